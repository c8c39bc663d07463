# The bundled plugins: each one a MODULE library beside its manifests.
if(MFAL_WITH_PYTHON)
  add_subdirectory(python-bridge)  # the embedded interpreter of the Python bridge plugins
endif()
add_subdirectory(simulators)
add_subdirectory(controllers)
add_subdirectory(specifications)
add_subdirectory(acquisitions)
