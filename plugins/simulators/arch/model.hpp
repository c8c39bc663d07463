// One ARCH-COMP falsification model as the arch simulator plugin drives it:
// parameters (initial conditions) set at reset, inputs held constant over
// each output step, the state advanced by a
// fixed-step integrator whose step the plugin's configuration sets (that is
// what the cheap level changes).
#pragma once

#include <mfal/cpp/errors.hpp>
#include <mfal/cpp/simulator.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace mfal::plugins::arch {

class Model {
 public:
  virtual ~Model() = default;
  // Searched initial conditions (none for most problems).
  virtual std::vector<sdk::Parameter> params() const { return {}; }
  virtual std::vector<sdk::InputSignal> inputs() const = 0;
  // The output signals (the plugin adds the inputs after them).
  virtual std::vector<std::string> outputs() const = 0;
  // Seconds the requirements look at.
  virtual double horizon() const = 0;
  // Rejects an integration step the model cannot take (InvalidArgument).
  virtual void check_step(double /*h*/) const {}
  // The initial state, from one value per params() entry.
  virtual void reset(const double *params) = 0;
  // Advances `substeps` integration steps of `h` seconds with the inputs u.
  virtual void advance(const double *u, double h, int substeps) = 0;
  // One value per outputs() name.
  virtual void read(double *out) const = 0;
};

// Throws InvalidArgument(`message`) unless `step` divides `period` (a
// whole number of times, at least once) to a relative 1e-9.
inline long long require_divides(double period, double step, const std::string &message) {
  const double ratio = period / step;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
    throw sdk::InvalidArgument(message);
  return std::llround(ratio);  // how many steps make the period
}

// For check_step: an integration step `h` must divide a sampled part's
// `period` (the controller, the shift logic, the autopilot); `what` names
// that part in the message.
inline void require_step_divides(double period, double h, const std::string &what) {
  require_divides(period, h, "/substeps: the integration step must divide " + what);
}

}  // namespace mfal::plugins::arch
