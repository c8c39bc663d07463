// Failure search's refuted points (refuted.hpp, config `skip_refuted`): on
// a hand-made model whose top level is an even bet everywhere, a candidate
// within the distinct tolerance of a top-level observation that did not
// fail — 0 or -0.0 included — is worth nothing on every level; everywhere
// else, and with the rule off, the value is the one before, bit for bit.
#include "fixture.hpp"
#include "hand_made_model.hpp"

#include <gtest/gtest.h>

using namespace mfal::acquisition::test;
using mfal::plugin::AcquisitionInstance;

namespace {

double refuted_rule_value(HandMadeModel &model, double x, uint32_t level, bool skip) {
  AcquisitionInstance acq = bundled().create_acquisition("failure-search", {{"skip_refuted", skip}});
  acq.prepare(*model.api(), 1);
  return acq.evaluate(&x, 1, level, nullptr);
}

// Two levels, costs 1 and 5; the top level N(0, 1) everywhere (P = 1/2), the
// lower one correlated 0.9 with it.
HandMadeModel even_bet() {
  HandMadeModel m;
  m.belief = {[](double) { return Belief{0.0, 1.0}; }, [](double) { return Belief{0.0, 1.0}; }};
  m.cov_with_top = {[](double) { return 0.9; }, [](double) { return 1.0; }};
  m.costs = {1.0, 5.0};
  m.noise = {0.0, 0.0};
  return m;
}

}  // namespace

TEST(FailureSearchRefuted, SafeTopLevelObservationsAreWorthNothingWithinTheTolerance) {
  HandMadeModel m = even_bet();
  // A top-level 0 (the edge of a failure set), a -0.0 (no failure either), a
  // failing top-level point and a safe lower-level one (no top-level answer).
  m.observations = {{0.5, 1, 0.0}, {0.2, 1, -0.0}, {0.8, 1, -0.3}, {0.35, 0, 0.4}};
  for (uint32_t level : {0u, 1u}) {
    for (double x : {0.5, 0.505, 0.4901, 0.2, 0.209}) {  // tolerance 0.01 of the box's width 1
      EXPECT_GT(refuted_rule_value(m, x, level, false), 0.0) << x << " level " << level;
      EXPECT_EQ(refuted_rule_value(m, x, level, true), 0.0) << x << " level " << level;
    }
    for (double x : {0.512, 0.488, 0.8, 0.35, 0.65})  // outside it, a failure, a lower-level point: unchanged
      EXPECT_EQ(refuted_rule_value(m, x, level, true), refuted_rule_value(m, x, level, false))
          << x << " level " << level;
  }
  // Without any safe top-level observation the rule changes nothing.
  m.observations = {{0.8, 1, -0.3}, {0.5, 0, 0.0}};
  for (uint32_t level : {0u, 1u})
    EXPECT_EQ(refuted_rule_value(m, 0.5, level, true), refuted_rule_value(m, 0.5, level, false));
}

// One level (BO): the top level's own safe observations are refuted too.
TEST(FailureSearchRefuted, OneLevel) {
  HandMadeModel m;
  m.belief = {[](double) { return Belief{0.0, 1.0}; }};
  m.cov_with_top = {[](double) { return 1.0; }};
  m.costs = {5.0};
  m.noise = {0.0};
  m.observations = {{0.3, 0, 0.05}};
  EXPECT_EQ(refuted_rule_value(m, 0.305, 0, true), 0.0);
  EXPECT_NEAR(refuted_rule_value(m, 0.305, 0, false), 0.5 / 5.0, 1e-15);
  EXPECT_NEAR(refuted_rule_value(m, 0.7, 0, true), 0.5 / 5.0, 1e-15);
}
