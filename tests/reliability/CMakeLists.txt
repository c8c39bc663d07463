# Reliability of the host's files and inputs: atomic results files, the
# journal on a full disk, the results-folder lock, parsers bounded in depth
# and numbers and counts range-checked.
mfal_add_test(test_reliability CLI
  SOURCES test_results_files.cpp test_parser_limits.cpp test_cli_inputs.cpp
  LINK mfal_campaign mfal_stl
  DEPENDS mfal_plugin_stl mfal_plugin_benchmarks)
target_include_directories(test_reliability PRIVATE ${PROJECT_SOURCE_DIR}/tests/foundation)
