# mfal_clang_runtime(<result> <runtime>): <result> is ON when clang (Debian's
# clang-14, or clang) is installed with compiler-rt's libclang_rt.<runtime>
# (libclang-rt-14-dev; libFuzzer's also needs libfuzzer-14-dev), and sets
# MFAL_CLANGXX / MFAL_CLANG, and MFAL_CLANG_STATUS says which (for configure's
# message). The fuzz and the sanitizer tests need it.
find_program(MFAL_CLANGXX NAMES clang++-14 clang++)
find_program(MFAL_CLANG NAMES clang-14 clang)
function(mfal_clang_runtime result runtime)
  set(found OFF)
  if(MFAL_CLANGXX AND MFAL_CLANG)
    execute_process(COMMAND ${MFAL_CLANGXX} -print-file-name=libclang_rt.${runtime}-x86_64.a
      OUTPUT_VARIABLE lib OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(lib AND IS_ABSOLUTE "${lib}" AND EXISTS "${lib}")
      set(found ON)
    endif()
  endif()
  if(found)
    set(MFAL_CLANG_STATUS "with ${MFAL_CLANGXX}" PARENT_SCOPE)
  else()
    set(MFAL_CLANG_STATUS "left out: clang with libclang_rt.${runtime} not found" PARENT_SCOPE)
  endif()
  set(${result} ${found} PARENT_SCOPE)
endfunction()

# mfal_add_clang_build(<test> SOURCE <dir> BINARY <dir> [ARGS <-D...>...]
#                      [TARGETS <target>...] [DIRS <dir>...])
# A ctest entry that configures SOURCE in BINARY with clang (and this build's
# compiler launcher) plus ARGS, builds TARGETS (all when none) with -j2 and
# creates DIRS (cmake/MfalClangBuild.cmake).
function(mfal_add_clang_build test)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "SOURCE;BINARY" "ARGS;TARGETS;DIRS")
  foreach(list ARGS TARGETS DIRS)
    string(REPLACE ";" "," ${list} "${ARG_${list}}")  # one -D each for the script
  endforeach()
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND}
    -DSOURCE=${ARG_SOURCE} -DBINARY=${ARG_BINARY} -DARGS=${ARGS} -DTARGETS=${TARGETS} -DDIRS=${DIRS}
    -DCXX=${MFAL_CLANGXX} -DCC=${MFAL_CLANG} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${PROJECT_SOURCE_DIR}/cmake/MfalClangBuild.cmake)
endfunction()
