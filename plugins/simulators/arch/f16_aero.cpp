#include "f16_aero.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mfal::plugins::arch::f16 {
namespace {

// Linear in a uniform table at fractional index s, the end segments
// extended past the table (as the book's lookup routines do).
template <size_t N>
double lerp(const std::array<double, N> &t, double s) {
  const int i = std::clamp(static_cast<int>(std::floor(s)), 0, static_cast<int>(N) - 2);
  return t[i] + (s - i) * (t[i + 1] - t[i]);
}

// Bilinear in a uniform table t[row][column], extrapolating likewise.
template <size_t R, size_t C>
double lerp2(const std::array<std::array<double, C>, R> &t, double row, double column) {
  const int i = std::clamp(static_cast<int>(std::floor(row)), 0, static_cast<int>(R) - 2);
  const double below = lerp(t[i], column), above = lerp(t[i + 1], column);
  return below + (row - i) * (above - below);
}

// Damping derivatives by coefficient, over alpha = -10, -5, ..., 45 degrees.
constexpr std::array<std::array<double, 12>, 9> kDamping = {{
    {-.267, -.110, .308, 1.34, 2.08, 2.91, 2.76, 2.05, 1.50, 1.49, 1.83, 1.21},            // Cxq
    {.882, .852, .876, .958, .962, .974, .819, .483, .590, 1.21, -.493, -1.04},             // Cyr
    {-.108, -.108, -.188, .110, .258, .226, .344, .362, .611, .529, .298, -2.27},           // Cyp
    {-8.80, -25.8, -28.9, -31.4, -31.2, -30.7, -27.7, -28.2, -29.0, -29.8, -38.3, -35.3},  // Czq
    {-.126, -.026, .063, .113, .208, .230, .319, .437, .680, .100, .447, -.330},            // Clr
    {-.360, -.359, -.443, -.420, -.383, -.375, -.329, -.294, -.230, -.210, -.120, -.100},   // Clp
    {-7.21, -.540, -5.23, -5.26, -6.11, -6.64, -5.69, -6.00, -6.20, -6.40, -6.60, -6.00},   // Cmq
    {-.380, -.363, -.378, -.386, -.370, -.453, -.550, -.582, -.595, -.637, -1.02, -.840},   // Cnr
    {.061, .052, .052, -.012, -.013, -.024, .050, .150, .130, .158, .240, .150},            // Cnp
}};

// Thrust (lbf) by Mach 0, 0.2, ..., 1.0 (rows) and altitude 0, 10,000, ...,
// 50,000 ft (columns): idle, military and maximum (afterburner) power.
using ThrustTable = std::array<std::array<double, 6>, 6>;
constexpr ThrustTable kIdle = {{{1060, 670, 880, 1140, 1500, 1860},
                                {635, 425, 690, 1010, 1330, 1700},
                                {60, 25, 345, 755, 1130, 1525},
                                {-1020, -170, -300, 350, 910, 1360},
                                {-2700, -1900, -1300, -247, 600, 1100},
                                {-3600, -1400, -595, -342, -200, 700}}};
constexpr ThrustTable kMilitary = {{{12680, 9150, 6200, 3950, 2450, 1400},
                                    {12680, 9150, 6313, 4040, 2470, 1400},
                                    {12610, 9312, 6610, 4290, 2600, 1560},
                                    {12640, 9839, 7090, 4660, 2840, 1660},
                                    {12390, 10176, 7750, 5320, 3250, 1930},
                                    {11680, 9848, 8050, 6100, 3800, 2310}}};
constexpr ThrustTable kMaximum = {{{20000, 15000, 10800, 7000, 4000, 2500},
                                   {21420, 15700, 11225, 7323, 4435, 2600},
                                   {22700, 16860, 12250, 8154, 5000, 2835},
                                   {24240, 18910, 13760, 9285, 5700, 3215},
                                   {26070, 21075, 15975, 11115, 6860, 3950},
                                   {28886, 23319, 18300, 13484, 8642, 5057}}};

// Wing span, mean chord (ft) for the rate normalisation.
constexpr double kSpan = 30.0, kChord = 11.32;

}  // namespace

Coefficients morelli(double a, double b, double de, double da, double dr, double p, double q, double r, double vt) {
  const double ph = p * kSpan / (2 * vt), qh = q * kChord / (2 * vt), rh = r * kSpan / (2 * vt);
  const double a2 = a * a, a3 = a2 * a, a4 = a3 * a, a5 = a4 * a, b2 = b * b, b3 = b2 * b;

  const double cx0 = -1.943367e-2 + 2.136104e-1 * a - 2.903457e-1 * de * de - 3.348641e-3 * de - 2.060504e-1 * a * de +
                     6.988016e-1 * a2 - 9.035381e-1 * a3;
  const double cxq = 4.833383e-1 + 8.644627 * a + 1.131098e1 * a2 - 7.422961e1 * a3 + 6.075776e1 * a4;
  const double cy0 = -1.145916 * b + 6.016057e-2 * da + 1.642479e-1 * dr;
  const double cyp = -1.006733e-1 + 8.679799e-1 * a + 4.260586 * a2 - 6.923267 * a3;
  const double cyr = 8.071648e-1 + 1.189633e-1 * a + 4.177702 * a2 - 9.162236 * a3;
  const double cz0 = (-1.378278e-1 - 4.211369 * a + 4.775187 * a2 - 1.026225e1 * a3 + 8.399763 * a4) * (1 - b2) -
                     4.354000e-1 * de;
  const double czq = -3.054956e1 - 4.132305e1 * a + 3.292788e2 * a2 - 6.848038e2 * a3 + 4.080244e2 * a4;
  const double cl0 = -1.05853e-1 * b - 5.776677e-1 * a * b - 1.672435e-2 * a2 * b + 1.357256e-1 * b2 +
                     2.172952e-1 * a * b2 + 3.464156 * a3 * b - 2.835451 * a4 * b - 1.098104 * a2 * b2;
  const double clp = -4.126806e-1 - 1.189974e-1 * a + 1.247721 * a2 - 7.391132e-1 * a3;
  const double clr = 6.250437e-2 + 6.067723e-1 * a - 1.101964 * a2 + 9.100087 * a3 - 1.192672e1 * a4;
  const double clda = -1.463144e-1 - 4.07391e-2 * a + 3.253159e-2 * b + 4.851209e-1 * a2 + 2.978850e-1 * a * b -
                      3.746393e-1 * a2 * b - 3.213068e-1 * a3;
  const double cldr = 2.635729e-2 - 2.192910e-2 * a - 3.152901e-3 * b - 5.817803e-2 * a * b + 4.516159e-1 * a2 * b -
                      4.928702e-1 * a3 * b - 1.579864e-2 * b2;
  const double cm0 = -2.029370e-2 + 4.660702e-2 * a - 6.012308e-1 * de - 8.062977e-2 * a * de + 8.320429e-2 * de * de +
                     5.018538e-1 * a2 * de + 6.378864e-1 * de * de * de + 4.226356e-1 * a * de * de;
  const double cmq = -5.19153 - 3.554716 * a - 3.598636e1 * a2 + 2.247355e2 * a3 - 4.120991e2 * a4 + 2.411750e2 * a5;
  const double cn0 = 2.993363e-1 * b + 6.594004e-2 * a * b - 2.003125e-1 * b2 - 6.233977e-2 * a * b2 -
                     2.107885 * a2 * b + 2.141420 * a2 * b2 + 8.476901e-1 * a3 * b;
  const double cnp = 2.677652e-2 - 3.298246e-1 * a + 1.926178e-1 * a2 + 4.013325 * a3 - 4.404302 * a4;
  const double cnr = -3.698756e-1 - 1.167551e-1 * a - 7.641297e-1 * a2;
  const double cnda = -3.348717e-2 + 4.276655e-2 * a + 6.573646e-3 * b + 3.535831e-1 * a * b - 1.373308 * a2 * b +
                      1.237582 * a3 * b + 2.302543e-1 * a2 - 2.512876e-1 * a3 + 1.588105e-1 * b3 -
                      5.199526e-1 * a * b3;
  const double cndr = -8.115894e-2 - 1.156580e-2 * a + 2.514167e-2 * b + 2.038748e-1 * a * b -
                      3.337476e-1 * a2 * b + 1.004297e-1 * a2;

  // The centre of gravity sits at the reference, so the cg transfer terms vanish.
  return {cx0 + cxq * qh,
          cy0 + cyp * ph + cyr * rh,
          cz0 + czq * qh,
          cl0 + clp * ph + clr * rh + clda * da + cldr * dr,
          cm0 + cmq * qh,
          cn0 + cnp * ph + cnr * rh + cnda * da + cndr * dr};
}

std::array<double, 9> damping(double alpha_deg) {
  std::array<double, 9> d{};
  for (size_t i = 0; i < d.size(); ++i) d[i] = lerp(kDamping[i], 0.2 * alpha_deg + 2.0);
  return d;
}

AirData air_data(double vt, double altitude) {
  const double tfac = 1.0 - 0.703e-5 * altitude;
  const double temperature = altitude >= 35000.0 ? 390.0 : 519.0 * tfac;  // Rankine
  const double rho = 2.377e-3 * std::pow(tfac, 4.14);                     // slug/ft^3
  return {vt / std::sqrt(1.4 * 1716.3 * temperature), 0.5 * rho * vt * vt};
}

double gearing(double throttle) { return throttle <= 0.77 ? 64.94 * throttle : 217.38 * throttle - 117.38; }

double power_rate(double power, double commanded) {
  // The reciprocal time constant falls from 1 to 0.1 as the gap grows
  // from 25 to 50 percent; crossing 50 percent (the afterburner) aims at
  // 60 or 40 first.
  auto rtau = [](double gap) { return gap <= 25.0 ? 1.0 : gap >= 50.0 ? 0.1 : 1.9 - 0.036 * gap; };
  double target = commanded, rate;
  if (commanded >= 50.0) {
    if (power >= 50.0) {
      rate = 5.0;
    } else {
      target = 60.0;
      rate = rtau(target - power);
    }
  } else if (power >= 50.0) {
    target = 40.0;
    rate = 5.0;
  } else {
    rate = rtau(target - power);
  }
  return rate * (target - power);
}

double thrust(double power, double altitude, double mach) {
  const double h = 1e-4 * (altitude < 0.0 ? 0.01 : altitude), m = 5.0 * mach;
  const double mil = lerp2(kMilitary, m, h);
  if (power < 50.0) {
    const double idle = lerp2(kIdle, m, h);
    return idle + (mil - idle) * power * 0.02;
  }
  return mil + (lerp2(kMaximum, m, h) - mil) * (power - 50.0) * 0.02;
}

}  // namespace mfal::plugins::arch::f16
