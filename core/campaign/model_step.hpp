// The BO step of mfbo and bo: fit the model to the data, hand it to the
// acquisition plugin through the host model API, optimise the acquisition
// over the box at every allowed level. A pure function of (data, iteration,
// seed): hyperparameters are refit from the data alone (every refit_every
// iterations, from the data of the last refit iteration; refit "when-moved":
// when the data moved the likelihood's optimum, model/refit_gain.hpp), never
// warm-started from a previous run's state.
#pragma once

#include "campaign/campaign.hpp"
#include "campaign/engine.hpp"
#include "campaign/system.hpp"
#include "plugin/registry.hpp"

#include <atomic>
#include <memory>
#include <vector>

namespace mfal::campaign {

// What the BO step needs to know of the system under test: the searched
// box, the level costs and the specification's predicate tree. System gives
// it; an ask/tell caller with no simulator plugins (the Python box engine)
// states it.
struct ProposerSpace {
  std::vector<double> lower, upper;
  std::vector<double> costs;       // per level, lowest first
  std::vector<sdk::SpecNode> tree;  // empty: no per-predicate model
  size_t num_predicates = 0;
  std::vector<bool> prefix_levels;  // System::prefix_levels (empty: none)
};
ProposerSpace proposer_space(const System &system);

// seed: the run seed (hyperparameter fits derive theirs from it and the
// refit iteration). stop: when set, the model fits look at it before every
// evaluation of their objective, and the acquisition search before every
// call of the acquisition; once true, propose throws Interrupted
// (system.hpp) and caches nothing of the fit it broke off.
std::unique_ptr<Proposer> make_proposer(const Campaign &campaign, const MethodSpec &method, const System &system,
                                        const plugin::Registry &registry, uint64_t seed,
                                        const std::atomic<bool> *stop = nullptr);
std::unique_ptr<Proposer> make_proposer(const Campaign &campaign, const MethodSpec &method,
                                        const ProposerSpace &space, const plugin::Registry &registry, uint64_t seed,
                                        const std::atomic<bool> *stop = nullptr);

}  // namespace mfal::campaign
