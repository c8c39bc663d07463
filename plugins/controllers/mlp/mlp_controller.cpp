// The `mlp` controller plugin: runs a policy file (config key "policy", a
// path relative to the manifest's folder) deterministically.
#include "network.hpp"
#include "policy.hpp"

#include <mfal/plugin.hpp>

#include <nlohmann/json.hpp>

#include <memory>

namespace mfal::plugins::mlp {

class MlpController : public mfal::sdk::Controller {
 public:
  MlpController(const mfal::sdk::CreateContext &ctx, const mfal::sdk::Layout &layout) {
    nlohmann::json config;
    try {
      config = nlohmann::json::parse(ctx.config_json());
    } catch (const nlohmann::json::parse_error &e) {
      throw mfal::sdk::InvalidArgument(std::string("config is not valid JSON: ") + e.what());
    }
    mfal::sdk::Config(ctx.config_json(), {"policy"});  // a misspelt key would leave the policy unread
    auto it = config.find("policy");
    if (!config.is_object() || it == config.end() || !it->is_string() || it->get<std::string>().empty())
      throw mfal::sdk::InvalidArgument(
          "config: /policy: expected the policy file's path, e.g. {\"id\": \"mlp\", \"config\": {\"policy\": "
          "\"my_policy.json\"}} (in a campaign relative to the campaign file, in a manifest to " +
          ctx.resource_dir() + ")");
    const std::string path = ctx.resource_path(it->get<std::string>());
    Policy policy;
    try {
      policy = load_policy(path);
    } catch (const PolicyError &) {
      throw;
    } catch (const std::exception &e) {
      throw mfal::sdk::IoError(e.what());
    }
    bind_to_layout(policy, layout, path);
    network_ = std::make_unique<PolicyNetwork>(std::move(policy));
  }

  void act(const double *obs, double *action) override { network_->act(obs, action); }

 private:
  std::unique_ptr<PolicyNetwork> network_;
};

}  // namespace mfal::plugins::mlp

MFAL_PLUGIN(mfal::plugins::mlp::MlpController, "mlp", "1.0.0",
            "Deterministic multilayer-perceptron policy read from a policy file (schemas/policy.schema.json)")
