// A replayed episode as the report's charts read it (the worst
// counterexample's section, the requirement summary's best falsifying
// input, the counterexample table's replayed rows): its signals and rows,
// the predicates and the comparisons they make, read once from its JSON;
// which columns hold the input signals, which other signals the predicates
// mention, and the temporal windows a chart shades.
#pragma once

#include "report/comparisons.hpp"
#include "report/svg_plot.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace mfal::campaign {

struct Episode {
  // `replayed`: {"trace": {"signals", "signal_values", "input_names",
  // "time_step", ...}, "predicates": [...], ...} (worst_trace.json, an entry
  // of counterexample_traces.json).
  explicit Episode(const nlohmann::json &replayed);

  std::vector<std::string> names;  // the signal columns
  std::vector<std::vector<double>> rows;
  std::vector<std::string> predicates;
  std::vector<std::string> input_names;  // as recorded, present or not
  double dt = 0;                         // seconds a row; 0: counted in steps
  std::vector<Comparison> compared;      // comparisons(predicates, names)

  size_t last_row() const { return rows.empty() ? 0 : rows.size() - 1; }
  double time(size_t row) const { return dt > 0 ? static_cast<double>(row) * dt : static_cast<double>(row); }
  std::string x_label() const { return dt > 0 ? "time (s)" : "step"; }
  // The columns of the input signals the search chose, in input_names
  // order (a simulator with inputs publishes them among its signals).
  std::vector<size_t> input_columns() const;
  // The other columns, in order, that some predicate mentions (mentions()).
  std::vector<size_t> mentioned_outputs() const;
};

// Shades on `chart` the window (predicate_window) of each of the predicates
// `which` (indices, in the order given) that has one, each stretch once.
void shade_windows(LineChart &chart, const Episode &e, const std::vector<size_t> &which);

struct ReportInput;

// Each campaign's worst trace read once, however many parts of the report
// draw it.
class Episodes {
 public:
  // The episode of `campaign`'s worst_trace.json (it must hold a "trace").
  // `campaign` must outlive this cache (it is keyed by its address).
  const Episode &worst_of(const ReportInput &campaign);

 private:
  std::map<const ReportInput *, Episode> read_;  // a map's entries never move
};

}  // namespace mfal::campaign
