# Benchmark functions simulator: one .so, one manifest per problem and level.
mfal_add_plugin(benchmarks
  SOURCES benchmarks.cpp functions.cpp reliability.cpp
  MANIFESTS
    forrester-low.plugin.json forrester-high.plugin.json
    currin-low.plugin.json currin-high.plugin.json
    park-low.plugin.json park-high.plugin.json
    borehole-low.plugin.json borehole-high.plugin.json
    hartmann3-low.plugin.json hartmann3-medium.plugin.json hartmann3-high.plugin.json
    four-branch-low.plugin.json four-branch-high.plugin.json
    multimodal-low.plugin.json multimodal-high.plugin.json
  LINK mfal_sim_common)
