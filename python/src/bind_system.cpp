// mfal.System: a campaign's system under test at every level (simulator +
// controller + specification from the plugins), one evaluation a pure
// function of (x, level, seed) — what `mfal evaluate` runs; a plugin fault is
// a failed result, as in `mfal run`.
#include "campaign_arg.hpp"
#include "system_arg.hpp"

#include "evaluation/in_process.hpp"

#include <pybind11/stl.h>

namespace mfal::python {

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
  if (trace) d["trace"] = json_to_python(campaign::to_json(*trace));
  return d;
}

namespace {

class PySystem {
 public:
  explicit PySystem(const campaign::Campaign &c) : registry_(make_registry()), system_(c, registry_) {}

  py::dict evaluate(const std::vector<double> &x, std::optional<uint32_t> level, uint64_t seed, bool with_trace) {
    campaign::Trace trace;
    campaign::EvalResult r;
    {
      py::gil_scoped_release release;  // a Python plugin takes the GIL itself
      const uint32_t l = level ? *level : system_.top_level();
      // With a trace the episode runs directly (a plugin fault raises RunError);
      // without, as `mfal run` runs it (a plugin fault is a failed result).
      r = with_trace ? system_.evaluate(x, l, seed, &trace) : evaluation::run_guarded(system_, {0, x, l, seed});
    }
    return result_dict(r, with_trace ? &trace : nullptr);
  }

  const campaign::System &system() const { return system_; }

 private:
  plugin::Registry registry_;
  campaign::System system_;
};

}  // namespace

void bind_system(py::module_ &m) {
  py::class_<PySystem>(m, "System", "A campaign's system under test (its plugins) at every fidelity level.")
      .def(py::init([](py::handle c) { return std::make_unique<PySystem>(to_campaign(c)); }), py::arg("campaign"))
      .def("evaluate", &PySystem::evaluate, py::arg("x"), py::arg("level") = py::none(), py::arg("seed") = 0,
           py::arg("trace") = false,
           "One closed-loop episode from searched point x at `level` (default the top): robustness, per-predicate "
           "values, steps, cost, and failure (None, or the reason and message of a plugin fault, as mfal run "
           "records it). With trace=True the episode as `mfal simulate` writes it (a plugin fault raises RunError).")
      .def_property_readonly("names", [](const PySystem &s) { return s.system().space().names; })
      .def_property_readonly("lower", [](const PySystem &s) { return s.system().space().lower; })
      .def_property_readonly("upper", [](const PySystem &s) { return s.system().space().upper; })
      .def_property_readonly("costs", [](const PySystem &s) { return s.system().costs(); })
      .def_property_readonly("levels", [](const PySystem &s) { return s.system().num_levels(); })
      .def_property_readonly("formula", [](const PySystem &s) { return s.system().specification().formula; });
}

}  // namespace mfal::python
