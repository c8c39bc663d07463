// The abstract fuel control (arch-afc-high, arch-afc-low) against reference
// trajectories of zlscheck's Zelus model of the competition's
// AbstractFuelControl_M1, corrected where it departs from the Simulink
// model and run outside this tree with forward Euler at 1e-5 s
// (tests/arch/data/afc_reference.json and afc_reference/ say how), on four
// pedal inputs (10 segments of 5 s, both modes, rises and falls) at engine
// speeds from 900 to 1100 rpm; and spec-arch-afc27/29/33's robustness on
// each trace against the reference's direct evaluation.
//
// Tolerances (max |plugin - reference| over the samples every 0.05 s from
// 1.05 s, where the measurement has started in both; A/F also before):
//   top level (Heun/trapezoidal steps of 5e-5 s): mu 5e-5, A/F 1e-3, A/F
//     before 1 s 1e-2 (measured 3.1e-5, 3.9e-4, 6.4e-3: the first delayed
//     A/F arrives as a jump, resolved to a step); the reference's own error
//     is about 5e-6 in mu (its 2.5e-5 s run is 6.8e-6 from it). The A/F
//     reference and the controller mode exactly, so a mode switch one 0.01 s
//     sample off fails.
//   cheap level (steps of 1e-3 s): mu 1e-3, A/F 1e-2, before 1 s 0.2
//     (measured 4.5e-4, 5.6e-3, 0.117), the mode and reference exactly.
//   robustness: within the mu tolerance of the reference's.
#include "campaign/system.hpp"
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mfal::campaign {
namespace {

using nlohmann::json;

const json &reference() {
  static const json doc = json::parse(test::read_text(std::string(MFAL_SOURCE_DIR) + "/tests/arch/data/afc_reference.json"));
  return doc;
}

const std::vector<std::string> kSpecs = {"spec-arch-afc27", "spec-arch-afc29", "spec-arch-afc33"};

Trace run(const std::string &simulator, const json &c) {
  const json doc = {{"system", {{"levels", {simulator}}, {"specification", kSpecs.front()}}},
                    {"space",
                     {{"inputs",
                       {{"throttle", {{"control_points", 10}, {"horizon", 50}}}, {"engine", {{"control_points", 1}}}}}}}};
  System sys(parse_campaign(doc, "afc.json"), test::registry());
  std::vector<double> x = c.at("throttle").get<std::vector<double>>();
  x.push_back(c.at("engine").get<double>());
  Trace trace;
  sys.evaluate(x, 0, 0, &trace);
  return trace;
}

double robustness(const std::string &id, const Trace &trace) {
  std::vector<double> rows;
  for (const auto &r : trace.signals) rows.insert(rows.end(), r.begin(), r.end());
  auto spec = test::registry().create_specification(id, trace.signal_names, trace.time_step, json::object());
  return spec.robustness(rows.data(), trace.signals.size(), trace.signal_names.size()).robustness;
}

size_t column(const Trace &trace, const std::string &name) {
  const auto it = std::find(trace.signal_names.begin(), trace.signal_names.end(), name);
  EXPECT_NE(it, trace.signal_names.end()) << name;
  return static_cast<size_t>(it - trace.signal_names.begin());
}

struct Worst {
  double mu = 0.0, af = 0.0, af_start = 0.0;  // af_start: before the measurement starts at 1 s
};
struct Tolerance {
  double mu, af, af_start;
};

// Compares every case, recording the largest errors in *w.
void compare(const std::string &simulator, const Tolerance &tol, Worst *w) {
  const json &ref = reference();
  const auto names = ref.at("signals").get<std::vector<std::string>>();
  const size_t stride = static_cast<size_t>(std::llround(ref.at("time_step").get<double>() / 0.01));
  for (const auto &c : ref.at("cases")) {
    const Trace trace = run(simulator, c);
    ASSERT_EQ(trace.signals.size(), 5501u) << simulator;
    ASSERT_NEAR(trace.time_step, 0.01, 1e-15);
    const auto &rows = c.at("rows");
    ASSERT_EQ(rows.size(), 1101u);
    // The inputs the plugin saw are the case's: pedal per 5 s segment, engine constant.
    const size_t pedal = column(trace, "throttle"), engine = column(trace, "engine");
    const auto values = c.at("throttle").get<std::vector<double>>();
    for (size_t t = 0; t < 5000; t += 250) {
      EXPECT_EQ(trace.signals[t][pedal], values[t / 500]) << t;
      EXPECT_EQ(trace.signals[t][engine], c.at("engine").get<double>());
    }
    const size_t mu = column(trace, "mu"), af = column(trace, "AF"), ref_af = column(trace, "AFref"),
                 mode = column(trace, "mode");
    Worst here;
    for (size_t t = 0; t < rows.size(); ++t) {
      const auto &r = trace.signals[t * stride];
      const double af_error = std::abs(r[af] - rows[t][0].get<double>());
      if (t * stride > 100) {
        here.mu = std::max(here.mu, std::abs(r[mu] - rows[t][2].get<double>()));
        here.af = std::max(here.af, af_error);
      } else {
        here.af_start = std::max(here.af_start, af_error);
      }
      ASSERT_EQ(r[ref_af], rows[t][1].get<double>()) << simulator << " t " << t * stride;
      ASSERT_EQ(r[mode], rows[t][3].get<double>()) << simulator << " t " << t * stride;
    }
    EXPECT_LE(here.mu, tol.mu) << simulator << " engine " << c.at("engine");
    EXPECT_LE(here.af, tol.af) << simulator << " engine " << c.at("engine");
    EXPECT_LE(here.af_start, tol.af_start) << simulator << " engine " << c.at("engine");
    w->mu = std::max(w->mu, here.mu), w->af = std::max(w->af, here.af), w->af_start = std::max(w->af_start, here.af_start);
    for (const auto &id : kSpecs)
      EXPECT_NEAR(robustness(id, trace), c.at("robustness").at(id).get<double>(), tol.mu) << simulator << " " << id;
  }
}

TEST(ArchAfc, TopLevelMatchesTheReference) {
  Worst w;
  compare("arch-afc-high", {5e-5, 1e-3, 1e-2}, &w);
  // The reference's cases reach both sides of AFC29's threshold.
  int violated = 0;
  for (const auto &c : reference().at("cases")) violated += c.at("robustness").at("spec-arch-afc29").get<double>() < 0;
  EXPECT_EQ(violated, 2);
  std::printf("arch-afc-high: worst mu %.3g, A/F %.3g, A/F before 1 s %.3g\n", w.mu, w.af, w.af_start);
}

TEST(ArchAfc, CheapLevelFollowsTheReference) {
  Worst w;
  compare("arch-afc-low", {1e-3, 1e-2, 0.2}, &w);
  std::printf("arch-afc-low: worst mu %.3g, A/F %.3g, A/F before 1 s %.3g\n", w.mu, w.af, w.af_start);
}

TEST(ArchAfc, RejectsAStepThatDoesNotDivideTheControllerSample) {
  // Steps of 0.011 s (which divide the 55 s horizon): the controller's samples would fall between them.
  const json doc = {{"system",
                     {{"levels", {{{"simulator", "arch-afc-high"}, {"config", {{"time_step", 0.011}, {"substeps", 1}}}}}},
                      {"specification", kSpecs.front()}}},
                    {"space", {{"inputs", {{"throttle", {{"control_points", 1}}}, {"engine", {{"control_points", 1}}}}}}}};
  try {
    System sys(parse_campaign(doc, "afc.json"), test::registry());
    ADD_FAILURE() << "accepted";
  } catch (const std::exception &e) {
    EXPECT_NE(std::string(e.what()).find("must divide the controller's 0.01 s sample"), std::string::npos) << "message: " << e.what();
  }
}

TEST(ArchAfc, RejectsATimeStepThatDoesNotDivideTheHorizon) {
  // 0.3 s steps (a multiple of the controller's 0.01 s sample) do not divide the 55 s horizon.
  for (const double step : {0.3, 100.0}) {
    const json doc = {{"system",
                       {{"levels", {{{"simulator", "arch-afc-high"}, {"config", {{"time_step", step}}}}}},
                        {"specification", kSpecs.front()}}},
                      {"space", {{"inputs", {{"throttle", {{"control_points", 1}}}, {"engine", {{"control_points", 1}}}}}}}};
    try {
      System sys(parse_campaign(doc, "afc.json"), test::registry());
      ADD_FAILURE() << "accepted " << step;
    } catch (const std::exception &e) {
      EXPECT_NE(std::string(e.what()).find("afc.json: /system/levels/0/config"), std::string::npos) << "message: " << e.what();
      EXPECT_NE(std::string(e.what()).find("/time_step: must divide the horizon of 55"), std::string::npos)
          << "message: " << e.what();
    }
  }
}

}  // namespace
}  // namespace mfal::campaign
