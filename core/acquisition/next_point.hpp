// The acquisition step of a BO iteration: given the fitted model (which also
// carries the data, the levels' costs and the box) and an acquisition
// plugin, choose the next (x, level) to evaluate.
//
//   mfal::model::HostModel host(surrogate, costs, lower, upper);
//   NextPointOptions options;
//   options.seed = derive_seed(campaign_seed, iteration);
//   options.levels = {};                       // all levels (mfbo); {top} for bo
//   Proposal p = next_point(*host.api(), acquisition, options);
//
// What it does, per allowed level (only the top level when the plugin is
// MFAL_ACQ_TOP_LEVEL_ONLY):
//   1. acquisition.prepare(model, derive_seed(seed, 0)) once for all levels;
//   2. evaluates the acquisition on a seeded Latin hypercube of
//      `num_candidates` points (in one evaluate_batch call when the plugin
//      serves it, ABI 1.2, and `batched_candidates` is on; the values equal
//      the single-point ones up to rounding, and the proposals are the same)
//      plus the
//      `num_observed_starts` best observed points (lowest y, any level);
//   3. runs a bounded local maximisation with NLopt from the best
//      `num_starts` candidates and from those observed points: LD_LBFGS when
//      the plugin has gradients, LN_BOBYQA otherwise (in coordinates scaled
//      to the unit cube, so boxes of very different widths behave alike);
// then the largest value over all levels wins (values are compared as the
// plugin returns them: a cost-aware plugin has already divided by the
// level's cost, MFAL_ACQ_COST_AWARE); levels whose best values are within
// `level_tie_tolerance` (relative) of it tie, and the highest of them wins.
// A flat acquisition — the largest and smallest value found (times the
// level's cost when the plugin is cost-aware) within `flat_tolerance` of
// each other relative to their magnitude, e.g. all 0 (entropy search once
// the model is confident: it reports information under 1e-6 nats as 0) —
// does not say where to look; then the proposal is the highest allowed
// level's point of lowest LCB mean - fallback_kappa · sd, searched the same
// way (step 2 and 3), and
// its value is the acquisition's there. A point within
// `duplicate_tolerance` (max-norm, relative to the box widths) of an
// observation at the same level is never proposed: it is replaced by a
// seeded perturbation of radius 10 × tolerance, or the next best point.
//
// Pure: the result depends only on the model, the plugin (its config) and
// the options; no state survives the call apart from the plugin's prepare.
// Errors: mfal::InputError when the allowed levels are out of range or
// exclude the top level of a top-level-only acquisition; mfal::RuntimeError
// (from the plugin proxy) when the plugin fails.
#pragma once

#include "plugin/instances.hpp"

#include <mfal/model.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace mfal::acquisition {

struct NextPointOptions {
  uint64_t seed = 0;
  std::vector<uint32_t> levels;        // allowed levels; empty = all
  size_t num_candidates = 256;         // space-filling points per level
  size_t num_starts = 4;               // local searches from the best candidates
  size_t num_observed_starts = 2;      // local searches from the best observed points
  size_t max_evaluations = 100;        // per local search
  double duplicate_tolerance = 1e-6;   // relative to the box width, per axis
  double flat_tolerance = 1e-9;        // (max - min) / max |value| (× cost if cost-aware) at most this: flat; < 0: never
  double level_tie_tolerance = 1e-9;   // relative: levels this close to the best tie, the highest wins
  double fallback_kappa = 2.0;         // LCB width of the flat-acquisition fallback
  bool batched_candidates = true;      // step 2 in one evaluate_batch call when the plugin has it (ABI 1.2)
  // Looked at before every call of the acquisition after its prepare (each
  // candidate, each local search's evaluation, the batched candidate
  // call): once true, next_point throws SearchStopped within one call, so a Ctrl-C in mfal's
  // own process stops a long acquisition search as it stops a model fit
  // (model/fit.hpp: FitOptions::stop). The batched call is not split: its
  // values could differ by rounding from those of smaller batches.
  const std::atomic<bool> *stop = nullptr;
  // Set to true once the acquisition has been prepared on `model` (then it
  // may keep that table until its next prepare: model.h), so a caller whose
  // search threw knows which table to keep.
  bool *prepared = nullptr;
};

// A search broken off by NextPointOptions::stop: a request, not a failure.
struct SearchStopped : std::runtime_error {
  SearchStopped() : std::runtime_error("the acquisition search was stopped") {}
};

struct Proposal {
  std::vector<double> x;  // dim values, inside the box
  uint32_t level = 0;
  double value = 0.0;     // the acquisition value there (per unit cost if the plugin is cost-aware)
};

Proposal next_point(const mfal_model_api &model, plugin::AcquisitionInstance &acquisition,
                    const NextPointOptions &options);

}  // namespace mfal::acquisition
