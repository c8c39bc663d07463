// The per-predicate decomposition: which splits it makes (only exact ones),
// the predicate texts, the tree's shape, and that the tree combines the
// predicate values into the whole robustness.
#include "decompose.hpp"
#include "spec.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

using mfal::plugins::stl::Spec;

const std::vector<std::string> kDecomposeSignals = {"x", "momentum", "theta", "a", "b", "c"};

// The tree as text, e.g. "min(0,1,neg(2))", with predicate indices at leaves.
std::string shape(const std::vector<mfal::sdk::SpecNode> &nodes, uint32_t k = 0) {
  const auto &n = nodes[k];
  if (n.op == MFAL_SPEC_LEAF) return std::to_string(n.predicate);
  std::string s = n.op == MFAL_SPEC_MIN ? "min(" : n.op == MFAL_SPEC_MAX ? "max(" : "neg(";
  for (size_t i = 0; i < n.children.size(); ++i) s += (i ? "," : "") + shape(nodes, n.children[i]);
  return s + ")";
}

struct Split {
  std::vector<std::string> predicates;
  std::string tree;
};

Split split(const std::string &formula) {
  const Spec spec(formula, kDecomposeSignals, 0);
  Split s;
  for (const auto &p : spec.decomposition().predicates) s.predicates.push_back(mfal::plugins::stl::to_text(*p));
  s.tree = shape(spec.decomposition().nodes);
  return s;
}

using Texts = std::vector<std::string>;

TEST(StlDecompose, CartPoleConjunctionUnderAlways) {
  const Split s = split("always[0,400](abs(x) <= 1 and abs(momentum) < 1 and abs(theta) <= 0.157)");
  EXPECT_EQ(s.predicates, (Texts{"always[0,400] abs(x) <= 1", "always[0,400] abs(momentum) < 1",
                                 "always[0,400] abs(theta) <= 0.157"}));
  EXPECT_EQ(s.tree, "min(0,1,2)");
}

TEST(StlDecompose, ExactSplitsOnly) {
  EXPECT_EQ(split("eventually (a > 0 or b > 0)").tree, "max(0,1)");
  EXPECT_EQ(split("eventually (a > 0 or b > 0)").predicates, (Texts{"eventually a > 0", "eventually b > 0"}));
  // always over or, eventually over and, until: not identities, kept whole.
  EXPECT_EQ(split("always (a > 0 or b > 0)").predicates, (Texts{"always (a > 0 or b > 0)"}));
  EXPECT_EQ(split("eventually[0,5] (a > 0 and b > 0)").predicates, (Texts{"eventually[0,5] (a > 0 and b > 0)"}));
  EXPECT_EQ(split("a > 0 until b > 0").predicates, (Texts{"a > 0 until b > 0"}));
  EXPECT_EQ(split("always eventually (a > 0 or b > 0)").predicates, (Texts{"always eventually (a > 0 or b > 0)"}));
  EXPECT_EQ(split("always eventually (a > 0 or b > 0)").tree, "0");
}

TEST(StlDecompose, NegationAndImplication) {
  // always not (a or b) = not eventually (a or b) = not (eventually a or eventually b).
  const Split s = split("always not (a > 0 or b > 0)");
  EXPECT_EQ(s.predicates, (Texts{"eventually a > 0", "eventually b > 0"}));
  EXPECT_EQ(s.tree, "neg(max(0,1))");
  // Nothing splits below: the formula stays as written.
  EXPECT_EQ(split("always not a > 0").predicates, (Texts{"always not a > 0"}));
  EXPECT_EQ(split("a > 0 implies b > 0").tree, "max(neg(0),1)");
  const Split e = split("eventually (a > 0 implies b > 0)");
  EXPECT_EQ(e.predicates, (Texts{"always a > 0", "eventually b > 0"}));
  EXPECT_EQ(e.tree, "max(neg(0),1)");
  EXPECT_EQ(split("not not a > 0").tree, "0");
}

TEST(StlDecompose, NestedTemporalAndSharedPredicates) {
  const Split s = split("always (a > 0 and always[0,5] (b > 0 and c > 0))");
  EXPECT_EQ(s.predicates, (Texts{"always a > 0", "always always[0,5] b > 0", "always always[0,5] c > 0"}));
  EXPECT_EQ(s.tree, "min(0,1,2)");
  // The same sub-formula twice is one predicate used by two leaves.
  const Split d = split("(a > 0 and b > 0) or (a > 0 and c < 1)");
  EXPECT_EQ(d.predicates, (Texts{"a > 0", "b > 0", "c < 1"}));
  EXPECT_EQ(d.tree, "max(min(0,1),min(0,2))");
}

TEST(StlDecompose, MountainCarShape) {
  const Split s = split(
      "always abs(a) <= 0.04 and (eventually[0,200] b >= c or always (b >= -0.7 and b <= -0.3))");
  EXPECT_EQ(s.predicates, (Texts{"always abs(a) <= 0.04", "eventually[0,200] b >= c", "always b >= -0.7",
                                 "always b <= -0.3"}));
  EXPECT_EQ(s.tree, "min(0,max(1,min(2,3)))");
}

TEST(StlDecompose, ChildrenComeAfterParents) {
  const Spec spec("not (always (a > 0 and b > 0) or eventually (c > 0 or a < 0)) implies b < 1", kDecomposeSignals, 0);
  const auto &nodes = spec.decomposition().nodes;
  for (size_t k = 0; k < nodes.size(); ++k) {
    for (uint32_t c : nodes[k].children) EXPECT_GT(c, k);
    if (nodes[k].op == MFAL_SPEC_LEAF) EXPECT_TRUE(nodes[k].children.empty());
    if (nodes[k].op == MFAL_SPEC_NEG) EXPECT_EQ(nodes[k].children.size(), 1u);
  }
  EXPECT_TRUE(spec.tree_is_exact());
}

// Each predicate's value is its own sub-formula's robustness at time 0, and
// the tree gives the whole robustness (on random traces).
TEST(StlDecompose, TreeReproducesWholeRobustness) {
  const Spec spec("always[0,9] (a > 0 and not eventually[1,3] (b > 1 or c < -1)) or (a > 0.5 implies always b < 2)",
                  kDecomposeSignals, 0);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    const size_t rows = 1 + rng() % 30;
    std::vector<double> trace(rows * kDecomposeSignals.size());
    for (double &v : trace) v = u(rng);
    std::vector<double> preds(spec.decomposition().predicates.size());
    const double whole = spec.robustness(trace.data(), rows, preds.data());
    EXPECT_EQ(mfal::plugins::stl::combine_tree(spec.decomposition().nodes, preds.data()), whole);
    for (size_t k = 0; k < preds.size(); ++k) {
      const Spec alone(mfal::plugins::stl::to_text(*spec.decomposition().predicates[k]), kDecomposeSignals, 0);
      EXPECT_EQ(alone.robustness(trace.data(), rows, nullptr), preds[k]);
    }
  }
  // always[0,9] a, eventually[0,9] eventually[1,3] b and c, a > 0.5, always b.
  EXPECT_EQ(spec.decomposition().predicates.size(), 5u);
}

}  // namespace
