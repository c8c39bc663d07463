// Fixture controller: u = clamp(-gain * obs[0]) for one continuous action
// ({"clamp": false}: unclamped, so it can leave the action bounds).
#include <mfal/plugin.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace {

class Proportional : public mfal::sdk::Controller {
 public:
  Proportional(const mfal::sdk::CreateContext &ctx, const mfal::sdk::Layout &layout) : layout_(layout) {
    const auto config = nlohmann::json::parse(ctx.config_json());
    gain_ = config.value("gain", 2.0);
    clamp_ = config.value("clamp", true);
    if (layout.discrete || layout.action_dim() != 1 || layout.obs_dim() < 1)
      throw mfal::sdk::InvalidArgument("fx-proportional: needs at least 1 observation and 1 continuous action, got " +
                                       std::to_string(layout.obs_dim()) + " observations and " +
                                       std::to_string(layout.action_dim()) +
                                       (layout.discrete ? " discrete" : " continuous") + " action values");
  }
  void act(const double *obs, double *action) override {
    action[0] = clamp_ ? std::clamp(-gain_ * obs[0], layout_.action_lower[0], layout_.action_upper[0]) : -gain_ * obs[0];
  }

 private:
  mfal::sdk::Layout layout_;
  double gain_ = 2.0;
  bool clamp_ = true;
};

}  // namespace

MFAL_PLUGIN(Proportional, "fx-proportional", "1.0.0", "fixture: proportional controller u = -k x")
