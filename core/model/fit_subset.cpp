#include "model/fit_subset.hpp"

#include <algorithm>
#include <numeric>

namespace mfal::model {

namespace {

// A row's priority: SplitMix64's finaliser of its index (Steele, Lea &
// Flood 2014), so the order is fixed for every data set and platform.
uint64_t row_priority(uint64_t row) {
  uint64_t z = row + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<size_t> fit_subset(const std::vector<uint32_t> &levels, uint32_t num_levels, size_t budget) {
  std::vector<size_t> all(levels.size());
  std::iota(all.begin(), all.end(), size_t{0});
  if (levels.size() <= budget) return all;
  std::vector<std::vector<size_t>> by_level(num_levels);
  for (size_t i = 0; i < levels.size(); ++i) by_level.at(levels[i]).push_back(i);
  // Smallest levels first, so what they cannot use goes to the larger ones.
  std::vector<uint32_t> order(num_levels);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return by_level[a].size() < by_level[b].size(); });
  std::vector<size_t> rows;
  size_t left = budget;
  for (size_t k = 0; k < order.size(); ++k) {
    std::vector<size_t> &r = by_level[order[k]];
    const size_t share = std::min(r.size(), left / (order.size() - k));
    // Distinct indices have distinct priorities (the finaliser is a bijection).
    std::nth_element(r.begin(), r.begin() + static_cast<long>(share), r.end(),
                     [](size_t a, size_t b) { return row_priority(a) < row_priority(b); });
    rows.insert(rows.end(), r.begin(), r.begin() + static_cast<long>(share));
    left -= share;
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

}  // namespace mfal::model
