// `mfal evaluate CAMPAIGN.json --level I [--param NAME=VALUE]... [--seed S]
// [--trace FILE]`: one evaluation of the campaign's system, as JSON, so that
// scripts and other optimisers can use mfal's systems directly. Searched
// parameters not given take the simulator's default value, an input's
// control points and switches their lower bounds. It runs as
// `mfal run` evaluates (the campaign's evaluation.isolation and timeout: an
// mfal-worker process by default), so a crash or a hang is a failed
// evaluation ("status": "failed", its reason and message naming the call
// and the plugin; exit 1), not the end of mfal.
#include "commands.hpp"

#include "campaign/campaign.hpp"
#include "campaign/plugin_folders.hpp"
#include "campaign/results.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "evaluation/make_evaluator.hpp"
#include "plugin/registry.hpp"

#include <iostream>

namespace mfal::cli {

namespace {

struct EvaluateArgs {
  std::string campaign, trace;
  int level = -1;
  std::vector<std::string> params;
  uint64_t seed = 0;
};

int evaluate_command(const EvaluateArgs &a) {
  const campaign::Campaign c = campaign::load_campaign(a.campaign);
  const plugin::Registry registry = campaign::campaign_registry({c});
  campaign::System system(c, registry);
  const auto &space = system.space();
  if (a.level < 0 || static_cast<uint32_t>(a.level) >= system.num_levels())
    throw InputError("--level: must be 0.." + std::to_string(system.num_levels() - 1) + " (0 = lowest fidelity)");
  // The simulator's own parameters first, then the inputs' control points
  // and switches, which have no default: their lower bounds, as `mfal
  // simulate` holds an input not given.
  std::vector<double> x;
  for (size_t i = 0; i < space.dim(); ++i) x.push_back(i < space.index.size() ? space.base[space.index[i]] : space.lower[i]);
  for (const auto &p : a.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos) throw InputError("--param '" + p + "': expected NAME=VALUE");
    const std::string name = p.substr(0, eq);
    auto it = std::find(space.names.begin(), space.names.end(), name);
    if (it == space.names.end()) {
      std::string known;
      for (const auto &n : space.names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--param '" + p + "': '" + name + "' is not a searched parameter (searched: " + known + ")");
    }
    try {
      size_t used = 0;
      x[static_cast<size_t>(it - space.names.begin())] = std::stod(p.substr(eq + 1), &used);
      if (used != p.size() - eq - 1) throw std::invalid_argument("trailing characters");
    } catch (const std::exception &) {
      throw InputError("--param '" + p + "': '" + p.substr(eq + 1) + "' is not a number");
    }
  }
  campaign::Trace trace;
  const uint32_t level = static_cast<uint32_t>(a.level);
  const auto evaluator = evaluation::make_evaluator(c, registry, system);
  auto r = evaluation::evaluate(*evaluator, {0, x, level, a.seed});
  if (!r.ok()) {
    std::cout << nlohmann::json{{"level", level},
                                {"simulator", system.simulator_id(level)},
                                {"seed", a.seed},
                                {"status", "failed"},
                                {"failure",
                                 {{"reason", evaluation::to_string(r.failure->reason)}, {"message", r.failure->message}}}}
                     .dump(2)
              << "\n";
    std::cerr << "mfal: the evaluation failed (" << evaluation::to_string(r.failure->reason)
              << "): " << r.failure->message << "\n";
    return 1;
  }
  // The trace is recorded here, once the isolated evaluation showed this
  // point is safe to run in this process (the same result: evaluations are
  // deterministic).
  if (!a.trace.empty()) r = system.evaluate(x, level, a.seed, &trace);
  nlohmann::json params = nlohmann::json::object();
  const auto full = space.full(x);
  for (size_t i = 0; i < full.size(); ++i) params[space.all_names[i]] = full[i];
  for (size_t i = space.index.size(); i < space.dim(); ++i) params[space.names[i]] = x[i];
  nlohmann::json preds = nlohmann::json::array();
  for (size_t i = 0; i < r.predicates.size(); ++i)
    preds.push_back({{"predicate", system.specification().predicate_texts.at(i)}, {"robustness", r.predicates[i]}});
  if (!a.trace.empty()) campaign::write_file_atomic(a.trace, campaign::to_json(trace).dump() + "\n");
  std::cout << nlohmann::json{{"level", level},
                              {"simulator", system.simulator_id(level)},
                              {"seed", a.seed},
                              {"status", "ok"},
                              {"params", params},
                              {"robustness", r.robustness},
                              {"falsified", r.robustness < 0.0},
                              {"predicates", preds},
                              {"steps", r.steps},
                              {"cost", r.cost},
                              {"wall_time", r.wall_time}}
                   .dump(2)
            << "\n";
  return 0;
}

}  // namespace

void register_evaluate_command(CLI::App &app, Action &run) {
  auto args = std::make_shared<EvaluateArgs>();
  auto *cmd = app.add_subcommand("evaluate", "Evaluate one configuration of a campaign's system at one level (JSON)");
  cmd->add_option("campaign", args->campaign, "Campaign JSON file")->required();
  cmd->add_option("--level", args->level, "Fidelity level, 0 = lowest")->required();
  cmd->add_option("--param", args->params, "NAME=VALUE of a searched parameter (repeatable)");
  cmd->add_option("--seed", args->seed, "Evaluation seed (default 0)")->check(seed_validator());
  cmd->add_option("--trace", args->trace, "Also write the episode's trace to this file");
  cmd->callback([&run, args] { run = [args] { return evaluate_command(*args); }; });
}

}  // namespace mfal::cli
