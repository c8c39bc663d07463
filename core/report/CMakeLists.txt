# What is drawn from a campaign's results: the HTML report (report.hpp) and
# its parts: SVG charts (svg_plot.hpp), the parameter-space view
# (pair_plot.hpp), the worst counterexample's signals (worst_trace_chart.hpp)
# the failed evaluations (failures_html.hpp), the progress curves
# (progress_curves.hpp), the counterexample tables (counterexample_table.hpp),
# the per-requirement summary (requirement_summary.hpp), the comparisons
# it reads from a specification's text (comparisons.hpp), the signals and
# temporal windows a predicate's text names (predicate_text.hpp) and the
# replayed episodes those charts draw (episode.hpp).
add_library(mfal_report STATIC
  svg_plot.cpp
  failures_html.cpp
  worst_trace_chart.cpp
  pair_plot.cpp
  progress_curves.cpp
  confirmation_rates.cpp
  counterexample_table.cpp
  comparisons.cpp
  episode.cpp
  predicate_text.cpp
  requirement_summary.cpp
  report_script.cpp
  report.cpp)
target_link_libraries(mfal_report PUBLIC mfal_campaign mfal_analysis)
