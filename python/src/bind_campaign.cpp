// The command line's main verbs as functions: load_campaign, plugins, run.
#include "campaign_arg.hpp"
#include "until_signalled.hpp"

#include "report/report.hpp"
#include "campaign/results.hpp"
#include "campaign/run_failures.hpp"
#include "campaign/runner.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <mutex>
#include <vector>

namespace mfal::python {

namespace fs = std::filesystem;

campaign::Campaign to_campaign(py::handle value) {
  if (py::isinstance<campaign::Campaign>(value)) return value.cast<campaign::Campaign>();
  if (py::isinstance<py::dict>(value)) return campaign::parse_campaign(json_from_python(value), {});
  if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"))
    return campaign::load_campaign(py::module_::import("os").attr("fspath")(value).cast<std::string>());
  throw InputError("expected a campaign: a path, a dict or an mfal.Campaign");
}

namespace {

py::dict plugin_entry(const plugin::Manifest &m) {
  py::dict d;
  d["id"] = m.id;
  d["kind"] = m.kind;
  d["plugin"] = m.plugin_id;
  d["fidelity"] = m.fidelity ? py::object(py::int_(*m.fidelity)) : py::object(py::none());
  d["cost"] = m.cost ? py::object(py::float_(*m.cost)) : py::object(py::none());
  d["description"] = m.description;
  d["manifest"] = m.path.string();
  d["library"] = m.library.string();
  d["config"] = json_to_python(m.config);
  return d;
}

// What failed on each level, as the "failures" entry of run()'s summary.
nlohmann::json failures_json(const std::vector<campaign::LevelFailures> &levels) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto &l : levels) {
    nlohmann::json reasons = nlohmann::json::object();
    for (const auto &[reason, n] : l.by_reason) reasons[evaluation::to_string(reason)] = n;
    out.push_back({{"level", l.level},
                   {"simulator", l.simulator},
                   {"evaluations", l.evaluations},
                   {"failed", l.failed},
                   {"reasons", reasons},
                   {"first", l.failed ? nlohmann::json(l.example) : nlohmann::json()}});
  }
  return out;
}

// The campaign's warnings, from the run's thread to Python's.
class PendingWarnings {
 public:
  void add(const std::string &text) {
    std::lock_guard<std::mutex> lock(mutex_);
    texts_.push_back(text);
  }
  // As Python warnings (UserWarning); false when one was raised as an error.
  bool issue() {
    std::vector<std::string> texts;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      texts.swap(texts_);
    }
    for (const auto &t : texts)
      if (PyErr_WarnEx(PyExc_UserWarning, t.c_str(), 1) != 0) return false;
    return true;
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> texts_;
};

// run(campaign, out=None, resume=False, jobs=1, quiet=True) → summary dict.
py::object run(py::handle campaign_value, std::optional<fs::path> out, bool resume, int jobs, bool quiet) {
  if (jobs < 1) throw InputError("jobs: must be at least 1");
  const campaign::Campaign c = to_campaign(campaign_value);
  const fs::path folder = out ? *out : c.output;
  std::atomic<bool> stop{false};
  PendingWarnings warnings;
  campaign::RunOptions options{resume, jobs, quiet};
  options.stop = &stop;
  options.warn = [&warnings](const std::string &text) { warnings.add(text); };
  nlohmann::json summary;
  const bool signalled = run_until_signalled(stop, [&] {
    const plugin::Registry registry = make_registry(c);
    const auto record = campaign::run_campaign(c, registry, folder, options);
    campaign::write_report(folder, folder / "report.html");
    summary = campaign::campaign_summary(record);
    const auto failures = campaign::level_failures(record);
    summary["failures"] = failures_json(failures);
    if (const auto why = campaign::never_succeeded_message(failures); !why.empty())
      throw RuntimeError(why + " (results in " + folder.string() + ")");
  }, [&warnings] { return warnings.issue(); });
  // A warning raised as an error, or Ctrl-C: then a KeyboardInterrupt that
  // says what is left and how to go on.
  if (signalled)
    raise_stopped("mfal.run stopped: the journals in " + folder.string() +
                  " hold every evaluation that finished; mfal.run(..., resume=True) continues the runs");
  return json_to_python(summary);
}

}  // namespace

void bind_campaign(py::module_ &m) {
  py::class_<campaign::Campaign>(m, "Campaign", "A checked campaign with every default filled in.")
      .def_property_readonly("name", [](const campaign::Campaign &c) { return c.name; })
      .def_property_readonly("file", [](const campaign::Campaign &c) { return c.file.string(); })
      .def_property_readonly("seeds", [](const campaign::Campaign &c) { return c.seeds; })
      .def_property_readonly("methods",
                             [](const campaign::Campaign &c) {
                               std::vector<std::string> labels;
                               for (const auto &me : c.methods) labels.push_back(me.label);
                               return labels;
                             })
      .def_property_readonly("output", [](const campaign::Campaign &c) { return c.output.string(); })
      .def("to_dict", [](const campaign::Campaign &c) { return json_to_python(campaign::to_json(c)); },
           "The campaign with every default written out (as summary.json records it).")
      .def("__repr__", [](const campaign::Campaign &c) { return "<mfal.Campaign '" + c.name + "'>"; });

  m.def("load_campaign", [](py::handle v) { return to_campaign(v); }, py::arg("path_or_dict"),
        "Reads and checks a campaign (a file path or a dict). Raises InputError naming the file and the JSON pointer.");
  m.def(
      "plugins",
      [] {
        const plugin::Registry registry = make_registry();
        py::list out;
        for (const auto &man : registry.manifests()) out.append(plugin_entry(man));
        return out;
      },
      "Every plugin found (bundled and on MFAL_PLUGIN_PATH), as `mfal plugins list --json` lists them.");
  m.def("plugin_problems", [] { return make_registry().problems(); },
        "The manifests that could not be registered, one message each.");
  m.def(
      "summary_text",
      [](const fs::path &out) {
        const auto record = campaign::load_results(out);
        return campaign::summary_text(record, campaign::campaign_summary(record), out) +
               campaign::failures_text(campaign::level_failures(record));
      },
      py::arg("out"), "The one-screen summary `mfal run` prints, for a results folder.");
  m.def("run", &run, py::arg("campaign"), py::arg("out") = py::none(), py::arg("resume") = false,
        py::arg("jobs") = 1, py::arg("quiet") = true,
        "Runs (or resumes) every run of a campaign into `out` (default: the campaign's output) as `mfal run` "
        "does, writes the results and report.html, and returns summary.json as a dict, with \"failures\": per "
        "level, how many evaluations failed and why. Raises RunError when every evaluation of some level failed. "
        "The campaign's warnings (a cheap level that is not cheaper, a config merge that keeps a manifest's "
        "entries) are UserWarnings. Ctrl-C stops it within about a second with KeyboardInterrupt; the journals then hold every evaluation that "
        "finished, and resume=True continues them to the results an uninterrupted run gives.");
}

}  // namespace mfal::python
