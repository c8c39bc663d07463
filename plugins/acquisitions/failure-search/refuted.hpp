// Refuted points (config `skip_refuted`, on in the `falsify` preset): the
// top level has already answered within the campaign's distinct tolerance
// of a top-level observation that did not fail (y >= 0), so a candidate
// there — a top-level run, or a probe whose plan confirms there — is worth
// nothing. The model's failure chance at such a point need not say so: at
// the edge of a failure set the top level returns 0 (or -0.0, which is no
// failure), the fit interpolates it, P(f_T < 0) stays near 1/2, and the
// search would run the top level again and again at the same edge (the
// benchmark family, where a region meets the box's face: docs/
// benchmarks-family.md). Distances are max-norm in box widths, as the
// campaign's distinct rule measures them.
#pragma once

#include <mfal/cpp/model_view.hpp>

#include "within_tolerance.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace mfal::plugins::failure_search {

class RefutedPoints {
 public:
  explicit RefutedPoints(bool on) : on_(on) {}

  // The top-level observations of `model` that did not fail.
  void prepare(const mfal::sdk::ModelView &model, const std::vector<double> &width) {
    points_.clear();
    if (!on_) return;
    width_ = width;
    tolerance_ = model.distinct_tolerance();
    const uint32_t top = model.top_level();
    std::vector<double> x;
    uint32_t level;
    double y;
    for (size_t i = 0; i < model.num_observations(); ++i) {
      model.observation(i, x, level, y);
      if (level == top && !(y < 0.0)) points_.push_back(x);
    }
  }

  // Whether x lies within the distinct tolerance of a refuted point.
  bool near(const double *x) const {
    for (const auto &p : points_)
      if (within_tolerance(x, p.data(), width_, tolerance_)) return true;
    return false;
  }

 private:
  bool on_;
  double tolerance_ = 0.0;
  std::vector<double> width_;
  std::vector<std::vector<double>> points_;
};

}  // namespace mfal::plugins::failure_search
