// The models' lookup tables as Simulink's Lookup_n-D blocks read them:
// linear interpolation between breakpoints, linear extrapolation past the
// first and last (the end segments carried on).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace mfal::plugins::arch {

// The segment of a table's breakpoints that interpolates (or, outside,
// extrapolates) at u, and u's position in it (0 at the left breakpoint).
template <size_t N>
std::pair<size_t, double> segment(const std::array<double, N> &x, double u) {
  const size_t i = static_cast<size_t>(std::clamp<std::ptrdiff_t>(
      std::upper_bound(x.begin(), x.end(), u) - x.begin() - 1, 0, static_cast<std::ptrdiff_t>(N) - 2));
  return {i, (u - x[i]) / (x[i + 1] - x[i])};
}

template <size_t N>
double lookup(const std::array<double, N> &x, const std::array<double, N> &y, double u) {
  const auto [i, w] = segment(x, u);
  return y[i] + w * (y[i + 1] - y[i]);
}

// Bilinear over rows at breakpoints x and columns at c, t[row][col]:
// along the rows (in u) first, then the columns (in v).
template <size_t R, size_t C, class Grid>
double lookup2(const std::array<double, R> &x, const std::array<double, C> &c, const Grid &t, double u, double v) {
  const auto [i, wu] = segment(x, u);
  const auto [j, wv] = segment(c, v);
  const double lo = t[i][j] + wu * (t[i + 1][j] - t[i][j]);
  const double hi = t[i][j + 1] + wu * (t[i + 1][j + 1] - t[i][j + 1]);
  return lo + wv * (hi - lo);
}

}  // namespace mfal::plugins::arch
