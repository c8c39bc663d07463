#include "transmission.hpp"

#include "lookup.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mfal::plugins::arch {
namespace {

// The model's data (the competition's sldemo_autotrans_data).
constexpr double kIei = 0.0219914882835559;  // engine and impeller inertia, lb-ft-s^2
constexpr double kIv = 12.09414785731247;    // vehicle inertia
constexpr double kRfd = 3.23;                // final drive ratio
constexpr double kDrag = 40.0, kAero = 0.02; // road load 40 + 0.02 mph^2
constexpr double kMphPerRpm = 2.0 * M_PI * 60.0 / 5280.0;  // wheel radius 1 ft
constexpr double kNeMin = 600.0, kNeMax = 6000.0, kNe0 = 1000.0;
constexpr double kChartPeriod = 0.04;
constexpr unsigned kWaitSamples = 2;  // TWAIT

constexpr std::array<double, 4> kGearRatio = {2.393, 1.450, 1.000, 0.677};

constexpr std::array<double, 10> kThrottle = {0, 20, 30, 40, 50, 60, 70, 80, 90, 100};
constexpr std::array<double, 11> kEngineRpm = {800, 1200, 1600, 2000, 2400, 2800, 3200, 3600, 4000, 4400, 4800};
constexpr double kEngineTorque[10][11] = {
    {-40, -44, -49, -53, -57, -61, -65, -70, -74, -78, -82},
    {215, 117, 85, 66, 44, 29, 10, -2, -13, -22, -32},
    {245, 208, 178, 148, 122, 104, 85, 66, 48, 33, 18},
    {264, 260, 241, 219, 193, 167, 152, 133, 119, 96, 85},
    {264, 279, 282, 275, 260, 238, 223, 208, 189, 171, 152},
    {267, 290, 293, 297, 290, 275, 260, 256, 234, 212, 193},
    {267, 297, 305, 305, 305, 301, 293, 282, 267, 249, 226},
    {267, 301, 308, 312, 319, 323, 319, 316, 297, 279, 253},
    {267, 301, 312, 319, 327, 327, 327, 327, 312, 293, 267},
    {267, 301, 312, 319, 327, 334, 334, 334, 319, 305, 275},
};

constexpr std::array<double, 21> kSpeedRatio = {0.0,  0.1,  0.2,  0.3,  0.4,  0.5,  0.6,  0.7,  0.8,  0.81, 0.82,
                                                0.83, 0.84, 0.85, 0.86, 0.87, 0.88, 0.89, 0.9,  0.92, 0.94};
constexpr std::array<double, 21> kFactorK = {
    137.4652089938063,  137.06501915685197, 135.86444964598905, 135.66435472751189, 137.56525645304487,
    140.36658531172509, 145.26891081441539, 152.87251771654735, 162.97731109964374, 164.2779280697452,
    166.17882979527823, 167.97968406157264, 170.08068070558275, 172.78196210502438, 175.38319604522741,
    179.58518933324765, 183.58708770279083, 189.89007763482121, 197.69377945543027, 215.90241703685155,
    244.51599037908485};
constexpr std::array<double, 21> kTorqueRatio = {2.232, 2.075, 1.975, 1.846, 1.72,  1.564, 1.409,
                                                 1.254, 1.096, 1.08,  1.061, 1.043, 1.028, 1.012,
                                                 1.002, 1.002, 1.001, 0.998, 0.999, 1.001, 1.002};

// Shift thresholds (mph) by throttle (rows) and gear 1..4 (columns).
constexpr std::array<double, 6> kUpThrottle = {0, 25, 35, 50, 90, 100};
constexpr double kUpSpeed[6][4] = {{10, 30, 50, 1e6}, {10, 30, 50, 1e6}, {15, 30, 50, 1e6},
                                   {23, 41, 60, 1e6}, {40, 70, 100, 1e6}, {40, 70, 100, 1e6}};
constexpr std::array<double, 6> kDownThrottle = {0, 5, 40, 50, 90, 100};
constexpr double kDownSpeed[6][4] = {{0, 5, 20, 35}, {0, 5, 20, 35}, {0, 5, 25, 40},
                                     {0, 5, 30, 50}, {0, 30, 50, 80}, {0, 30, 50, 80}};

constexpr std::array<double, 4> kGears = {1, 2, 3, 4};

}  // namespace

std::vector<sdk::InputSignal> Transmission::inputs() const { return {{"throttle", 0.0, 100.0}, {"brake", 0.0, 325.0}}; }

std::vector<std::string> Transmission::outputs() const { return {"speed", "RPM", "gear"}; }

void Transmission::check_step(double h) const {
  require_step_divides(kChartPeriod, h, "the shift logic's sample time of 0.04 s");
}

void Transmission::reset(const double *) {
  x_ = {0.0, kNe0};
  // The chart is entered at t = 0: first gear, steady state.
  gear_ = 1;
  selection_ = Selection::steady;
  samples_in_state_ = 0;
  steps_ = 0;
}

double Transmission::speed() const { return kMphPerRpm * x_[0]; }

Transmission::State Transmission::derivative(const State &x, double throttle, double brake) const {
  // The engine's integrator is limited: its output is held in the range, and
  // it stops at a limit unless its derivative points back inside.
  const double ne = std::clamp(x[1], kNeMin, kNeMax);
  const double ratio = kGearRatio[static_cast<size_t>(gear_ - 1)];
  const double sr = ratio * kRfd * x[0] / ne;
  const double q = ne / lookup(kSpeedRatio, kFactorK, sr);
  const double ti = q * q;
  const double tout = ti * lookup(kSpeedRatio, kTorqueRatio, sr) * ratio;
  double dne = (lookup2(kThrottle, kEngineRpm, kEngineTorque, throttle, ne) - ti) / kIei;
  if ((ne <= kNeMin && dne <= 0.0) || (ne >= kNeMax && dne >= 0.0)) dne = 0.0;
  const double mph = kMphPerRpm * x[0];
  const double sign = mph > 0.0 ? 1.0 : mph < 0.0 ? -1.0 : 0.0;
  const double dnw = (kRfd * tout - sign * (kDrag + kAero * mph * mph + brake)) / kIv;
  return {dnw, dne};
}

void Transmission::shift_logic(double throttle) {
  ++samples_in_state_;
  const double g = gear_;
  const double up = lookup2(kUpThrottle, kGears, kUpSpeed, throttle, g);
  const double down = lookup2(kDownThrottle, kGears, kDownSpeed, throttle, g);
  const double v = speed();
  switch (selection_) {
    case Selection::steady:
      if (v > up) selection_ = Selection::upshifting, samples_in_state_ = 0;
      else if (v < down) selection_ = Selection::downshifting, samples_in_state_ = 0;
      break;
    case Selection::upshifting:
      if (samples_in_state_ >= kWaitSamples && v >= up) {
        gear_ = std::min(gear_ + 1, 4);
        selection_ = Selection::steady;
      } else if (v < up) {
        selection_ = Selection::steady;
      }
      break;
    case Selection::downshifting:
      if (samples_in_state_ >= kWaitSamples && v <= down) {
        gear_ = std::max(gear_ - 1, 1);
        selection_ = Selection::steady;
      } else if (v > down) {
        selection_ = Selection::steady;
      }
      break;
  }
}

void Transmission::advance(const double *u, double h, int substeps) {
  // Simulink's ode5: Dormand-Prince's stages and fifth-order weights, fixed step.
  static constexpr double a[5][5] = {{1.0 / 5},
                                     {3.0 / 40, 9.0 / 40},
                                     {44.0 / 45, -56.0 / 15, 32.0 / 9},
                                     {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
                                     {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}};
  static constexpr double b[6] = {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84};
  const double throttle = u[0], brake = u[1];
  const long long per_sample = std::llround(kChartPeriod / h);
  for (int s = 0; s < substeps; ++s) {
    if (steps_ > 0 && steps_ % per_sample == 0) shift_logic(throttle);
    std::array<State, 6> k;
    k[0] = derivative(x_, throttle, brake);
    for (size_t stage = 1; stage < 6; ++stage) {
      State y = x_;
      for (size_t m = 0; m < stage; ++m)
        for (size_t j = 0; j < 2; ++j) y[j] += h * a[stage - 1][m] * k[m][j];
      k[stage] = derivative(y, throttle, brake);
    }
    for (size_t m = 0; m < 6; ++m)
      for (size_t j = 0; j < 2; ++j) x_[j] += h * b[m] * k[m][j];
    x_[1] = std::clamp(x_[1], kNeMin, kNeMax);
    ++steps_;
  }
}

void Transmission::read(double *out) const {
  out[0] = speed();
  out[1] = x_[1];
  out[2] = gear_;
}

}  // namespace mfal::plugins::arch
