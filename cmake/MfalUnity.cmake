# Unity builds for the targets with several sources that share heavy headers
# (Eigen, nlohmann::json, GoogleTest, CLI11, pybind11): CMake compiles each
# batch of up to 8 of a target's sources as one translation unit, so those
# headers are parsed and their templates instantiated once per batch instead
# of once per file. Only the targets listed here, each checked to compile
# this way (no two of its sources define the same internal name); a source
# with its own compile definitions stays on its own. The sanitizer tree
# (MfalSanitize.cmake) is configured from the same files and gains the same.
# What it saves: docs/performance.md#building. -DMFAL_UNITY_BUILD=OFF
# compiles every source on its own (to find which file an error is in).
option(MFAL_UNITY_BUILD "Compile the targets of MFAL_UNITY_TARGETS as unity builds" ON)
set(MFAL_UNITY_TARGETS
  mfal_config mfal_plugin_host mfal_model mfal_acquisition_opt mfal_campaign_system mfal_campaign_engine mfal_campaign
  mfal_evaluation mfal_sim_common mfal_mlp_policy mfal_stl mfal_acquisition_common mfal_train mfal mfal_python
  test_campaign_core test_campaign_cli mfal_test_model foundation_plugin_test
  foundation_config_test acquisition_benchmarks_test test_evaluation test_fmu test_reliability
  test_hardening spec_stl_tests test_report
  mfal_report mfal_analysis mfal_fmu_import mfal_plugin_family
  mfal_test_sparse_model family_test acquisition_failure_search_test test_controller_no_alloc
  test_arch_inputs test_scale_workers test_scale_sleep test_scale_batch test_scale_mpi
  test_report_page test_sparse_campaign)
# Sources of those targets that define a name another source of theirs
# defines too, so they compile on their own.
set(MFAL_UNITY_SKIP tests/model/test_fit_edges.cpp)
if(MFAL_UNITY_BUILD)
  # Targets of a folder left out of this build (the tests without
  # MFAL_BUILD_TESTS) do not exist and are passed over.
  foreach(target IN LISTS MFAL_UNITY_TARGETS)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON)
      foreach(source IN LISTS MFAL_UNITY_SKIP)
        set_property(SOURCE ${PROJECT_SOURCE_DIR}/${source} TARGET_DIRECTORY ${target}
          PROPERTY SKIP_UNITY_BUILD_INCLUSION ON)
      endforeach()
    endif()
  endforeach()
endif()
