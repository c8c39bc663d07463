// What the model's observations have cost, per level and in all, each at
// cost_of(level), added in the order they were made: the spend balance
// (phase.hpp) and the share cap (level_share.hpp) count the same spend at
// different prices.
#pragma once

#include <mfal/cpp/model_view.hpp>

#include <cstdint>
#include <vector>

namespace mfal::plugins::failure_search {

struct Spend {
  std::vector<double> per_level;
  double all = 0.0;
};

template <class CostOf>
Spend spend_of(const mfal::sdk::ModelView &model, CostOf cost_of) {
  Spend s;
  s.per_level.assign(model.num_levels(), 0.0);
  std::vector<double> x;
  uint32_t level;
  double y;
  for (size_t i = 0; i < model.num_observations(); ++i) {
    model.observation(i, x, level, y);
    const double c = cost_of(level);
    s.per_level[level] += c;
    s.all += c;
  }
  return s;
}

}  // namespace mfal::plugins::failure_search
