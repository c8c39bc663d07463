// `mfal simulate`: one trajectory of a simulator plugin, driven by a list of
// actions or by a controller plugin, and its input signals (ABI 1.4) by
// their control points, written as the trace JSON every other command reads
// (campaign::to_json: observations with the initial one first, actions,
// rewards, terminated_at = the 1-based terminating step or null, truncated,
// signals and signal_values, params, time_step, input_names and inputs).
#include "commands.hpp"

#include "campaign/input_signal.hpp"
#include "campaign/system.hpp"
#include "common/errors.hpp"
#include "config/json_file.hpp"
#include "config/output_file.hpp"
#include "plugin/registry.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace mfal::cli {
namespace {

using nlohmann::json;

struct SimulateOptions {
  std::string simulator, controller, actions_file, out_file;
  std::string config = "{}", controller_config = "{}";
  std::vector<std::string> params, inputs;
  uint64_t seed = 0;
  std::optional<uint64_t> steps;
};

// NAME=VALUE pairs onto the simulator's default parameter vector.
std::vector<double> parameter_vector(const sdk::SimulatorDescription &d, const std::vector<std::string> &assignments) {
  std::vector<double> values;
  for (const auto &p : d.params) values.push_back(p.default_value);
  for (const auto &a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw InputError("--param " + a + ": expected NAME=VALUE");
    const std::string name = a.substr(0, eq), text = a.substr(eq + 1);
    size_t i = 0;
    while (i < d.params.size() && d.params[i].name != name) ++i;
    if (i == d.params.size()) {
      std::string known;
      for (const auto &p : d.params) known += (known.empty() ? "" : ", ") + p.name;
      throw InputError("--param " + a + ": unknown parameter '" + name + "' (known: " + known + ")");
    }
    char *end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError("--param " + a + ": '" + text + "' is not a finite number");
    values[i] = v;
  }
  return values;
}

// The actions file: a JSON array, one action per step (a number for a
// discrete or one-dimensional action, an array of numbers for a vector).
std::vector<std::vector<double>> read_actions(const std::string &file, const sdk::Layout &layout) {
  const json doc = config::load_json_file(file);
  if (!doc.is_array()) throw InputError(file + ": /: expected an array of actions, one per step");
  const size_t dim = layout.action_dim();
  std::vector<std::vector<double>> actions;
  for (size_t k = 0; k < doc.size(); ++k) {
    const std::string where = file + ": /" + std::to_string(k);
    const json &a = doc[k];
    std::vector<double> row;
    if (a.is_number()) row.push_back(a.get<double>());
    else if (a.is_array())
      for (size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number()) throw InputError(where + "/" + std::to_string(i) + ": expected a number");
        row.push_back(a[i].get<double>());
      }
    else throw InputError(where + ": expected a number or an array of numbers");
    if (row.size() != dim)
      throw InputError(where + ": expected " + std::to_string(dim) + " action value(s), got " + std::to_string(row.size()));
    for (double v : row)
      if (!std::isfinite(v)) throw InputError(where + ": the action is not finite");
    if (layout.discrete && (row[0] != std::floor(row[0]) || row[0] < 0 || row[0] >= double(layout.num_actions)))
      throw InputError(where + ": a discrete action must be an integer in [0, " + std::to_string(layout.num_actions) + ")");
    actions.push_back(std::move(row));
  }
  return actions;
}

// One input signal as --input gives it and the values to hold it at.
struct GivenInput {
  campaign::InputSpec spec;
  std::vector<double> points;
};

double parse_number(const std::string &text, const std::string &where) {
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(where + ": '" + text + "' is not a finite number");
  return v;
}

// NAME=[linear:]V0,V1,... for each of the simulator's input signals: the
// control points spread evenly over the run (piecewise constant unless
// "linear:"), each inside the signal's declared range.
std::vector<campaign::InputSignal> input_signals(const sdk::SimulatorDescription &d, const std::vector<std::string> &given,
                                                 double horizon, std::vector<double> &points,
                                                 std::vector<size_t> &offsets) {
  std::vector<GivenInput> parsed;
  for (const auto &a : given) {
    const std::string where = "--input " + a;
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw InputError(where + ": expected NAME=V0,V1,... (or NAME=linear:V0,V1,...)");
    GivenInput g;
    g.spec.name = a.substr(0, eq);
    if (std::none_of(d.inputs.begin(), d.inputs.end(), [&](const auto &u) { return u.name == g.spec.name; })) {
      std::string known;
      for (const auto &u : d.inputs) known += (known.empty() ? "" : ", ") + u.name;
      throw InputError(where + ": unknown input signal '" + g.spec.name + "' (known: " + known + ")");
    }
    if (std::any_of(parsed.begin(), parsed.end(), [&](const auto &p) { return p.spec.name == g.spec.name; }))
      throw InputError(where + ": input signal '" + g.spec.name + "' given twice");
    std::string list = a.substr(eq + 1);
    const std::string linear = "linear:";
    if (list.rfind(linear, 0) == 0) {
      g.spec.shape = campaign::SignalShape::piecewise_linear;
      list = list.substr(linear.size());
    }
    for (size_t start = 0;;) {
      const size_t comma = list.find(',', start);
      g.points.push_back(parse_number(list.substr(start, comma - start), where));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    g.spec.control_points = g.points.size();
    parsed.push_back(std::move(g));
  }
  std::vector<campaign::InputSignal> out;
  for (const auto &u : d.inputs) {
    const auto g = std::find_if(parsed.begin(), parsed.end(), [&](const auto &p) { return p.spec.name == u.name; });
    // An input not given holds its lower bound, as the simulator starts it.
    GivenInput held{{u.name}, {u.lower}};
    held.spec.control_points = 1;
    const GivenInput &use = g == parsed.end() ? held : *g;
    for (size_t j = 0; j < use.points.size(); ++j)
      if (use.points[j] < u.lower || use.points[j] > u.upper)
        throw InputError("--input " + u.name + ": value " + std::to_string(j) + " (" + std::to_string(use.points[j]) +
                         ") leaves the signal's range [" + std::to_string(u.lower) + ", " + std::to_string(u.upper) + "]");
    try {
      out.emplace_back(use.spec, u.lower, u.upper, horizon);
    } catch (const InputError &e) {
      throw InputError("--input " + u.name + ": " + e.what());
    }
    offsets.push_back(points.size());
    points.insert(points.end(), use.points.begin(), use.points.end());
  }
  return out;
}

json parse_object(const std::string &text, const std::string &option) {
  json j = config::parse_json(text, option);
  if (!j.is_object()) throw InputError(option + ": expected a JSON object");
  return j;
}

void write_output(const json &trace, const std::string &out_file) {
  if (out_file.empty() || out_file == "-") {
    std::cout << trace.dump() << "\n";
    return;
  }
  config::write_file_atomic(out_file, trace.dump() + "\n");
}

int simulate(const SimulateOptions &o) {
  if (!o.actions_file.empty() && !o.controller.empty())
    throw InputError("give one of --actions FILE and --controller ID, not both");
  const plugin::Registry registry(plugin::Registry::default_search_path());
  auto sim = registry.create_simulator(o.simulator, parse_object(o.config, "--config"));
  const auto &d = sim.description();
  // A simulator without actions (one driven by its input signals only)
  // needs neither.
  if (!o.inputs.empty() && d.inputs.empty())
    throw InputError("--input " + o.inputs.front() + ": simulator '" + o.simulator + "' declares no input signals");
  const bool takes_actions = d.layout.action_dim() > 0;
  if (takes_actions && o.actions_file.empty() && o.controller.empty())
    throw InputError("give one of --actions FILE and --controller ID (simulator '" + o.simulator + "' takes actions)");
  const std::vector<double> params = parameter_vector(d, o.params);

  std::vector<std::vector<double>> actions;
  std::optional<plugin::ControllerInstance> controller;
  if (!o.actions_file.empty()) actions = read_actions(o.actions_file, d.layout);
  else if (!o.controller.empty())
    controller.emplace(registry.create_controller(o.controller, sim.layout(), parse_object(o.controller_config, "--controller-config")));

  uint64_t limit = o.steps ? *o.steps : d.max_steps;
  if (!controller && takes_actions) limit = std::min<uint64_t>(limit, actions.size());
  campaign::Trace t;
  std::vector<double> points;
  std::vector<size_t> offsets;
  const auto inputs = input_signals(d, o.inputs, static_cast<double>(limit) * d.time_step, points, offsets);
  std::vector<double> u(inputs.size());
  std::vector<std::vector<double>> switches;  // each input's switching times, once
  for (size_t i = 0; i < inputs.size(); ++i) switches.push_back(inputs[i].switching_times(points.data() + offsets[i]));
  // The inputs at step k's time, handed to the simulator before the step
  // and recorded beside that step's signals.
  auto apply_inputs = [&](uint64_t k, bool to_simulator) {
    if (u.empty()) return;
    for (size_t i = 0; i < inputs.size(); ++i)
      u[i] = inputs[i].value(points.data() + offsets[i], switches[i], static_cast<double>(k) * d.time_step);
    if (to_simulator) sim.set_inputs(u.data());
    t.inputs.push_back(u);
  };

  t.obs_names = d.layout.obs_names;
  t.signal_names = d.signal_names;
  for (const auto &p : d.params) t.param_names.push_back(p.name);
  t.params = params;
  t.time_step = d.time_step;
  std::vector<double> obs(d.layout.obs_dim()), signals(d.signal_names.size()), action(d.layout.action_dim());
  for (const auto &in : inputs) t.input_names.push_back(in.name());
  sim.reset(params, o.seed, obs.data());
  if (controller) controller->reset(o.seed);
  apply_inputs(0, true);
  sim.signals(signals.data());
  t.observations.push_back(obs);
  t.signals.push_back(signals);
  for (uint64_t k = 0; k < limit; ++k) {
    if (controller) controller->act(obs.data(), action.data());
    else if (takes_actions) action = actions[k];
    const auto r = sim.step(action.data(), obs.data());
    apply_inputs(k + 1, !(r.terminated || r.truncated));
    sim.signals(signals.data());
    t.actions.push_back(action);
    t.observations.push_back(obs);
    t.signals.push_back(signals);
    t.rewards.push_back(r.reward);
    t.truncated = r.truncated;
    if (r.terminated) t.terminated_at = k + 1;
    if (r.terminated || r.truncated) break;
  }
  json out = campaign::to_json(t);
  out["simulator"] = o.simulator;
  out["seed"] = o.seed;
  if (controller) out["controller"] = o.controller;
  write_output(out, o.out_file);
  return 0;
}

}  // namespace

void register_simulate_command(CLI::App &app, Action &run) {
  auto *cmd = app.add_subcommand("simulate", "Run one trajectory of a simulator and print (or write) its trace as JSON");
  auto o = std::make_shared<SimulateOptions>();
  cmd->add_option("--simulator", o->simulator, "Simulator plugin id (e.g. cartpole, lunarlander-noise)")->required();
  cmd->add_option("--param", o->params, "NAME=VALUE for one environment parameter (repeatable; others take defaults)");
  cmd->add_option("--config", o->config, "JSON object merged into the simulator manifest's config");
  cmd->add_option("--seed", o->seed, "Evaluation seed (noise, random draws)")->check(seed_validator())->capture_default_str();
  cmd->add_option("--steps", o->steps, "At most this many steps (default: the simulator's episode limit)");
  auto *actions = cmd->add_option("--actions", o->actions_file, "JSON file: an array with one action per step");
  auto *controller = cmd->add_option("--controller", o->controller, "Controller plugin id choosing the actions");
  actions->excludes(controller);
  cmd->add_option("--controller-config", o->controller_config, "JSON object merged into the controller's config");
  cmd->add_option("--input", o->inputs,
                  "NAME=V0,V1,... for one input signal: its control points spread evenly over the run, held "
                  "piecewise constant (NAME=linear:V0,V1,... for piecewise linear); repeatable, inputs not given "
                  "hold their lower bound");
  cmd->add_option("--out", o->out_file, "Write the trace here instead of standard output");
  cmd->callback([&run, o] { run = [o] { return simulate(*o); }; });
}

}  // namespace mfal::cli
