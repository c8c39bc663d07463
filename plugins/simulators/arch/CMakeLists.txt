# ARCH-COMP falsification models: one .so, one manifest per problem and
# fidelity level (a level differs by its integration and output steps).
mfal_add_plugin(arch
  SOURCES plugin.cpp afc.cpp chasing_cars.cpp f16.cpp f16_aero.cpp maglev.cpp transmission.cpp
  MANIFESTS
    arch-at-low.plugin.json arch-at-high.plugin.json
    arch-cc-low.plugin.json arch-cc-high.plugin.json
    arch-nn-low.plugin.json arch-nn-high.plugin.json
    arch-f16-low.plugin.json arch-f16-high.plugin.json
    arch-afc-low.plugin.json arch-afc-high.plugin.json
  DATA narmamaglev.json
  LINK mfal_sim_common)
