#include "afc.hpp"

#include "lookup.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace mfal::plugins::arch {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSample = 0.01;         // controller period, s
constexpr double kMaxDelay = 10.0;       // the transport delay block's maximum, s
constexpr double kManifold = 0.41328;    // RT / Vm
constexpr double kPump = 0.9;            // the plant's pumping against the estimator's
constexpr double kInitialRatio = 14.7;

// A 5 x 4 table over (engine speed in rpm, cylinder air charge in g), as
// the model writes it (value[rpm][charge]), interpolated and extrapolated
// linearly as its Lookup_n-D blocks do: along the charge first, so it is
// kept by charge (lookup2 interpolates along its rows first).
class Table {
 public:
  using Values = std::array<std::array<double, 4>, 5>;
  constexpr Table(const std::array<double, 5> &rpm, const std::array<double, 4> &charge, const Values &value)
      : rpm_(rpm), charge_(charge) {
    for (size_t i = 0; i < rpm.size(); ++i)
      for (size_t j = 0; j < charge.size(); ++j) by_charge_[j][i] = value[i][j];
  }
  double operator()(double n, double c) const { return lookup2(charge_, rpm_, by_charge_, c, n); }

 private:
  std::array<double, 5> rpm_;
  std::array<double, 4> charge_;
  std::array<std::array<double, 5>, 4> by_charge_{};  // by_charge_[charge][rpm]
};

constexpr Table kKappa{{1000, 1500, 2000, 2500, 3000},
                       {0.1, 0.2, 0.3, 0.4},
                       {{{0.8, 0.7, 0.66, 0.6},
                         {0.7, 0.66, 0.66, 0.6},
                         {0.7, 0.65, 0.63, 0.6},
                         {0.8, 0.73, 0.66, 0.6},
                         {0.9, 0.85, 0.8, 0.7}}}};
constexpr Table kTauWw{{1000, 1500, 2000, 2500, 3000},
                       {0.1, 0.2, 0.3, 0.4},
                       {{{0.4, 0.22, 0.2, 0.35},
                         {0.3, 0.22, 0.22, 0.3},
                         {0.35, 0.4, 0.5, 0.45},
                         {0.3, 0.35, 0.4, 0.5},
                         {0.2, 0.5, 0.35, 0.4}}}};
constexpr Table kDelay{{800, 1000, 1500, 2000, 3000},
                       {0.05, 0.15, 0.2, 0.25},
                       {{{0.8, 0.4, 0.3, 0.25},
                         {0.6, 0.3, 0.25, 0.2},
                         {0.4, 0.2, 0.2, 0.2},
                         {0.3, 0.2, 0.2, 0.2},
                         {0.2, 0.2, 0.2, 0.2}}}};

double throttle_angle(double lag) { return std::clamp(lag + 8.8, 0.0, 90.0); }

double opening(double theta) { return 2.821 - 0.05231 * theta + 0.10299 * theta * theta - 0.00063 * theta * theta * theta; }

// Throttle flow (g/s) at opening f (the polynomial in theta) and manifold
// pressure p (bar, against 1 bar outside), with its derivative in p.
double throttle_flow(double f, double p, double *dq) {
  const double ratio = std::min(p, 1.0 / p);
  const double dratio = p < 1.0 ? 1.0 : -1.0 / (p * p);
  const double direction = p < 1.0 ? 1.0 : (p > 1.0 ? -1.0 : 0.0);
  if (ratio < 0.5) {
    if (dq) *dq = 0.0;
    return f * direction;
  }
  const double root = std::sqrt(std::max(ratio - ratio * ratio, 0.0));
  if (dq) *dq = root > 0 ? f * direction * (1.0 - 2.0 * ratio) / root * dratio : -1e300;
  return f * 2.0 * root * direction;
}

// Air pumped into the cylinders (g/s) as the estimator states it, at
// manifold pressure p and engine speed w (rad/s), with its derivative in p.
double pumping(double p, double w, double *dc = nullptr) {
  if (dc) *dc = 0.08979 * w - 2.0 * 0.0337 * w * p + 0.0001 * w * w;
  return -0.366 + 0.08979 * p * w - 0.0337 * w * p * p + 0.0001 * p * w * w;
}

// The trapezoidal rule for p' = RT/Vm (q(p) - 0.9 pumping(p)):
// p1 = p0 + h/2 (d0 + p'(p1)), with d0 the derivative at the step's start.
// The residual p1 - p0 - h/2 (d0 + p'(p1)) increases with p1, so the root is
// bracketed and a Newton step that leaves the bracket is replaced by
// bisection.
double manifold_step(double p0, double d0, double f1, double w, double h) {
  const auto residual = [&](double p, double *d) {
    double dq = 0, dc = 0;
    const double q = throttle_flow(f1, p, &dq), c = kPump * pumping(p, w, &dc);
    if (d) *d = 1.0 - 0.5 * h * kManifold * (dq - kPump * dc);
    return p - p0 - 0.5 * h * (d0 + kManifold * (q - c));
  };
  const double reach = h * (std::abs(d0) + kManifold * (std::abs(f1) + std::abs(kPump * pumping(p0, w)) + 1.0));
  double lo = p0 - reach, hi = p0 + reach, p = p0;
  for (int it = 0; it < 60; ++it) {
    double d = 0;
    const double r = residual(p, &d);
    if (r == 0.0) return p;
    (r < 0 ? lo : hi) = p;
    double next = p - r / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - p) <= 1e-14 * std::max(1.0, std::abs(p))) return next;
    p = next;
  }
  return p;
}

}  // namespace

std::vector<sdk::InputSignal> FuelControl::inputs() const { return {{"throttle", 0.0, 81.2}, {"engine", 900.0, 1100.0}}; }

std::vector<std::string> FuelControl::outputs() const { return {"AF", "AFref", "mu", "mode"}; }

void FuelControl::check_step(double h) const {
  require_step_divides(kSample, h, "the controller's 0.01 s sample");
}

void FuelControl::reset(const double *) {
  x_ = State{};
  fuel_ = 0.1726;
  normal_ = power_ = fail_ = false, open_loop_ = true;
  clock_ = 0.0, p_est_ = 0.982, z_ = 0.0, ref_ = kInitialRatio;
  steps_ = 0, h_ = 0.0;
  history_.clear();
}

void FuelControl::record(double ratio) {
  history_[static_cast<size_t>(steps_ % static_cast<long long>(history_.size()))] = ratio;
}

// The undelayed A/F at time t (at most the maximum delay back), linear
// between the recorded steps; the block's initial output before time 0.
// Both of a step's rate evaluations see the steps before it recorded (the
// first before it records its own, the second after it counts itself).
double FuelControl::delayed(double t) const {
  const long long recorded = steps_ - 1;
  t = std::max(t, time() - kMaxDelay);
  if (t < 0.0) return kInitialRatio;
  const double at = t / h_;
  auto k = static_cast<long long>(std::floor(at));
  const auto value = [&](long long i) { return history_[static_cast<size_t>(i % static_cast<long long>(history_.size()))]; };
  if (k >= recorded) return value(recorded);  // never past the last recorded step
  const double frac = at - static_cast<double>(k);
  return value(k) + frac * (value(k + 1) - value(k));
}

FuelControl::Rates FuelControl::rates(const State &x, double pedal, double omega, double rpm, double t) const {
  const double cyl_air = kPump * pumping(x.p, omega);
  const double charge = kPi * cyl_air / omega;
  const double kappa = kKappa(rpm, charge), tau = kTauWw(rpm, charge);
  const double evaporating = x.m / tau;
  Rates r;
  r.ratio = cyl_air / (kappa * fuel_ + evaporating);
  r.a = 10.0 * (pedal - x.a);
  r.p = kManifold * (throttle_flow(opening(throttle_angle(x.a)), x.p, nullptr) - cyl_air);
  r.m = (1.0 - kappa) * fuel_ - evaporating;
  r.e = 10.0 * (delayed(t - kDelay(rpm, charge)) - x.e);
  r.s = 50.0 * (x.e - x.s);
  return r;
}

// Heun's method, with the stiff p by the trapezoidal rule at the predicted
// throttle angle: second order, and stable at any step for p.
void FuelControl::integrate(double pedal, double omega, double rpm, double h) {
  const Rates r0 = rates(x_, pedal, omega, rpm, time());
  record(r0.ratio);
  State x1{x_.a + h * r0.a, x_.p, x_.m + h * r0.m, x_.e + h * r0.e, x_.s + h * r0.s};
  x1.p = manifold_step(x_.p, r0.p, opening(throttle_angle(x1.a)), omega, h);
  ++steps_;
  const Rates r1 = rates(x1, pedal, omega, rpm, time());
  x_.a += 0.5 * h * (r0.a + r1.a);
  x_.p = x1.p;
  x_.m += 0.5 * h * (r0.m + r1.m);
  x_.e += 0.5 * h * (r0.e + r1.e);
  x_.s += 0.5 * h * (r0.s + r1.s);
}

void FuelControl::control(double omega) {
  const double theta = throttle_angle(x_.a);
  const double flow = throttle_flow(opening(theta), x_.p, nullptr);
  const double measured = x_.s;
  // mode (fuel_controller_mode_10ms)
  fail_ = fail_ || measured <= -1.0;
  clock_ += kSample;
  normal_ = normal_ || clock_ >= 10.0;
  power_ = theta >= (power_ ? 50.0 : 70.0);
  open_loop_ = fail_ || !normal_ || power_;
  ref_ = normal_ && power_ ? 12.5 : 14.7;
  // fuel (fuel_controller_10ms), after the mode at the same sample
  const double estimate = pumping(p_est_, omega);
  p_est_ += kSample * kManifold * (flow - estimate);
  double feedback = 1.0;
  if (!open_loop_) {
    const double err = measured - ref_;
    z_ += kSample * 0.14 * err;
    feedback = std::max(0.0, 1.0 + 0.04 * err + z_);
  }
  fuel_ = std::clamp(estimate / ref_ * feedback, 0.13, 1.66);
}

void FuelControl::advance(const double *u, double h, int substeps) {
  if (h_ == 0.0) {
    h_ = h;
    steps_per_sample_ = std::llround(kSample / h);
    history_.assign(static_cast<size_t>(std::ceil(kMaxDelay / h)) + 2, kInitialRatio);
  }
  const double rpm = std::clamp(u[1], 900.0, 1100.0);
  const double omega = rpm * kPi / 30.0;
  for (int k = 0; k < substeps; ++k) {
    integrate(u[0], omega, rpm, h);
    if (steps_ % steps_per_sample_ == 0) control(omega);
  }
}

void FuelControl::read(double *out) const {
  const bool powered = time() >= 0.001;  // the power-on trigger at 1 ms sets mode and reference
  const double ref = powered ? ref_ : 0.0;
  out[0] = x_.s;
  out[1] = ref;
  out[2] = time() >= 1.0 - 1e-9 ? x_.s / ref - 1.0 : 0.0;
  out[3] = powered && open_loop_ ? 1.0 : 0.0;
}

}  // namespace mfal::plugins::arch
