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

// The constants the comparisons bound signal `signal` alone by ("x < 2.4";
// "abs(theta) <= 0.2" gives 0.2 and -0.2), sorted, once each: what its own
// chart can mark. A constant bounding an expression over it ("y5 - y4 <=
// 40") is no bound on the signal.
std::vector<double> thresholds(const std::vector<Comparison> &compared, size_t signal);

}  // namespace mfal::campaign
