// The recommended configuration, `"method": "falsify"`: the failure-search
// acquisition with its phase rule (phase "auto": a search for any failure
// until one is seen, its probes balanced against top-level runs by the
// plugin's search_balance, and no top-level run while the top level has
// cost more than the probes minus one top-level run, probe_lead, then its
// coverage value) and no top-level run where one
// already did not fail (skip_refuted), after the first confirmed
// counterexample a share of the cost for cheap probes that look for other
// regions and none past it (explore_share), a design of a few cheap points and no
// top-level point, every failing probe confirmed on the top level at once
// (confirm "immediately": the first real counterexample is sought exactly
// where the cheap level failed, not next to it), when the
// campaign sets none a total cost of kFalsifyTopRuns top-level runs, and,
// when neither the method nor the campaign caps the iterations, as many as
// the total cost pays for on the cheapest level, up to
// kFalsifyMaxIterations: a search that probes the cheap level spends its
// whole budget at cost ratios up to 1:100 unless it makes hundreds of
// probes, where the model's fit (cubic in the data) would cost more than
// the simulations.
// Chosen on the benchmark family (docs/benchmarks-family.md), not on one
// problem. Keys written beside "name": "falsify" override these choices
// (acquisition_config keys are added to the preset's).
#pragma once

#include "campaign/campaign.hpp"

#include <cstddef>

namespace mfal::campaign {

constexpr int kFalsifyCheapPoints = 4;      // initial points on the lowest level
constexpr double kFalsifyTopRuns = 30.0;    // default total cost, in top-level runs
constexpr int kFalsifyMaxIterations = 400;  // the cost-derived iteration cap's ceiling
constexpr double kFalsifyExploreShare = 0.25;  // failure search's explore_share: probes for new regions

// The method for a campaign of `levels` levels (one level: BO on it, no design).
MethodSpec falsify_method(size_t levels);

}  // namespace mfal::campaign
