// Piecewise-constant inputs whose switching times are searched: the
// mapping from the box to the times (order, dwell, bounds at every corner,
// its law against sorted uniform draws), the values held between switches,
// and the box and the received trace through a campaign on the real arch
// plugin.
#include "campaign/input_signal.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace mfal::campaign {
namespace {

InputSignal searched(size_t values, double dwell, double horizon, double lower = 0.0, double upper = 1.0) {
  InputSpec s;
  s.name = "u";
  s.control_points = values;
  if (dwell > 0) s.min_dwell = dwell;
  s.switch_times = SwitchTimes::searched;
  return InputSignal(s, lower, upper, horizon);
}

// The input's parameters: values 10, 11, ... then the switch parameters w.
std::vector<double> with_switches(const InputSignal &u, const std::vector<double> &w) {
  std::vector<double> p;
  for (size_t j = 0; j < u.points(); ++j) p.push_back(10.0 + static_cast<double>(j));
  p.insert(p.end(), w.begin(), w.end());
  return p;
}

TEST(InputSwitchTimes, TheBoxIsTheValuesThenOneUnitParameterPerSwitch) {
  const InputSignal u = searched(4, 5.0, 30.0, 0.0, 100.0);
  EXPECT_EQ(u.parameters(), 7u);
  EXPECT_EQ(u.parameter_names(), (std::vector<std::string>{"u[0]", "u[1]", "u[2]", "u[3]", "u.switch[1]", "u.switch[2]",
                                                           "u.switch[3]"}));
  EXPECT_EQ(u.parameter_lower(2), 0.0);
  EXPECT_EQ(u.parameter_upper(2), 100.0);
  EXPECT_EQ(u.parameter_lower(5), 0.0);
  EXPECT_EQ(u.parameter_upper(5), 1.0);
}

TEST(InputSwitchTimes, EveryCornerOfTheBoxIsOrderedAndKeepsTheDwell) {
  // AT (5 switches, 5 s over 30 s), CC (4 over 100 s), a tight fit (6
  // switches of 5 s in 26 s: 1 s free), and no dwell at all.
  struct Case {
    size_t values;
    double dwell, horizon;
  };
  for (const Case c : {Case{6, 5.0, 30.0}, Case{5, 5.0, 100.0}, Case{7, 5.0, 26.0}, Case{4, 0.0, 10.0}}) {
    const InputSignal u = searched(c.values, c.dwell, c.horizon);
    const size_t m = c.values - 1;
    for (unsigned corner = 0; corner < (1u << m); ++corner) {
      std::vector<double> w(m);
      for (size_t k = 0; k < m; ++k) w[k] = (corner >> k) & 1u ? 1.0 : 0.0;
      const auto p = with_switches(u, w);
      const auto t = u.switching_times(p.data());
      ASSERT_EQ(t.size(), m);
      EXPECT_GE(t.front(), 0.0);
      EXPECT_LE(t.back(), c.horizon + 1e-12);
      for (size_t k = 1; k < m; ++k) EXPECT_GE(t[k] - t[k - 1], c.dwell - 1e-12) << "corner " << corner << ", switch " << k;
    }
  }
}

TEST(InputSwitchTimes, TheBoxsExtremesPackTheSwitchesAtEitherEnd) {
  const InputSignal u = searched(4, 5.0, 30.0);  // 3 switches, 20 s free
  const auto early = with_switches(u, {0.0, 0.0, 0.0}), late = with_switches(u, {1.0, 1.0, 1.0});
  EXPECT_EQ(u.switching_times(early.data()), (std::vector<double>{0.0, 5.0, 10.0}));
  EXPECT_EQ(u.switching_times(late.data()), (std::vector<double>{20.0, 25.0, 30.0}));
  // w_1 = 1 sends every later switch to the end too; w_1 = 0 leaves the
  // rest to w_2, w_3: switch 2 = the least of two uniform points' time.
  const auto first_late = with_switches(u, {1.0, 0.0, 0.0});
  EXPECT_EQ(u.switching_times(first_late.data()), (std::vector<double>{20.0, 25.0, 30.0}));
  const auto half = with_switches(u, {0.0, 0.75, 0.0});  // 1 - (1 - 0.75)^(1/2) = 0.5 of the 20 s
  const auto t = u.switching_times(half.data());
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_DOUBLE_EQ(t[1], 5.0 + 10.0);
  EXPECT_DOUBLE_EQ(t[2], 10.0 + 10.0);
  // A switch depends on the parameters before it only.
  auto moved = half;
  moved[u.points() + 2] = 0.9;
  EXPECT_EQ(u.switching_times(moved.data())[1], t[1]);
}

TEST(InputSwitchTimes, ValuesHoldBetweenTheSwitches) {
  const InputSignal u = searched(4, 5.0, 30.0);
  const auto p = with_switches(u, {0.2, 0.5, 0.3});
  const auto t = u.switching_times(p.data());
  ASSERT_LT(0.0, t[0]);
  for (size_t j = 0; j < 4; ++j) {
    const double from = j == 0 ? 0.0 : t[j - 1], to = j == 3 ? 40.0 : t[j];
    for (const double f : {0.0, 0.25, 0.5, 0.999})
      EXPECT_EQ(u.value(p.data(), t, from + f * (to - from)), 10.0 + static_cast<double>(j)) << "piece " << j << " at " << f;
  }
  EXPECT_EQ(u.value(p.data(), t, t[1]), 12.0);          // a switch's own time takes the new value
  EXPECT_EQ(u.value(p.data(), t, t[1] - 1e-6), 11.0);
  EXPECT_EQ(u.value(p.data(), t, -3.0), 10.0);
  EXPECT_EQ(u.value(p.data(), t, 100.0), 13.0);          // past the horizon the last value holds
}

TEST(InputSwitchTimes, UniformParametersGiveUniformlyDrawnSchedules) {
  // Against the schedule's direct construction: the slack positions of m
  // sorted uniform points. Means and the 0.9 quantile of every switch,
  // 20,000 draws each (standard errors about 0.002 of the free time).
  const size_t m = 4;
  const double dwell = 5.0, horizon = 30.0, free = horizon - static_cast<double>(m - 1) * dwell;
  const InputSignal u = searched(m + 1, dwell, horizon);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int draws = 20000;
  std::vector<std::vector<double>> mapped(m), sorted(m);
  for (int i = 0; i < draws; ++i) {
    std::vector<double> w(m), direct(m);
    for (auto &v : w) v = unit(rng);
    for (auto &v : direct) v = unit(rng);
    std::sort(direct.begin(), direct.end());
    const auto p = with_switches(u, w);
    const auto t = u.switching_times(p.data());
    for (size_t k = 0; k < m; ++k) {
      mapped[k].push_back((t[k] - static_cast<double>(k) * dwell) / free);
      sorted[k].push_back(direct[k]);
    }
  }
  for (size_t k = 0; k < m; ++k) {
    double a = 0, b = 0;
    for (int i = 0; i < draws; ++i) a += mapped[k][i], b += sorted[k][i];
    EXPECT_NEAR(a / draws, b / draws, 0.01) << "switch " << k + 1;
    EXPECT_NEAR(a / draws, static_cast<double>(k + 1) / static_cast<double>(m + 1), 0.01) << "switch " << k + 1;
    std::sort(mapped[k].begin(), mapped[k].end());
    std::sort(sorted[k].begin(), sorted[k].end());
    EXPECT_NEAR(mapped[k][draws * 9 / 10], sorted[k][draws * 9 / 10], 0.015) << "switch " << k + 1;
  }
}

TEST(InputSwitchTimes, ImpossibleSchedulesAreRejected) {
  InputSpec s;
  s.name = "u";
  s.control_points = 8;  // 7 switches 5 s apart need 30 s of the 30: none left to search
  s.min_dwell = 5.0;
  s.switch_times = SwitchTimes::searched;
  try {
    InputSignal(s, 0, 1, 30.0);
    FAIL() << "a schedule with no free time was accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("7 switches at least min_dwell 5 s apart do not fit in the horizon 30 s"),
              std::string::npos)
        << e.what();
  }
  s.control_points = 7;
  EXPECT_NO_THROW(InputSignal(s, 0, 1, 30.0));
  s.shape = SignalShape::piecewise_linear;
  s.min_dwell.reset();
  EXPECT_THROW(InputSignal(s, 0, 1, 30.0), InputError);
  s.shape = SignalShape::piecewise_constant;
  s.control_points.reset();
  s.segment = 5.0;
  EXPECT_THROW(InputSignal(s, 0, 1, 30.0), InputError);
}

nlohmann::json cc_searched_campaign(const nlohmann::json &throttle) {
  return {{"system", {{"levels", {"arch-cc-low", "arch-cc-high"}}, {"specification", "spec-arch-cc1"}}},
          {"space", {{"inputs", {{"throttle", throttle}, {"brake", {{"control_points", 1}}}}}}}};
}

TEST(InputSwitchTimesCampaign, TheSimulatorReceivesTheScheduleAtItsSteps) {
  const nlohmann::json throttle = {{"control_points", 5}, {"min_dwell", 5}, {"switch_times", "searched"}};
  System s(parse_campaign(cc_searched_campaign(throttle), "cc.json"), test::registry());
  const Space &sp = s.space();
  ASSERT_EQ(sp.dim(), 10u);  // 5 values, 4 switches, brake's one value
  EXPECT_EQ(sp.names[5], "throttle.switch[1]");
  EXPECT_EQ(sp.lower[5], 0.0);
  EXPECT_EQ(sp.upper[8], 1.0);
  EXPECT_EQ(sp.names[9], "brake[0]");
  // Corners and an inner point, on both levels (0.5 s and 0.1 s steps):
  // the recorded throttle changes only at the schedule's switches, each
  // at the first step at or after its time, consecutive changes at least
  // the dwell apart.
  for (const std::vector<double> &w : std::vector<std::vector<double>>{
           {0, 0, 0, 0}, {1, 1, 1, 1}, {0, 1, 0, 1}, {0.31, 0.07, 0.66, 0.5}}) {
    std::vector<double> x{0.1, 0.3, 0.5, 0.7, 0.9};
    x.insert(x.end(), w.begin(), w.end());
    x.push_back(0.0);
    const auto t = sp.inputs[0].switching_times(x.data());
    for (uint32_t level = 0; level < 2; ++level) {
      Trace trace;
      s.evaluate(x, level, 0, &trace);
      std::vector<double> changes;
      for (size_t r = 1; r < trace.inputs.size(); ++r)
        if (trace.inputs[r][0] != trace.inputs[r - 1][0]) changes.push_back(static_cast<double>(r) * trace.time_step);
      std::vector<double> expected;
      for (const double tk : t) {
        const double first_step = std::ceil(tk / trace.time_step - 1e-9) * trace.time_step;
        if (tk > 1e-9 && first_step <= 100.0 + 1e-9) expected.push_back(first_step);
      }
      ASSERT_EQ(changes.size(), expected.size()) << "level " << level;
      for (size_t k = 0; k < changes.size(); ++k) EXPECT_NEAR(changes[k], expected[k], 1e-9);
      for (size_t k = 1; k < changes.size(); ++k) EXPECT_GE(changes[k] - changes[k - 1], 5.0 - 1e-9);
    }
  }
}

TEST(InputSwitchTimesCampaign, AGridCampaignRecordsNoSwitchTimesKey) {
  // Campaigns written before the key keep their record (and so their hash).
  const Campaign grid = parse_campaign(cc_searched_campaign({{"control_points", 5}}), "cc.json");
  EXPECT_FALSE(to_json(grid).dump().find("switch_times") != std::string::npos);
  const Campaign searched_times =
      parse_campaign(cc_searched_campaign({{"control_points", 5}, {"switch_times", "searched"}}), "cc.json");
  EXPECT_NE(to_json(searched_times).dump().find("\"switch_times\":\"searched\""), std::string::npos);
}

}  // namespace
}  // namespace mfal::campaign
