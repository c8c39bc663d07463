#include "f16.hpp"

#include "f16_aero.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::plugins::arch {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 57.29578;  // the model's own constant
constexpr double kG = 32.17;             // ft/s^2

// Airframe (Stevens & Lewis): wing area, span, mean chord, 1/mass, engine
// angular momentum and the inertia combinations c1..c9.
constexpr double kArea = 300.0, kSpan = 30.0, kChord = 11.32, kInvMass = 1.57e-3, kEngineMomentum = 160.0;
constexpr double c1 = -0.770, c2 = 0.02755, c3 = 1.055e-4, c4 = 1.642e-6, c5 = 0.9604, c6 = 1.759e-2,
                 c7 = 1.792e-5, c8 = -0.7336, c9 = 1.587e-5;
// Accelerations are sensed 15 ft ahead of the centre of gravity.
constexpr double kSensorArm = 15.0;

// The inner loop's trim point (alpha, elevator in degrees, throttle) and
// LQR gains: elevator from (alpha, q, integral of the Nz error); aileron
// and rudder from (beta, p, r, integral of the ps error, integral of the
// Ny + r error).
constexpr double kTrimAlpha = 0.0389, kTrimElevator = -0.7496, kTrimThrottle = 0.1395;
constexpr double kLong[3] = {-156.8801506723475, -31.037008068526642, -38.72983346216317};
constexpr double kLat[2][5] = {{37.84483, -25.40956, -6.82876, -332.88343, -17.15997},
                               {-23.91233, 5.69968, -21.63431, 64.49490, -88.36203}};

// GCAS: 1/30 s samples, the wings-level and roll-rate thresholds, the
// roll PD gains, the pull's load factor and least duration, the floor
// below which a nose-low standby rolls again.
constexpr double kSample = 1.0 / 30.0;
constexpr double kWingsLevel = 5.0 * kPi / 180.0, kRollRateLow = 10.0 * kPi / 180.0;
constexpr double kRollP = 4.0, kRollD = 2.0, kPullNz = 5.0, kFlightDeck = 1000.0;
constexpr long long kMinPullSamples = 60;  // 2 s

// The angle's distance from the nearest multiple of a full turn (Python's
// round, half to even, as the autopilot uses).
double from_level(double angle) { return angle - 2.0 * kPi * std::nearbyint(angle / (2.0 * kPi)); }

enum Index { VT, ALPHA, BETA, PHI, THETA, PSI, P, Q, R, NORTH, EAST, ALT, POW, INT_NZ, INT_PS, INT_NYR };

}  // namespace

std::vector<sdk::Parameter> F16::params() const {
  return {{"roll", 0.2 * kPi, 17.0 * kPi / 60.0, 0.25 * kPi},
          {"pitch", -0.4 * kPi, -0.35 * kPi, -0.375 * kPi},
          {"yaw", -0.375 * kPi, -0.125 * kPi, -0.25 * kPi}};
}

std::vector<std::string> F16::outputs() const {
  return {"altitude", "airspeed",  "alpha",      "beta",     "roll",  "pitch", "yaw",
          "roll_rate", "pitch_rate", "yaw_rate", "north", "east",  "power", "gcas_mode"};
}

void F16::check_step(double h) const {
  require_step_divides(kSample, h, "the autopilot's 1/30 s sample");
}

void F16::reset(const double *params) {
  x_ = {540.0, 2.1215 * kPi / 180.0, 0.0, params[0], params[1], params[2], 0, 0, 0, 0, 0, initial_altitude_, 9.0,
        0,     0,                    0};
  mode_ = Mode::roll;
  ticks_ = samples_ = pull_start_ = 0;
  update_mode();
}

void F16::update_mode() {
  const bool nose_high = from_level(x_[THETA] - x_[ALPHA]) > 0.0;
  switch (mode_) {
    case Mode::standby:
      if (!nose_high && x_[ALT] < kFlightDeck) mode_ = Mode::roll;
      break;
    case Mode::roll:
      if (std::abs(x_[P]) < kRollRateLow && std::abs(from_level(x_[PHI])) < kWingsLevel) {
        mode_ = Mode::pull;
        pull_start_ = samples_;
      }
      break;
    case Mode::pull:
      if (nose_high && samples_ - pull_start_ >= kMinPullSamples) mode_ = Mode::standby;
      break;
  }
}

F16::State F16::derivative(const State &x) const {
  // Outer loop: the GCAS mode's references (Nz, ps, Ny + r; throttle none).
  double nz_ref = 0.0, ps_ref = 0.0;
  if (mode_ == Mode::roll) ps_ref = -from_level(x[PHI]) * kRollP - x[P] * kRollD;
  if (mode_ == Mode::pull) nz_ref = kPullNz;

  // Inner loop: LQR about the trim point, surfaces saturated (degrees).
  const double dalpha = x[ALPHA] - kTrimAlpha;
  const double lat[5] = {x[BETA], x[P], x[R], x[INT_PS], x[INT_NYR]};
  double elevator = kTrimElevator - (kLong[0] * dalpha + kLong[1] * x[Q] + kLong[2] * x[INT_NZ]);
  double aileron = 0.0, rudder = 0.0;
  for (int i = 0; i < 5; ++i) {
    aileron -= kLat[0][i] * lat[i];
    rudder -= kLat[1][i] * lat[i];
  }
  const double throttle = kTrimThrottle;  // the GCAS commands no change of throttle
  elevator = std::clamp(elevator, -25.0, 25.0);
  aileron = std::clamp(aileron, -21.5, 21.5);
  rudder = std::clamp(rudder, -30.0, 30.0);

  // Plant.
  const double vt = x[VT], alpha_deg = x[ALPHA] * kDegPerRad, p = x[P], q = x[Q], r = x[R];
  const f16::AirData air = f16::air_data(vt, x[ALT]);
  const double thrust = f16::thrust(x[POW], x[ALT], air.mach);
  f16::Coefficients c = f16::morelli(alpha_deg * kPi / 180.0, x[BETA] * kDegPerRad * kPi / 180.0,
                                     elevator * kPi / 180.0, aileron * kPi / 180.0, rudder * kPi / 180.0, p, q, r, vt);
  const auto d = f16::damping(alpha_deg);
  const double b2v = kSpan * 0.5 / vt, cq = kChord * q * 0.5 / vt;
  c.cx += cq * d[0];
  c.cy += b2v * (d[1] * r + d[2] * p);
  c.cz += cq * d[3];
  c.cl += b2v * (d[4] * r + d[5] * p);
  c.cm += cq * d[6];
  c.cn += b2v * (d[7] * r + d[8] * p);

  const double cbeta = std::cos(x[BETA]);
  const double u = vt * std::cos(x[ALPHA]) * cbeta, v = vt * std::sin(x[BETA]), w = vt * std::sin(x[ALPHA]) * cbeta;
  const double sth = std::sin(x[THETA]), cth = std::cos(x[THETA]), sph = std::sin(x[PHI]), cph = std::cos(x[PHI]);
  const double spsi = std::sin(x[PSI]), cpsi = std::cos(x[PSI]);
  const double qs = air.qbar * kArea, qsb = qs * kSpan;
  const double ay = kInvMass * qs * c.cy, az = kInvMass * qs * c.cz;

  State xd{};
  const double udot = r * v - q * w - kG * sth + kInvMass * (qs * c.cx + thrust);
  const double vdot = p * w - r * u + kG * cth * sph + ay;
  const double wdot = q * u - p * v + kG * cth * cph + az;
  const double uw2 = u * u + w * w;
  xd[VT] = (u * udot + v * vdot + w * wdot) / vt;
  xd[ALPHA] = (u * wdot - w * udot) / uw2;
  xd[BETA] = (vt * vdot - v * xd[VT]) * cbeta / uw2;
  xd[PHI] = p + (sth / cth) * (q * sph + r * cph);
  xd[THETA] = q * cph - r * sph;
  xd[PSI] = (q * sph + r * cph) / cth;
  xd[P] = (c2 * p + c1 * r + c4 * kEngineMomentum) * q + qsb * (c3 * c.cl + c4 * c.cn);
  xd[Q] = (c5 * p - c7 * kEngineMomentum) * r + c6 * (r * r - p * p) + qs * kChord * c7 * c.cm;
  xd[R] = (c8 * p - c2 * r + c9 * kEngineMomentum) * q + qsb * (c4 * c.cl + c9 * c.cn);
  xd[NORTH] = u * cth * cpsi + v * (sph * cpsi * sth - cph * spsi) + w * (cph * sth * cpsi + sph * spsi);
  xd[EAST] = u * cth * spsi + v * (sph * spsi * sth + cph * cpsi) + w * (cph * sth * spsi - sph * cpsi);
  xd[ALT] = u * sth - v * sph * cth - w * cph * cth;
  xd[POW] = f16::power_rate(x[POW], f16::gearing(throttle));

  // The inner loop's integrators: Nz and Ny measured at the sensor, ps
  // and r relative to the trim point.
  const double nz = -(az - kSensorArm * xd[Q]) / kG - 1.0;
  const double ny = (ay + kSensorArm * xd[R]) / kG;
  const double ps = p * std::cos(dalpha) + r * std::sin(dalpha);
  xd[INT_NZ] = nz - nz_ref;
  xd[INT_PS] = ps - ps_ref;
  xd[INT_NYR] = ny + r;  // its reference is 0 in every mode
  return xd;
}

void F16::advance(const double *, double h, int substeps) {
  ticks_per_sample_ = std::llround(kSample / h);
  auto axpy = [](const State &x, double a, const State &k) {
    State y;
    for (size_t i = 0; i < y.size(); ++i) y[i] = x[i] + a * k[i];
    return y;
  };
  for (int s = 0; s < substeps; ++s) {
    const State k1 = derivative(x_);
    const State k2 = derivative(axpy(x_, h / 2, k1));
    const State k3 = derivative(axpy(x_, h / 2, k2));
    const State k4 = derivative(axpy(x_, h, k3));
    for (size_t i = 0; i < x_.size(); ++i) x_[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (++ticks_ % ticks_per_sample_ == 0) {
      ++samples_;
      update_mode();
    }
  }
}

void F16::read(double *out) const {
  out[0] = x_[ALT];
  for (int i = VT; i < ALT; ++i) out[1 + i] = x_[i];
  out[12] = x_[POW];
  out[13] = static_cast<double>(mode_);
}

}  // namespace mfal::plugins::arch
