# Reliability of the host's files and inputs: atomic results files, the
# journal on a full disk, the results-folder lock, parsers bounded in depth
# and numbers and counts range-checked.
mfal_add_test(test_reliability CLI
  SOURCES test_results_files.cpp test_parser_limits.cpp test_cli_inputs.cpp
  LINK mfal_campaign mfal_stl
  DEPENDS mfal_plugin_stl mfal_plugin_benchmarks)
target_include_directories(test_reliability PRIVATE ${PROJECT_SOURCE_DIR}/tests/foundation)

# Hardening: what hostile plugins and hostile files must not do to mfal
# (crash it, clobber files, hang silently, leave orphans), each case a
# fixture manifest of one library (fx_hostile) or a crafted input.
set(MFAL_HOSTILE_FIXTURE_DIR "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
file(GLOB hostile_manifests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.plugin.json")
mfal_add_plugin(fx_hostile SOURCES plugins/fx_hostile.cpp OUTPUT_DIR "${MFAL_HOSTILE_FIXTURE_DIR}"
  MANIFESTS ${hostile_manifests})
mfal_add_plugin(fx_hostile_acquisition SOURCES plugins/fx_hostile_acquisition.cpp
  OUTPUT_DIR "${MFAL_HOSTILE_FIXTURE_DIR}")
mfal_add_test(test_hardening CLI
  SOURCES test_hostile_plugins.cpp test_hostile_files.cpp
  LINK mfal_campaign
  DEPENDS mfal_plugin_fx_hostile mfal_plugin_fx_hostile_acquisition mfal_plugin_stl mfal_plugin_benchmarks mfal_plugin_mlp
          mfal_plugin_cartpole mfal_plugin_lcb mfal_plugin_entropy-search)
target_include_directories(test_hardening PRIVATE ${PROJECT_SOURCE_DIR}/tests/foundation)
target_compile_definitions(test_hardening PRIVATE MFAL_HOSTILE_FIXTURE_DIR="${MFAL_HOSTILE_FIXTURE_DIR}")
