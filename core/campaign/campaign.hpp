// A campaign as the user wrote it (schemas/campaign.schema.json), checked
// and with every default filled in. Pure data: nothing here loads a plugin;
// System (system.hpp) resolves the ids.
#pragma once

#include "campaign/input_signal.hpp"
#include "campaign/kinds.hpp"
#include "evaluation/failure.hpp"
#include "model/kernel_type.hpp"
#include "model/level_scale.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

struct PluginRef {
  std::string id;
  nlohmann::json config = nlohmann::json::object();  // merged into the manifest's
};

struct LevelSpec {
  std::string simulator;
  nlohmann::json config = nlohmann::json::object();
  std::optional<double> cost;  // default: the manifest's cost, else 1
  // Its place in the fidelity order; default: the manifest's fidelity, which
  // describes the manifest's own config, so a level that overrides it may
  // need its own.
  std::optional<int> fidelity;
  // "cost": "measured": calibrated at the start of a run (measured_cost.hpp),
  // which then sets `cost` to the figure; the campaign's JSON keeps "measured".
  bool measured_cost = false;
};

struct ParamSpec {
  std::string name;
  std::optional<double> lower, upper;  // default: the simulator's bounds
};

struct OptimizerSpec {
  int starts = 4;
  int candidates = 256;
  int max_evals = 100;
};

// A named configuration a method starts from ("name": "falsify": falsify.hpp).
enum class MethodPreset { none, falsify };

struct MethodSpec {
  MethodKind kind = MethodKind::mfbo;  // "name" in the file
  MethodPreset preset = MethodPreset::none;
  std::string label;          // default: "MF-BO", "BO", "random"
  std::string acquisition = "entropy-search";
  nlohmann::json acquisition_config = nlohmann::json::object();
  OptimizerSpec optimizer;
  // q: requests that may be outstanding at once; request i is decided from
  // the evaluations of requests 0..i-q, the ones in between are pending.
  int batch = 1;
  // The method's own initial design (points per level) and confirmation
  // rule; none: the campaign's. Methods compared at one total cost may need
  // different ones (a search that confirms by itself wants no top-level
  // design point and no confirmation runs of its lower-level failures).
  std::optional<std::vector<int>> initial_points;
  std::optional<ConfirmWhen> confirm;
  // The method's own search-iteration cap ("iterations" beside the name),
  // instead of budget.iterations.
  std::optional<int> iterations;
  // Where neither the method nor the campaign caps the iterations
  // (falsify): the cap is what the total cost pays for on the cheapest
  // level (so the total cost binds first), at most max_iterations_until_spent.
  bool iterations_until_spent = false;
  int max_iterations_until_spent = 0;
  // The method's total cost where the campaign gives none (falsify), in
  // top-level runs (times the top cost).
  std::optional<double> total_cost_top_runs;
  std::string pointer = "/method";  // where it is in the campaign file ("/methods/N")
};

struct ModelSpec {
  ModelType type = ModelType::whole;
  model::KernelType kernel = model::KernelType::Rbf;
  model::LevelScaleSetting level_scale = model::LevelScaleSetting::constant;
  model::LevelCut level_cut = model::LevelCut::none;
  RefitPolicy refit = RefitPolicy::always;
  int refit_every = 1;  // when_moved: 10 unless given
  double refit_gain = 0.5;  // when_moved: refit above this expected gain, in nats
  int restarts = 2;
  HyperparameterFit fit = HyperparameterFit::map;
  ModelApproximation approximation = ModelApproximation::automatic;
  int sparse_above = 500;     // auto: the sparse GP past this many observations
  int inducing_points = 256;  // sparse: at most this many inducing points
  int fit_points = 256;       // sparse: hyperparameters fitted on at most this many observations
};

struct InitialSpec {
  std::vector<int> points;  // per level, lowest first (filled to num_levels)
  bool nested = true;
  InitialDesign design = InitialDesign::lhs;
};

struct BudgetSpec {
  int iterations = 30;
  std::optional<double> cost;        // initial design + search
  std::optional<double> total_cost;  // every evaluation, confirmations included
};

// Where evaluations run and what a failed one means (campaign key "evaluation").
struct EvaluationSpec {
  Isolation isolation = Isolation::process;  // worker processes: crashes and hangs cost one evaluation
  std::optional<double> timeout;             // seconds per evaluation (worker processes only)
  // No "timeout" key: worker processes derive a deadline per level from its
  // first evaluations (WorkerPool); "timeout": null disables every deadline.
  bool automatic_timeout = true;
  // Seconds one proposal (acquisition plugin and optimiser, in this process)
  // may take before mfal stops (StallWatch); nothing: no limit.
  std::optional<double> proposal_timeout = 1800.0;
  evaluation::OnFailure on_failure = evaluation::OnFailure::skip;
};

struct Campaign {
  std::filesystem::path file;  // where it was read from (may be empty)
  nlohmann::json source;       // the document as written (results keep it for replay)
  std::string name, experiment, description;
  std::vector<LevelSpec> levels;  // lowest first
  std::optional<PluginRef> controller;
  PluginRef specification;
  std::optional<uint64_t> max_steps;
  std::vector<ParamSpec> params;  // empty: every simulator parameter
  std::map<std::string, double> fixed;
  std::vector<InputSpec> inputs;  // searched input signals, by name
  std::vector<MethodSpec> methods;  // at least one; labels distinct
  ModelSpec model;
  InitialSpec initial;
  BudgetSpec budget;
  std::vector<uint64_t> seeds;
  ConfirmWhen confirm = ConfirmWhen::end;
  double distinct_tolerance = 0.01;
  std::optional<size_t> confirm_limit;  // confirmation runs per run; none = no limit
  EvaluationSpec evaluation;
  std::filesystem::path output;
  std::vector<std::filesystem::path> plugin_folders;  // "plugins", through campaign_path

  uint32_t num_levels() const { return static_cast<uint32_t>(levels.size()); }
};

// The initial design and the confirmation rule method `m` runs with.
InitialSpec initial_of(const Campaign &c, const MethodSpec &m);
ConfirmWhen confirm_of(const Campaign &c, const MethodSpec &m);

// Reads, validates (schemas/campaign.schema.json, then the rules a schema cannot say) and fills
// defaults. Throws mfal::InputError naming the file and the JSON pointer.
Campaign load_campaign(const std::filesystem::path &file);
// The same for a document already in memory; `file` is for messages and the
// default name. A json object does not keep its keys' order: the searched
// parameters come sorted by name until order_params puts them in the order
// the user wrote (load_campaign does, from the file).
Campaign parse_campaign(const nlohmann::json &doc, const std::filesystem::path &file);
// Puts c.params in `order` (names not in it keep their place at the end).
void order_params(Campaign &c, const std::vector<std::string> &order);

// A path the campaign writes (a plugin folder, a policy file) as the file
// system sees it: relative paths start from the campaign file's folder, or
// from the working directory for a campaign given as data (no file).
std::filesystem::path campaign_path(const Campaign &c, const std::filesystem::path &path);

// The folder name of a method label (runs/<slug>/): its letters and digits
// in lower case, other runs of characters as one '-' ("MF-BO" → "mf-bo").
std::string slug(const std::string &label);

// How messages name a campaign file: its path, or "campaign" for one given
// as data (no file).
std::string file_label(const std::filesystem::path &file);
// The "file: /json/pointer: " prefix of a message about the campaign.
std::string where(const Campaign &c, const std::string &pointer);

// The campaign with every default written out (what summary.json records).
nlohmann::json to_json(const Campaign &c);
nlohmann::json to_json(const MethodSpec &m);

// The inputs that determine one run (method + seed): every field but the
// output folder, the other methods, the other seeds and the method's label.
nlohmann::json run_inputs(const Campaign &c, const MethodSpec &m, uint64_t seed);
// Identifies them: a journal written under another hash is another run
// (run_journal.hpp says when it can still be resumed).
std::string run_hash(const Campaign &c, const MethodSpec &m, uint64_t seed);

}  // namespace mfal::campaign
