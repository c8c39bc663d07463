// Chasing cars (ARCH-COMP FALS "CC", after Hu et al.): five cars in a line.
// Car 1 is driven by throttle and brake in [0, 1]:
//   v1' = -throttle - brake * v1,   y1' = v1.
// Each car k = 2..5 follows car k-1 through a three-mode automaton on the
// gap d = y_k - y_{k-1} (modes as in the competition's Stateflow model):
//   keeping:  v' = 0,  y' =  v;   d >= 15 -> chasing, d <= 5 -> braking
//   chasing:  v' = 1,  y' = -v;   d <= 10 -> keeping
//   braking:  v' = -v, y' = -v;   d >= 20 -> chasing
// Initially y = (0, 10, 20, 30, 40), v = 0, every follower keeping.
//
// The followers chatter between keeping and chasing, and a switch taken
// late moves every later one: positions taken with the guards checked only
// at the end of each step differ from the located solution by metres even
// at a 1e-4 s step. So each switch is located (bisection on the step to
// 1e-12 s, as the competition's variable-step solver locates its zero
// crossings; "switch_tolerance" widens that bracket, which is what the
// cheap level saves). Taken at the step's end instead, a follower keeps
// chasing or braking to it: gaps overshoot their guards by metres at a
// 0.5 s step, cars pass each other, and the gap requirements fail where
// the located model satisfies them.
#pragma once

#include "model.hpp"

#include <array>

namespace mfal::plugins::arch {

class ChasingCars : public Model {
 public:
  enum class Mode { keeping, chasing, braking };

  // `switch_tolerance`: seconds to which each located switch is bracketed.
  explicit ChasingCars(double switch_tolerance) : tolerance_(switch_tolerance) {}

  std::vector<sdk::InputSignal> inputs() const override;
  std::vector<std::string> outputs() const override;
  double horizon() const override { return 100.0; }
  void reset(const double *params) override;
  void advance(const double *u, double h, int substeps) override;
  void read(double *out) const override;

  Mode mode(int car) const { return mode_[static_cast<size_t>(car)]; }

 private:
  using State = std::array<double, 10>;  // y1..y5, v1..v5
  State derivative(const State &s, double throttle, double brake) const;
  State rk4(const State &s, double h, double throttle, double brake) const;
  bool any_guard(const State &s) const;
  void switch_modes();

  double tolerance_ = 1e-12;
  State s_{};
  std::array<Mode, 5> mode_{};  // index 0 (car 1) unused
};

}  // namespace mfal::plugins::arch
