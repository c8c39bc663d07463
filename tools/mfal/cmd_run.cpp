// `mfal run CAMPAIGN.json|FOLDER [--out DIR] [--resume] [--jobs N] [--quiet]`:
// runs a campaign (every method × seed) or a suite (every campaign file of
// a folder), writes the results and the report, prints the summary (for a
// suite, the paper's comparison table).
#include "commands.hpp"

#include "campaign/campaign.hpp"
#include "campaign/plugin_folders.hpp"
#include "campaign/report.hpp"
#include "campaign/results.hpp"
#include "campaign/runner.hpp"
#include "common/errors.hpp"
#include "plugin/registry.hpp"

#include <filesystem>
#include <iostream>

namespace mfal::cli {

namespace {

struct RunArgs {
  std::string path, out;
  bool resume = false, quiet = false;
  int jobs = 1;
};

int run_command(const RunArgs &a) {
  namespace fs = std::filesystem;
  if (a.jobs < 1) throw InputError("--jobs: must be at least 1");
  campaign::RunOptions options{a.resume, a.jobs, a.quiet};
  if (fs::is_directory(a.path)) {
    std::vector<campaign::Campaign> campaigns;
    for (const auto &file : campaign::campaign_files(a.path)) campaigns.push_back(campaign::load_campaign(file));
    const plugin::Registry registry = campaign::campaign_registry(campaigns);
    const fs::path out = a.out.empty() ? fs::path("results") / fs::path(a.path).lexically_normal().filename() : fs::path(a.out);
    const auto records = campaign::run_suite(campaigns, registry, out, options);
    campaign::write_file_atomic(out / "suite.json", campaign::suite_json(records).dump(2) + "\n");
    campaign::write_report(out, out / "report.html");
    std::cout << campaign::suite_table(records);
    std::cout << "results: " << out.string() << "/<campaign>/; table: " << (out / "suite.json").string() << "\n";
    std::cout << "report:  " << (out / "report.html").string() << "  (open it in a browser)\n";
    return 0;
  }
  const campaign::Campaign c = campaign::load_campaign(a.path);
  const plugin::Registry registry = campaign::campaign_registry({c});
  const fs::path out = a.out.empty() ? c.output : fs::path(a.out);
  const auto record = campaign::run_campaign(c, registry, out, options);
  campaign::write_report(out, out / "report.html");
  std::cout << campaign::summary_text(record, campaign::campaign_summary(record), out);
  std::cout << "report:  " << (out / "report.html").string() << "  (open it in a browser)\n";
  return 0;
}

}  // namespace

void register_run_command(CLI::App &app, Action &run) {
  auto args = std::make_shared<RunArgs>();
  auto *cmd = app.add_subcommand("run", "Run a campaign file, or every campaign file of a folder (a suite)");
  cmd->add_option("campaign", args->path, "Campaign JSON file, or a folder of them")->required();
  cmd->add_option("--out", args->out, "Results folder (default: the campaign's 'output'; for a folder results/<folder>)");
  cmd->add_flag("--resume", args->resume, "Continue the runs recorded in the results folder's journals");
  cmd->add_option("--jobs,-j", args->jobs, "Runs (method × seed) executed in parallel");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress on stderr");
  cmd->callback([&run, args] { run = [args] { return run_command(*args); }; });
}

}  // namespace mfal::cli
