// `mfal replay DIR --counterexample K [--out FILE] [--top]`: re-runs
// counterexample K of counterexamples.json (at its level and evaluation
// seed, or on the top level with --top) and writes its trace, in the format
// of `mfal simulate --out`, to FILE or stdout.
#include "commands.hpp"

#include "campaign/plugin_folders.hpp"
#include "campaign/results.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "plugin/registry.hpp"

#include <cmath>
#include <iostream>

namespace mfal::cli {

namespace {

struct ReplayArgs {
  std::string dir, out;
  size_t index = 0;
  bool top = false;
};

int replay_command(const ReplayArgs &a) {
  namespace fs = std::filesystem;
  const campaign::CampaignRecord rec = campaign::load_results(a.dir);
  const auto list = config::load_json_file(fs::path(a.dir) / "counterexamples.json").at("counterexamples");
  if (a.index >= list.size())
    throw InputError("--counterexample: " + std::to_string(a.index) + " out of range (" + fs::path(a.dir).string() +
                     " holds " + std::to_string(list.size()) + " counterexamples, numbered from 0)");
  const auto &cx = list.at(a.index);
  const campaign::RunRecord *run = nullptr;
  for (const auto &r : rec.runs)
    if (r.label == cx.at("label").get<std::string>() && r.seed == cx.at("seed").get<uint64_t>()) run = &r;
  if (!run) throw InputError(fs::path(a.dir).string() + ": the journal of counterexample " + std::to_string(a.index) + " is missing");
  const auto &e = run->evaluations.at(cx.at("evaluation").get<size_t>());
  const plugin::Registry registry = campaign::results_registry(a.dir);  // what the run used
  campaign::System system(rec.campaign, registry);
  const uint32_t level = a.top ? system.top_level() : e.request.level;
  campaign::Trace trace;
  const auto r = system.evaluate(e.request.x, level, e.request.seed, &trace);
  nlohmann::json j = campaign::to_json(trace);
  j["level"] = level;
  j["simulator"] = system.simulator_id(level);
  j["robustness"] = r.robustness;
  j["predicates"] = r.predicates;
  const std::string text = j.dump() + "\n";
  if (a.out.empty()) std::cout << text;
  else campaign::write_file_atomic(a.out, text);
  std::cerr << "counterexample " << a.index << " (" << run->label << ", seed " << run->seed << ", evaluation " << e.index
            << ") replayed on level " << level << ": robustness " << r.robustness;
  if (level == e.request.level) std::cerr << (r.robustness == e.result.robustness ? " (identical to the journal)" : " (journal: " + std::to_string(e.result.robustness) + ")");
  std::cerr << "\n";
  return 0;
}

}  // namespace

void register_replay_command(CLI::App &app, Action &run) {
  auto args = std::make_shared<ReplayArgs>();
  auto *cmd = app.add_subcommand("replay", "Re-run a counterexample of a results folder and write its trace");
  cmd->add_option("dir", args->dir, "Results folder")->required();
  cmd->add_option("--counterexample,-k", args->index, "Index in counterexamples.json")->required();
  cmd->add_option("--out,-o", args->out, "Trace file (default: stdout)");
  cmd->add_flag("--top", args->top, "Replay on the top level instead of the level it was found on");
  cmd->callback([&run, args] { run = [args] { return replay_command(*args); }; });
}

}  // namespace mfal::cli
