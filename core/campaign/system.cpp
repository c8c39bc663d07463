#include "campaign/system.hpp"

#include "campaign/formula_error.hpp"
#include "campaign/plugin_folders.hpp"
#include "common/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mfal::campaign {

std::vector<double> Space::full(const std::vector<double> &x) const {
  std::vector<double> p = base;
  for (size_t i = 0; i < index.size(); ++i) p[index[i]] = x[i];
  return p;
}

std::vector<std::vector<double>> Space::switching_times(const std::vector<double> &x) const {
  std::vector<std::vector<double>> out;
  for (size_t k = 0; k < inputs.size(); ++k) out.push_back(inputs[k].switching_times(x.data() + input_offset[k]));
  return out;
}

void Space::input_values(const std::vector<double> &x, const std::vector<std::vector<double>> &switches, double t,
                         double *out) const {
  for (size_t k = 0; k < inputs.size(); ++k) out[k] = inputs[k].value(x.data() + input_offset[k], switches[k], t);
}

void Space::check(const std::vector<double> &x) const {
  if (x.size() != dim())
    throw InputError("expected " + std::to_string(dim()) + " searched parameters, got " + std::to_string(x.size()));
  for (size_t i = 0; i < dim(); ++i)
    if (!std::isfinite(x[i]) || x[i] < lower[i] || x[i] > upper[i])
      throw InputError("parameter '" + names[i] + "' = " + std::to_string(x[i]) + " is outside [" +
                       std::to_string(lower[i]) + ", " + std::to_string(upper[i]) + "]");
}

struct System::Level {
  plugin::SimulatorInstance simulator;
  std::optional<plugin::ControllerInstance> controller;
  plugin::SpecificationInstance specification;
  double cost;
};

namespace {

// Runs `make` (a registry lookup or a plugin create); an InputError it
// throws is the campaign's mistake, so it is reported at `pointer`.
template <class Make>
auto at(const Campaign &c, const std::string &pointer, Make &&make) -> decltype(make()) {
  try {
    return make();
  } catch (const InputError &e) {
    throw InputError(where(c, pointer) + e.what());
  }
}

// The specification's create, with a formula error shown at the campaign's
// formula with its caret.
plugin::SpecificationInstance create_specification(const Campaign &c, const plugin::Registry &registry,
                                                   const std::vector<std::string> &signals, double time_step) {
  at(c, "/system/specification", [&] { return &registry.find(c.specification.id, "specification"); });
  try {
    return registry.create_specification(c.specification.id, signals, time_step, c.specification.config);
  } catch (const InputError &e) {
    const auto formula = c.specification.config.find("formula");
    if (formula != c.specification.config.end() && formula->is_string() && c.source.contains("system") &&
        c.source.at("system").value("specification", nlohmann::json()).contains("formula"))
      if (auto shown = formula_error_with_caret(e.what(), formula->get<std::string>()))
        throw InputError(where(c, "/system/specification/formula") + *shown);
    throw InputError(where(c, "/system/specification") + e.what());
  }
}

}  // namespace

System::System(const Campaign &c, const plugin::Registry &registry) {
  struct LevelFidelity {
    size_t level;
    int value;
  };
  std::optional<LevelFidelity> last_fidelity;
  for (size_t i = 0; i < c.levels.size(); ++i) {
    const LevelSpec &spec = c.levels[i];
    const std::string ptr = "/system/levels/" + std::to_string(i);
    const plugin::Manifest *manifest = at(c, ptr, [&] { return &registry.find(spec.simulator, "simulator"); });
    for (size_t j = 0; j < i; ++j)
      if (c.levels[j].simulator == spec.simulator && c.levels[j].config == spec.config)
        throw InputError(where(c, ptr) + "level " + std::to_string(i) + " repeats level " + std::to_string(j) + " ('" +
                         spec.simulator + "' with the same config): each level must be another simulator, or the "
                         "same one with another \"config\"");
    if (const std::optional<int> fidelity = spec.fidelity ? spec.fidelity : manifest->fidelity) {
      if (last_fidelity && *fidelity <= last_fidelity->value) {
        const LevelSpec &before = c.levels[last_fidelity->level];
        // An override of the manifest's config makes another level, but not
        // another manifest fidelity: say where the clashing figure came from.
        const bool inherited = (!spec.fidelity && !spec.config.empty()) || (!before.fidelity && !before.config.empty());
        throw InputError(where(c, ptr) + "levels must be listed lowest fidelity first, but level " +
                         std::to_string(i) + " ('" + spec.simulator + "') has fidelity " + std::to_string(*fidelity) +
                         " after level " + std::to_string(last_fidelity->level) + "'s " +
                         std::to_string(last_fidelity->value) +
                         (inherited ? "; a level that overrides its manifest's \"config\" still takes the manifest's "
                                      "fidelity: give the level its own \"fidelity\""
                                    : ""));
      }
      last_fidelity = LevelFidelity{i, *fidelity};
    }
    plugin::SimulatorInstance sim = at(c, spec.config.empty() ? ptr : ptr + "/config",
                                       [&] {
                                         return registry.create_simulator(
                                             spec.simulator, with_campaign_paths(c, registry, spec.simulator, spec.config));
                                       });
    const auto &desc = sim.description();
    std::optional<plugin::ControllerInstance> ctrl;
    if (c.controller) {
      at(c, "/system/controller", [&] { return &registry.find(c.controller->id, "controller"); });
      ctrl.emplace(at(c, "/system/controller", [&] {
        return registry.create_controller(c.controller->id, sim.layout(),
                                          with_campaign_paths(c, registry, c.controller->id, c.controller->config));
      }));
    } else if (desc.layout.action_dim() > 0 && !(desc.layout.discrete && desc.layout.num_actions <= 1)) {
      throw InputError(where(c, "/system/controller") + "simulator '" + spec.simulator +
                       "' takes actions, so the campaign needs a controller");
    }
    plugin::SpecificationInstance sp = create_specification(c, registry, desc.signal_names, desc.time_step);
    // Every level must take the same parameters as the first.
    std::vector<std::string> names;
    for (const auto &p : desc.params) names.push_back(p.name);
    const double cost = spec.cost ? *spec.cost : manifest->cost.value_or(1.0);
    levels_.push_back(std::make_unique<Level>(Level{std::move(sim), std::move(ctrl), std::move(sp), cost}));
    if (i == 0) {
      space_.all_names = names;
    } else if (names != space_.all_names) {
      throw InputError(where(c, ptr) + "simulator '" + spec.simulator +
                       "' takes other parameters than the lowest level's '" + c.levels[0].simulator + "'");
    }
  }

  // The box: the top level's declaration, narrowed by the campaign.
  const auto &top = levels_.back()->simulator.description();
  for (const auto &p : top.params) space_.base.push_back(p.default_value);
  auto position = [&](const std::string &name, const std::string &ptr) {
    auto it = std::find(space_.all_names.begin(), space_.all_names.end(), name);
    if (it == space_.all_names.end()) {
      std::string known;
      for (const auto &n : space_.all_names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where(c, ptr) + "unknown parameter '" + name + "' (the simulator has: " + known + ")");
    }
    return static_cast<size_t>(it - space_.all_names.begin());
  };
  std::vector<ParamSpec> searched = c.params;
  if (searched.empty())
    for (const auto &p : top.params)
      if (!c.fixed.count(p.name)) searched.push_back({p.name, std::nullopt, std::nullopt});
  for (const auto &p : searched) {
    const size_t k = position(p.name, "/space/params/" + p.name);
    space_.names.push_back(p.name);
    space_.index.push_back(k);
    space_.lower.push_back(p.lower.value_or(top.params[k].lower));
    space_.upper.push_back(p.upper.value_or(top.params[k].upper));
    // Beyond what a level declares the simulator may refuse, fail or make
    // no sense: a run would lose evaluations there at random.
    for (size_t l = 0; l < levels_.size(); ++l) {
      const auto &declared = levels_[l]->simulator.description().params[k];
      for (const auto &[bound, key] : {std::pair{space_.lower.back(), p.lower ? "/lower" : ""},
                                       std::pair{space_.upper.back(), p.upper ? "/upper" : ""}})
        if (bound < declared.lower || bound > declared.upper)
          throw InputError(where(c, "/space/params/" + p.name + key) + nlohmann::json(bound).dump() +
                           " is outside the range simulator '" + c.levels[l].simulator + "' declares for '" + p.name +
                           "', [" + nlohmann::json(declared.lower).dump() + ", " + nlohmann::json(declared.upper).dump() +
                           "]: it may refuse or fail there");
    }
    if (!(space_.lower.back() < space_.upper.back()))
      throw InputError(where(c, "/space/params/" + p.name) + "empty range [" + std::to_string(space_.lower.back()) +
                       ", " + std::to_string(space_.upper.back()) + "]");
  }
  for (const auto &[name, value] : c.fixed) space_.base[position(name, "/space/fixed/" + name)] = value;

  max_steps_ = c.max_steps.value_or(top.max_steps ? top.max_steps : 100000);
  add_inputs(c);
  if (space_.names.empty()) throw InputError(where(c, "/space") + "no parameter is searched");

  // A level computes a prefix of the top level's episode when its manifest
  // says so of the top level's simulator, both as their manifests configure
  // them (a campaign's config may change what either computes).
  const bool monotone = specification().prefix_monotone;
  for (size_t i = 0; i < c.levels.size(); ++i) {
    const auto &prefix_of = levels_[i]->simulator.manifest().prefix_of;
    prefix_levels_.push_back(monotone && i + 1 < c.levels.size() && prefix_of &&
                             *prefix_of == c.levels.back().simulator && c.levels[i].config.empty() &&
                             c.levels.back().config.empty());
  }
}

// The inputs every level declares, parametrised as the campaign says.
void System::add_inputs(const Campaign &c) {
  const auto &top = levels_.back()->simulator.description();
  for (size_t i = 0; i < levels_.size(); ++i) {
    std::vector<std::string> names;
    for (const auto &u : levels_[i]->simulator.description().inputs) names.push_back(u.name);
    std::vector<std::string> top_names;
    for (const auto &u : top.inputs) top_names.push_back(u.name);
    if (names != top_names)
      throw InputError(where(c, "/system/levels/" + std::to_string(i)) + "simulator '" + c.levels[i].simulator +
                       "' takes other input signals than the top level's '" + c.levels.back().simulator + "'");
  }
  for (const auto &spec : c.inputs)
    if (std::none_of(top.inputs.begin(), top.inputs.end(), [&](const auto &u) { return u.name == spec.name; })) {
      std::string known;
      for (const auto &u : top.inputs) known += (known.empty() ? "" : ", ") + u.name;
      throw InputError(where(c, "/space/inputs/" + spec.name) + "unknown input signal '" + spec.name + "' (" +
                       (known.empty() ? "the simulator has none" : "the simulator has: " + known) + ")");
    }
  const double episode = static_cast<double>(max_steps_) * top.time_step;
  for (const auto &u : top.inputs) {
    const auto spec = std::find_if(c.inputs.begin(), c.inputs.end(), [&](const auto &s) { return s.name == u.name; });
    if (spec == c.inputs.end())
      throw InputError(where(c, "/space/inputs") + "simulator '" + c.levels.back().simulator + "' takes input signal '" +
                       u.name + "': give its parametrisation (shape, control_points or segment)");
    const std::string ptr = "/space/inputs/" + u.name;
    const double lo = spec->lower.value_or(u.lower), hi = spec->upper.value_or(u.upper);
    if (lo < u.lower || hi > u.upper)
      throw InputError(where(c, ptr) + "[" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "] leaves the simulator's range [" + std::to_string(u.lower) + ", " + std::to_string(u.upper) + "]");
    const double horizon = spec->horizon.value_or(episode);
    if (!(horizon > 0))
      throw InputError(where(c, ptr) + "give a horizon: the simulator declares no time step to derive it from");
    space_.inputs.push_back(at(c, ptr, [&] { return InputSignal(*spec, lo, hi, horizon); }));
    space_.input_offset.push_back(space_.names.size());
    const InputSignal &signal = space_.inputs.back();
    const auto names = signal.parameter_names();
    for (size_t i = 0; i < names.size(); ++i) {
      space_.names.push_back(names[i]);
      space_.lower.push_back(signal.parameter_lower(i));
      space_.upper.push_back(signal.parameter_upper(i));
    }
  }
}

System::~System() = default;
System::System(System &&) noexcept = default;

uint32_t System::num_levels() const { return static_cast<uint32_t>(levels_.size()); }
double System::cost(uint32_t level) const { return levels_.at(level)->cost; }
std::vector<double> System::costs() const {
  std::vector<double> out;
  for (const auto &l : levels_) out.push_back(l->cost);
  return out;
}
const std::string &System::simulator_id(uint32_t level) const { return levels_.at(level)->simulator.manifest().id; }

const sdk::SpecificationDescription &System::specification() const {
  return levels_.back()->specification.description();
}

EvalResult System::evaluate(const std::vector<double> &x, uint32_t level, uint64_t seed, Trace *trace) {
  if (level >= num_levels())
    throw InputError("level " + std::to_string(level) + " out of range (the campaign has " +
                     std::to_string(num_levels()) + " levels, 0 = lowest)");
  space_.check(x);
  const auto start = std::chrono::steady_clock::now();
  Level &lv = *levels_[level];
  const auto &desc = lv.simulator.description();
  const size_t obs_dim = desc.layout.obs_dim(), act_dim = desc.layout.action_dim();
  const size_t num_signals = desc.signal_names.size();
  const std::vector<double> params = space_.full(x);

  std::vector<double> obs(obs_dim), action(act_dim, 0.0), rows(num_signals), u(space_.inputs.size());
  const std::vector<std::vector<double>> switches = space_.switching_times(x);
  // The inputs at the current step's time, before its signals are read
  // (recorded at the last row too, where no step follows to receive them).
  auto apply_inputs = [&](uint64_t step, bool to_simulator) {
    if (u.empty()) return;
    space_.input_values(x, switches, static_cast<double>(step) * desc.time_step, u.data());
    if (to_simulator) lv.simulator.set_inputs(u.data());
    if (trace) trace->inputs.push_back(u);
  };
  lv.simulator.reset(params, seed, obs.data());
  if (lv.controller) lv.controller->reset(seed);
  if (trace) *trace = Trace{};
  apply_inputs(0, true);
  lv.simulator.signals(rows.data());
  if (trace) {
    for (const auto &in : space_.inputs) trace->input_names.push_back(in.name());
    trace->obs_names = desc.layout.obs_names;
    trace->signal_names = desc.signal_names;
    trace->param_names = space_.all_names;
    trace->params = params;
    trace->time_step = desc.time_step;
    trace->observations.push_back(obs);
    trace->signals.emplace_back(rows.begin(), rows.end());
  }
  uint64_t steps = 0;
  const uint64_t limit = std::min<uint64_t>(max_steps_, desc.max_steps ? desc.max_steps : max_steps_);
  if (trace) trace->step_limit = limit;
  while (steps < limit) {
    if (stop_ && stop_->load()) throw Interrupted("interrupted");
    if (lv.controller) lv.controller->act(obs.data(), action.data());
    const sdk::StepOutcome o = lv.simulator.step(action.data(), obs.data());
    ++steps;
    apply_inputs(steps, !(o.terminated || o.truncated));
    const size_t at = rows.size();
    rows.resize(at + num_signals);
    lv.simulator.signals(rows.data() + at);
    if (trace) {
      trace->actions.push_back(action);
      trace->observations.push_back(obs);
      trace->rewards.push_back(o.reward);
      trace->signals.emplace_back(rows.begin() + static_cast<long>(at), rows.end());
      if (o.terminated) trace->terminated_at = steps;
      trace->truncated = o.truncated;
    }
    if (o.terminated || o.truncated) break;
  }
  const auto r = lv.specification.robustness(rows.data(), rows.size() / num_signals, num_signals);
  EvalResult out;
  out.robustness = r.robustness;
  out.predicates = r.predicates;
  out.steps = steps;
  out.cost = lv.cost;
  const auto region = std::find(desc.signal_names.begin(), desc.signal_names.end(), "region");
  if (region != desc.signal_names.end())
    out.region = static_cast<int>(std::lround(rows[rows.size() - num_signals + static_cast<size_t>(region - desc.signal_names.begin())]));
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

nlohmann::json to_json(const Trace &t) {
  nlohmann::json j{{"observations", t.observations},
                   {"actions", t.actions},
                   {"rewards", t.rewards},
                   {"input_names", t.input_names},
                   {"inputs", t.inputs},
                   {"terminated_at", t.terminated_at ? nlohmann::json(*t.terminated_at) : nlohmann::json()},
                   {"truncated", t.truncated},
                   {"obs_names", t.obs_names},
                   {"signals", t.signal_names},
                   {"signal_values", t.signals},
                   {"params", nlohmann::json::object()},
                   {"param_names", t.param_names},  // the campaign's order ("params" sorts them)
                   {"time_step", t.time_step},
                   {"step_limit", t.step_limit}};
  for (size_t i = 0; i < t.param_names.size(); ++i) j["params"][t.param_names[i]] = t.params[i];
  return j;
}

}  // namespace mfal::campaign
