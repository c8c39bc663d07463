# Foundation: JSON/schema config, plugin loading, the mfal CLI, the SDK, install.
set(MFAL_FIXTURE_DIR "${CMAKE_CURRENT_BINARY_DIR}/fixtures")
add_subdirectory(plugins)

set(fixture_defs MFAL_FIXTURE_DIR="${MFAL_FIXTURE_DIR}")

mfal_add_test(foundation_config_test
  SOURCES test_json_file.cpp test_schema.cpp test_schema_suite.cpp
  LINK mfal_config
  LABELS foundation)

mfal_add_test(foundation_plugin_test
  SOURCES test_manifest.cpp test_loading.cpp test_instances.cpp test_registry.cpp test_exports.cpp
  LINK mfal_plugin_host
  DEPENDS ${MFAL_FIXTURE_TARGETS}
  LABELS foundation)
target_compile_definitions(foundation_plugin_test PRIVATE ${fixture_defs})


mfal_add_test(foundation_cli_test
  SOURCES test_cli.cpp
  DEPENDS ${MFAL_FIXTURE_TARGETS}
  LABELS foundation
  CLI)
target_compile_definitions(foundation_cli_test PRIVATE ${fixture_defs})
add_subdirectory(sdk)

# The install tree on its own: install, build the out-of-tree example
# against it, run the installed binary (ctest fixtures order the steps).
set(install_args -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test/prefix
  -DEXAMPLE_SRC=${PROJECT_SOURCE_DIR}/examples/third-party-simulator
  -DEXAMPLE_BUILD=${CMAKE_CURRENT_BINARY_DIR}/install-test/example)
foreach(step install example check list)
  add_test(NAME foundation.install.${step}
    COMMAND ${CMAKE_COMMAND} ${install_args} -DSTEP=${step} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(foundation.install.${step} PROPERTIES LABELS "foundation;install" TIMEOUT 300)
endforeach()
set_tests_properties(foundation.install.install PROPERTIES FIXTURES_SETUP mfal_installed)
set_tests_properties(foundation.install.example PROPERTIES FIXTURES_REQUIRED mfal_installed FIXTURES_SETUP mfal_example)
set_tests_properties(foundation.install.check foundation.install.list PROPERTIES
  FIXTURES_REQUIRED "mfal_installed;mfal_example")

# The pure-C example, built with strict C99 warnings against the install and
# checked against a Python integration (python3 is on the test install line;
# a build without it, e.g. the quick start, leaves this one test out).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME foundation.install.c_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test/prefix
    -DEXAMPLE_SRC=${PROJECT_SOURCE_DIR}/examples/c-simulator
    -DEXAMPLE_BUILD=${CMAKE_CURRENT_BINARY_DIR}/install-test/c-example
    -DPYTHON=${Python3_EXECUTABLE} -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/pendulum_reference.py
    -DSTEP=c_example -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(foundation.install.c_example PROPERTIES
  LABELS "foundation;install" TIMEOUT 300 FIXTURES_REQUIRED mfal_installed)
else()
  message(STATUS "python3 not found: foundation.install.c_example left out")
endif()
