# python-policy: a Python callable (an SB3 model's predict, a torch module)
# as a controller plugin (embedded interpreter).
mfal_add_plugin(python-policy
  SOURCES python_policy.cpp
  MANIFESTS python-policy.plugin.json
  LINK mfal_python_bridge)
