// The arch models against reference.py (another integrator, written apart
// from the plugin, run as a separate python3 process on the trace's
// inputs), and every ARCH requirement's robustness against its direct
// evaluation there, on the same recorded traces.
//
// Tolerances (max |plugin - reference| over every output sample):
//   chasing cars, top level, y1..y5: 1e-4 m (both locate every mode
//     switch; the reference's own error at its step is about 1e-5 m, a
//     switch taken at a step's end instead moves positions by metres, a
//     wrong guard or dynamics term by more).
//   maglev, top level: the loop is chaotic (reference.py, nn_outputs), so
//     the plant is integrated open loop under the trace's currents (Pos:
//     1e-8 m; RK4 at 1 ms against adaptive Dormand-Prince at 1e-11) and
//     the controller is applied to the trace's positions (current: 1e-9 A).
//   automatic transmission, top level: speed 2e-3 mph, RPM 0.5 rpm, gear exactly
//     (ode5 at 0.01 s against RK4 at 1/8 of it: 2e-4 mph and 0.05 rpm
//     apart on the published counterexample; both sample the shift
//     logic at the same 0.04 s ticks, so a gear or threshold term that
//     differs shows as a whole gear, and a shift one tick late moves the
//     speed by tenths of a mph).
//   robustness: 1e-9 (the same min/max of the same numbers).
#include "campaign/system.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

namespace mfal::campaign {
namespace {

using nlohmann::json;

json run_reference(const std::filesystem::path &trace_file) {
  const std::string cmd = std::string("\"") + MFAL_PYTHON + "\" \"" + MFAL_SOURCE_DIR + "/tests/arch/reference.py\" \"" +
                          trace_file.string() + "\" \"" + MFAL_SOURCE_DIR +
                          "/plugins/simulators/arch/narmamaglev.json\"";
  FILE *pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + cmd);
  std::string out;
  char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error("reference.py failed (" + std::to_string(status) + "): " + cmd);
  return json::parse(out);
}

struct Checked {
  double max_output_error = 0.0;
  Trace trace;
};

// Runs the top level at x, checks outputs and each requirement against the
// reference; returns the largest output error.
Checked check(const std::string &simulator, const json &inputs, const std::vector<double> &x,
              const std::vector<std::string> &specs, const std::map<std::string, double> &tolerance) {
  const json doc = {{"system", {{"levels", {simulator}}, {"specification", specs.front()}}},
                    {"space", {{"inputs", inputs}}}};
  System sys(parse_campaign(doc, "arch.json"), test::registry());
  Checked c;
  sys.evaluate(x, 0, 0, &c.trace);
  const auto dir = test::scratch_dir("arch-models");
  test::write_text(dir / "trace.json", to_json(c.trace).dump());
  const json ref = run_reference(dir / "trace.json");

  EXPECT_EQ(ref.at("outputs").size(), tolerance.size());
  for (const auto &[name, values] : ref.at("outputs").items()) {
    const auto col = std::find(c.trace.signal_names.begin(), c.trace.signal_names.end(), name);
    if (col == c.trace.signal_names.end() || tolerance.count(name) != 1 || values.size() != c.trace.signals.size()) {
      ADD_FAILURE() << name << ": not a signal of the trace, no tolerance, or another length";
      continue;
    }
    const size_t k = static_cast<size_t>(col - c.trace.signal_names.begin());
    double worst = 0.0;
    for (size_t t = 0; t < values.size(); ++t)
      worst = std::max(worst, std::abs(values[t].get<double>() - c.trace.signals[t][k]));
    EXPECT_LE(worst, tolerance.at(name)) << simulator << " " << name;
    c.max_output_error = std::max(c.max_output_error, worst);
  }

  std::vector<double> rows;
  for (const auto &r : c.trace.signals) rows.insert(rows.end(), r.begin(), r.end());
  for (const auto &id : specs) {
    auto spec = test::registry().create_specification(id, c.trace.signal_names, c.trace.time_step, json::object());
    const double rho = spec.robustness(rows.data(), c.trace.signals.size(), c.trace.signal_names.size()).robustness;
    EXPECT_NEAR(rho, ref.at("robustness").at(id).get<double>(), 1e-9) << id;
  }
  return c;
}

const std::vector<std::string> kCarsSpecs = {"spec-arch-cc1", "spec-arch-cc2", "spec-arch-cc3",
                                             "spec-arch-cc4", "spec-arch-cc5", "spec-arch-ccx"};
const std::vector<std::string> kMaglevSpecs = {"spec-arch-nn-003", "spec-arch-nn-004", "spec-arch-nnx"};
const std::map<std::string, double> kCarsTolerance = {{"y1", 1e-4}, {"y2", 1e-4}, {"y3", 1e-4}, {"y4", 1e-4}, {"y5", 1e-4}};
const std::map<std::string, double> kMaglevTolerance = {{"Pos", 1e-8}, {"current", 1e-9}};
const std::vector<std::string> kTransmissionSpecs = {"spec-arch-at1",  "spec-arch-at2",  "spec-arch-at51", "spec-arch-at52",
                                                     "spec-arch-at53", "spec-arch-at54", "spec-arch-at6a", "spec-arch-at6b",
                                                     "spec-arch-at6c", "spec-arch-at6abc"};
const std::map<std::string, double> kTransmissionTolerance = {{"speed", 2e-3}, {"RPM", 0.5}, {"gear", 0.0}};

TEST(ArchModels, ChasingCarsFullThrottle) {
  const json in = {{"throttle", {{"control_points", 1}}}, {"brake", {{"control_points", 1}}}};
  const Checked c = check("arch-cc-high", in, {1.0, 0.0}, kCarsSpecs, kCarsTolerance);
  // Car 1 runs away: y1 = -t^2 / 2 at full throttle and no brake.
  EXPECT_NEAR(c.trace.signals.back()[0], -5000.0, 1e-6);
}

TEST(ArchModels, ChasingCarsPiecewiseConstant) {
  const json pc = {{"control_points", 5}};
  check("arch-cc-high", {{"throttle", pc}, {"brake", pc}}, {0.2, 0.9, 0.0, 0.6, 0.3, 0.1, 0.0, 0.8, 0.2, 0.5},
        kCarsSpecs, kCarsTolerance);
}

TEST(ArchModels, ChasingCarsPiecewiseLinear) {
  const json pl = {{"shape", "piecewise-linear"}, {"control_points", 4}};
  check("arch-cc-high", {{"throttle", pl}, {"brake", pl}}, {0.0, 0.7, 0.1, 1.0, 0.9, 0.0, 0.4, 0.05}, kCarsSpecs,
        kCarsTolerance);
}

// The cheap chasing-cars level computes less (one RK4 step per output,
// switches bracketed to 1e-4 s) but reads the same inputs at the same
// times and gives the requirements the same samples: its trace has the
// top level's rows and inputs, and every CC requirement the top level's
// sign and, to 0.05, its robustness (0.026 at most measured; the level
// that took the followers' switches at 0.5 s step ends gave -31.0 for CC4
// on the first point, where the top level gives +1.96). Positions drift
// apart by up to 1.9 m over the 100 s (switch times 1e-4 s off, repeated);
// that level drifted by tens of metres.
TEST(ArchModels, ChasingCarsCheapLevelReadsTheSameSignal) {
  const json pc = {{"control_points", 5}};
  const std::vector<std::vector<double>> points = {{0.2, 0.9, 0.0, 0.6, 0.3, 0.1, 0.0, 0.8, 0.2, 0.5},
                                                   {0.05, 0.0, 0.95, 0.4, 0.6, 0.9, 0.2, 0.1, 0.0, 0.7}};
  for (const auto &spec : kCarsSpecs) {
    const json doc = {{"system", {{"levels", {"arch-cc-low", "arch-cc-high"}}, {"specification", spec}}},
                      {"space", {{"inputs", {{"throttle", pc}, {"brake", pc}}}}}};
    System sys(parse_campaign(doc, "arch.json"), test::registry());
    for (size_t p = 0; p < points.size(); ++p) {
      Trace low, high;
      const EvalResult rl = sys.evaluate(points[p], 0, 0, &low), rh = sys.evaluate(points[p], 1, 0, &high);
      ASSERT_TRUE(rl.ok() && rh.ok()) << spec;
      EXPECT_EQ(low.time_step, high.time_step);
      ASSERT_EQ(low.signals.size(), high.signals.size());
      EXPECT_EQ(low.inputs, high.inputs);
      double worst = 0.0;
      for (size_t t = 0; t < high.signals.size(); ++t)
        for (size_t k = 0; k < 5; ++k) worst = std::max(worst, std::abs(low.signals[t][k] - high.signals[t][k]));
      EXPECT_LE(worst, 2.5) << spec << " point " << p;
      EXPECT_EQ(rl.robustness < 0, rh.robustness < 0) << spec << " point " << p << ": " << rl.robustness << " against "
                                                      << rh.robustness;
      EXPECT_NEAR(rl.robustness, rh.robustness, 0.05) << spec << " point " << p;
    }
  }
}

TEST(ArchModels, ChasingCarsRejectsABadSwitchTolerance) {
  for (const double tolerance : {0.0, -1e-6, 0.5}) {
    const json doc = {
        {"system",
         {{"levels", {{{"simulator", "arch-cc-low"}, {"config", {{"switch_tolerance", tolerance}}}}}},
          {"specification", "spec-arch-cc1"}}},
        {"space", {{"inputs", {{"throttle", {{"control_points", 1}}}, {"brake", {{"control_points", 1}}}}}}}};
    try {
      System sys(parse_campaign(doc, "cc.json"), test::registry());
      ADD_FAILURE() << tolerance << " accepted";
    } catch (const std::exception &e) {
      EXPECT_NE(std::string(e.what()).find("switch_tolerance"), std::string::npos) << e.what();
    }
  }
}

TEST(ArchModels, MaglevThreeSteps) {
  const Checked c = check("arch-nn-high", {{"Ref", {{"control_points", 3}}}}, {2.0, 1.2, 2.8}, kMaglevSpecs, kMaglevTolerance);
  // The controller brings the magnet to each reference: within 2 % at the
  // end of each 13.3 s segment.
  for (auto [row, ref] : std::vector<std::pair<size_t, double>>{{1300, 2.0}, {2650, 1.2}, {4000, 2.8}})
    EXPECT_NEAR(c.trace.signals[row][0], ref, 0.02 * ref) << row;
}

TEST(ArchModels, MaglevPiecewiseLinear) {
  check("arch-nn-high", {{"Ref", {{"shape", "piecewise-linear"}, {"control_points", 5}}}}, {1.0, 3.0, 1.5, 2.5, 2.0},
        kMaglevSpecs, kMaglevTolerance);
}

// The instance-1 campaigns' input: Ref piecewise linear through 41 values
// a second apart. Ramps of 2 /s (here 1 to 3 and back) leave the magnet
// lagging by more than either band for seconds: a violation far outside
// the few thousandths the loop's chaos moves the robustness by near the
// threshold, on the cheap level too (the reference checks the top level's
// outputs and robustness; the margin is the model's, about -0.17 / -0.15).
TEST(ArchModels, MaglevSteepRampsViolateBothBandsOnBothLevels) {
  const json ramps = {{"Ref", {{"shape", "piecewise-linear"}, {"control_points", 41}}}};
  std::vector<double> zigzag;
  for (int k = 0; k <= 40; ++k) zigzag.push_back(k % 2 == 0 ? 1.0 : 3.0);
  check("arch-nn-high", ramps, zigzag, kMaglevSpecs, kMaglevTolerance);
  for (const std::string level : {"arch-nn-low", "arch-nn-high"})
    for (const std::string spec : {"spec-arch-nn-003", "spec-arch-nn-004"}) {
      const json doc = {{"system", {{"levels", {level}}, {"specification", spec}}}, {"space", {{"inputs", ramps}}}};
      System sys(parse_campaign(doc, "arch.json"), test::registry());
      EXPECT_LT(sys.evaluate(zigzag, 0, 0).robustness, -0.1) << level << " " << spec;
    }
}

TEST(ArchModels, MaglevNnxRange) {
  check("arch-nn-high", {{"Ref", {{"control_points", 2}, {"lower", 1.95}, {"upper", 2.05}}}}, {2.05, 1.95}, kMaglevSpecs,
        kMaglevTolerance);
}

// FalStar's published counterexample for always[0,30] speed < 120 (its
// README): throttle 75 to 10 s, 100 to 25 s, then 37.5 with brake 243.75;
// it reports robustness -6.8497 from the competition's Simulink model.
TEST(ArchModels, TransmissionPublishedCounterexample) {
  const json pc = {{"control_points", 6}};
  const Checked c = check("arch-at-high", {{"throttle", pc}, {"brake", pc}},
                          {75, 75, 100, 100, 100, 37.5, 0, 0, 0, 0, 0, 243.75}, kTransmissionSpecs, kTransmissionTolerance);
  double top = 0.0;
  std::vector<double> gears;
  for (const auto &row : c.trace.signals) {
    top = std::max(top, row[0]);
    if (gears.empty() || gears.back() != row[2]) gears.push_back(row[2]);
  }
  EXPECT_NEAR(120.0 - top, -6.8497, 0.005);
  EXPECT_EQ(gears, (std::vector<double>{1, 2, 3, 4}));
}

TEST(ArchModels, TransmissionBrakingDownshifts) {
  // Full throttle, full brake, then both (the kick-down threshold at full
  // throttle is 80 mph in fourth): up through the gears, down to third and
  // up again, the car rolling throughout.
  const json pc = {{"control_points", 6}};
  const Checked c = check("arch-at-high", {{"throttle", pc}, {"brake", pc}}, {100, 100, 0, 100, 100, 30, 0, 0, 325, 325, 0, 0},
                          kTransmissionSpecs, kTransmissionTolerance);
  std::vector<double> gears;
  double slowest = 1e9;
  for (size_t k = 0; k < c.trace.signals.size(); ++k) {
    const auto &row = c.trace.signals[k];
    if (gears.empty() || gears.back() != row[2]) gears.push_back(row[2]);
    if (k >= 100) slowest = std::min(slowest, row[0]);
  }
  EXPECT_EQ(gears, (std::vector<double>{1, 2, 3, 4, 3, 4}));
  EXPECT_GT(slowest, 10.0);
}

TEST(ArchModels, TransmissionSteadyThrottle) {
  // Throttle 40 throughout: the engine stays below 3000 rpm and the car
  // passes 65 mph before 20 s, so AT6c and AT6abc fail (robustness about
  // -8 mph) while AT6a and AT6b hold by about 1 mph.
  const Checked c = check("arch-at-high", {{"throttle", {{"control_points", 1}}}, {"brake", {{"control_points", 1}}}},
                          {40, 0}, kTransmissionSpecs, kTransmissionTolerance);
  double rpm = 0.0;
  for (const auto &row : c.trace.signals) rpm = std::max(rpm, row[1]);
  EXPECT_LT(rpm, 3000.0);
  EXPECT_GT(c.trace.signals[2000][0], 65.0);
}

TEST(ArchModels, TransmissionPiecewiseLinear) {
  const json pl = {{"shape", "piecewise-linear"}, {"control_points", 5}};
  check("arch-at-high", {{"throttle", pl}, {"brake", pl}}, {10, 90, 40, 100, 30, 0, 50, 0, 200, 0}, kTransmissionSpecs,
        kTransmissionTolerance);
}

}  // namespace
}  // namespace mfal::campaign
