# The ARCH-COMP problems: the input-signal parametrisation, and the arch
# models and requirements against the independent references of
# reference.py (python3 from the test install line; a build without it
# leaves the model test out and says so) and, for F16, against stored
# reference trajectories (data/f16_reference.json, and for AFC
# data/afc_reference.json).
set(arch_test_plugins mfal_plugin_arch mfal_plugin_stl)
mfal_add_test(test_arch_inputs
  SOURCES test_input_signal.cpp test_input_switch_times.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS ${arch_test_plugins}
  LABELS arch)
target_include_directories(test_arch_inputs PRIVATE ${PROJECT_SOURCE_DIR}/tests)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  mfal_add_test(test_arch_models
    SOURCES test_arch_models.cpp
    LINK mfal_campaign_test_helpers
    DEPENDS ${arch_test_plugins}
    LABELS arch)
  target_compile_definitions(test_arch_models PRIVATE MFAL_PYTHON="${Python3_EXECUTABLE}")
else()
  message(STATUS "python3 not found: test_arch_models left out")
endif()
mfal_add_test(test_arch_f16
  SOURCES test_arch_f16.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS ${arch_test_plugins}
  LABELS arch)
target_include_directories(test_arch_f16 PRIVATE ${PROJECT_SOURCE_DIR}/tests)
mfal_add_test(test_arch_afc
  SOURCES test_arch_afc.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS ${arch_test_plugins}
  LABELS arch)
target_include_directories(test_arch_afc PRIVATE ${PROJECT_SOURCE_DIR}/tests)
mfal_add_test(test_arch_table
  SOURCES test_falsification_table.cpp
  LINK mfal_campaign
  LABELS arch)
mfal_add_test(test_arch_cli CLI
  SOURCES test_arch_cli.cpp
  LINK mfal_campaign_test_helpers
  DEPENDS ${arch_test_plugins} mfal_plugin_failure-search mfal_plugin_benchmarks
  LABELS arch)
target_include_directories(test_arch_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
