#include "page_fixture.hpp"

#include "../campaign/helpers.hpp"
#include "config/json_file.hpp"

#include <gtest/gtest.h>

namespace mfal::campaign::test {

const Page &report_page() {
  static const Page page = [] {
    Page p;
    p.dir = scratch_dir("report-page") / "results";
    const auto run = run_mfal({"run", MFAL_SOURCE_DIR "/tests/report/data/report-page.json", "--out", p.dir.string()});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    p.html = read_text(p.dir / "report.html");
    p.counterexamples = config::load_json_file(p.dir / "counterexamples.json");
    return p;
  }();
  return page;
}

const Page &requirements_page() {
  static const Page page = [] {
    Page p;
    p.dir = scratch_dir("report-requirements") / "results";
    const auto run = run_mfal(
        {"run", MFAL_SOURCE_DIR "/tests/report/data/requirements", "--out", p.dir.string(), "--jobs", "2", "--quiet"});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    p.html = read_text(p.dir / "report.html");
    return p;
  }();
  return page;
}

}  // namespace mfal::campaign::test
