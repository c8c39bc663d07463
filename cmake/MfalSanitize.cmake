# Every unit test under AddressSanitizer and UndefinedBehaviorSanitizer, when
# clang with compiler-rt is installed (Debian: clang-14, libclang-rt-14-dev).
# ctest's sanitize_build (fixture mfal_sanitize_build) configures this
# repository a second time in <build>/sanitize with clang and MFAL_SANITIZE=ON
# (cmake/MfalSanitizeFlags.cmake) and builds the GoogleTest executables there
# (with the plugins and the mfal binary they load or run, all instrumented);
# then sanitize.<test> runs each one. Without clang none of these tests
# exist, and configure says so. The Python tests are not unit test binaries
# (the interpreter is not instrumented) and are left out.
# On by default (-DMFAL_SANITIZE_TESTS=OFF leaves them out). They were
# taken out of CI once (7961e1e) because a forked evaluation worker hung in
#   __sanitizer::SizeClassAllocator64<...>::GetFromAllocator <- asan_memalign
#   <- operator new <- campaign::System::evaluate
# when another thread of the test held that size class's lock at fork():
# clang 14's ASan has no fork handler for its allocator. That cannot happen
# any more, at the mechanism: nothing forks while other threads may run.
# Evaluation workers are posix_spawn'ed mfal-worker processes (the pool
# never forks: core/evaluation/worker_pool.hpp), the tests start programs
# with posix_spawn (tests/foundation/process.hpp), the full-disk test lowers
# its own file size limit instead of forking, and death tests re-execute
# the test binary ("threadsafe" style, also set below). Should anything
# still hang, each sanitize.* test has a TIMEOUT well under CI's budget.
include(MfalClang)
mfal_clang_runtime(sanitize_ok asan)
get_property(unit_tests GLOBAL PROPERTY MFAL_UNIT_TESTS)
message(STATUS "mfal: sanitize.* tests (the unit test executables under ASan/UBSan): ${MFAL_CLANG_STATUS}")
if(NOT sanitize_ok)
  return()
endif()

set(sanitize_bin "${PROJECT_BINARY_DIR}/sanitize")
mfal_add_clang_build(sanitize_build SOURCE ${PROJECT_SOURCE_DIR} BINARY ${sanitize_bin}
  ARGS -DCMAKE_BUILD_TYPE=None -DMFAL_SANITIZE=ON -DMFAL_BUILD_BENCH=OFF TARGETS ${unit_tests})
# The longest test: COST makes ctest start it first.
set_tests_properties(sanitize_build PROPERTIES FIXTURES_SETUP mfal_sanitize_build TIMEOUT 2400 COST 10000
  LABELS sanitize)

# handle_segv=0: the evaluation tests' faulty plugin segfaults on purpose and
# its worker must die of signal 11 (ASan would exit 1 instead); a real
# segfault still fails the test. No leak check under mpirun: OpenMPI's
# components leak at MPI_Finalize from dlopen'ed modules already unloaded,
# which LeakSanitizer can neither name nor suppress (addresses and UB are
# still checked).
set(no_leak_check test_scale_mpi)
# A hang fails in this many seconds instead of stalling CI (its 30 min
# budget). The slowest executables, measured three times each at load 4-6
# (ctest -j2): test_campaign_cli 42-100 s, test_campaign_default 42-70 s,
# test_campaign_rescale 52 s; every other one under 45 s.
set(MFAL_SANITIZE_TEST_TIMEOUT 300 CACHE STRING "Seconds one sanitize.<test> may run")
foreach(test IN LISTS unit_tests)
  get_target_property(dir ${test} BINARY_DIR)
  file(RELATIVE_PATH rel "${PROJECT_BINARY_DIR}" "${dir}")
  set(leaks 1)
  if(test IN_LIST no_leak_check)
    set(leaks 0)
  endif()
  add_test(NAME sanitize.${test} COMMAND ${sanitize_bin}/${rel}/${test} WORKING_DIRECTORY ${sanitize_bin}/${rel})
  # MFAL_WORKER unset: the sanitize tree's own (instrumented) mfal-worker is found in that build tree.
  set_tests_properties(sanitize.${test} PROPERTIES FIXTURES_REQUIRED mfal_sanitize_build TIMEOUT ${MFAL_SANITIZE_TEST_TIMEOUT}
    LABELS sanitize
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=${leaks}:handle_segv=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;GTEST_DEATH_TEST_STYLE=threadsafe"
    ENVIRONMENT_MODIFICATION "MFAL_WORKER=unset:")
endforeach()
