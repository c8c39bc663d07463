// The distribution of the top level's minimum value f* in max-value entropy
// search: Wang & Jegelka 2017 (sec. 3.1) treat the candidates' values as
// independent, P[f* > y] = Π_j Φ((mu_j - y)/sd_j), and fit a minimum-Gumbel
// P[f* > y] = exp(-exp((y - a)/b)) to its quartiles.
//
// The quartiles are found by Newton's method on log P[f* > y], started ten
// standard deviations above the smallest mean: f* may well lie above the
// smallest mean (with one dominant candidate N(m, s²), f* ~ N(m, s²) and
// P[f* > m] = 1/2), so neither the search nor the samples may stop there.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mfal::plugins::acquisition {

struct MinGumbel {
  double location = 0;  // a
  double scale = 1;     // b > 0
  // y with P[f* <= y] = u, for u in (0, 1).
  double quantile(double u) const;
};

// sd must be > 0 (floor it first); mean and sd have one entry per candidate.
MinGumbel fit_min_gumbel(const std::vector<double> &mean, const std::vector<double> &sd);

// `count` seeded draws of f* from the fitted Gumbel.
std::vector<double> sample_min_values(const MinGumbel &g, size_t count, uint64_t seed);

}  // namespace mfal::plugins::acquisition
