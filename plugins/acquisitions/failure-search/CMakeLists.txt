mfal_add_plugin(failure-search
  SOURCES failure_search.cpp
  MANIFESTS failure-search.plugin.json
  LINK mfal_acquisition_common)
