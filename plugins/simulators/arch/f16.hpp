// The ARCH-COMP F16 benchmark: an F-16 in a steep dive under the AeroBenchVV
// ground-collision avoidance autopilot (Heidlauf, Collins, Bolender and Bak
// 2018), from 2338 ft at 540 ft/s; searched are the initial roll, pitch
// and yaw angles. `G[0,15] altitude > 0`.
//
// Plant: the Stevens & Lewis six-degree-of-freedom equations (flat earth,
// 13 states: airspeed, alpha, beta, roll, pitch, yaw, body rates p q r,
// north, east, altitude, engine power) with Morelli's aerodynamic
// polynomials, the book's damping tables and engine (f16_aero.hpp).
// Inner loop: AeroBenchVV's LQR tracking normal load Nz, stability-axis
// roll rate ps and Ny + r, with three error integrators (16 states in
// all), about its trim point, the surfaces saturated.
// Outer loop: the GCAS state machine, evaluated every 1/30 s (its mode
// then holds for the sample): roll (command ps = -4 phi - 2 p to the
// nearest wings-level angle) until |phi| < 5 deg and |p| < 10 deg/s, then
// pull (Nz = 5 g) until the flight path is above the horizon (theta -
// alpha > 0) and at least 2 s have passed, then standby (no commands;
// back to roll if the nose drops below the horizon under 1000 ft). The
// benchmark starts in roll.
#pragma once

#include "model.hpp"

#include <array>

namespace mfal::plugins::arch {

class F16 : public Model {
 public:
  enum class Mode { standby = 0, roll = 1, pull = 2 };
  using State = std::array<double, 16>;

  explicit F16(double initial_altitude) : initial_altitude_(initial_altitude) {}

  std::vector<sdk::Parameter> params() const override;
  std::vector<sdk::InputSignal> inputs() const override { return {}; }
  std::vector<std::string> outputs() const override;
  double horizon() const override { return 15.0; }
  void check_step(double h) const override;
  void reset(const double *params) override;
  void advance(const double *u, double h, int substeps) override;
  void read(double *out) const override;

 private:
  // The closed loop's derivative in the current GCAS mode.
  State derivative(const State &x) const;
  void update_mode();

  double initial_altitude_;
  State x_{};
  Mode mode_ = Mode::roll;
  long long ticks_ = 0, ticks_per_sample_ = 1;
  long long samples_ = 0, pull_start_ = 0;
};

}  // namespace mfal::plugins::arch
