# Math shared by the bundled acquisitions (EP for p_min, quadrature,
# candidate sets): a static library linked into each plugin. It sees only
# the SDK, like the plugins themselves.
add_library(mfal_acquisition_common STATIC
  ep_pmin.cpp
  frozen_update.cpp
  quadrature.cpp
  max_value_information.cpp
  min_value_gumbel.cpp
  candidates.cpp)
target_include_directories(mfal_acquisition_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfal_acquisition_common PUBLIC mfal::sdk Eigen3::Eigen nlohmann_json::nlohmann_json)
set_target_properties(mfal_acquisition_common PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
