# The flags of the sanitizer tree (MFAL_SANITIZE=ON, configured by ctest's
# sanitize_build, see MfalSanitize.cmake): every object of the host, the
# plugins and the tests under AddressSanitizer and UndefinedBehaviorSanitizer,
# any UB report fatal. -O0 compiles in half the time of -O1, but Eigen's
# expression templates at -O0 run the numerical code 40-190x slower than the
# Release tests (mfal_test_model: 87 s of CPU against 2.3 s), so the folders
# of that code (MFAL_SANITIZE_O1_DIRS) get -O1 (mfal_sanitize_o1, called once
# every target exists).
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${sanitize} -O0 -g0)
add_link_options(${sanitize})
set(MFAL_SANITIZE_O1_DIRS core/model core/acquisition plugins/acquisitions plugins/controllers tools/train
  tests/model tests/acquisition)

function(mfal_sanitize_o1_dir dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY" AND NOT type STREQUAL "UTILITY")
      target_compile_options(${target} PRIVATE -O1)  # after -O0: the last one counts
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    mfal_sanitize_o1_dir(${sub})
  endforeach()
endfunction()

function(mfal_sanitize_o1)
  foreach(dir IN LISTS MFAL_SANITIZE_O1_DIRS)
    mfal_sanitize_o1_dir(${PROJECT_SOURCE_DIR}/${dir})
  endforeach()
endfunction()

# In this tree the test executables share one precompiled header (GoogleTest,
# nlohmann::json, Eigen, the standard library), built once with CMake's
# -fpch-instantiate-templates, so their common templates are parsed and
# instantiated once: a single-source test compiles in about half the CPU time
# (docs/performance.md#building). Only the tests with this tree's plain flags
# use it: clang refuses a PCH built with other options (-O1 folders), and a
# test with a macro of its own that changes those headers
# (EIGEN_RUNTIME_NO_MALLOC) must parse them itself.
function(mfal_sanitize_test_pch)
  set(source ${PROJECT_BINARY_DIR}/mfal_test_pch.cpp)
  file(WRITE ${source} "int main() { return 0; }\n")
  find_package(GTest REQUIRED)  # its targets are the tests folder's; this runs at the top
  add_executable(mfal_test_pch EXCLUDE_FROM_ALL ${source})
  target_link_libraries(mfal_test_pch PRIVATE GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json)
  mfal_test_definitions(mfal_test_pch)
  target_precompile_headers(mfal_test_pch PRIVATE
    <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
    <algorithm> <chrono> <cmath> <filesystem> <fstream> <map> <optional> <random> <set> <sstream> <string>
    <thread> <vector>)
  get_target_property(plain mfal_test_pch COMPILE_OPTIONS)  # this tree's, from add_compile_options
  get_property(tests GLOBAL PROPERTY MFAL_UNIT_TESTS)
  foreach(test IN LISTS tests)
    get_target_property(options ${test} COMPILE_OPTIONS)
    get_target_property(definitions ${test} COMPILE_DEFINITIONS)
    if(NOT definitions)
      set(definitions "")
    endif()
    list(FILTER definitions EXCLUDE REGEX "^MFAL_")
    if(options STREQUAL plain AND NOT definitions)
      target_precompile_headers(${test} REUSE_FROM mfal_test_pch)
    endif()
  endforeach()
endfunction()
