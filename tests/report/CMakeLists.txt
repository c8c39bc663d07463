# Report tests: the parts of the HTML report drawn from results (the
# parameter-space view, the worst counterexample's signals, the per-cost
# curves, the comparisons read from a specification), parsed back as XML and
# checked against the data they draw; a real campaign's report and a real
# suite's per-requirement section checked against their results files; and that report as
# headless Chromium lays it out (where Chromium is installed).
find_package(Boost 1.74 REQUIRED)
mfal_add_test(test_report
  SOURCES test_worst_trace_chart.cpp test_pair_plot.cpp test_progress_curves.cpp test_comparisons.cpp
  LINK mfal_report Boost::headers)
# The campaign whose report the page and browser tests read, compiled once for both.
add_library(mfal_report_test_page STATIC page_fixture.cpp)
target_link_libraries(mfal_report_test_page PUBLIC mfal_campaign_test_helpers)
mfal_test_definitions(mfal_report_test_page)
set(report_page_plugins mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_ei mfal_plugin_random mfal_plugin_arch)
mfal_add_test(test_report_page CLI
  SOURCES test_report_page.cpp test_report_requirements.cpp
  LINK mfal_report_test_page mfal_report
  DEPENDS ${report_page_plugins})

find_program(MFAL_CHROMIUM NAMES chromium chromium-browser google-chrome-stable google-chrome)
if(MFAL_CHROMIUM)
  mfal_add_test(test_report_browser CLI
    SOURCES test_report_browser.cpp
    LINK mfal_report_test_page
    DEPENDS ${report_page_plugins})
  target_compile_definitions(test_report_browser PRIVATE MFAL_CHROMIUM="${MFAL_CHROMIUM}")
  message(STATUS "mfal: the report's browser test runs in ${MFAL_CHROMIUM}")
else()
  message(STATUS "mfal: chromium not found: the report's browser test (test_report_browser) is left out")
endif()
