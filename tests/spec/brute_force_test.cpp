// Robustness of random formulas over random traces against a brute-force
// evaluator written here from the definitions (Donzé & Maler 2010, Def. 3),
// with naive O(n * window) loops and none of the library's code, on the
// trace extended by its last row. min and
// max are exact, so values must agree bit for bit; the decomposition's tree
// must reproduce the whole robustness, and the normalised text must parse
// back to the same formula.
#include "decompose.hpp"
#include "robustness.hpp"
#include "spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kNone = static_cast<size_t>(-1);
constexpr double kTimeStep = 0.5;

using SignalRows = std::vector<std::vector<double>>;  // [row][signal]: a, b, c

struct Node {
  enum Kind { Pred, Not, And, Or, Implies, Always, Eventually, Until } kind;
  // Pred: rel(k_a * a + k_b * b [under abs], c), with a division by 4 when quarter.
  double ka = 0, kb = 0, c = 0;
  bool abs_lhs = false, quarter = false, flipped = false;
  int rel = 0;  // 0 <, 1 <=, 2 >, 3 >=, 4 ==
  size_t lo = 0, hi = kNone;  // steps; hi kNone = unbounded
  bool bounded = false;
  std::vector<std::unique_ptr<Node>> kids;
};

// --- the brute-force semantics -------------------------------------------

double lhs_value(const Node &p, const std::vector<double> &row) {
  double v = p.ka * row[0] + p.kb * row[1];
  if (p.quarter) v = v / 4;
  return p.abs_lhs ? std::fabs(v) : v;
}

double pred_value(const Node &p, const std::vector<double> &row) {
  // `flipped` writes the constant on the left: c REL lhs.
  const double l = p.flipped ? p.c : lhs_value(p, row), r = p.flipped ? lhs_value(p, row) : p.c;
  switch (p.rel) {
    case 0:
    case 1: return r - l;
    case 2:
    case 3: return l - r;
    default: return -std::fabs(l - r);
  }
}

size_t clamped_windows = 0;  // windows that started past the end

std::vector<double> reference_rho(const Node &f, const SignalRows &tr) {
  const size_t n = tr.size();
  std::vector<double> out(n);
  // The window [t+lo, t+hi] on the trace extended by its last row for ever:
  // cut at n-1, and the last row alone when it starts past the end.
  auto first = [&](size_t t) {
    if (t + f.lo > n - 1) ++clamped_windows;
    return std::min(n - 1, t + f.lo);
  };
  auto last = [&](size_t t) { return f.hi == kNone ? n - 1 : std::min(n - 1, t + f.hi); };
  switch (f.kind) {
    case Node::Pred:
      for (size_t t = 0; t < n; ++t) out[t] = pred_value(f, tr[t]);
      return out;
    case Node::Not: {
      auto x = reference_rho(*f.kids[0], tr);
      for (size_t t = 0; t < n; ++t) out[t] = -x[t];
      return out;
    }
    case Node::And:
    case Node::Or:
    case Node::Implies: {
      auto x = reference_rho(*f.kids[0], tr), y = reference_rho(*f.kids[1], tr);
      for (size_t t = 0; t < n; ++t)
        out[t] = f.kind == Node::And ? std::min(x[t], y[t]) : f.kind == Node::Or ? std::max(x[t], y[t]) : std::max(-x[t], y[t]);
      return out;
    }
    case Node::Always:
    case Node::Eventually: {
      auto x = reference_rho(*f.kids[0], tr);
      const bool always = f.kind == Node::Always;
      for (size_t t = 0; t < n; ++t) {
        double acc = always ? kInf : -kInf;  // every window holds a row
        for (size_t k = first(t); k <= last(t); ++k) acc = always ? std::min(acc, x[k]) : std::max(acc, x[k]);
        out[t] = acc;
      }
      return out;
    }
    case Node::Until: {
      auto x = reference_rho(*f.kids[0], tr), y = reference_rho(*f.kids[1], tr);
      for (size_t t = 0; t < n; ++t) {
        double best = -kInf;
        for (size_t k = first(t); k <= last(t); ++k) {
          double m = y[k];
          for (size_t j = t; j <= k; ++j) m = std::min(m, x[j]);
          best = std::max(best, m);
        }
        out[t] = best;
      }
      return out;
    }
  }
  return out;
}

// --- random formulas, printed fully parenthesised with random spellings ---

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(uint64_t seed) : rng(seed) {}
  int pick(int n) { return static_cast<int>(rng() % static_cast<uint64_t>(n)); }
  double quarter_in(int lo, int hi) { return (lo + pick(hi - lo + 1)) / 4.0; }

  std::unique_ptr<Node> formula(int depth) {
    auto f = std::make_unique<Node>();
    if (depth == 0 || pick(4) == 0) {
      f->kind = Node::Pred;
      f->ka = quarter_in(-8, 8);
      f->kb = pick(2) ? quarter_in(-8, 8) : 0;
      f->c = quarter_in(-8, 8);
      f->abs_lhs = pick(3) == 0;
      f->quarter = pick(4) == 0;
      f->flipped = pick(3) == 0;
      f->rel = pick(9) == 0 ? 4 : pick(4);
      return f;
    }
    f->kind = static_cast<Node::Kind>(1 + pick(7));
    if (f->kind == Node::Always || f->kind == Node::Eventually || f->kind == Node::Until) {
      f->bounded = pick(4) != 0;
      if (f->bounded) {
        f->lo = static_cast<size_t>(pick(6));
        f->hi = pick(5) == 0 ? kNone : f->lo + static_cast<size_t>(pick(9));
      }
    }
    const int arity = f->kind == Node::Not || f->kind == Node::Always || f->kind == Node::Eventually ? 1 : 2;
    for (int k = 0; k < arity; ++k) f->kids.push_back(formula(depth - 1));
    return f;
  }

  std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }

  std::string interval(const Node &f) {
    if (!f.bounded) return "";
    // Half of the bounds in seconds (time step 0.5 s), which convert exactly.
    const bool seconds = pick(2);
    auto bound = [&](size_t b) {
      if (b == kNone) return std::string("inf");
      return seconds ? num(static_cast<double>(b) * kTimeStep) + "s" : std::to_string(b);
    };
    return "[" + bound(f.lo) + (pick(2) ? ", " : ",") + bound(f.hi) + "]";
  }

  std::string text(const Node &f) {
    auto sp = [&](const char *a, const char *b) { return std::string(pick(2) ? a : b); };
    auto kid = [&](size_t k) { return "(" + text(*f.kids[k]) + ")"; };
    switch (f.kind) {
      case Node::Pred: {
        std::string lhs = num(f.ka) + " * a";
        if (f.kb != 0) lhs += " + " + num(f.kb) + "*b";
        if (f.quarter) lhs = "(" + lhs + ") / 4";
        if (f.abs_lhs) lhs = "abs(" + lhs + ")";
        static const char *const kRel[] = {"<", "<=", ">", ">=", "=="};
        return f.flipped ? num(f.c) + " " + kRel[f.rel] + " " + lhs : lhs + " " + kRel[f.rel] + " " + num(f.c);
      }
      case Node::Not: return sp("not ", "!") + kid(0);
      case Node::And: return kid(0) + sp(" and ", " && ") + kid(1);
      case Node::Or: return kid(0) + sp(" or ", " || ") + kid(1);
      case Node::Implies: return kid(0) + sp(" implies ", " -> ") + kid(1);
      case Node::Always: return sp("always", "G") + interval(f) + " " + kid(0);
      case Node::Eventually: return sp("eventually", "F") + interval(f) + " " + kid(0);
      case Node::Until: return kid(0) + sp(" until", " U") + interval(f) + " " + kid(1);
    }
    return "";
  }

  SignalRows trace(size_t rows) {
    SignalRows tr(rows, std::vector<double>(3));
    for (auto &row : tr)
      for (auto &v : row) v = quarter_in(-8, 8);  // coarse values: many ties
    return tr;
  }
};

std::vector<double> row_major(const SignalRows &tr) {
  std::vector<double> flat;
  for (const auto &row : tr) flat.insert(flat.end(), row.begin(), row.end());
  return flat;
}

const std::vector<std::string> kAbcSignals = {"a", "b", "c"};

TEST(StlBruteForce, RandomFormulasOnRandomTraces) {
  Gen gen(20261212);
  int cases = 0;
  clamped_windows = 0;
  for (int i = 0; i < 4000; ++i) {
    const auto f = gen.formula(1 + gen.pick(4));
    const std::string text = gen.text(*f);
    const SignalRows tr = gen.trace(1 + static_cast<size_t>(gen.pick(24)));
    const auto flat = row_major(tr);
    SCOPED_TRACE("formula: " + text + "  rows: " + std::to_string(tr.size()));

    const mfal::plugins::stl::Spec spec(text, kAbcSignals, kTimeStep);
    std::vector<double> preds(spec.decomposition().predicates.size());
    const double got = spec.robustness(flat.data(), tr.size(), preds.data());
    const std::vector<double> want_signal = reference_rho(*f, tr);
    const double want = want_signal[0];
    ASSERT_EQ(got, want);
    // The whole robustness signal, not only its value at time 0.
    mfal::plugins::stl::Evaluator eval(flat.data(), tr.size(), kAbcSignals.size());
    ASSERT_EQ(eval.signal(*spec.formula()), want_signal);
    ASSERT_EQ(mfal::plugins::stl::combine_tree(spec.decomposition().nodes, preds.data()), want);

    const mfal::plugins::stl::Spec again(spec.text(), kAbcSignals, kTimeStep);
    ASSERT_EQ(again.text(), spec.text());
    ASSERT_EQ(again.robustness(flat.data(), tr.size(), nullptr), want);
    ASSERT_TRUE(std::isfinite(want));
    ++cases;
  }
  EXPECT_EQ(cases, 4000);
  // The generator reaches windows past the end of the trace.
  EXPECT_GT(clamped_windows, 1000u);
}

// Long windows over longer traces: the deque's bookkeeping beyond toy sizes.
TEST(StlBruteForce, WindowsOnLongerTraces) {
  Gen gen(7);
  for (int i = 0; i < 300; ++i) {
    auto f = std::make_unique<Node>();
    f->kind = static_cast<Node::Kind>(Node::Always + gen.pick(3));
    f->bounded = true;
    f->lo = static_cast<size_t>(gen.pick(40));
    f->hi = gen.pick(6) == 0 ? kNone : f->lo + static_cast<size_t>(gen.pick(120));
    f->kids.push_back(gen.formula(0));
    if (f->kind == Node::Until) f->kids.push_back(gen.formula(0));
    const std::string text = gen.text(*f);
    const SignalRows tr = gen.trace(1 + static_cast<size_t>(gen.pick(400)));
    const auto flat = row_major(tr);
    SCOPED_TRACE("formula: " + text + "  rows: " + std::to_string(tr.size()));
    const mfal::plugins::stl::Spec spec(text, kAbcSignals, kTimeStep);
    ASSERT_EQ(spec.robustness(flat.data(), tr.size(), nullptr), reference_rho(*f, tr)[0]);
  }
}

}  // namespace
