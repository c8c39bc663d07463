# Mountain car: the physics as a static library (tests and benchmarks call it
# directly) and the plugin with one manifest per fidelity scenario.
add_library(mfal_mountaincar_dynamics STATIC mountaincar_dynamics.cpp)
target_link_libraries(mfal_mountaincar_dynamics PUBLIC mfal_sim_common)
target_include_directories(mfal_mountaincar_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mfal_add_plugin(mountaincar
  SOURCES plugin.cpp
  MANIFESTS
    mountaincar.plugin.json
    mountaincar-noise.plugin.json
    mountaincar-round.plugin.json
    mountaincar-3l-low.plugin.json
    mountaincar-3l-mid.plugin.json
    mountaincar-3l-high.plugin.json
    mountaincar-coarse-step.plugin.json
    mountaincar-coarse10.plugin.json
    mountaincar-short.plugin.json
    mountaincar-3c-low.plugin.json
    mountaincar-3c-mid.plugin.json
    mountaincar-3c-high.plugin.json
  LINK mfal_mountaincar_dynamics)
