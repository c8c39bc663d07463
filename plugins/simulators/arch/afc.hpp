// Abstract fuel control (ARCH-COMP FALS "AFC"; Jin, Deshmukh, Kapinski,
// Ueda and Butts, "Powertrain Control Verification Benchmark", HSCC 2014),
// as the competition's AbstractFuelControl_M1 model states it.
//
// Inputs: the pedal angle u (deg, "throttle") and the engine speed N (rpm,
// saturated to [900, 1100]; omega = N pi / 30).
// Plant (continuous; states: throttle lag a, manifold pressure p, fuel
// puddle m, exhaust lag e, A/F sensor lag s):
//   a' = 10 (u - a),  theta = clamp(a + 8.8, 0, 90)
//   throttle flow  q = f(theta) g(p) sign(1 - p),
//     f = 2.821 - 0.05231 theta + 0.10299 theta^2 - 0.00063 theta^3,
//     r = min(p, 1/p), g = 2 sqrt(r - r^2) if r >= 0.5 else 1
//   cylinder air   c = 0.9 (-0.366 + 0.08979 p w - 0.0337 w p^2 + 0.0001 p w^2)
//   p' = 0.41328 (q - c),  charge = pi c / w
//   wall wetting: fuel injected F, kappa = K(N, charge), tau = T(N, charge),
//     m' = (1 - kappa) F - m / tau, cylinder fuel = kappa F + m / tau
//   e' = 10 (r_d - e), r_d = (c / fuel) delayed by D(N, charge) s
//     (14.7 before there is history), s' = 50 (e - s); A/F = s
// K, T, D: the model's 5 x 4 tables, linear inter- and extrapolation.
// Initial state: a = 0, p = 0.982, m = 0.0112, e = s = 14.7.
// Controller, every 0.01 s from t = 0.01 (inputs sampled then, output held):
//   mode = 1 (open loop) unless, latched, 10 s have passed, and neither the
//   sensor reads <= -1 (latched) nor power mode is on (theta >= 70, left
//   below 50); reference 12.5 when normal and power, else 14.7;
//   air estimate: p_e from 0.982, c_e = the pumping polynomial at (p_e, w),
//   p_e += 0.01 * 0.41328 (q - c_e); feedforward c_e / reference;
//   in closed loop only (an enabled subsystem: its state holds otherwise),
//   PI on err = A/F - reference: z += 0.01 * 0.14 err, trim = 0.04 err + z,
//   feedback max(0, 1 + trim) (1 in open loop);
//   F = clamp(feedforward * feedback, 0.13, 1.66), 0.1726 before the first.
// mu = A/F / reference - 1 from t = 1 s (measureTime), 0 before.
// The sensor fault (at 60 s) and the tolerances (all 1) lie outside the
// benchmark's 50 s and are not modelled.
//
// Integration: fixed steps of Heun's method, with p by the trapezoidal rule
// (solved by a safeguarded Newton iteration): near p = 1 the throttle
// flow's square root makes its equation stiff, with eigenvalues past
// 1e4 / s at wide throttle, where an explicit step diverges above 1e-4 s.
#pragma once

#include "model.hpp"

#include <vector>

namespace mfal::plugins::arch {

class FuelControl : public Model {
 public:
  std::vector<sdk::InputSignal> inputs() const override;
  std::vector<std::string> outputs() const override;
  double horizon() const override { return 55.0; }  // AFC27 looks 5 s past the inputs' 50
  void check_step(double h) const override;
  void reset(const double *params) override;
  void advance(const double *u, double h, int substeps) override;
  void read(double *out) const override;

 private:
  struct State {
    double a = 0.0, p = 0.982, m = 0.0112, e = 14.7, s = 14.7;
  };
  struct Rates {
    double a, p, m, e, s;
    double ratio;  // the undelayed A/F, cylinder air over cylinder fuel
  };
  Rates rates(const State &x, double pedal, double omega, double rpm, double t) const;
  void integrate(double pedal, double omega, double rpm, double h);
  void control(double omega);
  void record(double ratio);
  double delayed(double t) const;
  double time() const { return static_cast<double>(steps_) * h_; }

  State x_;
  double fuel_ = 0.1726;  // commanded, held between controller samples
  // controller
  bool normal_ = false, power_ = false, fail_ = false, open_loop_ = true;
  double clock_ = 0, p_est_ = 0.982, z_ = 0, ref_ = 14.7;
  // steps of h taken, and the history of the undelayed A/F, one value per step
  long long steps_ = 0, steps_per_sample_ = 1;
  double h_ = 0;
  std::vector<double> history_;  // ring buffer of the last max-delay seconds
};

}  // namespace mfal::plugins::arch
