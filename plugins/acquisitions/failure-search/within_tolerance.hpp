// Whether two points are one counterexample by the campaign's distinct rule:
// within `tolerance` box widths of each other in every coordinate.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace mfal::plugins::failure_search {

inline bool within_tolerance(const double *a, const double *b, const std::vector<double> &width, double tolerance) {
  for (size_t k = 0; k < width.size(); ++k)
    if (std::abs(a[k] - b[k]) > tolerance * width[k]) return false;
  return true;
}

}  // namespace mfal::plugins::failure_search
