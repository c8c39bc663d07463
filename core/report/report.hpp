// The HTML report: one self-contained XHTML page (inline SVG, CSS and one
// script, report_script.hpp; no network) over one results folder or a suite
// of them. Per experiment, the answer first: the real failures each method
// found (count per seed, total cost, regions, cost to the first), where
// they are in parameter space (pair_plot.hpp), which predicates they
// violate and how often each lower level's counterexamples held on the top
// level; then progress over total cost, the level each MF-BO iteration
// chose, the signals of the worst counterexample (worst_trace_chart.hpp),
// counts and costs, failed evaluations, and last the table of confirmed
// counterexamples (counterexample_table.hpp). Every interval is a 95 % one.
#pragma once

#include "campaign/results.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace mfal::campaign {

struct ReportInput {
  CampaignRecord record;
  nlohmann::json worst_trace;            // worst_trace.json, or null
  nlohmann::json counterexample_traces;  // counterexample_traces.json, or null
};

// The campaign whose worst_trace.json has the lowest robustness among those
// that hold `key` ("robustness": any; "trace": a replayed episode), or null.
const ReportInput *lowest_worst_trace(const std::vector<const ReportInput *> &inputs, const char *key);

std::string render_report(const std::vector<ReportInput> &inputs);

// Reads a results folder, or a suite folder whose subfolders are results
// folders. Throws InputError when `dir` is neither.
std::vector<ReportInput> load_report_inputs(const std::filesystem::path &dir);

// load_report_inputs + render_report + atomic write.
void write_report(const std::filesystem::path &dir, const std::filesystem::path &file);

}  // namespace mfal::campaign
