#include "campaign/campaign.hpp"

#include "campaign/falsify.hpp"
#include "campaign/seeds.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "config/schemas.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

namespace mfal::campaign {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::filesystem::path &file, const std::string &pointer, const std::string &what) {
  throw InputError(file_label(file) + ": " + pointer + ": " + what);
}

PluginRef plugin_ref(const json &v, const char *default_id) {
  PluginRef r;
  if (v.is_string()) {
    r.id = v.get<std::string>();
    return r;
  }
  r.id = v.value("id", std::string(default_id));
  if (v.contains("config")) r.config = v.at("config");
  return r;
}

MethodSpec parse_method(const json &written, size_t levels) {
  const json v = written.is_string() ? json{{"name", written}} : written;  // "method": "falsify"
  MethodSpec m;
  static const std::map<MethodKind, std::string> labels{
      {MethodKind::mfbo, "MF-BO"}, {MethodKind::bo, "BO"}, {MethodKind::random, "random"}};
  // The schema allows only the three kinds and "falsify".
  if (v.value("name", std::string()) == "falsify") {
    m = falsify_method(levels);
  } else {
    if (v.contains("name")) m.kind = *parse_method_kind(v.at("name").get<std::string>());
    m.label = labels.at(m.kind);
  }
  m.label = v.value("label", m.label);
  if (v.contains("acquisition") && v.at("acquisition").get<std::string>() != m.acquisition) {
    m.acquisition = v.at("acquisition").get<std::string>();
    m.acquisition_config = json::object();  // a preset's keys are its own acquisition's
  }
  if (v.contains("acquisition_config")) {  // a preset's keys stay unless written again
    if (!m.acquisition_config.is_object()) m.acquisition_config = json::object();
    m.acquisition_config.merge_patch(v.at("acquisition_config"));
  }
  m.batch = v.value("batch", m.batch);
  if (v.contains("initial_points")) m.initial_points = v.at("initial_points").get<std::vector<int>>();
  if (v.contains("confirm")) m.confirm = *parse_confirm_when(v.at("confirm").get<std::string>());  // schema: one of three
  if (v.contains("iterations")) m.iterations = v.at("iterations").get<int>();
  if (v.contains("optimizer")) {
    const json &o = v.at("optimizer");
    m.optimizer.starts = o.value("starts", m.optimizer.starts);
    m.optimizer.candidates = o.value("candidates", m.optimizer.candidates);
    m.optimizer.max_evals = o.value("max_evals", m.optimizer.max_evals);
  }
  return m;
}

// The names of /space/params in the order the file writes them
// (nlohmann::json sorts keys; the order is the user's, so results keep it).
std::vector<std::string> written_param_order(const std::filesystem::path &file) {
  std::ifstream in(file);
  const auto doc = nlohmann::ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  std::vector<std::string> names;
  if (doc.is_object() && doc.contains("space") && doc.at("space").is_object() && doc.at("space").contains("params") &&
      doc.at("space").at("params").is_object())
    for (const auto &item : doc.at("space").at("params").items()) names.push_back(item.key());
  return names;
}

}  // namespace

namespace {

InputSpec parse_input(const std::filesystem::path &file, const std::string &name, const json &u) {
  InputSpec in;
  in.name = name;
  if (u.contains("lower")) in.lower = u.at("lower").get<double>();
  if (u.contains("upper")) in.upper = u.at("upper").get<double>();
  if (in.lower && in.upper && !(*in.lower < *in.upper))
    fail(file, "/space/inputs/" + name, "lower must be less than upper");
  if (u.value("shape", std::string("piecewise-constant")) == "piecewise-linear")
    in.shape = SignalShape::piecewise_linear;
  if (u.contains("control_points")) in.control_points = u.at("control_points").get<size_t>();
  if (u.contains("segment")) in.segment = u.at("segment").get<double>();
  if (u.contains("min_dwell")) in.min_dwell = u.at("min_dwell").get<double>();
  if (u.contains("horizon")) in.horizon = u.at("horizon").get<double>();
  if (u.value("switch_times", std::string("grid")) == "searched") in.switch_times = SwitchTimes::searched;
  return in;
}

}  // namespace

Campaign load_campaign(const std::filesystem::path &file) {
  Campaign c = parse_campaign(config::load_json_file(file), file);
  order_params(c, written_param_order(file));
  return c;
}

void order_params(Campaign &c, const std::vector<std::string> &order) {
  auto rank = [&](const ParamSpec &p) {
    return static_cast<size_t>(std::find(order.begin(), order.end(), p.name) - order.begin());
  };
  std::stable_sort(c.params.begin(), c.params.end(),
                   [&](const ParamSpec &a, const ParamSpec &b) { return rank(a) < rank(b); });
}

Campaign parse_campaign(const json &doc, const std::filesystem::path &file) {
  config::schema("campaign").check(doc, file_label(file));

  Campaign c;
  c.file = file;
  c.source = doc;
  c.name = doc.value("name", file.empty() ? std::string("campaign") : file.stem().string());
  // The name becomes a folder (results/<name>, a suite's <out>/<name>): one
  // path component that stays where it is put.
  if (c.name == "." || c.name == ".." || c.name.find_first_of("/\\") != std::string::npos ||
      std::any_of(c.name.begin(), c.name.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; }))
    fail(file, doc.contains("name") ? "/name" : "(root)",
         "campaign name " + json(c.name).dump() +
             " cannot be a folder name (no '/', '\\', control characters, '.' or '..'; it names the results folder)");
  c.experiment = doc.value("experiment", c.name);
  c.description = doc.value("description", std::string());

  const json &sys = doc.at("system");
  for (const json &l : sys.at("levels")) {
    LevelSpec level;
    if (l.is_string()) {
      level.simulator = l.get<std::string>();
    } else {
      level.simulator = l.at("simulator").get<std::string>();
      if (l.contains("config")) level.config = l.at("config");
      if (l.contains("cost")) {
        if (l.at("cost").is_string()) level.measured_cost = true;  // the schema allows only "measured"
        else level.cost = l.at("cost").get<double>();
      }
      if (l.contains("fidelity")) level.fidelity = l.at("fidelity").get<int>();
    }
    c.levels.push_back(std::move(level));
  }
  if (sys.contains("controller") && !sys.at("controller").is_null()) c.controller = plugin_ref(sys.at("controller"), "");
  c.specification = plugin_ref(sys.at("specification"), "stl");
  if (sys.is_object() && sys.at("specification").is_object() && sys.at("specification").contains("formula"))
    c.specification.config["formula"] = sys.at("specification").at("formula");
  if (sys.contains("max_steps")) c.max_steps = sys.at("max_steps").get<uint64_t>();

  if (doc.contains("space")) {
    const json &space = doc.at("space");
    if (space.contains("params"))
      for (const auto &[name, b] : space.at("params").items()) {
        ParamSpec p{name, std::nullopt, std::nullopt};
        if (b.contains("lower")) p.lower = b.at("lower").get<double>();
        if (b.contains("upper")) p.upper = b.at("upper").get<double>();
        if (p.lower && p.upper && !(*p.lower < *p.upper))
          fail(file, "/space/params/" + name, "lower must be less than upper");
        c.params.push_back(std::move(p));
      }
    if (space.contains("fixed"))
      for (const auto &[name, v] : space.at("fixed").items()) {
        for (const auto &p : c.params)
          if (p.name == name) fail(file, "/space/fixed/" + name, "'" + name + "' is both searched and fixed");
        c.fixed[name] = v.get<double>();
      }
    if (space.contains("inputs"))
      for (const auto &[name, u] : space.at("inputs").items()) c.inputs.push_back(parse_input(file, name, u));
  }

  if (doc.contains("method") && doc.contains("methods"))
    fail(file, "/methods", "give either 'method' or 'methods', not both");
  if (doc.contains("methods")) {
    for (const json &m : doc.at("methods")) {
      c.methods.push_back(parse_method(m, c.levels.size()));
      c.methods.back().pointer = "/methods/" + std::to_string(c.methods.size() - 1);
    }
  } else {
    c.methods.push_back(parse_method(doc.value("method", json::object()), c.levels.size()));
  }
  std::set<std::string> labels;
  std::map<std::string, std::string> folders;  // runs/<slug(label)>: by folder, the label that has it
  for (size_t i = 0; i < c.methods.size(); ++i) {
    const std::string &label = c.methods[i].label;
    if (!labels.insert(label).second)
      fail(file, "/methods/" + std::to_string(i) + "/label", "label '" + label + "' is used twice");
    const auto [was, fresh] = folders.emplace(slug(label), label);
    if (!fresh)
      fail(file, "/methods/" + std::to_string(i) + "/label",
           "label '" + label + "' and label '" + was->second + "' both name the results folder runs/" + was->first +
               "; choose labels that differ in their letters or digits");
  }

  if (doc.contains("model")) {
    const json &m = doc.at("model");
    if (m.contains("type")) c.model.type = *parse_model_type(m.at("type").get<std::string>());  // schema: one of two
    if (m.contains("kernel")) c.model.kernel = model::parse_kernel_type(m.at("kernel").get<std::string>());  // schema: one of two
    if (m.contains("level_scale"))
      c.model.level_scale = model::parse_level_scale_setting(m.at("level_scale").get<std::string>());  // schema: one of three
    if (m.contains("level_cut")) c.model.level_cut = model::parse_level_cut(m.at("level_cut").get<std::string>());  // schema: one of three
    if (c.model.level_cut != model::LevelCut::none && c.model.level_scale == model::LevelScaleSetting::automatic)
      fail(file, "/model/level_cut",
           std::string("\"") + model::level_cut_name(c.model.level_cut) +
               "\" needs a fixed level_scale (\"constant\" or \"linear\"), not \"auto\"");
    if (m.contains("refit")) c.model.refit = *parse_refit_policy(m.at("refit").get<std::string>());  // schema: one of two
    if (c.model.refit == RefitPolicy::when_moved) c.model.refit_every = 10;
    c.model.refit_every = m.value("refit_every", c.model.refit_every);
    c.model.refit_gain = m.value("refit_gain", c.model.refit_gain);
    c.model.restarts = m.value("restarts", c.model.restarts);
    if (m.contains("fit")) c.model.fit = *parse_hyperparameter_fit(m.at("fit").get<std::string>());  // schema: one of two
    if (m.contains("approximation"))
      c.model.approximation = *parse_model_approximation(m.at("approximation").get<std::string>());  // schema: one of three
    c.model.sparse_above = m.value("sparse_above", c.model.sparse_above);
    c.model.inducing_points = m.value("inducing_points", c.model.inducing_points);
    c.model.fit_points = m.value("fit_points", c.model.fit_points);
  }

  const json initial = doc.value("initial", json::object());
  c.initial.nested = initial.value("nested", c.initial.nested);
  if (initial.contains("design"))
    c.initial.design = *parse_initial_design(initial.at("design").get<std::string>());  // schema: one of two
  if (initial.contains("points")) {
    c.initial.points = initial.at("points").get<std::vector<int>>();
  } else {
    c.initial.points.assign(c.levels.size(), 0);
    int n = 3;
    for (size_t i = c.levels.size(); i-- > 0; n *= 2) c.initial.points[i] = n;
  }
  auto check_points = [&](const std::vector<int> &points, const std::string &pointer) {
    if (points.size() != c.levels.size())
      fail(file, pointer,
           "expected one count per level (" + std::to_string(c.levels.size()) + "), got " +
               std::to_string(points.size()));
    if (c.initial.nested)
      for (size_t i = 1; i < points.size(); ++i)
        if (points[i] > points[i - 1])
          fail(file, pointer + "/" + std::to_string(i),
               "a nested design needs no more points on a level than on the level below");
  };
  check_points(c.initial.points, "/initial/points");
  for (const auto &m : c.methods)
    if (m.initial_points) check_points(*m.initial_points, m.pointer + "/initial_points");

  if (doc.contains("budget")) {
    const json &b = doc.at("budget");
    c.budget.iterations = b.value("iterations", c.budget.iterations);
    if (b.contains("cost") && !b.at("cost").is_null()) c.budget.cost = b.at("cost").get<double>();
    if (b.contains("total_cost") && !b.at("total_cost").is_null())
      c.budget.total_cost = b.at("total_cost").get<double>();
  }

  const bool iterations_written = doc.contains("budget") && doc.at("budget").contains("iterations");
  for (auto &m : c.methods)
    if (m.preset == MethodPreset::falsify) {
      m.iterations_until_spent = !iterations_written && !m.iterations;
      m.max_iterations_until_spent = kFalsifyMaxIterations;
      if (!c.budget.total_cost) m.total_cost_top_runs = kFalsifyTopRuns;
    }

  if (!doc.contains("seeds")) {
    c.seeds = {0};
  } else if (doc.at("seeds").is_number_integer()) {
    for (uint64_t s = 0; s < doc.at("seeds").get<uint64_t>(); ++s) c.seeds.push_back(s);
  } else {
    c.seeds = doc.at("seeds").get<std::vector<uint64_t>>();
    std::set<uint64_t> seen;
    for (size_t i = 0; i < c.seeds.size(); ++i)
      if (!seen.insert(c.seeds[i]).second)
        fail(file, "/seeds/" + std::to_string(i), "seed " + std::to_string(c.seeds[i]) + " is listed twice");
  }
  if (doc.contains("confirm")) c.confirm = *parse_confirm_when(doc.at("confirm").get<std::string>());  // schema: one of three
  c.distinct_tolerance = doc.value("distinct_tolerance", c.distinct_tolerance);
  if (doc.contains("confirm_limit") && !doc.at("confirm_limit").is_null())
    c.confirm_limit = doc.at("confirm_limit").get<size_t>();
  if (doc.contains("evaluation")) {
    const json &ev = doc.at("evaluation");
    if (ev.contains("isolation")) c.evaluation.isolation = *parse_isolation(ev.at("isolation").get<std::string>());  // schema: one of three
    if (ev.contains("timeout")) c.evaluation.automatic_timeout = false;
    if (ev.contains("timeout") && !ev.at("timeout").is_null()) {
      c.evaluation.timeout = ev.at("timeout").get<double>();
      if (c.evaluation.isolation == Isolation::in_process)
        fail(file, "/evaluation/timeout", "a timeout needs worker processes (isolation \"process\" or \"exec\"): an evaluation in this process cannot be stopped");
    }
    if (ev.contains("proposal_timeout"))
      c.evaluation.proposal_timeout =
          ev.at("proposal_timeout").is_null() ? std::nullopt : std::optional<double>(ev.at("proposal_timeout").get<double>());
    if (ev.value("on_failure", std::string("skip")) == "counterexample")
      c.evaluation.on_failure = evaluation::OnFailure::counterexample;
  }
  // Like every other path in a campaign, "output" is relative to the file;
  // the default folder is the working directory's results/<name>.
  c.output = doc.contains("output") ? campaign_path(c, doc.at("output").get<std::string>())
                                    : std::filesystem::path("results") / c.name;
  if (doc.contains("plugins"))
    for (const json &folder : doc.at("plugins")) c.plugin_folders.push_back(campaign_path(c, folder.get<std::string>()));
  return c;
}

std::string slug(const std::string &label) {
  std::string s;
  for (char ch : label) {
    if (std::isalnum(static_cast<unsigned char>(ch))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s.empty() ? "run" : s;
}

std::string file_label(const std::filesystem::path &file) { return file.empty() ? "campaign" : file.string(); }

std::string where(const Campaign &c, const std::string &pointer) { return file_label(c.file) + ": " + pointer + ": "; }

std::filesystem::path campaign_path(const Campaign &c, const std::filesystem::path &path) {
  if (path.is_absolute()) return path.lexically_normal();
  const auto base = c.file.empty() ? std::filesystem::current_path() : std::filesystem::absolute(c.file).parent_path();
  return (base / path).lexically_normal();
}

InitialSpec initial_of(const Campaign &c, const MethodSpec &m) {
  InitialSpec i = c.initial;
  if (m.initial_points) i.points = *m.initial_points;
  return i;
}

ConfirmWhen confirm_of(const Campaign &c, const MethodSpec &m) { return m.confirm.value_or(c.confirm); }

json to_json(const MethodSpec &m) {
  json j = {{"name", to_string(m.kind)},
          {"label", m.label},
          {"acquisition", m.acquisition},
          {"acquisition_config", m.acquisition_config},
          {"optimizer",
           {{"starts", m.optimizer.starts},
            {"candidates", m.optimizer.candidates},
            {"max_evals", m.optimizer.max_evals}}},
          {"batch", m.batch}};
  // Only when given, so the run hashes of methods without them stay as they were.
  if (m.initial_points) j["initial_points"] = *m.initial_points;
  if (m.confirm) j["confirm"] = to_string(*m.confirm);
  if (m.preset == MethodPreset::falsify) j["preset"] = "falsify";
  if (m.iterations) j["iterations"] = *m.iterations;
  if (m.iterations_until_spent)
    j["iterations"] = "until the total cost is spent, at most " + std::to_string(m.max_iterations_until_spent);
  if (m.total_cost_top_runs) j["total_cost_top_runs"] = *m.total_cost_top_runs;
  return j;
}

namespace {

json inputs_json(const std::vector<InputSpec> &inputs) {
  json out = json::object();
  for (const auto &u : inputs) {
    json j{{"shape", to_string(u.shape)}};
    if (u.lower) j["lower"] = *u.lower;
    if (u.upper) j["upper"] = *u.upper;
    if (u.control_points) j["control_points"] = *u.control_points;
    if (u.segment) j["segment"] = *u.segment;
    if (u.min_dwell) j["min_dwell"] = *u.min_dwell;
    if (u.horizon) j["horizon"] = *u.horizon;
    // Written only when searched, so a grid campaign's record (and hash)
    // is what it was before the key existed.
    if (u.switch_times == SwitchTimes::searched) j["switch_times"] = to_string(u.switch_times);
    out[u.name] = j;
  }
  return out;
}

// Everything but the output folder, the methods and the seeds.
json system_json(const Campaign &c) {
  json levels = json::array();
  for (const auto &l : c.levels) {
    json j{{"simulator", l.simulator}, {"config", l.config}};
    if (l.measured_cost) j["cost"] = "measured";  // the figure is the run's, not the campaign's
    else if (l.cost) j["cost"] = *l.cost;
    if (l.fidelity) j["fidelity"] = *l.fidelity;
    levels.push_back(j);
  }
  json sys{{"levels", levels},
           {"specification", {{"id", c.specification.id}, {"config", c.specification.config}}}};
  sys["controller"] = c.controller ? json{{"id", c.controller->id}, {"config", c.controller->config}} : json(nullptr);
  if (c.max_steps) sys["max_steps"] = *c.max_steps;
  json params = json::array();
  for (const auto &p : c.params) {
    json j{{"name", p.name}};
    if (p.lower) j["lower"] = *p.lower;
    if (p.upper) j["upper"] = *p.upper;
    params.push_back(j);
  }
  json out{{"system", sys},
          {"space", {{"params", params}, {"fixed", c.fixed}}},
          {"model",
           {{"type", to_string(c.model.type)},
            {"kernel", model::kernel_name(c.model.kernel)},
            {"refit_every", c.model.refit_every},
            {"restarts", c.model.restarts},
            {"fit", to_string(c.model.fit)}}},
          {"initial", {{"points", c.initial.points}, {"nested", c.initial.nested}, {"design", to_string(c.initial.design)}}},
          {"budget", {{"iterations", c.budget.iterations}, {"cost", c.budget.cost ? json(*c.budget.cost) : json()}}},
          {"confirm", to_string(c.confirm)},
          {"distinct_tolerance", c.distinct_tolerance}};
  if (!c.inputs.empty()) out["space"]["inputs"] = inputs_json(c.inputs);
  // Only when given, so the run hashes of campaigns without it stay as they were.
  if (c.confirm_limit) out["confirm_limit"] = *c.confirm_limit;
  if (c.budget.total_cost) out["budget"]["total_cost"] = *c.budget.total_cost;
  if (c.model.level_scale != model::LevelScaleSetting::constant)
    out["model"]["level_scale"] = model::level_scale_setting_name(c.model.level_scale);
  if (c.model.level_cut != model::LevelCut::none) out["model"]["level_cut"] = model::level_cut_name(c.model.level_cut);
  if (c.model.refit == RefitPolicy::when_moved) {
    out["model"]["refit"] = to_string(c.model.refit);
    out["model"]["refit_gain"] = c.model.refit_gain;
  }
  // The approximation only when it differs from the default: a campaign
  // that never reaches sparse_above keeps its run hash.
  const ModelSpec defaults;
  if (c.model.approximation != defaults.approximation || c.model.sparse_above != defaults.sparse_above ||
      c.model.inducing_points != defaults.inducing_points || c.model.fit_points != defaults.fit_points) {
    out["model"]["approximation"] = to_string(c.model.approximation);
    out["model"]["sparse_above"] = c.model.sparse_above;
    out["model"]["inducing_points"] = c.model.inducing_points;
    out["model"]["fit_points"] = c.model.fit_points;
  }
  // The failure rule changes the run's decisions; isolation and timeout do
  // not (a run may be resumed with another isolation).
  if (c.evaluation.on_failure != evaluation::OnFailure::skip) out["evaluation"] = {{"on_failure", "counterexample"}};
  return out;
}

}  // namespace

json to_json(const Campaign &c) {
  json j = system_json(c);
  j["name"] = c.name;
  j["experiment"] = c.experiment;
  j["description"] = c.description;
  j["methods"] = json::array();
  for (const auto &m : c.methods) j["methods"].push_back(to_json(m));
  j["seeds"] = c.seeds;
  j["evaluation"] = {{"isolation", to_string(c.evaluation.isolation)},
                     {"timeout", c.evaluation.timeout ? json(*c.evaluation.timeout) : json()},
                     {"on_failure", c.evaluation.on_failure == evaluation::OnFailure::skip ? "skip" : "counterexample"}};
  j["output"] = c.output.string();
  return j;
}

json run_inputs(const Campaign &c, const MethodSpec &m, uint64_t seed) {
  json j = system_json(c);
  j["method"] = to_json(m);
  j["method"].erase("label");
  // q = 1 is the sequential search every journal before batches ran: its
  // hash stays as it was, so those journals still resume.
  if (m.batch == 1) j["method"].erase("batch");
  j["seed"] = seed;
  return j;
}

std::string run_hash(const Campaign &c, const MethodSpec &m, uint64_t seed) {
  return hex64(fnv1a64(run_inputs(c, m, seed).dump()));
}

}  // namespace mfal::campaign
