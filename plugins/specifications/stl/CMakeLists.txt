# Signal temporal logic: the library (parser, robustness, decomposition) is
# static so tests and benches use it directly; the plugin wraps it.
add_library(mfal_stl STATIC
  ast.cpp
  lexer.cpp
  parser.cpp
  window.cpp
  robustness.cpp
  decompose.cpp
  spec.cpp)
add_library(mfal::stl ALIAS mfal_stl)
target_include_directories(mfal_stl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfal_stl PUBLIC mfal::sdk)

mfal_add_plugin(stl
  SOURCES plugin.cpp
  MANIFESTS
    stl.plugin.json
    spec-cartpole.plugin.json
    spec-mountaincar.plugin.json
    spec-lunarlander.plugin.json
    spec-cartpole-code.plugin.json
    spec-mountaincar-code.plugin.json
    spec-lunarlander-code.plugin.json
    spec-mountaincar-rare.plugin.json
    spec-lunarlander-rare.plugin.json
    spec-arch-at1.plugin.json
    spec-arch-at2.plugin.json
    spec-arch-at51.plugin.json
    spec-arch-at52.plugin.json
    spec-arch-at53.plugin.json
    spec-arch-at54.plugin.json
    spec-arch-at6a.plugin.json
    spec-arch-at6b.plugin.json
    spec-arch-at6c.plugin.json
    spec-arch-at6abc.plugin.json
    spec-arch-cc1.plugin.json
    spec-arch-cc2.plugin.json
    spec-arch-cc3.plugin.json
    spec-arch-cc4.plugin.json
    spec-arch-cc5.plugin.json
    spec-arch-ccx.plugin.json
    spec-arch-nn-003.plugin.json
    spec-arch-nn-004.plugin.json
    spec-arch-nnx.plugin.json
    spec-arch-f16.plugin.json
    spec-arch-afc27.plugin.json
    spec-arch-afc29.plugin.json
    spec-arch-afc33.plugin.json
  LINK mfal_stl nlohmann_json::nlohmann_json)
