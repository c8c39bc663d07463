# mfal_add_test(<name> SOURCES <src>... [LINK <target>...] [DEPENDS <target>...]
#               [LABELS <label>...] [CLI])
# One GoogleTest executable; each test becomes a ctest entry. Tests find the
# build tree through compile definitions:
#   MFAL_SOURCE_DIR   the repository root
#   MFAL_PLUGIN_DIR   <build>/plugins (the bundled plugins with manifests)
#   MFAL_BINARY       the mfal command line
#   MFAL_TESTDATA_DIR tests/data
# CLI: the test runs the mfal binary, so building the test builds it first
# (left out otherwise, so a test of one concept does not compile them all).
# mfal_test_definitions(<target>): the build-tree definitions above, also for
# a library of helpers that several test executables share.
function(mfal_test_definitions target)
  target_compile_definitions(${target} PRIVATE
    MFAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MFAL_PLUGIN_DIR="${MFAL_BUILD_PLUGIN_DIR}"
    MFAL_BINARY="$<TARGET_FILE:mfal>"
    MFAL_TESTDATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endfunction()

function(mfal_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "CLI" "" "SOURCES;LINK;DEPENDS;LABELS")
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LINK})
  mfal_test_definitions(${name})
  # The tests' own sources at -O0 in Release, those of the numerical code's
  # tests (MFAL_NUMERICAL_DIRS: they instantiate its inline Eigen code) at
  # -O1: what they test (the core libraries, the plugins, mfal) stays at
  # -O3, and without -ffast-math the optimisation level changes no
  # floating-point result, so the tests check the same bits; -O3 compiles
  # test code about 40 % longer than -O1, -O1 about 15 % longer than -O0
  # (docs/performance.md#building). The sanitizer tree keeps its own levels.
  if(NOT MFAL_SANITIZE)
    set(level -O0)
    foreach(dir IN LISTS MFAL_NUMERICAL_DIRS)
      string(FIND "${CMAKE_CURRENT_SOURCE_DIR}/" "${PROJECT_SOURCE_DIR}/${dir}/" at)
      if(at EQUAL 0)
        set(level -O1)
      endif()
    endforeach()
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:${level}>)
  endif()
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  if(ARG_CLI)
    add_dependencies(${name} mfal)
  endif()
  # Any campaign a test runs evaluates in mfal-worker processes (the default isolation).
  add_dependencies(${name} mfal-worker)
  set_property(GLOBAL APPEND PROPERTY MFAL_UNIT_TESTS ${name})  # for sanitize.* (MfalSanitize.cmake)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()
