# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer, when
# clang with compiler-rt is installed (Debian: clang-14, libclang-rt-14-dev).
# ctest's sanitize_build (fixture mfal_sanitize_build) configures this
# repository a second time in <build>/sanitize with clang and MFAL_SANITIZE=ON
# (cmake/MfalSanitizeFlags.cmake) and builds the GoogleTest executables there
# (with the plugins and the mfal binary they load or run, all instrumented);
# then sanitize.<test> runs each one. Without clang none of these tests
# exist, and configure says so. The Python tests are not unit test binaries
# (the interpreter is not instrumented) and are left out, and so are the
# executables of MFAL_SANITIZE_SKIP below; every other one, including any
# added later, is in the pass (docs/testing.md says what it covers).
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
# Left out: executables that drive whole campaigns or foreign programs end to
# end. Under the sanitizers they cost most of the pass (about half its run
# time, measured: docs/performance.md#building) and reach no memory-unsafe
# code that the pass does not already run through a unit test of its own:
# the parsers (foundation_config_test, spec_stl_tests, the policy format,
# test_reliability, the fuzzers), the journal and resume (test_campaign_core,
# test_scale_workers), the model numerics (the model and acquisition tests),
# the plugin ABI and hostile plugins (foundation_*, test_env_plugins,
# test_hardening), the worker protocol (test_evaluation, test_evaluation_cli)
# and FMU archives (test_fmu). They still run, uninstrumented, in the main tree.
set(MFAL_SANITIZE_SKIP
  test_campaign_cli             # the command line in every method, reproducibility, --resume
  test_campaign_default         # the default campaign (label slow)
  test_failure_search_campaign  # failure search's efficacy on whole campaigns
  test_faithful_levels          # the same, multi-fidelity against the top level alone
  test_campaign_rescale         # whole campaigns at 13 robustness scales
  test_sparse_campaign          # whole campaigns on the sparse GP through the command line
  test_arch_cli                 # the ARCH-COMP quick campaign end to end
  test_scale_mpi                # mpirun; OpenMPI's own leaks already turn the leak check off
  test_controller_policy_eval   # 100-episode evaluations of the shipped policies (label slow)
  test_controller_convert       # torch in an uninstrumented python3 converts policies
  test_report_browser)          # Chromium lays out the report of test_report_page's campaign
list(REMOVE_ITEM unit_tests ${MFAL_SANITIZE_SKIP})
list(JOIN MFAL_SANITIZE_SKIP ", " skipped)
message(STATUS "mfal: sanitize.* tests (the unit test executables under ASan/UBSan): ${MFAL_CLANG_STATUS}; not in that pass: ${skipped}")
if(NOT sanitize_ok)
  return()
endif()

set(sanitize_bin "${PROJECT_BINARY_DIR}/sanitize")
mfal_add_clang_build(sanitize_build SOURCE ${PROJECT_SOURCE_DIR} BINARY ${sanitize_bin}
  ARGS -DCMAKE_BUILD_TYPE=None -DMFAL_SANITIZE=ON -DMFAL_BUILD_TESTS=ON -DMFAL_BUILD_BENCH=OFF TARGETS ${unit_tests})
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
# budget). The slowest ones in the pass, in ctest's recorded costs (ctest
# -j2 on a loaded 2-core machine, the mean of two runs): test_evaluation_cli
# 37 s, test_hardening 35 s; every other one under 25 s.
set(MFAL_SANITIZE_TEST_TIMEOUT 300 CACHE STRING "Seconds one sanitize.<test> may run")
# Tests left out of an executable's pass (a gtest negative filter), each
# for its reason; they still run, uninstrumented, in the main tree:
# - test_hardening's Ctrl-C during an in-process model fit runs a whole
#   campaign's exact fit of 500 observations (62 s under ASan, about 8 s
#   uninstrumented) to reach the fit's stop flag, which test_fit's
#   FitStopped case runs through in the pass; the default-timeout test
#   waits out its 10 s floor twice (22 s) whatever the build.
set(MFAL_SANITIZE_EXCLUDE_test_hardening
  "HostilePlugins.SigintDuringAnInProcessModelFit*:HostilePlugins.AHangWithTheDefaultSettingsTimesOutAndIsReported")
# The pass's longest executables (seconds under ASan, ctest -j2 at low
# load): ctest starts a test of a higher COST first once the tree is built,
# so that they do not run alone at the end.
set(MFAL_SANITIZE_COST_test_hardening 45)
set(MFAL_SANITIZE_COST_test_evaluation_cli 40)
set(MFAL_SANITIZE_COST_test_scale_workers 23)
set(MFAL_SANITIZE_COST_foundation_cli_test 19)
foreach(test IN LISTS unit_tests)
  get_target_property(dir ${test} BINARY_DIR)
  file(RELATIVE_PATH rel "${PROJECT_BINARY_DIR}" "${dir}")
  set(leaks 1)
  if(test IN_LIST no_leak_check)
    set(leaks 0)
  endif()
  set(filter)
  if(DEFINED MFAL_SANITIZE_EXCLUDE_${test})
    set(filter "--gtest_filter=-${MFAL_SANITIZE_EXCLUDE_${test}}")
  endif()
  add_test(NAME sanitize.${test} COMMAND ${sanitize_bin}/${rel}/${test} ${filter} WORKING_DIRECTORY ${sanitize_bin}/${rel})
  if(DEFINED MFAL_SANITIZE_COST_${test})
    set_tests_properties(sanitize.${test} PROPERTIES COST ${MFAL_SANITIZE_COST_${test}})
  endif()
  # MFAL_WORKER unset: the sanitize tree's own (instrumented) mfal-worker is found in that build tree.
  set_tests_properties(sanitize.${test} PROPERTIES FIXTURES_REQUIRED mfal_sanitize_build TIMEOUT ${MFAL_SANITIZE_TEST_TIMEOUT}
    LABELS sanitize
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=${leaks}:handle_segv=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;GTEST_DEATH_TEST_STYLE=threadsafe"
    ENVIRONMENT_MODIFICATION "MFAL_WORKER=unset:")
endforeach()
