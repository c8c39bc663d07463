// `mfal run campaigns/arch/quick` end to end: the input signals searched
// through real plugins, and the competition's table printed; `mfal simulate
// --input`: one run with given input signals, and its bad input.
#include "../campaign/helpers.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign {
namespace {

TEST(ArchCli, QuickSuitePrintsTheFalsificationTable) {
  const auto out = test::scratch_dir("arch-quick");
  const auto r = test::run_mfal({"run", test::campaign_file("arch/quick").string(), "--out", out.string(), "--jobs", "2",
                                 "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const size_t table = r.out.find("requirement           method                FR   mean sims   median sims");
  ASSERT_NE(table, std::string::npos) << r.out;
  for (const std::string row : {"CC1                   MF failure search", "                      BO failure search"}) {
    const size_t at = r.out.find(row, table);
    ASSERT_NE(at, std::string::npos) << row << "\n" << r.out;
    EXPECT_NE(r.out.substr(at, 48).find("/2"), std::string::npos) << r.out.substr(at, 80);
  }
  // The journals searched the control points, one box parameter each.
  const auto journals = test::journals(out);
  ASSERT_EQ(journals.size(), 4u);
  const auto lines = test::journal_without_times(out / journals.front());
  bool saw_evaluation = false;
  for (const auto &l : lines)
    if (l.value("type", "") == "evaluation") {
      EXPECT_EQ(l.at("x").size(), 10u) << l.dump();
      saw_evaluation = true;
    }
  EXPECT_TRUE(saw_evaluation);
}

// A published counterexample (FalStar's README, ARCH-COMP AT: throttle 75
// for 10 s, 100 to 25 s, then 37.5 with brake 243.75) run from the command
// line: FalStar reports robustness -6.8497 for always[0,30] speed < 120.
TEST(ArchCli, SimulateTakesInputSignalsByTheirControlPoints) {
  const auto out = test::scratch_dir("arch-simulate") / "trace.json";
  std::filesystem::remove(out);
  const auto r = test::run_mfal({"simulate", "--simulator", "arch-at-high", "--input", "throttle=75,75,100,100,100,37.5",
                                 "--input", "brake=0,0,0,0,0,243.75", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = nlohmann::json::parse(test::read_text(out));
  ASSERT_EQ(t.at("input_names"), nlohmann::json({"throttle", "brake"}));
  const auto &u = t.at("inputs");
  ASSERT_EQ(u.size(), 3001u);
  ASSERT_EQ(t.at("signal_values").size(), 3001u);
  EXPECT_EQ(u[999], nlohmann::json({75.0, 0.0}));     // t = 9.99 s
  EXPECT_EQ(u[1000], nlohmann::json({100.0, 0.0}));   // t = 10 s
  EXPECT_EQ(u[2500], nlohmann::json({37.5, 243.75})); // t = 25 s
  EXPECT_EQ(u[3000], nlohmann::json({37.5, 243.75}));
  double top = 0.0;
  for (const auto &row : t.at("signal_values")) top = std::max(top, row[0].get<double>());
  EXPECT_NEAR(120.0 - top, -6.8497, 0.005);

  // Piecewise linear, and an input not given holding its lower bound.
  const auto lin = test::run_mfal({"simulate", "--simulator", "arch-at-low", "--input", "throttle=linear:0,100"});
  ASSERT_EQ(lin.exit_code, 0) << lin.err;
  const auto l = nlohmann::json::parse(lin.out).at("inputs");
  ASSERT_EQ(l.size(), 751u);
  EXPECT_NEAR(l[375][0].get<double>(), 50.0, 1e-9);  // t = 15 s
  EXPECT_EQ(l[375][1].get<double>(), 0.0);

  const auto help = test::run_mfal({"simulate", "--help"});
  EXPECT_NE(help.out.find("--input"), std::string::npos) << help.out;
}

// `mfal evaluate` on a campaign that searches input signals: control points
// given by name, the others at their lower bounds, the same robustness as
// the same input run by `mfal simulate`.
TEST(ArchCli, EvaluateTakesAnInputsControlPointsByName) {
  const std::string campaign = test::campaign_file("arch/at1.json").string();
  std::vector<std::string> args = {"evaluate", campaign, "--level", "1"};
  for (int k = 0; k < 4; ++k) args.insert(args.end(), {"--param", "throttle[" + std::to_string(k) + "]=100"});
  const auto r = test::run_mfal(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("params").at("throttle[3]"), 100.0);
  EXPECT_EQ(j.at("params").at("brake[0]"), 0.0);  // not given: its lower bound
  const auto sim = test::run_mfal({"simulate", "--simulator", "arch-at-high", "--input", "throttle=100"});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto t = nlohmann::json::parse(sim.out);
  double top = 0.0;  // always[0,20] speed < 120, 0.01 s rows
  for (size_t i = 0; i <= 2000; ++i) top = std::max(top, t.at("signal_values")[i][0].get<double>());
  EXPECT_NEAR(j.at("robustness").get<double>(), 120.0 - top, 1e-9);
  EXPECT_LT(j.at("robustness").get<double>(), 0.0);  // full throttle breaks AT1

  const auto plain = test::run_mfal({"evaluate", campaign, "--level", "0"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out).at("params").at("throttle[0]"), 0.0);
}

TEST(ArchCli, SimulateRefusesBadInputSignals) {
  const auto out = test::scratch_dir("arch-simulate-bad") / "trace.json";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--simulator", "arch-at-high", "--input", "gas=1"}, "unknown input signal 'gas' (known: throttle, brake)"},
      {{"--simulator", "arch-at-high", "--input", "brake=0,400"}, "--input brake: value 1 (400.000000) leaves the signal's range [0.000000, 325.000000]"},
      {{"--simulator", "arch-at-high", "--input", "throttle=1,,2"}, "--input throttle=1,,2: '' is not a finite number"},
      {{"--simulator", "arch-at-high", "--input", "throttle=1", "--input", "throttle=2"}, "input signal 'throttle' given twice"},
      {{"--simulator", "arch-at-high", "--input", "throttle"}, "expected NAME=V0,V1,..."},
      {{"--simulator", "arch-at-high", "--input", "throttle=linear:5"}, "a piecewise-linear input needs 2 control points"},
      {{"--simulator", "forrester-high", "--input", "u=1"}, "--input u=1: simulator 'forrester-high' declares no input signals"},
      {{"--simulator", "forrester-high"}, "give one of --actions FILE and --controller ID (simulator 'forrester-high' takes actions)"},
  };
  for (const auto &[args, message] : cases) {
    std::filesystem::remove(out);
    std::vector<std::string> full = {"simulate"};
    full.insert(full.end(), args.begin(), args.end());
    full.insert(full.end(), {"--out", out.string()});
    const auto r = test::run_mfal(full);
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << message;
  }
}

}  // namespace
}  // namespace mfal::campaign
