#include "report/episode.hpp"

#include "report/predicate_text.hpp"
#include "report/report.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace mfal::campaign {

Episode::Episode(const nlohmann::json &w) {
  const nlohmann::json &t = w.at("trace");
  names = t.at("signals").get<std::vector<std::string>>();
  rows = t.at("signal_values").get<std::vector<std::vector<double>>>();
  predicates = w.at("predicates").get<std::vector<std::string>>();
  input_names = t.value("input_names", std::vector<std::string>());
  dt = t.value("time_step", 0.0);
  compared = comparisons(predicates, names);
}

std::vector<size_t> Episode::input_columns() const {
  std::vector<size_t> out;
  for (const auto &input : input_names) {
    const auto at = std::find(names.begin(), names.end(), input);
    if (at != names.end()) out.push_back(static_cast<size_t>(at - names.begin()));
  }
  return out;
}

std::vector<size_t> Episode::mentioned_outputs() const {
  std::vector<size_t> out;
  for (size_t i = 0; i < names.size(); ++i)
    if (std::find(input_names.begin(), input_names.end(), names[i]) == input_names.end() &&
        std::any_of(predicates.begin(), predicates.end(), [&](const std::string &p) { return mentions(p, names[i]); }))
      out.push_back(i);
  return out;
}

void shade_windows(LineChart &chart, const Episode &e, const std::vector<size_t> &which) {
  const size_t last_row = e.last_row();
  std::set<std::pair<size_t, size_t>> drawn;
  for (size_t p : which) {
    const auto win = predicate_window(e.predicates[p]);
    if (!win) continue;
    const size_t to = win->to ? *win->to : std::max(last_row, win->from);
    if (drawn.insert({win->from, to}).second)
      chart.add_span({e.time(win->from), e.time(to), window_label(*win, e.dt, last_row), "#7c3aed"});
  }
}

const Episode &Episodes::worst_of(const ReportInput &campaign) {
  return read_.try_emplace(&campaign, campaign.worst_trace).first->second;
}

}  // namespace mfal::campaign
