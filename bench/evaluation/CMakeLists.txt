# Isolation overhead: an evaluation in process vs in a worker process
# (mfal-worker).
add_executable(bench_evaluator bench_evaluator.cpp)
target_link_libraries(bench_evaluator PRIVATE mfal_evaluation benchmark::benchmark)
target_compile_definitions(bench_evaluator PRIVATE MFAL_PLUGIN_DIR="${MFAL_BUILD_PLUGIN_DIR}"
                                                   MFAL_WORKER_BINARY="$<TARGET_FILE:mfal-worker>")
add_dependencies(bench_evaluator mfal-worker)
