# Scale-out: batch proposals (q > 1) with pending points, the engine's
# window, the ABI 1.3 pending-points entry, evaluation workers, --resume
# with evaluations in flight, and (when OpenMPI is found) mpirun against
# the single-process results.
set(scale_fixtures "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
mfal_add_plugin(fx_pending SOURCES plugins/fx_pending.cpp OUTPUT_DIR "${scale_fixtures}"
  MANIFESTS plugins/fx-pending.plugin.json)
mfal_add_plugin(fx_pending_1_0 SOURCES plugins/fx_pending_1_0.cpp OUTPUT_DIR "${scale_fixtures}"
  MANIFESTS plugins/fx-pending-1-0.plugin.json)
set(scale_plugins mfal_plugin_benchmarks mfal_plugin_stl mfal_plugin_ei mfal_plugin_entropy-search
  mfal_plugin_fx_pending mfal_plugin_fx_pending_1_0)
# The journal readers of the worker and MPI tests, compiled once for both.
add_library(mfal_scale_test_journal STATIC journal_lines.cpp)
target_link_libraries(mfal_scale_test_journal PUBLIC nlohmann_json::nlohmann_json GTest::gtest)
mfal_add_test(test_scale_batch
  SOURCES test_batch.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS ${scale_plugins})
target_compile_definitions(test_scale_batch PRIVATE MFAL_SCALE_FIXTURES="${scale_fixtures}")
mfal_add_test(test_scale_workers CLI
  SOURCES test_workers.cpp
  LINK mfal_campaign_test_helpers mfal_scale_test_journal
  DEPENDS ${scale_plugins} mfal_plugin_fx_bad_acquisition)
# The failing-acquisition fixture of the foundation tests: a failed proposal under q > 1.
target_compile_definitions(test_scale_workers PRIVATE
  MFAL_FAILING_ACQUISITION_DIR="$<TARGET_FILE_DIR:mfal_plugin_fx_bad_acquisition>")

# mpirun against the single-process results (only with MPI; CI installs it).
if(TARGET mfal_evaluation_mpi)
  mfal_add_test(test_scale_mpi CLI
    SOURCES test_mpi.cpp
    LINK mfal_campaign_test_helpers mfal_scale_test_journal
    DEPENDS ${scale_plugins})
  target_compile_definitions(test_scale_mpi PRIVATE MFAL_MPIRUN="${MPIEXEC_EXECUTABLE}")
  target_include_directories(test_scale_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests/foundation)
endif()

# The sleep simulator: its robustness, its sleeps, its config checks, and
# many workers sleeping at once.
mfal_add_test(test_scale_sleep
  SOURCES test_sleep_simulator.cpp
  LINK mfal_campaign
  DEPENDS mfal_plugin_sleep mfal_plugin_stl mfal-worker)
