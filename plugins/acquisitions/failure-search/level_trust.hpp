// How far failure search trusts a lower level where it is about to probe:
// the share of the points evaluated on both that level and the top (within
// the campaign's distinct tolerance: a confirmed or refuted counterexample,
// or any other pair) whose robustness has the same sign on both, near x:
//
//   a_l(x) = (p + sum_i w_i agree_i) / (p + sum_i w_i),
//   w_i = exp(-|x - x_i|^2 / 2 d r^2)   (box fractions, d dimensions),
//
// with p = trust_prior pseudo-pairs that agree (no pair: a = 1). The probe's
// sign skill is s_l(x) = max(0, 2 a_l(x) - 1): 1 where the level has told
// the top level's sign every time, 0 where it is no better than a coin. It
// scales the lookahead's beta (what the probe's outcome moves the top
// level's mean by): the AR1 model has one scale and one gap per level, so
// where a level agrees in one region and misleads in another it believes
// both alike, and the pairs correct it where they were observed.
//
// A level the model has cut from the top (model.level_cut "sign" or
// "calibrated": its held-out predictions of the top level's signs failed,
// and the fit fixed its scale into the next level at 0) has no covariance with
// the top level anywhere, so the view shows it as cov(f_l, f_T) = 0 at the
// box's centre. Failure search then treats it as absent: no probe of it,
// and none of its observations is evidence for the gate (failure_search.cpp),
// so with every lower level cut the search is the top level's alone.
#pragma once

#include <mfal/cpp/model_view.hpp>

#include "level_evidence.hpp"
#include "predictive.hpp"
#include "within_tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mfal::plugins::failure_search {

class LevelTrust {
 public:
  LevelTrust(double radius, double prior) : radius_(radius), prior_(prior) {}

  // Pairs every lower-level observation with the top-level observations
  // within `tolerance` (box fractions) of it.
  void prepare(const mfal::sdk::ModelView &model, const std::vector<double> &width) {
    width_ = width;
    pairs_.assign(model.num_levels(), {});
    find_cut_levels(model);
    if (model.num_levels() < 2) return;
    const uint32_t top = model.top_level();
    const double tolerance = model.distinct_tolerance();
    struct Obs {
      std::vector<double> x;
      uint32_t level;
      double y;
    };
    std::vector<Obs> obs(model.num_observations());
    for (size_t i = 0; i < obs.size(); ++i) model.observation(i, obs[i].x, obs[i].level, obs[i].y);
    for (const Obs &low : obs) {
      if (low.level == top) continue;
      for (const Obs &high : obs)
        if (high.level == top && close(low.x, high.x, tolerance))
          pairs_[low.level].push_back({low.x, (low.y < 0.0) == (high.y < 0.0), low.y < 0.0 || high.y < 0.0, low.y < 0.0});
    }
  }

  // s_l(x) in [0, 1].
  double skill(const double *x, uint32_t level) const {
    if (!(radius_ > 0.0) || level >= pairs_.size() || pairs_[level].empty()) return 1.0;
    const double scale = 2.0 * static_cast<double>(width_.size()) * radius_ * radius_;
    double agree = prior_, total = prior_;
    for (const Pair &p : pairs_[level]) {
      double d2 = 0.0;
      for (size_t k = 0; k < width_.size(); ++k) {
        const double u = (x[k] - p.x[k]) / width_[k];
        d2 += u * u;
      }
      const double w = std::exp(-d2 / scale);
      total += w;
      if (p.agree) agree += w;
    }
    return total > 0.0 ? std::max(0.0, 2.0 * agree / total - 1.0) : 1.0;
  }

  // Per lower level, its failures the top level confirmed or refuted (level_evidence.hpp).
  std::vector<FailureEvidence> failures() const {
    std::vector<FailureEvidence> out(pairs_.size());
    for (size_t l = 0; l < pairs_.size(); ++l)
      for (const Pair &p : pairs_[l])
        if (p.level_fails) (p.agree ? out[l].confirmed : out[l].refuted) += 1;
    return out;
  }

  // Per lower level, its decisive pairs: those where either side fails (level_evidence.hpp).
  std::vector<SignEvidence> decisive() const {
    std::vector<SignEvidence> out(pairs_.size());
    for (size_t l = 0; l < pairs_.size(); ++l)
      for (const Pair &p : pairs_[l])
        if (p.decisive) {
          ++out[l].total;
          out[l].agree += p.agree;
        }
    return out;
  }

  // Whether the model has cut `level` from the top level (above).
  bool cut(uint32_t level) const { return level < cut_.size() && cut_[level]; }
  // Whether some lower level is not cut.
  bool any_uncut() const { return std::find(cut_.begin(), cut_.end(), false) != cut_.end(); }

 private:
  void find_cut_levels(const mfal::sdk::ModelView &model) {
    cut_.clear();
    if (model.num_levels() < 2) return;
    std::vector<double> lo, hi;
    model.bounds(lo, hi);
    for (size_t k = 0; k < lo.size(); ++k) lo[k] = 0.5 * (lo[k] + hi[k]);
    acquisition::LevelAndTop joint;
    for (uint32_t l = 0; l < model.top_level(); ++l) {
      joint.compute(model, lo.data(), l);
      cut_.push_back(joint.cov == 0.0);
    }
  }

  struct Pair {
    std::vector<double> x;
    bool agree;
    bool decisive;     // either side fails
    bool level_fails;  // the lower level's observation fails
  };
  bool close(const std::vector<double> &a, const std::vector<double> &b, double tolerance) const {
    return within_tolerance(a.data(), b.data(), width_, tolerance);
  }

  double radius_, prior_;
  std::vector<double> width_;
  std::vector<std::vector<Pair>> pairs_;  // per lower level
  std::vector<bool> cut_;                 // per lower level
};

}  // namespace mfal::plugins::failure_search
