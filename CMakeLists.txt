cmake_minimum_required(VERSION 3.25)
project(mfal VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Falsification of learning-based controllers by multi-fidelity Bayesian optimisation")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The tests and benchmarks are left out of a plain build (they are most of
# its compile time: docs/performance.md#building); README's test command
# turns them on with -DMFAL_BUILD_TESTS=ON.
option(MFAL_BUILD_TESTS "Build the test suite and register it with ctest" OFF)
set(MFAL_BUILD_BENCH AUTO CACHE STRING "Build the benchmarks in bench/: ON, OFF, or AUTO (with the tests, so the test command keeps them compiling)")
set_property(CACHE MFAL_BUILD_BENCH PROPERTY STRINGS AUTO ON OFF)
if(MFAL_BUILD_BENCH STREQUAL "AUTO")
  set(mfal_build_bench ${MFAL_BUILD_TESTS})
else()
  set(mfal_build_bench ${MFAL_BUILD_BENCH})
endif()
option(MFAL_SANITIZE "Instrument everything with ASan/UBSan (the sanitizer tree ctest builds, cmake/MfalSanitize.cmake)" OFF)
# On by default, so in CI (when clang-14 and compiler-rt are installed):
# nothing forks while other threads run any more (evaluation workers are
# posix_spawn'ed mfal-worker processes), so clang 14's ASan, which does not
# lock its allocator around fork(), can no longer hang a worker (why it was
# off once: cmake/MfalSanitize.cmake).
option(MFAL_SANITIZE_TESTS "Add the sanitize.* tests: the unit tests under ASan/UBSan (needs clang; which: cmake/MfalSanitize.cmake)" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MfalPlugin)
include(MfalLinker)
# The folders of the numerical code (Eigen's expression templates, the
# hand-written linear algebra) and of its tests: at -O0 they run 40-190x
# slower, so they keep an optimisation level where the rest of a tree's
# code gets none (the sanitizer tree's objects, the tests' own sources:
# MfalSanitizeFlags.cmake, MfalTest.cmake).
set(MFAL_NUMERICAL_DIRS core/model core/acquisition plugins/acquisitions plugins/controllers tools/train
  tests/model tests/acquisition)
if(MFAL_SANITIZE)
  include(MfalSanitizeFlags)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(box2d REQUIRED)
find_package(CLI11 REQUIRED)
if(NOT MFAL_SANITIZE)
  include(MfalPython)
endif()
include(MfalFmu)

# Where the bundled plugins live, relative to the mfal binary, in the build
# tree and in the install prefix (the binary finds them with no variable set).
set(MFAL_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")
set(MFAL_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/mfal/plugins")
set(MFAL_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/mfal")

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(tools)
if(MFAL_WITH_PYTHON)
  add_subdirectory(python)
endif()

include(MfalInstall)

if(MFAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(NOT MFAL_SANITIZE)
    include(MfalFuzz)
    if(MFAL_SANITIZE_TESTS)
      include(MfalSanitize)
    endif()
  endif()
endif()
if(mfal_build_bench)
  add_subdirectory(bench)
endif()
include(MfalUnity)
if(MFAL_SANITIZE)
  mfal_sanitize_o1()
  mfal_sanitize_pch()
endif()
