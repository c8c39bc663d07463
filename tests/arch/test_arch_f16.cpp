// The F16 model (arch-f16-high, arch-f16-low) against reference
// trajectories of AeroBenchVVPython, the benchmark's model in Python, run
// outside this tree (tests/arch/data/f16_reference.json says how), from
// four initial attitudes spanning the searched box; and spec-arch-f16's
// robustness against the reference's least altitude.
//
// Tolerances (max |plugin - reference| over the samples every 0.1 s):
//   top level (RK4 at 1/300 s against DOP853 at 1e-11): altitude 2e-3 ft,
//     north/east 0.02 ft, airspeed 2e-4 ft/s, attitude and alpha/beta
//     5e-5 rad, body rates 1e-3 rad/s (measured: 4e-4 ft, 4e-3 ft,
//     2.5e-5 ft/s, 8.5e-6 rad, 1.8e-4 rad/s); the GCAS mode exactly, so a
//     switch one 1/30 s sample off fails (it moves the altitude by feet).
//   cheap level (one RK4 step per 1/30 s sample): altitude 0.05 ft,
//     the mode exactly (measured 8e-3 ft).
//   robustness: the reference's least altitude over all 1/30 s samples
//     within the altitude tolerance; the fourth case is the corner of the
//     box, where the reference dips 0.06 ft below the ground.
#include "campaign/system.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace mfal::campaign {
namespace {

using nlohmann::json;

const json &reference() {
  static const json doc = json::parse(test::read_text(std::string(MFAL_SOURCE_DIR) + "/tests/arch/data/f16_reference.json"));
  return doc;
}

Trace run(const std::string &simulator, const json &c) {
  const json doc = {{"system", {{"levels", {simulator}}, {"specification", "spec-arch-f16"}}}};
  System sys(parse_campaign(doc, "f16.json"), test::registry());
  Trace trace;
  sys.evaluate({c.at("roll").get<double>(), c.at("pitch").get<double>(), c.at("yaw").get<double>()}, 0, 0, &trace);
  return trace;
}

double robustness(const Trace &trace) {
  std::vector<double> rows;
  for (const auto &r : trace.signals) rows.insert(rows.end(), r.begin(), r.end());
  auto spec = test::registry().create_specification("spec-arch-f16", trace.signal_names, trace.time_step, json::object());
  return spec.robustness(rows.data(), trace.signals.size(), trace.signal_names.size()).robustness;
}

// Checks every reference signal that has a tolerance; the altitude's worst
// error goes to *worst_altitude.
void compare(const std::string &simulator, const std::map<std::string, double> &tolerance, double *worst_altitude) {
  const json &ref = reference();
  const auto names = ref.at("signals").get<std::vector<std::string>>();
  const size_t stride = static_cast<size_t>(std::llround(ref.at("time_step").get<double>() * 30.0));
  for (const auto &c : ref.at("cases")) {
    const Trace trace = run(simulator, c);
    ASSERT_EQ(trace.signals.size(), 451u) << simulator;
    ASSERT_NEAR(trace.time_step, 1.0 / 30.0, 1e-15);
    const auto &rows = c.at("rows");
    ASSERT_EQ(rows.size(), 151u);
    for (size_t j = 0; j < names.size(); ++j) {
      if (!tolerance.count(names[j])) continue;
      const auto col = std::find(trace.signal_names.begin(), trace.signal_names.end(), names[j]);
      ASSERT_NE(col, trace.signal_names.end()) << names[j];
      const size_t k = static_cast<size_t>(col - trace.signal_names.begin());
      double worst = 0.0;
      for (size_t t = 0; t < rows.size(); ++t)
        worst = std::max(worst, std::abs(trace.signals[t * stride][k] - rows[t][j].get<double>()));
      EXPECT_LE(worst, tolerance.at(names[j])) << simulator << " " << names[j] << " roll " << c.at("roll");
      if (names[j] == "altitude") *worst_altitude = std::max(*worst_altitude, worst);
    }
    const double min_altitude = c.at("min_altitude").get<double>();
    EXPECT_NEAR(robustness(trace), min_altitude, tolerance.at("altitude")) << simulator;
    // Every case dives below 1000 ft and is pulled out by the GCAS.
    EXPECT_LT(min_altitude, 1000.0);
  }
}

TEST(ArchF16, TopLevelMatchesReference) {
  double worst = 0.0;
  compare("arch-f16-high", {{"altitude", 2e-3},  {"north", 0.02},     {"east", 0.02},
                                                 {"airspeed", 2e-4},  {"alpha", 5e-5},     {"beta", 5e-5},
                                                 {"roll", 5e-5},      {"pitch", 5e-5},     {"yaw", 5e-5},
                                                 {"roll_rate", 1e-3}, {"pitch_rate", 1e-3}, {"yaw_rate", 1e-3},
                                                 {"gcas_mode", 0.0}},
          &worst);
  EXPECT_GT(worst, 0.0);  // the data are another integrator's, not a copy
}

TEST(ArchF16, CheapLevelMatchesReference) {
  double worst = 0.0;
  compare("arch-f16-low", {{"altitude", 0.05}, {"gcas_mode", 0.0}}, &worst);
  EXPECT_GT(worst, 0.0);
}

TEST(ArchF16, CornerOfTheBoxFalsifies) {
  // The largest roll with the steepest dive: the reference's least altitude
  // is -0.06 ft, and both levels agree in sign.
  const json &c = reference().at("cases").at(3);
  ASSERT_LT(c.at("min_altitude").get<double>(), 0.0);
  for (const char *sim : {"arch-f16-high", "arch-f16-low"}) EXPECT_LT(robustness(run(sim, c)), 0.0) << sim;
  // The GCAS goes roll -> pull -> standby in every case.
  for (const auto &k : reference().at("cases")) {
    std::vector<double> modes;
    for (const auto &row : run("arch-f16-high", k).signals)
      if (modes.empty() || modes.back() != row.back()) modes.push_back(row.back());
    EXPECT_EQ(modes, (std::vector<double>{1, 2, 0}));
  }
}

TEST(ArchF16, RejectsBadConfig) {
  // An altitude outside the model's range, and an integration step that
  // does not divide the autopilot's 1/30 s sample.
  const std::vector<std::pair<json, std::string>> cases = {{{{"initial_altitude", -5.0}}, "/initial_altitude"},
                                                           {{{"time_step", 0.05}}, "1/30 s sample"}};
  for (const auto &[config, expected] : cases) {
    const json doc = {{"system",
                       {{"levels", {{{"simulator", "arch-f16-high"}, {"config", config}}}},
                        {"specification", "spec-arch-f16"}}}};
    try {
      System sys(parse_campaign(doc, "f16.json"), test::registry());
      ADD_FAILURE() << config.dump() << " accepted";
    } catch (const std::exception &e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mfal::campaign
