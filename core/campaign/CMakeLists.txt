# Campaigns: system evaluation, journal, ask/tell engine, results, report
# (owner: campaign).
add_library(mfal_campaign STATIC
  campaign.cpp
  check.cpp
  formula_error.cpp
  plugin_folders.cpp
  system.cpp
  journal.cpp
  engine.cpp
  model_step.cpp
  tree_surrogate.cpp
  results.cpp
  progress.cpp
  runner.cpp
  svg_plot.cpp
  report.cpp)
target_link_libraries(mfal_campaign PUBLIC mfal_common mfal_config mfal_plugin_host mfal_model mfal_acquisition_opt)
find_package(Threads REQUIRED)
target_link_libraries(mfal_campaign PRIVATE Threads::Threads)
