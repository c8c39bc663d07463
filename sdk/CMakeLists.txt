# The SDK: C99 headers of the plugin ABI, the header-only C helper (mfal/c/)
# and the header-only C++ helper.
# A third party's plugin needs this target and nothing else.
add_library(mfal_sdk INTERFACE)
add_library(mfal::sdk ALIAS mfal_sdk)
target_include_directories(mfal_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mfal_sdk INTERFACE c_std_99)
set_target_properties(mfal_sdk PROPERTIES EXPORT_NAME sdk)
install(DIRECTORY include/mfal DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT mfal_sdk)
