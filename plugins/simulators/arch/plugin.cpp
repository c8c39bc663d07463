// The ARCH-COMP falsification models behind the simulator ABI, one library
// for every problem: a manifest picks the problem and the integration step.
// What is searched are the models' input signals (ABI 1.4), whose values
// at each step are published as signals after the model's outputs, so a
// requirement may refer to them (NN's reference), and for F16 its initial
// attitude as parameters.
//
// Config: "problem": "at" | "cc" | "nn" | "f16" | "afc"; "time_step": seconds between outputs
// (the trace the requirements are evaluated on); "substeps": integration
// steps per output step (time_step / substeps is the integrator's step);
// "switch_tolerance" (cc only, default 1e-12 s): how closely each mode
// switch inside a step is bracketed;
// "initial_altitude" (f16 only, default 2338 ft).
#include "afc.hpp"
#include "chasing_cars.hpp"
#include "common/config.hpp"
#include "f16.hpp"
#include "maglev.hpp"
#include "transmission.hpp"

#include <mfal/plugin.hpp>

#include <cmath>
#include <memory>

namespace mfal::plugins::arch {
namespace {

namespace cfg = simulators;

std::unique_ptr<Model> make_model(const std::string &problem, const cfg::Json &c, const sdk::CreateContext &ctx) {
  if (problem == "cc") {
    const double tolerance = cfg::number_or(c, "", "switch_tolerance", 1e-12);
    if (!(tolerance > 0.0 && tolerance <= 0.01))
      throw sdk::InvalidArgument("/switch_tolerance: must be in (0, 0.01] s");
    return std::make_unique<ChasingCars>(tolerance);
  }
  if (problem == "nn") return std::make_unique<Maglev>(NarmaL2::load(ctx.resource_path("narmamaglev.json")));
  if (problem == "at") return std::make_unique<Transmission>();
  if (problem == "afc") return std::make_unique<FuelControl>();
  if (problem == "f16") {
    const double altitude = cfg::number_or(c, "", "initial_altitude", 2338.0);
    if (!(altitude > 0.0 && altitude < 40000.0))
      throw sdk::InvalidArgument("/initial_altitude: must be in (0, 40000) ft");
    return std::make_unique<F16>(altitude);
  }
  throw sdk::InvalidArgument("/problem: unknown problem '" + problem + "' (known: at, cc, nn, f16, afc)");
}

}  // namespace

class ArchSimulator : public sdk::Simulator {
 public:
  explicit ArchSimulator(const sdk::CreateContext &ctx) {
    const auto c = cfg::parse_config(ctx.config_json());
    cfg::check_keys(c, "", {"problem", "time_step", "substeps", "switch_tolerance", "initial_altitude"});
    if (!c.contains("problem") || !c.at("problem").is_string())
      throw sdk::InvalidArgument("/problem: a string naming the model is required");
    model_ = make_model(c.at("problem").get<std::string>(), c, ctx);
    time_step_ = cfg::number_or(c, "", "time_step", 0.1);
    substeps_ = static_cast<int>(cfg::integer_or(c, "", "substeps", 1));
    if (!(time_step_ > 0)) throw sdk::InvalidArgument("/time_step: must be positive");
    if (substeps_ < 1) throw sdk::InvalidArgument("/substeps: must be at least 1");
    max_steps_ = static_cast<uint64_t>(require_divides(
        model_->horizon(), time_step_, "/time_step: must divide the horizon of " + std::to_string(model_->horizon()) + " s"));
    model_->check_step(time_step_ / substeps_);
    params_ = model_->params();
    inputs_ = model_->inputs();
    outputs_ = model_->outputs();
    u_.resize(inputs_.size());
  }

  sdk::SimulatorDescription describe() const override {
    sdk::SimulatorDescription d;
    d.params = params_;
    d.inputs = inputs_;
    d.layout.obs_names = outputs_;
    d.signal_names = outputs_;
    for (const auto &u : inputs_) d.signal_names.push_back(u.name);
    d.time_step = time_step_;
    d.max_steps = max_steps_;
    return d;
  }

  // The inputs start at their lower bounds until the host sets them.
  void reset(const double *params, uint64_t, double *obs) override {
    model_->reset(params);
    for (size_t i = 0; i < inputs_.size(); ++i) u_[i] = inputs_[i].lower;
    steps_ = 0;
    model_->read(obs);
  }

  void set_inputs(const double *values) override { u_.assign(values, values + inputs_.size()); }

  sdk::StepOutcome step(const double *, double *obs) override {
    model_->advance(u_.data(), time_step_ / substeps_, substeps_);
    model_->read(obs);
    ++steps_;
    return {0.0, false, steps_ >= max_steps_};
  }

  void signals(double *out) const override {
    model_->read(out);
    for (size_t i = 0; i < u_.size(); ++i) out[outputs_.size() + i] = u_[i];
  }

 private:
  std::unique_ptr<Model> model_;
  std::vector<sdk::Parameter> params_;
  std::vector<sdk::InputSignal> inputs_;
  std::vector<std::string> outputs_;
  std::vector<double> u_;
  double time_step_ = 0.1;
  int substeps_ = 1;
  uint64_t max_steps_ = 0;
  uint64_t steps_ = 0;
};

}  // namespace mfal::plugins::arch

MFAL_PLUGIN(mfal::plugins::arch::ArchSimulator, "arch", "1.0.0",
            "ARCH-COMP falsification models (automatic transmission, chasing cars, magnetic levitation with its NARMA-L2 "
            "controller, F-16 ground-collision avoidance, abstract fuel control)")
