// The `mlp` controller plugin: runs a policy file (config key "policy", a
// path relative to the manifest's folder) deterministically.
#include "network.hpp"
#include "policy.hpp"

#include <mfal/plugin.hpp>

#include <memory>
#include <string>

namespace mfal::plugins::mlp {

class MlpController : public mfal::sdk::Controller {
 public:
  MlpController(const mfal::sdk::CreateContext &ctx, const mfal::sdk::Layout &layout) {
    const mfal::sdk::Config config(ctx.config_json(), {"policy"});  // a misspelt key would leave the policy unread
    std::string file;
    try {
      file = config.text("policy", "");
    } catch (const mfal::sdk::InvalidArgument &) {
      // not a string: the message below says what to give
    }
    if (file.empty())
      throw mfal::sdk::InvalidArgument(
          "config: /policy: expected the policy file's path, e.g. {\"id\": \"mlp\", \"config\": {\"policy\": "
          "\"my_policy.json\"}} (in a campaign relative to the campaign file, in a manifest to " +
          ctx.resource_dir() + ")");
    const std::string path = ctx.resource_path(file);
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
