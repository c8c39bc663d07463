// Which lower levels count their counterexamples as the top level's as
// found: a level that computes the top level's first steps, under a formula
// a prefix bounds (docs/campaigns.md#counting-counterexamples), needs no
// confirmation run. The model's view does not name such levels, but its
// confirmed set shows them: the host lists a prefix level's counterexample
// there as observed (the same x and robustness as the lower-level
// observation) with no top-level run at that x. Before the first such
// counterexample the level is valued like any other (the lookahead).
//
// Where a level counts, a probe at x is worth its own failure probability
// per its own cost, P(f_l(x) < 0) / c_l (a confirmed counterexample at the
// cheap level's price), or the lookahead's value if that is larger (a probe
// that tells the top level's sign where the prefix misses the failure).
#pragma once

#include <mfal/cpp/model_view.hpp>

#include <vector>

namespace mfal::plugins::failure_search {

class PrefixLevels {
 public:
  void prepare(const mfal::sdk::ModelView &model) {
    counts_.assign(model.num_levels(), false);
    if (model.num_levels() < 2 || model.num_confirmed() == 0) return;
    const uint32_t top = model.top_level();
    struct Obs {
      std::vector<double> x;
      uint32_t level;
      double y;
    };
    std::vector<Obs> obs(model.num_observations());
    for (size_t i = 0; i < obs.size(); ++i) model.observation(i, obs[i].x, obs[i].level, obs[i].y);
    std::vector<double> x;
    double y;
    for (size_t c = 0; c < model.num_confirmed(); ++c) {
      model.confirmed(c, x, y);
      bool on_top = false;
      uint32_t lower = top;
      for (const Obs &o : obs) {
        if (o.x != x) continue;
        if (o.level == top) on_top = true;
        else if (o.y == y) lower = o.level;
      }
      if (!on_top && lower != top) counts_[lower] = true;
    }
  }

  // Whether a counterexample of `level` has been counted as the top level's.
  bool counts(uint32_t level) const { return level < counts_.size() && counts_[level]; }

 private:
  std::vector<bool> counts_;
};

}  // namespace mfal::plugins::failure_search
