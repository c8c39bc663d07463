# Campaign tests: the loader's messages, the engine (ask/tell, designs,
# confirmations, budgets, purity), the per-predicate model, results and the
# report on real plugins; the command line end to end (run in every method,
# bit-for-bit reproducibility, --resume after SIGKILL, evaluate, replay,
# report).
find_package(Boost 1.74 REQUIRED)
set(campaign_test_plugins
  mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_ei mfal_plugin_entropy-search mfal_plugin_random)
mfal_add_test(test_campaign_core
  SOURCES test_loader.cpp test_engine.cpp test_journal.cpp test_results.cpp test_efficacy.cpp test_progress.cpp test_run_changes.cpp test_worst_trace_chart.cpp test_pair_plot.cpp helpers.cpp
  LINK mfal_campaign Boost::headers
  DEPENDS ${campaign_test_plugins})
mfal_add_test(test_campaign_cli CLI
  SOURCES test_cli.cpp test_validate.cpp test_campaign_paths.cpp test_resume.cpp helpers.cpp
  LINK mfal_campaign Boost::headers
  DEPENDS ${campaign_test_plugins} mfal_plugin_cartpole mfal_plugin_mlp)
mfal_add_test(test_campaign_default CLI
  SOURCES test_default.cpp helpers.cpp
  LINK mfal_campaign
  DEPENDS mfal_plugin_cartpole mfal_plugin_mlp mfal_plugin_stl mfal_plugin_entropy-search
  LABELS slow)
mfal_add_test(test_campaign_code_specs
  SOURCES test_code_specs.cpp helpers.cpp
  LINK mfal_campaign Boost::headers
  DEPENDS mfal_plugin_stl mfal_plugin_cartpole mfal_plugin_mountaincar mfal_plugin_lunarlander mfal_plugin_mlp
          mfal_plugin_benchmarks)
mfal_add_test(test_failure_search_campaign
  SOURCES test_failure_search_campaign.cpp helpers.cpp
  LINK mfal_campaign
  DEPENDS mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_failure-search)
