// The smaller input checks of the command line: CSV traces take decimal
// numbers only and distinct signal names, --time-step must be a positive
// number, --out must be a folder; each is bad input (exit 2) naming where.
#include "process.hpp"
#include "scratch.hpp"

#include <gtest/gtest.h>

namespace {

mfal::test::ProcessResult mfal_cli(const std::vector<std::string> &args) {
  std::vector<std::string> argv{MFAL_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return mfal::test::run_process(argv);
}

TEST(TraceCsv, OnlyDecimalNumbersAndDistinctNames) {
  const auto dir = mfal::test::scratch_dir("cli-inputs-csv");
  struct Case {
    std::string text, where;
  };
  for (const Case &c : {Case{"x,y\n1,nan\n", ":2:3: expected a number"}, Case{"x,y\n1,inf\n", ":2:3: expected a number"},
                        Case{"x,y\n0x10,1\n", ":2:1: expected a number"}, Case{"x,y\n1,2e999\n", ":2:3: expected a number"},
                        Case{"x,x\n1,2\n", ":1:3: signal 'x' is named twice"},
                        Case{std::string("x,y\n1,\0\n", 8), ":2:3: expected a number"}}) {
    const std::string file = mfal::test::write_file(dir, "t.csv", c.text);
    const auto r = mfal_cli({"spec", "eval", "--formula", "always (x > 0)", "--trace", file});
    EXPECT_EQ(r.exit_code, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(file + c.where), std::string::npos) << r.err;
  }
  const std::string ok = mfal::test::write_file(dir, "ok.csv", "x,y\n1.5,-2e-3\n+3,.5\n");
  const auto r = mfal_cli({"spec", "eval", "--formula", "always (x > 0)", "--trace", ok});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(SpecEval, TimeStepMustBePositive) {
  const auto dir = mfal::test::scratch_dir("cli-inputs-step");
  const std::string file = mfal::test::write_file(dir, "t.csv", "x\n1\n2\n");
  for (const char *step : {"-1", "0", "nan", "-inf"}) {
    const auto r = mfal_cli({"spec", "eval", "--formula", "always (x > 0)", "--trace", file, "--time-step", step});
    EXPECT_EQ(r.exit_code, 2) << step << r.err;
    EXPECT_NE(r.err.find("--time-step"), std::string::npos) << r.err;
  }
  EXPECT_EQ(mfal_cli({"spec", "eval", "--formula", "always[0, 1s] (x > 0)", "--trace", file, "--time-step", "0.5"}).exit_code, 0);
}

TEST(Run, OutThatIsAFileIsBadInput) {
  const auto dir = mfal::test::scratch_dir("cli-inputs-out");
  const std::string file = mfal::test::write_file(dir, "not-a-folder", "x");
  const auto r = mfal_cli({"run", std::string(MFAL_SOURCE_DIR) + "/campaigns/test/forrester.json", "--out", file, "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
}

}  // namespace
