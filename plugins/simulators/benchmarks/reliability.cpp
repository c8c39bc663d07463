#include "reliability.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::plugins::benchmarks {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kSqrt2 = std::sqrt(2.0);

// The four branches at level `level` (0 = low, 1 = exact).
void four_branches(std::size_t level, const double *x, double g[4]) {
  const double x1 = x[0], x2 = x[1];
  const double a = level == 1 ? 1.0 : 0.8;   // mfpml's factor A
  const double b = level == 1 ? 1.0 : 0.9;   // mfpml's fixed 0.9 in branches 3, 4
  const double d = x1 - a * x2;
  g[0] = 3.0 + d * d / 10.0 - (a * x1 + x2) / kSqrt2;
  g[1] = 3.0 + d * d / 10.0 + (a * x1 + x2) / kSqrt2;
  g[2] = (x1 - b * x2) + 7.0 / kSqrt2;
  g[3] = -(x1 - b * x2) + 7.0 / kSqrt2;
}

double four_branch(std::size_t level, const double *x) {
  double g[4];
  four_branches(level, x, g);
  return *std::min_element(g, g + 4);
}

int four_branch_region(const double *x) {
  double g[4];
  four_branches(1, x, g);
  return static_cast<int>(std::min_element(g, g + 4) - g);
}

double multimodal(std::size_t level, const double *x) {
  const double x1 = x[0], x2 = x[1];
  if (level == 1) return 2.0 + std::sin(2.5 * x1) - (x1 * x1 + 4.0) * (x2 - 1.0) / 20.0;
  const double a = 0.2;
  const double s = x1 - 4.0 * a;
  return -((s * s + 4.0) * (x2 - a - 1.0) / 20.0 - std::sin((5.0 * x1 - 2.0 * a) / 2.0) - 2.0) -
         std::sin(5.0 / 22.0 * (x1 + x2 / 2.0) + 1.25);
}

int multimodal_region(const double *x) { return x[0] < -3.0 * kPi / 5.0 ? 0 : (x[0] < kPi / 5.0 ? 1 : 2); }

}  // namespace

Problem four_branch_problem() {
  return {"four-branch", {"x1", "x2"}, {-5.0, -5.0}, {5.0, 5.0}, {"low", "high"}, &four_branch, &four_branch_region};
}

Problem multimodal_problem() {
  return {"multimodal", {"x1", "x2"}, {-3.5, -2.5}, {6.5, 7.5}, {"low", "high"}, &multimodal, &multimodal_region};
}

}  // namespace mfal::plugins::benchmarks
