// Automatic transmission (ARCH-COMP FALS "AT", after Hoxha, Abbas and
// Fainekos 2014: MathWorks' "Modeling an Automatic Transmission Controller",
// the competition's Autotrans_shift model). Inputs throttle in [0, 100] and
// brake torque in [0, 325] (lb-ft); outputs speed (mph), RPM, gear.
//
// States: the engine speed Ne (rpm, from 1000, limited to [600, 6000]) and
// the wheel speed Nw (rpm, from 0):
//   Iei Ne' = Te(throttle, Ne) - Ti
//   Iv  Nw' = Rfd Tout - sign(mph) (40 + 0.02 mph^2 + brake)
// with the torque converter at speed ratio SR = R(gear) Rfd Nw / Ne:
//   Ti = (Ne / K(SR))^2,  Tout = R(gear) Ti T(SR),  mph = 2 pi Nw 60 / 5280.
// Te, K and T are the model's lookup tables (linear inter- and
// extrapolation), R the gear ratios. The shift logic is a Stateflow chart
// sampled every 0.04 s: from steady state it arms an upshift when speed
// exceeds the threshold up(throttle, gear) and a downshift when it falls
// below down(throttle, gear); an armed shift is taken two samples later if
// the condition still holds there, and dropped as soon as it does not.
// The thresholds are computed from the throttle at each sample. The
// competition integrates with Simulink's fixed-step ode5 (Dormand-Prince's
// fifth-order weights) at 0.01 s, inputs held over each step; so does the
// top level here.
#pragma once

#include "model.hpp"

#include <array>

namespace mfal::plugins::arch {

class Transmission : public Model {
 public:
  enum class Selection { steady, upshifting, downshifting };

  std::vector<sdk::InputSignal> inputs() const override;
  std::vector<std::string> outputs() const override;
  double horizon() const override { return 30.0; }
  void check_step(double h) const override;
  void reset(const double *params) override;
  void advance(const double *u, double h, int substeps) override;
  void read(double *out) const override;

 private:
  using State = std::array<double, 2>;  // Nw, Ne
  State derivative(const State &x, double throttle, double brake) const;
  void shift_logic(double throttle);
  double speed() const;

  State x_{};
  int gear_ = 1;
  Selection selection_ = Selection::steady;
  unsigned samples_in_state_ = 0;  // chart samples since entering the selection state
  long long steps_ = 0;            // integration steps taken
};

}  // namespace mfal::plugins::arch
