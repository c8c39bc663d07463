#include "functions.hpp"

#include "reliability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mfal::plugins::benchmarks {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Forrester et al. (2008), "Engineering design via surrogate modelling",
// sec. 8.5: f(x) = (6x-2)^2 sin(12x-4) on [0,1]; f_low = 0.5 f + 10 (x-0.5) - C
// with C = -5 (emukit's forrester_low). Minimum f(0.757249) = -6.02074.
double forrester_high(const double *x) {
  const double a = 6.0 * x[0] - 2.0;
  return a * a * std::sin(12.0 * x[0] - 4.0);
}
double forrester(std::size_t level, const double *x) {
  const double high = forrester_high(x);
  return level == 0 ? 0.5 * high + 10.0 * (x[0] - 0.5) + 5.0 : high;
}

// Currin et al. (1988) exponential function on [0,1]^2 (SFU curretal88exp);
// the low level averages it over four shifted points (Xiong et al. 2013).
// x2 = 0 is fine: exp(-1/(2*0)) = exp(-inf) = 0.
double currin_high(double x1, double x2) {
  const double num = 2300.0 * x1 * x1 * x1 + 1900.0 * x1 * x1 + 2092.0 * x1 + 60.0;
  const double den = 100.0 * x1 * x1 * x1 + 500.0 * x1 * x1 + 4.0 * x1 + 20.0;
  return (1.0 - std::exp(-1.0 / (2.0 * x2))) * num / den;
}
double currin(std::size_t level, const double *x) {
  if (level == 1) return currin_high(x[0], x[1]);
  const double lo = std::max(0.0, x[1] - 0.05);
  return 0.25 * (currin_high(x[0] + 0.05, x[1] + 0.05) + currin_high(x[0] + 0.05, lo) +
                 currin_high(x[0] - 0.05, x[1] + 0.05) + currin_high(x[0] - 0.05, lo));
}

// Park (1991) function 1 on [0,1]^4 (SFU park91a, with x3 squared as there;
// emukit's park.py drops the square). x1/2 (sqrt(1 + a/x1^2) - 1) is written
// as (sqrt(x1^2 + a) - x1)/2 so that x1 = 0 is finite (its limit).
double park_high(const double *x) {
  const double a = (x[1] + x[2] * x[2]) * x[3];
  return 0.5 * (std::sqrt(x[0] * x[0] + a) - x[0]) + (x[0] + 3.0 * x[3]) * std::exp(1.0 + std::sin(x[2]));
}
double park(std::size_t level, const double *x) {
  const double high = park_high(x);
  if (level == 1) return high;
  return (1.0 + std::sin(x[0]) / 10.0) * high - 2.0 * x[0] + x[1] * x[1] + x[2] * x[2] + 0.5;  // SFU park91alc
}

// Borehole (Morris et al. 1993; SFU borehole), water flow through a
// borehole; low level from Xiong et al. (2013): 5 instead of 2 pi and 1.5
// instead of 1 in the denominator.
// x = (rw, r, Tu, Hu, Tl, Hl, L, Kw).
double borehole(std::size_t level, const double *x) {
  const double rw = x[0], r = x[1], tu = x[2], hu = x[3], tl = x[4], hl = x[5], len = x[6], kw = x[7];
  const double log_ratio = std::log(r / rw);
  const double num = (level == 1 ? 2.0 * kPi : 5.0) * tu * (hu - hl);
  const double den = log_ratio * ((level == 1 ? 1.0 : 1.5) + 2.0 * len * tu / (log_ratio * rw * rw * kw) + tu / tl);
  return num / den;
}

// Hartmann 3-D (SFU hart3): f = -sum_i alpha_i exp(-sum_j A_ij (x_j - P_ij)^2)
// on [0,1]^3, minimum -3.86278 at (0.114614, 0.555649, 0.852547). Lower
// levels perturb alpha by delta = (0.01, -0.01, -0.1, 0.1): medium alpha +
// delta, low alpha + 2 delta (emukit's multi_fidelity_hartmann_3d, which
// writes the function without the leading minus, i.e. for maximisation).
double hartmann3(std::size_t level, const double *x) {
  static const double A[4][3] = {{3.0, 10.0, 30.0}, {0.1, 10.0, 35.0}, {3.0, 10.0, 30.0}, {0.1, 10.0, 35.0}};
  static const double P[4][3] = {{0.3689, 0.1170, 0.2673},
                                 {0.4699, 0.4387, 0.7470},
                                 {0.1091, 0.8732, 0.5547},
                                 {0.0381, 0.5743, 0.8828}};
  static const double alpha[4] = {1.0, 1.2, 3.0, 3.2};
  static const double delta[4] = {0.01, -0.01, -0.1, 0.1};
  const double shift = 2.0 - static_cast<double>(level);  // high (2): 0, medium (1): 1, low (0): 2
  double f = 0.0;
  for (int i = 0; i < 4; ++i) {
    double s = 0.0;
    for (int j = 0; j < 3; ++j) s += A[i][j] * (x[j] - P[i][j]) * (x[j] - P[i][j]);
    f -= (alpha[i] + shift * delta[i]) * std::exp(-s);
  }
  return f;
}

}  // namespace

const std::vector<Problem> &problems() {
  static const std::vector<Problem> all = {
      {"forrester", {"x"}, {0.0}, {1.0}, {"low", "high"}, &forrester},
      {"currin", {"x1", "x2"}, {0.0, 0.0}, {1.0, 1.0}, {"low", "high"}, &currin},
      {"park", {"x1", "x2", "x3", "x4"}, {0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}, {"low", "high"}, &park},
      {"borehole",
       {"rw", "r", "Tu", "Hu", "Tl", "Hl", "L", "Kw"},
       {0.05, 100.0, 63070.0, 990.0, 63.1, 700.0, 1120.0, 9855.0},
       {0.15, 50000.0, 115600.0, 1110.0, 116.0, 820.0, 1680.0, 12045.0},
       {"low", "high"},
       &borehole},
      {"hartmann3", {"x1", "x2", "x3"}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {"low", "medium", "high"}, &hartmann3},
      four_branch_problem(),
      multimodal_problem(),
  };
  return all;
}

const Problem &find_problem(const std::string &name) {
  std::string known;
  for (const auto &p : problems()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown benchmark problem '" + name + "' (known: " + known + ")");
}

}  // namespace mfal::plugins::benchmarks
