# The fuzzing and sanitizer build: its own project, configured and built by
# ctest with clang (see cmake/MfalFuzz.cmake), because libFuzzer and the
# sanitizers need clang's runtime while the main build uses any compiler.
# It compiles only the parsers and loaders the harnesses reach, instrumented
# with libFuzzer coverage, AddressSanitizer and UndefinedBehaviorSanitizer
# (every unit test under the same sanitizers is cmake/MfalSanitize.cmake's).
cmake_minimum_required(VERSION 3.20)
project(mfal_fuzz LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

get_filename_component(src "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${sanitize} -g -O1)
add_link_options(${sanitize})
include(${src}/cmake/MfalLinker.cmake)

# What the harnesses reach, with libFuzzer's coverage instrumentation.
add_library(fuzz_parsers STATIC
  ${src}/core/config/json_file.cpp
  ${src}/core/config/paths.cpp
  ${src}/core/config/schema.cpp
  ${src}/core/config/schemas.cpp
  ${src}/core/campaign/campaign.cpp
  ${src}/core/campaign/falsify.cpp
  ${src}/core/campaign/input_signal.cpp
  ${src}/core/plugin/manifest.cpp
  ${src}/tools/mfal/trace_file.cpp
  ${src}/plugins/controllers/mlp/policy.cpp
  ${src}/plugins/specifications/stl/ast.cpp
  ${src}/plugins/specifications/stl/lexer.cpp
  ${src}/plugins/specifications/stl/parser.cpp
  ${src}/plugins/specifications/stl/window.cpp
  ${src}/plugins/specifications/stl/robustness.cpp
  ${src}/plugins/specifications/stl/decompose.cpp
  ${src}/plugins/specifications/stl/spec.cpp)
target_compile_options(fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link)
target_include_directories(fuzz_parsers PUBLIC
  ${src}/core ${src}/sdk/include ${src}/tools/mfal ${src}/plugins/controllers/mlp ${src}/plugins/specifications/stl)
target_link_libraries(fuzz_parsers PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen)
# Schemas from the source tree (no install layout here).
target_compile_definitions(fuzz_parsers PRIVATE MFAL_SCHEMA_RELDIR="../no-installed-schemas"
  MFAL_SCHEMA_SOURCE_DIR="${src}/schemas")

foreach(name campaign manifest stl policy trace manifest_long plugin_text)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_parsers)
endforeach()

