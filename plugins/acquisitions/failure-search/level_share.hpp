// How much of the budget failure search lets a lower level take (config
// `trust_share` s0; 0, the default: no cap). The held-out evidence is the
// level's decisive pairs: points evaluated on it and on the top level
// (within the campaign's distinct tolerance, level_trust.hpp's pairs) where
// either side fails, a confirmed counterexample (both fail) agreeing, a
// refuted one or a missed failure disagreeing. With a agreeing of n and a
// uniform prior on the chance that the level tells the top's sign there,
//
//   t_l = (a + 1) / (n + 2),   k_l = max(0, 2 t_l - 1),
//   cap_l = s0 + (1 - s0) k_l,
//
// and a probe of level l is worth something only while the level's share
// of all cost spent so far, that probe included, stays within the cap:
// S_l + c_l <= cap_l (S + c_l), S_l the cost of the level's observations
// (its design points included), S that of every observation. A level with
// no decisive pair, or one refuted as often as confirmed, may take s0 of
// the budget: it is probed rarely, never not at all, so a probe that turns
// out confirmed earns it more; each confirmation raises the cap (one alone:
// s0 + (1 - s0) / 3), each refutation lowers it. Safe-safe pairs are not
// evidence: with rare failures almost every level agrees there.
#pragma once

#include <mfal/cpp/model_view.hpp>

#include "level_evidence.hpp"
#include "spend.hpp"

#include <cstdint>
#include <vector>

namespace mfal::plugins::failure_search {

// cap_l of the rule above.
inline double share_cap(double floor, const SignEvidence &e) {
  const double t = (e.agree + 1.0) / (e.total + 2.0);
  const double skill = t > 0.5 ? 2.0 * t - 1.0 : 0.0;
  return floor + (1.0 - floor) * skill;
}

// Whether one more probe of cost `cost` keeps the level's share of the
// spend within `cap`.
inline bool within_share(double spent_level, double spent_all, double cost, double cap) {
  return spent_level + cost <= cap * (spent_all + cost);
}

class LevelShare {
 public:
  explicit LevelShare(double floor) : floor_(floor) {}

  bool on() const { return floor_ > 0.0; }

  // evidence[l]: level l's decisive pairs (per lower level).
  void prepare(const mfal::sdk::ModelView &model, const std::vector<SignEvidence> &evidence) {
    allowed_.assign(model.num_levels(), true);
    if (!on() || model.num_levels() < 2) return;
    const Spend spent = spend_of(model, [&](uint32_t level) { return model.cost(level); });
    for (uint32_t l = 0; l < model.top_level() && l < evidence.size(); ++l)
      allowed_[l] = within_share(spent.per_level[l], spent.all, model.cost(l), share_cap(floor_, evidence[l]));
  }

  // Whether the cap lets `level` be probed now.
  bool allows(uint32_t level) const { return level >= allowed_.size() || allowed_[level]; }

 private:
  double floor_;
  std::vector<bool> allowed_;  // per level
};

}  // namespace mfal::plugins::failure_search
