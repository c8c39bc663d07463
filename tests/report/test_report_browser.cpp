// The report as a reader sees it: a real campaign's report.html loaded in
// headless Chromium with a probe script appended, which measures the laid
// out page after the report's own script ran: the real failures and the
// parameter-space view on the first screen, above the counterexample
// table; the table's rows collapsed past 20 until "show all"; a click on a
// heading sorts the rows (checked against counterexamples.json); a row's
// "signals" button shows its episode below the table. A suite that searches
// input signals leads with its per-requirement section, on the first
// screen: the competition's table, and each falsified requirement's input
// and compared signals laid out side by side.
#include "../campaign/helpers.hpp"
#include "page_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

namespace mfal::campaign {
namespace {

using nlohmann::json;

const char *kProbe = R"js(<script>
(function () {
  var out = {viewport: window.innerHeight};
  function top(sel) { var e = document.querySelector(sel); return e ? e.getBoundingClientRect().top + window.scrollY : -1; }
  out.failures = top('.failures-found');
  out.where = top('.where svg');
  out.table = top('table.counterexamples');
  var t = document.querySelector('table.counterexamples');
  var rows = t.tBodies[0].rows;
  function visible() { return Array.prototype.filter.call(rows, function (r) { return r.offsetParent !== null; }); }
  out.rows = rows.length;
  out.visible = visible().length;
  var heads = t.tHead.rows[0].cells, c = -1;
  for (var i = 0; i < heads.length; i++) if (heads[i].textContent.trim() === 'top-level robustness') c = i;
  function values() { return visible().map(function (r) { return Number(r.cells[c].textContent); }); }
  heads[c].click();
  out.ascending = values();
  heads[c].click();
  out.descending = values();
  var more = document.querySelector('button.more');
  out.button = more ? more.textContent : '';
  if (more) more.click();
  out.expanded = visible().length;
  var button = visible()[0].querySelector('button.trace');
  out.traceButton = !!button;
  if (button) {
    button.click();
    var view = document.querySelector('.trace-view');
    out.traceSvgs = view.querySelectorAll('svg').length;
    out.traceHeading = view.querySelector('h3') ? view.querySelector('h3').textContent : '';
    out.traceFor = button.getAttribute('data-trace');
    out.traceTop = view.getBoundingClientRect().top + window.scrollY;
  }
  var pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>)js";

// Where the suite's per-requirement section and its parts are laid out.
const char *kRequirementsProbe = R"js(<script>
(function () {
  function box(e) { var r = e.getBoundingClientRect(); return {top: r.top + window.scrollY, left: r.left, width: r.width, height: r.height, shown: e.offsetParent !== null}; }
  var out = {viewport: window.innerHeight, entries: []};
  var s = document.querySelector('section.requirements');
  out.section = s ? box(s) : null;
  var first = document.querySelector('section[id^=experiment-]');
  out.firstExperiment = first ? box(first).top : -1;
  var t = document.querySelector('table.falsification');
  out.table = t ? box(t) : null;
  out.tableRows = t ? t.querySelectorAll('tr[data-requirement]').length : 0;
  document.querySelectorAll('.requirement').forEach(function (d) {
    out.entries.push({name: d.getAttribute('data-requirement'), violated: d.getAttribute('data-violated'), box: box(d),
                      charts: Array.prototype.map.call(d.querySelectorAll('svg'), box)});
  });
  var pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>)js";

json probe(const std::filesystem::path &html_file, const char *script = kProbe) {
  std::string html = test::read_text(html_file);
  html.insert(html.rfind("</body>"), script);
  const auto dir = test::scratch_dir("report-browser");
  const auto page = dir / "probe.html", dom = dir / "dom.html", err = dir / "chromium.err";
  test::write_text(page, html);
  const std::string command = std::string("timeout 120 '") + MFAL_CHROMIUM +
                              "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                              "--disable-background-networking --disable-component-update --disable-sync "
                              "--window-size=1280,1000 --user-data-dir='" +
                              (dir / "profile").string() + "' --dump-dom 'file://" + page.string() + "' > '" +
                              dom.string() + "' 2> '" + err.string() + "'";
  const int rc = std::system(command.c_str());
  EXPECT_EQ(rc, 0) << command << "\n" << test::read_text(err);
  const std::string out = test::read_text(dom);
  const size_t from = out.find("<pre id=\"probe\">"), to = out.find("</pre>", from);
  if (from == std::string::npos || to == std::string::npos) {
    ADD_FAILURE() << "no probe result in the DOM Chromium dumped:\n" << out.substr(0, 2000) << test::read_text(err);
    return json::object();
  }
  return json::parse(out.substr(from + 16, to - from - 16));
}

TEST(ReportBrowser, FirstScreenShowsTheFailuresAndWhereTheyAreAndTheTableSorts) {
  const auto &page = test::report_page();
  const json p = probe(page.dir / "report.html");
  ASSERT_TRUE(p.contains("rows")) << p.dump();
  const double screen = p.at("viewport").get<double>();
  // What is visible first.
  EXPECT_GE(p.at("failures").get<double>(), 0);
  EXPECT_LT(p.at("failures").get<double>(), p.at("where").get<double>());
  EXPECT_LT(p.at("where").get<double>(), screen) << "the parameter-space view starts on the first screen";
  EXPECT_LT(p.at("where").get<double>(), p.at("table").get<double>());
  EXPECT_GT(p.at("table").get<double>(), screen) << "the counterexample table comes after the first screen";
  // Collapsed past 20 rows, all after "show all".
  const size_t rows = p.at("rows");
  ASSERT_GT(rows, 20u);
  EXPECT_EQ(p.at("visible").get<size_t>(), 20u);
  EXPECT_EQ(p.at("button").get<std::string>(), "show all " + std::to_string(rows) + " rows");
  EXPECT_EQ(p.at("expanded").get<size_t>(), rows);
  // Sorted by top-level robustness: the shown rows ascending from the lowest
  // of every confirmed counterexample, then descending from the highest.
  std::vector<double> all;
  for (const auto &c : page.counterexamples.at("counterexamples"))
    if (c.at("distinct_top_level").get<bool>())
      all.push_back(c.contains("confirmation") ? c.at("confirmation").at("robustness").get<double>()
                                               : c.at("robustness").get<double>());
  ASSERT_EQ(all.size(), rows);
  std::sort(all.begin(), all.end());
  const auto asc = p.at("ascending").get<std::vector<double>>(), desc = p.at("descending").get<std::vector<double>>();
  ASSERT_EQ(asc.size(), 20u);
  ASSERT_EQ(desc.size(), 20u);
  EXPECT_TRUE(std::is_sorted(asc.begin(), asc.end()));
  EXPECT_TRUE(std::is_sorted(desc.rbegin(), desc.rend()));
  EXPECT_NEAR(asc.front(), all.front(), 1e-4);  // the table shows 4 decimals
  EXPECT_NEAR(desc.front(), all.back(), 1e-4);
  // The shown first row's "signals" button shows its episode below the table.
  ASSERT_TRUE(p.at("traceButton").get<bool>());
  EXPECT_GE(p.at("traceSvgs").get<int>(), 1);
  const std::string heading = p.at("traceHeading"), id = p.at("traceFor");
  EXPECT_EQ(heading.rfind("Counterexample " + id.substr(id.rfind('-') + 1) + " of report-page", 0), 0u) << heading;
  EXPECT_GT(p.at("traceTop").get<double>(), p.at("table").get<double>());
}

TEST(ReportBrowser, ASuiteWithInputSignalsLeadsWithItsRequirements) {
  const json p = probe(test::requirements_page().dir / "report.html", kRequirementsProbe);
  ASSERT_TRUE(p.contains("entries")) << p.dump();
  ASSERT_TRUE(p.at("section").is_object()) << "no per-requirement section";
  const json &section = p.at("section");
  EXPECT_TRUE(section.at("shown").get<bool>());
  EXPECT_GE(section.at("top").get<double>(), 0);
  EXPECT_LT(section.at("top").get<double>(), p.at("viewport").get<double>()) << "it starts on the first screen";
  EXPECT_LT(section.at("top").get<double>() + section.at("height").get<double>(), p.at("firstExperiment").get<double>());
  ASSERT_TRUE(p.at("table").is_object());
  EXPECT_TRUE(p.at("table").at("shown").get<bool>());
  EXPECT_LT(p.at("table").at("top").get<double>(), p.at("viewport").get<double>());
  EXPECT_EQ(p.at("tableRows").get<int>(), 4);
  ASSERT_EQ(p.at("entries").size(), 2u);
  for (const auto &e : p.at("entries")) {
    EXPECT_TRUE(e.at("box").at("shown").get<bool>()) << e.dump();
    EXPECT_GT(e.at("box").at("height").get<double>(), 0) << e.dump();
    if (e.at("violated") == "false") {
      EXPECT_TRUE(e.at("charts").empty()) << e.dump();
      continue;
    }
    // Falsified: both inputs and the compared gap, side by side in one row.
    const auto &charts = e.at("charts");
    ASSERT_EQ(charts.size(), 3u) << e.dump();
    for (const auto &c : charts) {
      EXPECT_TRUE(c.at("shown").get<bool>());
      EXPECT_GT(c.at("width").get<double>(), 300);
      EXPECT_NEAR(c.at("top").get<double>(), charts[0].at("top").get<double>(), 1.0) << "one row";
    }
    EXPECT_LT(charts[0].at("left").get<double>(), charts[1].at("left").get<double>());
    EXPECT_LT(charts[1].at("left").get<double>(), charts[2].at("left").get<double>());
  }
}

}  // namespace
}  // namespace mfal::campaign
