# Cart-pole: the physics as a static library (tests and benchmarks call it
# directly) and the plugin with one manifest per fidelity scenario.
add_library(mfal_cartpole_dynamics STATIC cartpole_dynamics.cpp)
target_link_libraries(mfal_cartpole_dynamics PUBLIC mfal_sim_common)
target_include_directories(mfal_cartpole_dynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mfal_add_plugin(cartpole
  SOURCES plugin.cpp
  MANIFESTS
    cartpole.plugin.json
    cartpole-noise.plugin.json
    cartpole-round.plugin.json
    cartpole-3l-low.plugin.json
    cartpole-3l-mid.plugin.json
    cartpole-3l-high.plugin.json
    cartpole-coarse-step.plugin.json
    cartpole-short.plugin.json
    cartpole-short20.plugin.json
    cartpole-3c-low.plugin.json
    cartpole-3c-mid.plugin.json
    cartpole-3c-high.plugin.json
  LINK mfal_cartpole_dynamics)
