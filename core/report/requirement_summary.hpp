// The report's first section when its campaigns search input signals: per
// requirement (a campaign's experiment; several campaigns may share one),
// the falsification competitions' table (falsification rate, mean and
// median top-level simulations to the first violation, and the total cost
// to it for the multi-fidelity methods; analysis/falsification_table.hpp),
// then the best falsifying input: the replayed episode of the lowest
// top-level robustness over every method and seed (worst_trace.json),
// which method and seed found it, its input signals over time beside what
// the requirement compares (comparisons.hpp) with the thresholds marked.
// A requirement without a violation says so.
#pragma once

#include "report/episode.hpp"
#include "report/report.hpp"

#include <string>
#include <vector>

namespace mfal::campaign {

struct Requirement {
  std::string name;    // the experiment
  std::string anchor;  // id of its section further down (empty: no summary links to it)
  std::vector<const ReportInput *> campaigns;
};

// Whether any campaign declares input signals (the section is drawn then).
bool searches_inputs(const std::vector<ReportInput> &inputs);

// episodes: where the campaigns' worst traces are read (once for the whole report).
std::string requirement_summary(const std::vector<Requirement> &requirements, Episodes &episodes);

// The charts of one replayed episode: each input signal, then each
// expression the predicates compare (a lone signal, "y5 - y4", "abs(mu)"),
// with constant bounds as threshold rules and other bounds as dashed lines,
// over the rows a bounded temporal operator reads.
std::string falsifying_input_charts(const Episode &replayed);

}  // namespace mfal::campaign
