// The reports the page and browser tests read, each run once per test
// executable through the mfal command line. The report of a real campaign
// (data/report-page.json: two predicates, a lower level whose
// counterexamples are confirmed on the top level, more confirmed
// counterexamples than the table shows at first).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mfal::campaign::test {

struct Page {
  std::filesystem::path dir;  // the results folder; report.html in it
  std::string html;
  nlohmann::json counterexamples;  // counterexamples.json
};
const Page &report_page();

// A suite that searches input signals (data/requirements/: ARCH-COMP CC1 in
// two campaigns, three methods, and a requirement nothing violates), run
// the same way; its `counterexamples` is null.
const Page &requirements_page();

}  // namespace mfal::campaign::test
