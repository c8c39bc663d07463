// The report's section on the worst counterexample (worst_trace.json), and
// on any other replayed one: its
// parameters in the campaign's order, and for each signal the
// specification's predicates mention, its values over the episode against
// the constants its comparisons bound it by (comparisons.hpp: a bound on an
// expression over it is drawn in the requirement's summary, not here), the
// windows of their bounded temporal
// operators (always[a,b], eventually[a,b]) and, when the episode ended early
// (terminated), where it ended.
#pragma once

#include "report/comparisons.hpp"
#include "report/episode.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// searched: the campaign's searched parameters in its order (listed
// first); `episode`: `worst` as read for the charts.
std::string worst_trace_section(const nlohmann::json &worst, const Episode &episode,
                                const std::vector<std::string> &searched);
// The same for any replayed episode (counterexample_traces.hpp), under `heading`.
std::string trace_section(const nlohmann::json &replayed, const Episode &episode,
                          const std::vector<std::string> &searched, const std::string &heading);
std::string trace_section(const nlohmann::json &replayed, const std::vector<std::string> &searched,
                          const std::string &heading);

// Whether `predicate` names `signal` as a whole name ("x" is not in "max").
bool mentions(const std::string &predicate, const std::string &signal);

// The constants the comparisons bound signal `signal` alone by ("x < 2.4";
// "abs(theta) <= 0.2" gives 0.2 and -0.2), sorted, once each: what its own
// chart can mark. A constant bounding an expression over it ("y5 - y4 <=
// 40") is no bound on the signal.
std::vector<double> thresholds(const std::vector<Comparison> &compared, size_t signal);

// The rows a predicate reads, from its leading temporal operators in the
// STL plugin's normalised text: "always[20,60] ..." reads rows 20..60, and
// nested ones add up ("always[0,10] eventually[0,5] p": 0..15). Nothing for
// a predicate read over the whole trace (no bounds), one that starts with
// anything else, or an `until` (its window is not one stretch).
struct Window {
  size_t from = 0;
  std::optional<size_t> to;  // none: to the end of the trace
  std::string operators;     // "always[20,60]"
};
std::optional<Window> predicate_window(const std::string &predicate);
// "always[20,60] = 0.4–1.2 s" (in steps alone without a time step), noting
// a window that starts past the trace's last row.
std::string window_label(const Window &w, double dt, size_t last_row);

}  // namespace mfal::campaign
