# Install rules shared by the whole tree: the SDK as a CMake package
# (find_package(mfal) gives mfal::sdk and mfal_configure_plugin), and the
# schemas the binary reads at run time, and the policy converter. The mfal binary and the bundled
# plugins install themselves (tools/mfal, mfal_add_plugin).
include(CMakePackageConfigHelpers)

set(MFAL_INSTALL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/mfal")

install(TARGETS mfal_sdk EXPORT mfalTargets COMPONENT mfal_sdk)
install(EXPORT mfalTargets NAMESPACE mfal:: DESTINATION "${MFAL_INSTALL_CMAKE_DIR}" COMPONENT mfal_sdk)

# The ABI version, read from the header so it is written down once.
file(STRINGS "${PROJECT_SOURCE_DIR}/sdk/include/mfal/base.h" abi_lines REGEX "^#define MFAL_ABI_M(AJOR|INOR) ")
foreach(line IN LISTS abi_lines)
  if(line MATCHES "^#define (MFAL_ABI_M[A-Z]+) ([0-9]+)u")
    set(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/mfalConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/mfalConfig.cmake"
  INSTALL_DESTINATION "${MFAL_INSTALL_CMAKE_DIR}"
  PATH_VARS CMAKE_INSTALL_BINDIR MFAL_INSTALL_PLUGIN_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/mfalConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${PROJECT_BINARY_DIR}/cmake/mfalConfig.cmake"
  "${PROJECT_BINARY_DIR}/cmake/mfalConfigVersion.cmake"
  "${CMAKE_CURRENT_LIST_DIR}/MfalPluginTarget.cmake"
  "${CMAKE_CURRENT_LIST_DIR}/plugin-exports.map"
  DESTINATION "${MFAL_INSTALL_CMAKE_DIR}" COMPONENT mfal_sdk)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/schemas/" DESTINATION "${MFAL_INSTALL_DATA_DIR}/schemas"
  COMPONENT mfal_runtime FILES_MATCHING PATTERN "*.json")

# The PyTorch / Stable-Baselines3 policy converter (plugins/controllers/mlp/README.md).
install(PROGRAMS "${PROJECT_SOURCE_DIR}/tools/convert_policy.py" DESTINATION "${MFAL_INSTALL_DATA_DIR}/tools"
  COMPONENT mfal_runtime)
