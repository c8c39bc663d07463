// The reliability benchmarks (four-branch, multimodal) through the
// benchmarks plugin: values against a separate Python transcription of the
// published formulas, and region membership against an independent
// reference: a flood fill labels the connected components of the exact
// level's failure set on a grid, and each component must carry exactly one
// region label, a different one per component.
#include "fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <vector>

using namespace mfal::acquisition::test;

namespace {

struct Point {
  double y;
  int region;
};

Point at(mfal::plugin::SimulatorInstance &sim, double x1, double x2) {
  double obs, signals[4];
  sim.reset({x1, x2}, 0, &obs);
  sim.signals(signals);
  return {obs, static_cast<int>(signals[3])};
}

// Components of {y <= 0} on an n x n grid of cell centres (4-neighbour
// flood fill), each with the set of region labels the plugin gives its cells.
std::vector<std::set<int>> failure_components(const std::string &id, int n) {
  auto sim = bundled().create_simulator(id);
  const auto &p = sim.description().params;
  std::vector<Point> grid(static_cast<size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      grid[static_cast<size_t>(i * n + j)] = at(sim, p[0].lower + (p[0].upper - p[0].lower) * (i + 0.5) / n,
                                                p[1].lower + (p[1].upper - p[1].lower) * (j + 0.5) / n);
  std::vector<int> label(grid.size(), -1);
  std::vector<std::set<int>> out;
  for (size_t s = 0; s < grid.size(); ++s) {
    if (grid[s].y > 0.0 || label[s] >= 0) continue;
    out.emplace_back();
    std::vector<size_t> stack{s};
    label[s] = static_cast<int>(out.size() - 1);
    while (!stack.empty()) {
      const size_t c = stack.back();
      stack.pop_back();
      out.back().insert(grid[c].region);
      const int i = static_cast<int>(c) / n, j = static_cast<int>(c) % n;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || a >= n || b < 0 || b >= n) continue;
        const size_t d = static_cast<size_t>(a * n + b);
        if (grid[d].y <= 0.0 && label[d] < 0) {
          label[d] = label[s];
          stack.push_back(d);
        }
      }
    }
  }
  return out;
}

void expect_one_region_per_component(const std::string &id, size_t regions) {
  const auto components = failure_components(id, 300);
  ASSERT_EQ(components.size(), regions) << id;
  std::set<int> seen;
  for (const auto &c : components) {
    ASSERT_EQ(c.size(), 1u) << id << ": a failure component spans several region labels";
    EXPECT_TRUE(seen.insert(*c.begin()).second) << id << ": two components share region " << *c.begin();
  }
  EXPECT_EQ(*seen.begin(), 0);
  EXPECT_EQ(*seen.rbegin(), static_cast<int>(regions) - 1);
}

}  // namespace

TEST(Reliability, ManifestsAndSignals) {
  for (const char *id : {"four-branch-low", "four-branch-high", "multimodal-low", "multimodal-high"}) {
    const auto &m = bundled().find(id, "simulator");
    EXPECT_EQ(m.cost, std::string(id).find("low") != std::string::npos ? 1.0 : 5.0) << id;
    auto sim = bundled().create_simulator(id);
    EXPECT_EQ(sim.description().signal_names, (std::vector<std::string>{"y", "x1", "x2", "region"})) << id;
  }
  // The other benchmarks have no region signal.
  EXPECT_EQ(bundled().create_simulator("currin-high").description().signal_names.size(), 3u);
}

TEST(Reliability, FourBranchValuesAndRegions) {
  auto high = bundled().create_simulator("four-branch-high");
  auto low = bundled().create_simulator("four-branch-low");
  EXPECT_NEAR(at(high, 0, 0).y, 3.0, 1e-15);
  EXPECT_NEAR(at(high, 4, 4).y, -2.6568542494923797, 1e-12);
  EXPECT_NEAR(at(high, -4, 4).y, -3.0502525316941673, 1e-12);
  EXPECT_NEAR(at(low, 4, 4).y, -2.027168824543142, 1e-12);
  EXPECT_NEAR(at(low, 1, -2).y, 2.149747468305833, 1e-12);
  EXPECT_EQ(at(high, 4, 4).region, 0);    // branch 1: x1 + x2 large
  EXPECT_EQ(at(high, -4, -4).region, 1);  // branch 2: x1 + x2 very negative
  EXPECT_EQ(at(high, -4, 4).region, 2);   // branch 3: x2 - x1 large
  EXPECT_EQ(at(high, 4, -4).region, 3);   // branch 4: x1 - x2 large
  EXPECT_EQ(at(low, 4, 4).region, 0);     // the partition is the exact level's on every level
}

TEST(Reliability, MultimodalValuesAndRegions) {
  auto high = bundled().create_simulator("multimodal-high");
  auto low = bundled().create_simulator("multimodal-low");
  EXPECT_NEAR(at(high, 0, 0).y, 2.2, 1e-15);
  EXPECT_NEAR(at(high, 4, 6).y, -3.5440211108893696, 1e-12);
  EXPECT_NEAR(at(high, -1, 7).y, -0.09847214410395644, 1e-12);
  EXPECT_NEAR(at(high, -3, 5).y, -1.537999976774739, 1e-12);
  EXPECT_NEAR(at(low, 4, 6).y, -2.0802522991918133, 1e-12);
  EXPECT_NEAR(at(low, 0, 0).y, 1.1307460498493525, 1e-12);
  EXPECT_EQ(at(high, -3, 5).region, 0);
  EXPECT_EQ(at(high, -1, 7).region, 1);
  EXPECT_EQ(at(high, 4, 6).region, 2);
}

TEST(Reliability, FourBranchRegionsAreTheFailureComponents) { expect_one_region_per_component("four-branch-high", 4); }
TEST(Reliability, MultimodalRegionsAreTheFailureComponents) { expect_one_region_per_component("multimodal-high", 3); }
