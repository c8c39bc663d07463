// Fixture simulator: a 1-D integrator x' = x + dt * b * u, u in [-1, 1].
// Parameters x0 (initial state) and b (input gain); config dt, max_steps
// and an optional offset_file (relative to the manifest's folder) whose
// number is added to x0, so a test can see resource_dir at work.
#include <mfal/plugin.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace {

class Integrator : public mfal::sdk::Simulator {
 public:
  explicit Integrator(const mfal::sdk::CreateContext &ctx) {
    const auto config = nlohmann::json::parse(ctx.config_json());
    dt_ = config.value("dt", 0.1);
    max_steps_ = config.value("max_steps", 20);
    if (!(dt_ > 0)) throw mfal::sdk::InvalidArgument("fx-integrator: config 'dt' must be positive, got " + std::to_string(dt_));
    // Below warning: shown only with `mfal --verbose`.
    ctx.log(MFAL_LOG_INFO, "created with dt " + std::to_string(dt_));
    ctx.log(MFAL_LOG_DEBUG, "max_steps " + std::to_string(max_steps_));
    if (config.contains("offset_file")) {
      const std::string file = ctx.resource_path(config["offset_file"].get<std::string>());
      std::ifstream in(file);
      if (!(in >> offset_)) throw mfal::sdk::IoError("fx-integrator: cannot read a number from " + file);
    }
  }
  mfal::sdk::SimulatorDescription describe() const override {
    mfal::sdk::SimulatorDescription d;
    d.params = {{"x0", -1.0, 1.0, 0.5}, {"b", 0.5, 2.0, 1.0}};
    d.layout.obs_names = {"x"};
    d.layout.action_lower = {-1.0};
    d.layout.action_upper = {1.0};
    d.signal_names = {"x", "u"};
    d.time_step = dt_;
    d.max_steps = static_cast<uint64_t>(max_steps_);
    return d;
  }
  void reset(const double *params, uint64_t, double *obs) override {
    x_ = params[0] + offset_;
    b_ = params[1];
    u_ = 0.0;
    steps_ = 0;
    obs[0] = x_;
  }
  mfal::sdk::StepOutcome step(const double *action, double *obs) override {
    u_ = action[0];
    if (u_ < -1.0 || u_ > 1.0) throw mfal::sdk::InvalidArgument("fx-integrator: action outside [-1, 1]");
    x_ += dt_ * b_ * u_;
    obs[0] = x_;
    ++steps_;
    return {-x_ * x_, std::abs(x_) > 10.0, steps_ >= max_steps_};
  }
  void signals(double *out) const override {
    out[0] = x_;
    out[1] = u_;
  }

 private:
  double dt_ = 0.1, offset_ = 0.0, x_ = 0.0, b_ = 1.0, u_ = 0.0;
  int max_steps_ = 20, steps_ = 0;
};

}  // namespace

MFAL_PLUGIN(Integrator, "fx-integrator", "1.0.0", "fixture: 1-D integrator x' = x + dt b u")
