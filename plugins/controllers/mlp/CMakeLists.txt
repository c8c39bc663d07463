# The policy file format (shared with the trainer) and the `mlp` controller
# plugin that runs it. The trained policies ship as data beside their
# manifests.
add_library(mfal_mlp_policy STATIC policy.cpp network.cpp)
add_library(mfal::mlp_policy ALIAS mfal_mlp_policy)
target_include_directories(mfal_mlp_policy PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mfal_mlp_policy PUBLIC mfal::sdk Eigen3::Eigen nlohmann_json::nlohmann_json)

mfal_add_plugin(mlp
  SOURCES mlp_controller.cpp
  MANIFESTS mlp.plugin.json policy-cartpole.plugin.json policy-mountaincar.plugin.json policy-lunarlander.plugin.json
  DATA cartpole.policy.json mountaincar.policy.json lunarlander.policy.json
  LINK mfal_mlp_policy)
