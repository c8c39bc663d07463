// The input-signal generator (control points -> u(t)) on hand-made cases,
// and its parametrisation rules (counts, segments, dwell, bounds) through a
// campaign on the real arch plugin.
#include "campaign/input_signal.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

InputSpec spec(SignalShape shape, std::optional<size_t> points, std::optional<double> segment = std::nullopt,
               std::optional<double> dwell = std::nullopt) {
  InputSpec s;
  s.name = "u";
  s.shape = shape;
  s.control_points = points;
  s.segment = segment;
  s.min_dwell = dwell;
  return s;
}

TEST(InputSignal, PiecewiseConstantHoldsEachPointOverItsSegment) {
  const InputSignal u(spec(SignalShape::piecewise_constant, 4), 0.0, 1.0, 20.0);  // segments of 5 s
  const double c[] = {0.1, 0.7, 0.3, 0.9};
  const auto s = u.switching_times(c);
  EXPECT_DOUBLE_EQ(u.spacing(), 5.0);
  EXPECT_EQ(u.value(c, s, 0.0), 0.1);
  EXPECT_EQ(u.value(c, s, 4.9), 0.1);
  EXPECT_EQ(u.value(c, s, 5.0), 0.7);
  EXPECT_EQ(u.value(c, s, 50 * 0.1), 0.7);  // 5.000000000000001 or 4.999...: a multiple of the spacing up to rounding
  EXPECT_EQ(u.value(c, s, 14.999), 0.3);
  EXPECT_EQ(u.value(c, s, 15.0), 0.9);
  EXPECT_EQ(u.value(c, s, 20.0), 0.9);   // the horizon itself
  EXPECT_EQ(u.value(c, s, 35.0), 0.9);   // past it: the last value holds
  EXPECT_EQ(u.value(c, s, -1.0), 0.1);
  EXPECT_EQ(u.parameter_names(), (std::vector<std::string>{"u[0]", "u[1]", "u[2]", "u[3]"}));
}

TEST(InputSignal, PiecewiseLinearInterpolatesBetweenPointsAtBothEnds) {
  const InputSignal u(spec(SignalShape::piecewise_linear, 3), 0.0, 10.0, 40.0);  // points at 0, 20, 40
  const double c[] = {2.0, 6.0, 1.0};
  const auto s = u.switching_times(c);
  EXPECT_DOUBLE_EQ(u.spacing(), 20.0);
  EXPECT_DOUBLE_EQ(u.value(c, s, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(u.value(c, s, 5.0), 3.0);
  EXPECT_DOUBLE_EQ(u.value(c, s, 20.0), 6.0);
  EXPECT_DOUBLE_EQ(u.value(c, s, 30.0), 3.5);
  EXPECT_DOUBLE_EQ(u.value(c, s, 40.0), 1.0);
  EXPECT_DOUBLE_EQ(u.value(c, s, 45.0), 1.0);
}

TEST(InputSignal, SegmentLengthGivesThePointCount) {
  // 100 s in segments of 5 s: 20 constant pieces; linear: 21 points, the last at 100 s.
  EXPECT_EQ(InputSignal(spec(SignalShape::piecewise_constant, std::nullopt, 5.0), 0, 1, 100.0).points(), 20u);
  EXPECT_EQ(InputSignal(spec(SignalShape::piecewise_linear, std::nullopt, 5.0), 0, 1, 100.0).points(), 21u);
  // 40 s in segments of 3 s: 14 pieces, the last one short (39 .. 40 s).
  const InputSignal u(spec(SignalShape::piecewise_constant, std::nullopt, 3.0), 0, 1, 40.0);
  EXPECT_EQ(u.points(), 14u);
  std::vector<double> c(14);
  for (size_t j = 0; j < c.size(); ++j) c[j] = static_cast<double>(j);
  const auto s = u.switching_times(c.data());
  EXPECT_EQ(u.value(c.data(), s, 38.9), 12.0);
  EXPECT_EQ(u.value(c.data(), s, 39.0), 13.0);
}

TEST(InputSignal, DwellIsCheckedAgainstTheSegments) {
  // NN, instance 1: steps at least 3 s apart over 40 s: 13 points (3.08 s) pass, 14 (2.86 s) do not.
  EXPECT_NO_THROW(InputSignal(spec(SignalShape::piecewise_constant, 13, std::nullopt, 3.0), 1, 3, 40.0));
  try {
    InputSignal(spec(SignalShape::piecewise_constant, 14, std::nullopt, 3.0), 1, 3, 40.0);
    FAIL() << "a segment shorter than the dwell was accepted";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("shorter than min_dwell 3 s"), std::string::npos) << e.what();
  }
  // A segment of exactly the dwell is allowed (CC, instance 2: changes 5 s apart).
  EXPECT_NO_THROW(InputSignal(spec(SignalShape::piecewise_constant, 20, std::nullopt, 5.0), 0, 1, 100.0));
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_linear, 5, std::nullopt, 1.0), 0, 1, 10.0), InputError);
}

TEST(InputSignal, ImpossibleParametrisationsAreRejected) {
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_constant, 0), 0, 1, 10.0), InputError);
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_linear, 1), 0, 1, 10.0), InputError);
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_constant, 2, 5.0), 0, 1, 10.0), InputError);  // both
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_constant, 2), 1, 1, 10.0), InputError);
  EXPECT_THROW(InputSignal(spec(SignalShape::piecewise_constant, 2), 0, 1, 0.0), InputError);
}

nlohmann::json cc_campaign(const nlohmann::json &inputs) {
  return {{"system", {{"levels", {"arch-cc-low", "arch-cc-high"}}, {"specification", "spec-arch-cc1"}}},
          {"space", {{"inputs", inputs}}}};
}

std::string input_error(const nlohmann::json &doc) {
  try {
    System(parse_campaign(doc, "cc.json"), test::registry());
  } catch (const InputError &e) {
    return e.what();
  }
  return "";
}

TEST(InputSignalCampaign, ControlPointsBecomeTheBoxAfterTheParameters) {
  const nlohmann::json pc = {{"shape", "piecewise-constant"}, {"control_points", 5}};
  System s(parse_campaign(cc_campaign({{"throttle", pc}, {"brake", {{"control_points", 2}, {"upper", 0.5}}}}), "cc.json"),
           test::registry());
  const Space &sp = s.space();
  ASSERT_EQ(sp.dim(), 7u);
  // The simulator's declared order (throttle, brake), whatever the campaign's.
  EXPECT_EQ(sp.names.front(), "throttle[0]");
  EXPECT_EQ(sp.names[5], "brake[0]");
  EXPECT_EQ(sp.upper[5], 0.5);
  EXPECT_EQ(sp.upper[0], 1.0);
  // u(t) from x: throttle's 20 s segments over the 100 s episode.
  const std::vector<double> x{0.1, 0.2, 0.3, 0.4, 0.5, 0.05, 0.45};
  double u[2];
  sp.input_values(x, sp.switching_times(x), 39.9, u);
  EXPECT_EQ(u[0], 0.2);
  EXPECT_EQ(u[1], 0.05);
  sp.input_values(x, sp.switching_times(x), 60.0, u);
  EXPECT_EQ(u[0], 0.4);
  EXPECT_EQ(u[1], 0.45);
  // The trace records the inputs the simulator received, one row per signal row.
  Trace trace;
  s.evaluate(x, 1, 0, &trace);
  ASSERT_EQ(trace.inputs.size(), trace.signals.size());
  EXPECT_EQ(trace.input_names, (std::vector<std::string>{"throttle", "brake"}));
  EXPECT_EQ(trace.inputs[399][0], 0.2);
  EXPECT_EQ(trace.inputs[400][0], 0.3);
  // ... and the plugin publishes them among its signals.
  EXPECT_EQ(trace.signal_names[5], "throttle");
  EXPECT_EQ(trace.signals[400][5], 0.3);
  EXPECT_EQ(trace.signals[400][6], 0.05);
}

TEST(InputSignalCampaign, MistakesNameTheCampaignPointer) {
  const nlohmann::json pc = {{"control_points", 5}};
  EXPECT_NE(input_error(cc_campaign({{"throttle", pc}})).find("/space/inputs: simulator 'arch-cc-high' takes input signal 'brake'"),
            std::string::npos);
  EXPECT_NE(input_error(cc_campaign({{"throttle", pc}, {"brake", pc}, {"steer", pc}})).find("/space/inputs/steer: unknown input signal 'steer'"),
            std::string::npos);
  EXPECT_NE(input_error(cc_campaign({{"throttle", pc}, {"brake", {{"upper", 2.0}}}})).find("/space/inputs/brake: [0.000000, 2.000000] leaves"),
            std::string::npos);
  EXPECT_NE(input_error(cc_campaign({{"throttle", {{"control_points", 21}, {"min_dwell", 5}}}, {"brake", pc}}))
                .find("/space/inputs/throttle: input 'throttle': segments of 4.761905 s are shorter than min_dwell 5 s"),
            std::string::npos);
  // The schema catches an unknown shape before anything is built.
  EXPECT_NE(input_error(cc_campaign({{"throttle", {{"shape", "spline"}}}, {"brake", pc}})).find("/space/inputs/throttle/shape"),
            std::string::npos);
}

}  // namespace
}  // namespace mfal::campaign
