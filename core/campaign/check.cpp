#include "campaign/check.hpp"

#include "campaign/engine.hpp"
#include "campaign/model_step.hpp"
#include "common/errors.hpp"

namespace mfal::campaign {

namespace {

// Worker processes are forks of mfal: a plugin that says it cannot run in
// one (fork_safe false) makes the campaign evaluate in process, so neither
// an explicit isolation "process" nor a timeout can be honoured.
void check_isolation(const Campaign &c, const System &system) {
  const auto unsafe = system.fork_unsafe_plugins();
  if (unsafe.empty() || c.evaluation.isolation != Isolation::process) return;
  const std::string why = "plugin " + unsafe.front() +
                          " cannot run in a forked worker process (its manifest says \"fork_safe\": false), so "
                          "evaluations run in this process";
  if (c.evaluation.isolation_given)
    throw InputError(where(c, "/evaluation/isolation") + why + "; write \"in-process\" (or leave it out)");
  if (c.evaluation.timeout)
    throw InputError(where(c, "/evaluation/timeout") + why + ", where an evaluation cannot be stopped; remove the timeout");
}

// budget.total_cost pays for every evaluation, the initial design's too:
// the engine never cuts a design short, so a total the design alone exceeds
// would be overspent before the search starts.
void check_design_budget(const Campaign &c, const System &system) {
  if (!c.budget.total_cost) return;
  const double total = *c.budget.total_cost;
  for (const MethodSpec &m : c.methods) {
    const EngineConfig cfg =
        engine_config(c, m, c.seeds.front(), system.space().lower, system.space().upper, system.costs());
    const double cost = initial_design_cost(cfg);
    if (cost > total * (1.0 + 1e-12))
      throw InputError(where(c, "/budget/total_cost") + nlohmann::json(total).dump() +
                       " cannot pay for the initial design of method '" + m.label + "' (" +
                       std::to_string(initial_design(cfg).size()) + " evaluations costing " +
                       nlohmann::json(cost).dump() +
                       "); raise it or use fewer /initial/points");
  }
}

}  // namespace

System check_campaign(const Campaign &c, const plugin::Registry &registry) {
  System system(c, registry);
  check_isolation(c, system);
  check_design_budget(c, system);
  for (const MethodSpec &m : c.methods)
    if (m.kind != MethodKind::random) make_proposer(c, m, system, registry, c.seeds.front());
  return system;
}

}  // namespace mfal::campaign
