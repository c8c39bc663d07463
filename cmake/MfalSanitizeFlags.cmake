# The flags of the sanitizer tree (MFAL_SANITIZE=ON, configured by ctest's
# sanitize_build, see MfalSanitize.cmake): every object of the host, the
# plugins and the tests under AddressSanitizer and UndefinedBehaviorSanitizer,
# any UB report fatal. -O0 compiles in half the time of -O1, but Eigen's
# expression templates at -O0 run the numerical code 40-190x slower than the
# Release tests (mfal_test_model: 87 s of CPU against 2.3 s), so the folders
# of that code (MFAL_NUMERICAL_DIRS) get -O1 (mfal_sanitize_o1, called once
# every target exists), their tests too: they instantiate the inline
# numerical code of those folders' headers, and at -O0 mfal_test_model
# spent more CPU running than it saved compiling (docs/performance.md#building).
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${sanitize} -O0 -g0)
add_link_options(${sanitize})

# Every target defined in `dir` and the folders below it, into `out`.
function(mfal_targets_under dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    mfal_targets_under(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(mfal_sanitize_o1)
  foreach(dir IN LISTS MFAL_NUMERICAL_DIRS)
    mfal_targets_under(${PROJECT_SOURCE_DIR}/${dir} targets)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY" AND NOT type STREQUAL "UTILITY")
        target_compile_options(${target} PRIVATE -O1)  # after -O0: the last one counts
      endif()
    endforeach()
  endforeach()
endfunction()

# In this tree every C++ target shares a precompiled header (nlohmann::json,
# Eigen, the standard library; GoogleTest for the tests), built once per
# kind of object with CMake's -fpch-instantiate-templates, so their common
# templates are parsed and instantiated once: a single-source test compiles
# in about half the CPU time (docs/performance.md#building). Clang refuses a
# PCH built with other options, so there is one per optimisation level (-O0,
# or -O1 in MFAL_NUMERICAL_DIRS) and per kind: the tests (-fPIE, with
# GoogleTest), the static libraries and executables (-fPIC or -fPIE), the
# plugins (-fPIC with hidden visibility). A target with other options, C
# sources, or a macro of its own that may change those headers
# (EIGEN_RUNTIME_NO_MALLOC, BOOST_*) parses them itself.
set(MFAL_SANITIZE_PCH_HEADERS <nlohmann/json.hpp> <Eigen/Core>
  <algorithm> <chrono> <cmath> <filesystem> <fstream> <map> <memory> <optional> <random> <set> <sstream> <string>
  <thread> <vector>)

function(mfal_sanitize_pch_origin name type)
  set(source ${PROJECT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "int mfal_pch_origin_${name}() { return 0; }\n")
  set(headers ${MFAL_SANITIZE_PCH_HEADERS})
  if(type STREQUAL "TEST")
    file(WRITE ${source} "int main() { return 0; }\n")
    add_executable(${name} EXCLUDE_FROM_ALL ${source})
    target_link_libraries(${name} PRIVATE GTest::gtest)
    mfal_test_definitions(${name})
    list(PREPEND headers <gtest/gtest.h> <Eigen/Dense>)
  elseif(type STREQUAL "EXECUTABLE")
    file(WRITE ${source} "int main() { return 0; }\n")
    add_executable(${name} EXCLUDE_FROM_ALL ${source})
  elseif(type STREQUAL "MODULE_LIBRARY")
    add_library(${name} MODULE EXCLUDE_FROM_ALL ${source})
    set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  else()
    add_library(${name} STATIC EXCLUDE_FROM_ALL ${source})
  endif()
  target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${ARGN})
  target_precompile_headers(${name} PRIVATE ${headers})
endfunction()

# The kind of PCH a target can use (empty when none): its type, and for
# the tests, which are executables of their own kind.
function(mfal_sanitize_pch_kind target out)
  set(kind "")
  get_target_property(type ${target} TYPE)
  get_property(tests GLOBAL PROPERTY MFAL_UNIT_TESTS)
  get_target_property(definitions ${target} COMPILE_DEFINITIONS)
  if(NOT definitions)
    set(definitions "")
  endif()
  list(FILTER definitions EXCLUDE REGEX "^MFAL_")
  get_target_property(sources ${target} SOURCES)
  list(FILTER sources EXCLUDE REGEX "\\.(cpp|hpp|h)$")
  get_target_property(imported ${target} IMPORTED)
  if(definitions OR sources OR imported OR target MATCHES "^mfal_pch_")
    # other macros, C sources, or an origin itself
  elseif(target IN_LIST tests)
    set(kind TEST)
  elseif(type STREQUAL "EXECUTABLE" OR type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "MODULE_LIBRARY")
    get_target_property(visibility ${target} CXX_VISIBILITY_PRESET)
    get_target_property(inlines ${target} VISIBILITY_INLINES_HIDDEN)
    if(type STREQUAL "MODULE_LIBRARY" AND visibility STREQUAL "hidden" AND inlines)
      set(kind MODULE_LIBRARY)
    elseif(NOT visibility)
      set(kind ${type})
    endif()
  endif()
  set(${out} ${kind} PARENT_SCOPE)
endfunction()

function(mfal_sanitize_pch_targets)
  mfal_targets_under(${PROJECT_SOURCE_DIR} targets)
  foreach(target IN LISTS targets)
    mfal_sanitize_pch_kind(${target} kind)
    if(NOT kind)
      continue()
    endif()
    get_target_property(options ${target} COMPILE_OPTIONS)
    foreach(level o0 o1)
      get_target_property(origin_options mfal_pch_${kind}_${level} COMPILE_OPTIONS)
      if(options STREQUAL origin_options)
        target_precompile_headers(${target} REUSE_FROM mfal_pch_${kind}_${level})
      endif()
    endforeach()
  endforeach()
endfunction()

# Called at the top once every target exists, after mfal_sanitize_o1.
function(mfal_sanitize_pch)
  set(kinds STATIC_LIBRARY MODULE_LIBRARY EXECUTABLE)
  if(MFAL_BUILD_TESTS)
    find_package(GTest REQUIRED)  # its targets are the tests folder's; this runs at the top
    list(APPEND kinds TEST)
  endif()
  foreach(kind IN LISTS kinds)
    mfal_sanitize_pch_origin(mfal_pch_${kind}_o0 ${kind})
    mfal_sanitize_pch_origin(mfal_pch_${kind}_o1 ${kind} -O1)
  endforeach()
  mfal_sanitize_pch_targets()
endfunction()
