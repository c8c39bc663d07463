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

# In this tree the test executables share a precompiled header (GoogleTest,
# nlohmann::json, Eigen, the standard library), built once per optimisation
# level with CMake's -fpch-instantiate-templates, so their common templates
# are parsed and instantiated once: a single-source test compiles in about
# half the CPU time (docs/performance.md#building). Clang refuses a PCH built
# with other options, so a test uses the one built with its own (-O0, or -O1
# in MFAL_SANITIZE_O1_DIRS); a test with other options or a macro of its own
# that may change those headers (EIGEN_RUNTIME_NO_MALLOC) parses them itself.
function(mfal_sanitize_test_pch_origin name)
  set(source ${PROJECT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "int main() { return 0; }\n")
  add_executable(${name} EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json)
  mfal_test_definitions(${name})
  target_compile_options(${name} PRIVATE ${ARGN})
  target_precompile_headers(${name} PRIVATE
    <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
    <algorithm> <chrono> <cmath> <filesystem> <fstream> <map> <optional> <random> <set> <sstream> <string>
    <thread> <vector>)
endfunction()

function(mfal_sanitize_test_pch)
  find_package(GTest REQUIRED)  # its targets are the tests folder's; this runs at the top
  mfal_sanitize_test_pch_origin(mfal_test_pch_o0)
  mfal_sanitize_test_pch_origin(mfal_test_pch_o1 -O1)
  get_target_property(o0 mfal_test_pch_o0 COMPILE_OPTIONS)  # this tree's, from add_compile_options
  get_target_property(o1 mfal_test_pch_o1 COMPILE_OPTIONS)
  get_property(tests GLOBAL PROPERTY MFAL_UNIT_TESTS)
  foreach(test IN LISTS tests)
    get_target_property(options ${test} COMPILE_OPTIONS)
    get_target_property(definitions ${test} COMPILE_DEFINITIONS)
    if(NOT definitions)
      set(definitions "")
    endif()
    list(FILTER definitions EXCLUDE REGEX "^MFAL_")
    if(definitions)
      continue()
    elseif(options STREQUAL o0)
      target_precompile_headers(${test} REUSE_FROM mfal_test_pch_o0)
    elseif(options STREQUAL o1)
      target_precompile_headers(${test} REUSE_FROM mfal_test_pch_o1)
    endif()
  endforeach()
endfunction()
