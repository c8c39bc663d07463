# Campaign tests: the loader's messages, the engine (ask/tell, designs,
# confirmations, budgets, purity), the per-predicate model, results and the
# report on real plugins; the command line end to end (run in every method,
# bit-for-bit reproducibility, --resume after SIGKILL, evaluate, replay,
# report).
find_package(Boost 1.74 REQUIRED)
# The helpers (scratch folders, the registry, the command line) compiled
# once for every campaign and scale test executable.
add_library(mfal_campaign_test_helpers STATIC helpers.cpp)
target_link_libraries(mfal_campaign_test_helpers PUBLIC mfal_campaign GTest::gtest)
mfal_test_definitions(mfal_campaign_test_helpers)
set(campaign_test_plugins
  mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_ei mfal_plugin_entropy-search mfal_plugin_random)
mfal_add_test(test_campaign_core
  SOURCES test_loader.cpp test_method_presets.cpp test_engine.cpp test_journal.cpp test_results.cpp test_efficacy.cpp test_progress.cpp test_run_changes.cpp
  LINK mfal_campaign_test_helpers mfal_report Boost::headers
  DEPENDS ${campaign_test_plugins})
mfal_add_test(test_campaign_cli CLI
  SOURCES test_cli.cpp test_validate.cpp test_campaign_paths.cpp test_resume.cpp test_isolated_proposals.cpp
          test_calibrate.cpp
  LINK mfal_campaign_test_helpers Boost::headers
  DEPENDS ${campaign_test_plugins} mfal_plugin_cartpole mfal_plugin_mlp)
mfal_add_test(test_campaign_default CLI
  SOURCES test_default.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_cartpole mfal_plugin_mlp mfal_plugin_stl mfal_plugin_entropy-search mfal_plugin_failure-search
  LABELS slow)
mfal_add_test(test_campaign_code_specs
  SOURCES test_code_specs.cpp
  LINK mfal_campaign_test_helpers Boost::headers
  DEPENDS mfal_plugin_stl mfal_plugin_cartpole mfal_plugin_mountaincar mfal_plugin_lunarlander mfal_plugin_mlp
          mfal_plugin_benchmarks)
mfal_add_test(test_campaign_cheap_levels CLI
  SOURCES test_cheap_levels.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_stl mfal_plugin_cartpole mfal_plugin_mountaincar mfal_plugin_lunarlander mfal_plugin_mlp)
mfal_add_test(test_failure_search_campaign
  SOURCES test_failure_search_campaign.cpp test_sparse_level_cut.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_benchmarks mfal_plugin_family mfal_plugin_stl mfal_plugin_failure-search)
mfal_add_test(test_sparse_campaign CLI
  SOURCES test_sparse_campaign.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_ei mfal_plugin_entropy-search mfal_plugin_mes
          mfal_plugin_lcb mfal_plugin_failure-search)
mfal_add_test(test_campaign_rescale
  SOURCES test_rescale.cpp
  LINK mfal_campaign_test_helpers Boost::headers
  DEPENDS mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_entropy-search mfal_plugin_mes mfal_plugin_ei
          mfal_plugin_lcb mfal_plugin_random mfal_plugin_failure-search)

# A flat fixture acquisition (never installed) for the BO step's wiring.
set(MFAL_CAMPAIGN_FIXTURE_DIR "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
mfal_add_plugin(fx_flat_acquisition SOURCES plugins/fx_flat_acquisition.cpp LINK nlohmann_json::nlohmann_json
  OUTPUT_DIR "${MFAL_CAMPAIGN_FIXTURE_DIR}" MANIFESTS plugins/fx-flat.plugin.json)
mfal_add_test(test_campaign_model_step
  SOURCES test_model_step.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_fx_flat_acquisition)
target_compile_definitions(test_campaign_model_step PRIVATE MFAL_CAMPAIGN_FIXTURE_DIR="${MFAL_CAMPAIGN_FIXTURE_DIR}")
mfal_add_test(test_faithful_levels
  SOURCES test_faithful_levels.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_benchmarks mfal_plugin_cartpole mfal_plugin_mlp mfal_plugin_stl mfal_plugin_failure-search)
mfal_add_test(test_auto_level_scale
  SOURCES test_auto_level_scale.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_failure-search)
