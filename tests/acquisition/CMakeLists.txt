# Acquisition plugins, their shared math, the benchmark functions and the
# acquisition optimiser.
mfal_add_test(acquisition_ep_test
  SOURCES test_ep_pmin.cpp
  LINK mfal_acquisition_common
  LABELS acquisition)
mfal_add_test(acquisition_plugins_test
  SOURCES test_acquisitions.cpp
  LINK mfal_model mfal_plugin_host
  DEPENDS mfal_plugin_entropy-search mfal_plugin_mes mfal_plugin_ei mfal_plugin_lcb mfal_plugin_random
  LABELS acquisition)
target_include_directories(acquisition_plugins_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
mfal_add_test(acquisition_next_point_test
  SOURCES test_next_point.cpp
  LINK mfal_acquisition_opt mfal_model mfal_plugin_host
  DEPENDS mfal_plugin_entropy-search mfal_plugin_mes mfal_plugin_ei mfal_plugin_lcb mfal_plugin_random
          mfal_plugin_benchmarks mfal_plugin_failure-search
  LABELS acquisition)
mfal_add_test(acquisition_benchmarks_test
  SOURCES test_benchmarks.cpp test_reliability.cpp
  LINK mfal_model mfal_plugin_host
  DEPENDS mfal_plugin_benchmarks
  LABELS acquisition)

# The out-of-tree acquisition: build it against the installed SDK, then
# propose points with it (two ctest entries ordered by a fixture).
add_executable(acquisition_third_party_test test_third_party.cpp)
target_link_libraries(acquisition_third_party_test PRIVATE
  GTest::gtest GTest::gtest_main mfal_acquisition_opt mfal_model mfal_plugin_host)
target_compile_definitions(acquisition_third_party_test PRIVATE MFAL_PLUGIN_DIR="${MFAL_BUILD_PLUGIN_DIR}")
set(third_party_build ${CMAKE_CURRENT_BINARY_DIR}/third-party/example)
add_test(NAME acquisition.third_party.build
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/third-party/prefix
          -DEXAMPLE_SRC=${PROJECT_SOURCE_DIR}/examples/third-party-acquisition -DEXAMPLE_BUILD=${third_party_build}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/third_party.cmake)
set_tests_properties(acquisition.third_party.build PROPERTIES
  FIXTURES_SETUP acquisition_third_party LABELS acquisition TIMEOUT 300)
add_test(NAME acquisition.third_party.propose COMMAND acquisition_third_party_test)
set_tests_properties(acquisition.third_party.propose PROPERTIES
  FIXTURES_REQUIRED acquisition_third_party ENVIRONMENT "MFAL_THIRD_PARTY_DIR=${third_party_build}"
  LABELS acquisition TIMEOUT 300)
mfal_add_test(acquisition_mes_information_test
  SOURCES test_max_value_information.cpp
  LINK mfal_acquisition_common
  LABELS acquisition)
mfal_add_test(acquisition_failure_search_test
  SOURCES test_failure_search.cpp test_failure_search_refuted.cpp test_failure_search_probe_lead.cpp
    test_failure_search_level_evidence.cpp
  LINK mfal_model mfal_plugin_host mfal_acquisition_common
  DEPENDS mfal_plugin_failure-search
  LABELS acquisition)
target_include_directories(acquisition_failure_search_test PRIVATE
  ${PROJECT_SOURCE_DIR}/plugins/acquisitions/failure-search)
mfal_add_test(acquisition_failure_search_level_cut_test
  SOURCES test_failure_search_level_cut.cpp test_failure_search_level_share.cpp
  LINK mfal_model mfal_plugin_host
  DEPENDS mfal_plugin_failure-search
  LABELS acquisition)
target_include_directories(acquisition_failure_search_level_cut_test PRIVATE
  ${PROJECT_SOURCE_DIR}/plugins/acquisitions/failure-search)
mfal_add_test(acquisition_gaussian_test
  SOURCES test_gaussian.cpp
  LINK mfal_acquisition_common
  LABELS acquisition)
mfal_add_test(family_test
  SOURCES test_family.cpp ${PROJECT_SOURCE_DIR}/plugins/simulators/family/instance.cpp
  LINK mfal_model mfal_plugin_host
  DEPENDS mfal_plugin_family
  LABELS acquisition)
target_include_directories(family_test PRIVATE
  ${PROJECT_SOURCE_DIR}/plugins/simulators/family ${PROJECT_SOURCE_DIR}/plugins/simulators)
