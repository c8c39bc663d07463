#include "page_fixture.hpp"

#include "../campaign/helpers.hpp"
#include "config/json_file.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign::test {
namespace {

// `mfal run CAMPAIGN --out <scratch>/results` plus `options`, and the report it wrote.
Page run_page(const std::string &scratch, const std::string &campaign, const std::vector<std::string> &options) {
  Page p;
  p.dir = scratch_dir(scratch) / "results";
  std::vector<std::string> args{"run", MFAL_SOURCE_DIR "/tests/report/data/" + campaign, "--out", p.dir.string()};
  args.insert(args.end(), options.begin(), options.end());
  const auto run = run_mfal(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  p.html = read_text(p.dir / "report.html");
  return p;
}

}  // namespace

const Page &report_page() {
  static const Page page = [] {
    Page p = run_page("report-page", "report-page.json", {});
    p.counterexamples = config::load_json_file(p.dir / "counterexamples.json");
    return p;
  }();
  return page;
}

const Page &requirements_page() {
  static const Page page = run_page("report-requirements", "requirements", {"--jobs", "2", "--quiet"});
  return page;
}

}  // namespace mfal::campaign::test
