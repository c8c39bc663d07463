// The specifications as the authors' code computes them (spec-*-code), on
// the real systems: how they combine their predicates, and where they
// differ from the paper's text (spec-*).
#include "campaign/system.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mfal::campaign {
namespace {

System system_for(const std::string &sim, const std::string &controller, const std::string &spec) {
  const nlohmann::json doc = {{"system", {{"levels", {sim}}, {"controller", controller}, {"specification", spec}}}};
  return System(parse_campaign(doc, spec + ".json"), test::registry());
}

std::vector<double> point(const System &s, const std::map<std::string, double> &values) {
  std::vector<double> x;
  for (size_t i = 0; i < s.space().dim(); ++i) {
    const auto it = values.find(s.space().names[i]);
    x.push_back(it != values.end() ? it->second : s.space().base[s.space().index[i]]);
  }
  return x;
}

TEST(CodeSpecs, CartpoleIsTheDisjunctionOfTheThreeAlways) {
  System text = system_for("cartpole", "policy-cartpole", "spec-cartpole");
  System code = system_for("cartpole", "policy-cartpole", "spec-cartpole-code");
  // The cart starts at x = 1.5, outside |x| <= 1: the text's conjunction
  // fails at once, the code's disjunction holds while momentum and angle stay bounded.
  const auto x = point(code, {{"x0", 1.5}});
  const EvalResult t = text.evaluate(x, 0, 0), c = code.evaluate(x, 0, 0);
  EXPECT_LT(t.robustness, 0.0);
  EXPECT_GT(c.robustness, 0.0);
  ASSERT_EQ(c.predicates.size(), 3u);
  EXPECT_EQ(c.robustness, *std::max_element(c.predicates.begin(), c.predicates.end()));
  EXPECT_EQ(t.robustness, *std::min_element(t.predicates.begin(), t.predicates.end()));
}

TEST(CodeSpecs, MountaincarStaysOrReachesTheGoal) {
  System code = system_for("mountaincar", "policy-mountaincar", "spec-mountaincar-code");
  const EvalResult r = code.evaluate(point(code, {}), 0, 0);
  ASSERT_EQ(r.predicates.size(), 3u);  // always in region, always |v|, eventually goal
  EXPECT_EQ(r.robustness, std::max(std::min(r.predicates[0], r.predicates[1]), r.predicates[2]));
  EXPECT_GT(r.robustness, 0.0);  // the shipped policy reaches the goal at the defaults
}

TEST(CodeSpecs, LunarlanderReadsTheLastStepOfTheEpisode) {
  System code = system_for("lunarlander", "policy-lunarlander", "spec-lunarlander-code");
  Trace trace;
  const EvalResult r = code.evaluate(point(code, {}), 0, 0, &trace);
  const auto &names = trace.signal_names;
  const auto &last = trace.signals.back();
  auto at = [&](const std::string &n) { return last[static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin())]; };
  const double expected = std::min({0.1 - std::abs(at("x")), M_PI / 4 - std::abs(at("angle")), 0.2 - std::abs(at("angular_velocity"))});
  EXPECT_NEAR(r.robustness, expected, 1e-12);
  EXPECT_GT(trace.signals.size(), 2u);  // a whole episode, not the code's first step
}

}  // namespace
}  // namespace mfal::campaign
