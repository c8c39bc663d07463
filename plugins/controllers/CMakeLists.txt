# Bundled controllers plugins: one add_subdirectory per plugin.
add_subdirectory(mlp)
if(MFAL_WITH_PYTHON)
  add_subdirectory(python-policy)
endif()
