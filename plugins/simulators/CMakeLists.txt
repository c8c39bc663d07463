# Bundled simulators plugins: one add_subdirectory per plugin.
add_subdirectory(common)
add_subdirectory(cartpole)
add_subdirectory(mountaincar)
add_subdirectory(lunarlander)
add_subdirectory(benchmarks)
if(MFAL_WITH_PYTHON)
  add_subdirectory(python-env)
endif()
