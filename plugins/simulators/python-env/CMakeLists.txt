# python-env: Gymnasium-API environments written in Python as a simulator
# plugin (embedded interpreter). Bundled example env: envs/numpy_cartpole.py.
mfal_add_plugin(python-env
  SOURCES python_env.cpp
  MANIFESTS python-cartpole.plugin.json python-cartpole-noise.plugin.json
  LINK mfal_python_bridge mfal_sim_common)
# The example env beside the manifests (their python_path is "envs").
configure_file(envs/numpy_cartpole.py "${MFAL_BUILD_PLUGIN_DIR}/python-env/envs/numpy_cartpole.py" COPYONLY)
install(FILES envs/numpy_cartpole.py DESTINATION "${MFAL_INSTALL_PLUGIN_DIR}/python-env/envs" COMPONENT mfal_runtime)
