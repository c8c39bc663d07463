# Fuzzing and sanitizers in ctest, when clang with libFuzzer is installed
# (Debian: clang-14, libfuzzer-14-dev, libclang-rt-14-dev). ctest configures
# and builds fuzz/ with clang as its own project (fixture mfal_fuzz_build),
# then runs each libFuzzer harness for MFAL_FUZZ_SECONDS on its corpus in
# fuzz/corpus/<name>/ (new inputs go to the build tree, never the sources)
# and the ASan/UBSan build of the parser tests. Without clang none of these
# tests exist, and configure says so.
set(MFAL_FUZZ_SECONDS 12 CACHE STRING "Seconds each libFuzzer harness runs in ctest")
find_program(MFAL_CLANGXX NAMES clang++-14 clang++)
find_program(MFAL_CLANG NAMES clang-14 clang)
set(fuzz_ok OFF)
if(MFAL_CLANGXX AND MFAL_CLANG)
  execute_process(COMMAND ${MFAL_CLANGXX} -print-file-name=libclang_rt.fuzzer-x86_64.a
    OUTPUT_VARIABLE fuzzer_lib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(fuzzer_lib AND IS_ABSOLUTE "${fuzzer_lib}" AND EXISTS "${fuzzer_lib}")
    set(fuzz_ok ON)
  endif()
endif()
if(NOT fuzz_ok)
  message(STATUS "mfal: clang with libFuzzer not found: the fuzz and sanitizer tests are left out")
  return()
endif()
message(STATUS "mfal: fuzz and sanitizer tests with ${MFAL_CLANGXX}")

set(fuzz_bin "${PROJECT_BINARY_DIR}/fuzz")
add_test(NAME fuzz_build COMMAND ${CMAKE_COMMAND}
  -DSOURCE=${PROJECT_SOURCE_DIR}/fuzz -DBINARY=${fuzz_bin}
  -DCXX=${MFAL_CLANGXX} -DCC=${MFAL_CLANG} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
  -P ${PROJECT_SOURCE_DIR}/cmake/MfalFuzzBuild.cmake)
set_tests_properties(fuzz_build PROPERTIES FIXTURES_SETUP mfal_fuzz_build TIMEOUT 900 LABELS fuzz)

foreach(name campaign manifest stl policy trace)
  add_test(NAME fuzz_${name} COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
    ${fuzz_bin}/fuzz_${name} -max_total_time=${MFAL_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=1024 -max_len=65536
    -print_final_stats=1 -artifact_prefix=${fuzz_bin}/artifacts/${name}-
    ${fuzz_bin}/corpus/${name} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${name})
  set_tests_properties(fuzz_${name} PROPERTIES FIXTURES_REQUIRED mfal_fuzz_build TIMEOUT 300 LABELS fuzz)
endforeach()

add_test(NAME asan_parser_tests COMMAND ${fuzz_bin}/asan_parser_tests)
set_tests_properties(asan_parser_tests PROPERTIES FIXTURES_REQUIRED mfal_fuzz_build TIMEOUT 300 LABELS fuzz
  ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
