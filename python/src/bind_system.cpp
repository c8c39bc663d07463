// mfal.System: a campaign's system under test at every level (simulator +
// controller + specification from the plugins), one evaluation a pure
// function of (x, level, seed) — what `mfal evaluate` runs; a plugin fault is
// a failed result, as in `mfal run`.
#include "campaign_arg.hpp"
#include "system_arg.hpp"
#include "until_signalled.hpp"

#include "campaign_evaluator.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace mfal::python {

namespace {

py::array_t<double> rows_array(const std::vector<std::vector<double>> &rows, size_t width) {
  py::array_t<double> a({rows.size(), width});
  auto m = a.mutable_unchecked<2>();
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < width; ++j) m(i, j) = rows[i][j];
  return a;
}

}  // namespace

py::dict trace_dict(const campaign::Trace &t) {
  py::dict d = json_to_python(campaign::to_json(t));
  // The episode's numbers as numpy arrays (one row per step, the initial
  // observation first); names and scalars as `mfal simulate` writes them.
  d["observations"] = rows_array(t.observations, t.obs_names.size());
  d["actions"] = rows_array(t.actions, t.actions.empty() ? 0 : t.actions.front().size());
  d["signal_values"] = rows_array(t.signals, t.signal_names.size());
  d["rewards"] = py::array_t<double>(t.rewards.size(), t.rewards.data());
  return d;
}

py::dict result_dict(const campaign::EvalResult &r, const campaign::Trace *trace) {
  py::dict d;
  d["robustness"] = r.robustness;
  d["predicates"] = r.predicates;
  d["steps"] = r.steps;
  d["cost"] = r.cost;
  d["wall_time"] = r.wall_time;
  if (r.failure) {
    py::dict f;
    f["reason"] = evaluation::to_string(r.failure->reason);
    f["message"] = r.failure->message;
    d["failure"] = f;
  } else {
    d["failure"] = py::none();
  }
  if (trace) d["trace"] = trace_dict(*trace);
  return d;
}

namespace {

class PySystem {
 public:
  explicit PySystem(const campaign::Campaign &c)
      : campaign_(c), registry_(make_registry(campaign_)), system_(campaign_, registry_),
        evaluator_(campaign_, registry_, system_) {
    system_.stop_when(&stop_);
  }

  py::dict evaluate(const std::vector<double> &x, std::optional<uint32_t> level, uint64_t seed, bool with_trace) {
    campaign::Trace trace;
    // Without the GIL (a Python plugin takes it itself); Ctrl-C stops it
    // with KeyboardInterrupt.
    const campaign::EvalResult r = call_until_signalled(stop_, "mfal.System.evaluate stopped", [&] {
      const uint32_t l = level ? *level : system_.top_level();
      // As `mfal run` runs it (isolation, timeout: a plugin fault is a
      // failed result); the trace is then recorded here, once the point is
      // known to be safe (the same result: evaluations are deterministic).
      campaign::EvalResult result = evaluator_({0, x, l, seed}, &stop_);
      if (with_trace && result.ok()) result = system_.evaluate(x, l, seed, &trace);
      return result;
    });
    return result_dict(r, with_trace && r.ok() ? &trace : nullptr);
  }

  const campaign::System &system() const { return system_; }

 private:
  campaign::Campaign campaign_;
  plugin::Registry registry_;
  std::atomic<bool> stop_{false};  // set by Ctrl-C during evaluate; the system looks at it
  campaign::System system_;
  CampaignEvaluator evaluator_;
};

}  // namespace

void bind_system(py::module_ &m) {
  py::class_<PySystem>(m, "System", "A campaign's system under test (its plugins) at every fidelity level.")
      .def(py::init([](py::handle c) { return std::make_unique<PySystem>(to_campaign(c)); }), py::arg("campaign"))
      .def("evaluate", &PySystem::evaluate, py::arg("x"), py::arg("level") = py::none(), py::arg("seed") = 0,
           py::arg("trace") = false,
           "One closed-loop episode from searched point x at `level` (default the top): robustness, per-predicate "
           "values, steps, cost, and failure (None, or the reason and message of a plugin fault, as mfal run "
           "records it), evaluated as mfal run evaluates (the campaign's evaluation.isolation and timeout: a crash "
           "or a hang is a failed result). With trace=True, for an evaluation that did not fail, the episode as "
           "`mfal simulate` writes it, its numbers as numpy arrays (observations, actions, signal_values: one row "
           "per step; rewards).")
      .def_property_readonly("names", [](const PySystem &s) { return s.system().space().names; })
      .def_property_readonly("lower", [](const PySystem &s) { return s.system().space().lower; })
      .def_property_readonly("upper", [](const PySystem &s) { return s.system().space().upper; })
      .def_property_readonly("costs", [](const PySystem &s) { return s.system().costs(); })
      .def_property_readonly("levels", [](const PySystem &s) { return s.system().num_levels(); })
      .def_property_readonly("formula", [](const PySystem &s) { return s.system().specification().formula; });
}

}  // namespace mfal::python
