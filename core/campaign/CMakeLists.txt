# Campaigns: system evaluation, journal, ask/tell engine, runner, results.
# What is computed from results is in core/analysis,
# what is drawn from them in core/report.
# The campaign and the system under test alone: what evaluators need
# (core/evaluation builds on it; the rest of the campaign builds on both).
add_library(mfal_campaign_system STATIC
  campaign.cpp
  falsify.cpp
  input_signal.cpp
  formula_error.cpp
  plugin_folders.cpp
  system.cpp)
target_link_libraries(mfal_campaign_system PUBLIC mfal_common mfal_config mfal_plugin_host)
# The journal and the ask/tell engine over the system: what the analysis of
# a run's evaluations needs (core/analysis builds on it; the runner and the
# results build on both).
add_library(mfal_campaign_engine STATIC
  journal.cpp
  engine.cpp)
target_link_libraries(mfal_campaign_engine PUBLIC mfal_campaign_system)
add_library(mfal_campaign STATIC
  check.cpp
  campaign_code.cpp
  stall_watch.cpp
  run_journal.cpp
  run_changes.cpp
  model_step.cpp
  proposal_worker.cpp
  tree_surrogate.cpp
  results.cpp
  counterexample_traces.cpp
  progress.cpp
  measured_cost.cpp
  request_hand_out.cpp
  runner.cpp
  run_failures.cpp
  folder_lock.cpp)
target_link_libraries(mfal_campaign PUBLIC mfal_campaign_engine mfal_analysis mfal_campaign_system mfal_evaluation mfal_common mfal_config mfal_plugin_host mfal_model mfal_acquisition_opt)
find_package(Threads REQUIRED)
target_link_libraries(mfal_campaign PRIVATE Threads::Threads)

