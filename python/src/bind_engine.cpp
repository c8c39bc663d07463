// mfal.Engine: the campaign engine's ask/tell surface, for a campaign (its
// plugins give the box and the costs, and can evaluate a request) or for a
// plain box with levels and costs and no simulator plugins at all, so that
// Python code evaluates its own system and uses mfal as the optimiser.
// With `out`, every told evaluation goes to the run's journal exactly where
// and as `mfal run` writes it, so either one resumes the other's run.
#include "campaign_arg.hpp"
#include "campaign_evaluator.hpp"
#include "system_arg.hpp"
#include "until_signalled.hpp"

#include "campaign/engine.hpp"
#include "campaign/measured_cost.hpp"
#include "campaign/model_step.hpp"
#include "campaign/results.hpp"
#include "campaign/run_journal.hpp"
#include "campaign/system.hpp"
#include "evaluation/in_process.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>
#include <limits>

namespace mfal::python {

namespace fs = std::filesystem;
using campaign::Request;

namespace {

py::array_t<double> to_array(const std::vector<double> &v) { return py::array_t<double>(v.size(), v.data()); }

std::vector<double> to_vector(py::handle values, const char *what) {
  try {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!a || a.ndim() > 1) throw py::value_error();
    return {a.data(), a.data() + a.size()};
  } catch (const py::error_already_set &) {
    throw InputError(std::string(what) + ": expected a sequence of numbers");
  }
}

class PyEngine {
 public:
  // The engine of one run (method × seed) of a campaign.
  PyEngine(campaign::Campaign c, const std::optional<std::string> &method, std::optional<uint64_t> seed,
           const std::optional<fs::path> &out, bool resume)
      : registry_(make_registry(c)), campaign_(std::move(c)) {
    select(method, seed);
    // Measured costs: measured here, at every start (a resume whose journal
    // recorded other figures is refused, naming them).
    if (campaign::has_measured_costs(campaign_)) campaign::calibrate_costs(campaign_, registry_);
    system_ = std::make_unique<campaign::System>(campaign_, registry_);
    system_->stop_when(&stop_);
    evaluator_ = std::make_unique<CampaignEvaluator>(campaign_, registry_, *system_);
    start(campaign::proposer_space(*system_), out, resume);
  }

  // A plain box: options are the campaign document without "system"
  // (method, model, initial, budget, seeds, confirm, ...).
  PyEngine(const std::vector<double> &lower, const std::vector<double> &upper, const std::vector<double> &costs,
           nlohmann::json options, const std::optional<std::string> &method, std::optional<uint64_t> seed,
           const std::optional<fs::path> &out, bool resume)
      : registry_(make_registry()) {
    if (options.is_null()) options = nlohmann::json::object();
    if (!options.is_object()) throw InputError("campaign: expected the options as a dict");
    if (options.contains("system"))
      throw InputError("campaign: /system: a box engine has no system; give lower, upper and costs");
    if (costs.empty()) throw InputError("costs: expected one cost per level, lowest fidelity first");
    if (lower.empty() || lower.size() != upper.size())
      throw InputError("lower, upper: expected as many lower as upper bounds (at least one)");
    for (size_t k = 0; k < lower.size(); ++k)
      if (!(std::isfinite(lower[k]) && std::isfinite(upper[k]) && lower[k] < upper[k]))
        throw InputError("lower, upper: bound " + std::to_string(k) + " is not a finite range lower < upper");
    for (size_t l = 0; l < costs.size(); ++l)
      if (!(std::isfinite(costs[l]) && costs[l] > 0))
        throw InputError("costs: level " + std::to_string(l) + " has no positive cost");
    // The box's levels stand in for simulators: plain data, never resolved.
    nlohmann::json levels = nlohmann::json::array();
    for (size_t l = 0; l < costs.size(); ++l)
      levels.push_back({{"simulator", "level-" + std::to_string(l)}, {"cost", costs[l]}});
    options["system"] = {{"levels", levels}, {"specification", "box"}};
    if (!options.contains("name")) options["name"] = "box";
    campaign_ = campaign::parse_campaign(options, {});
    select(method, seed);
    start({lower, upper, costs, {}, 0}, out, resume);
  }

  // Ctrl-C breaks off a proposal (its fit or its acquisition search) with
  // KeyboardInterrupt; nothing of it is kept, so asking again repeats it.
  std::optional<Request> ask() {
    auto request = call_until_signalled(stop_, stopped_text(), [this] { return engine_->ask(); });
    if (request) asked_[request->index] = *request;
    return request;
  }

  // Refuses a request this engine did not hand out (another engine's, or
  // one edited since): telling it would record a point this run never chose.
  void check_own(const Request &request, const char *what) const {
    const auto it = asked_.find(request.index);
    if (it == asked_.end() || it->second.x != request.x || it->second.level != request.level ||
        it->second.seed != request.seed || it->second.phase != request.phase)
      throw InputError(std::string(what) + ": request " + std::to_string(request.index) +
                       " was not asked by this engine (another engine's request, or one changed since ask)");
  }

  void tell(const Request &request, double robustness, const std::optional<std::vector<double>> &predicates) {
    check_own(request, "tell");
    if (request.level >= costs_.size())
      throw InputError("tell: level " + std::to_string(request.level) + " is not a level of this engine");
    if (!std::isfinite(robustness)) throw InputError("tell: robustness is not a finite number");
    campaign::EvalResult r;
    r.robustness = robustness;
    if (predicates) r.predicates = *predicates;
    if (num_predicates_ && r.predicates.size() != num_predicates_)
      throw InputError("tell: expected " + std::to_string(num_predicates_) + " predicate values, got " +
                       std::to_string(r.predicates.size()));
    r.cost = costs_[request.level];
    engine_->tell(request, r);
    if (journal_) journal_->append(engine_->evaluations().back());
  }

  // Runs the campaign's own system on a request (campaign engines only), as
  // `mfal run` does: a plugin fault is a failed result. Ctrl-C stops it with
  // KeyboardInterrupt, the request not told.
  campaign::EvalResult evaluate(const Request &request) {
    if (!system_) throw InputError("evaluate: a box engine has no system; evaluate the request yourself and tell it");
    check_own(request, "evaluate");
    return call_until_signalled(stop_, "mfal.Engine.evaluate stopped: the request is not told; evaluate it again", [&] {
      return (*evaluator_)({engine_->evaluations().size(), request.x, request.level, request.seed}, &stop_);
    });
  }

  // A request that could not be evaluated: recorded as failed (its cost
  // charged), never shown to the model as a number.
  void tell_failure(const Request &request, const std::string &message, const std::string &reason) {
    check_own(request, "tell_failure");
    const auto r = evaluation::failure_reason(reason);
    if (!r) throw InputError("tell_failure: reason '" + reason + "' is not crash, timeout, non-finite or plugin-error");
    if (request.level >= costs_.size())
      throw InputError("tell_failure: level " + std::to_string(request.level) + " is not a level of this engine");
    campaign::EvalResult result;
    result.robustness = std::numeric_limits<double>::quiet_NaN();
    result.cost = costs_[request.level];
    result.failure = evaluation::Failure{*r, message};
    tell_result(request, result);
  }

  void tell_result(const Request &request, const campaign::EvalResult &result) {
    engine_->tell(request, result);
    if (journal_) journal_->append(engine_->evaluations().back());
  }

  const campaign::Engine &engine() const { return *engine_; }
  const campaign::MethodSpec &method() const { return *method_; }
  uint64_t seed() const { return seed_; }
  std::optional<fs::path> journal_file() const { return journal_file_; }
  void close() { journal_.reset(); }

 private:
  void select(const std::optional<std::string> &method, std::optional<uint64_t> seed) {
    method_ = &campaign_.methods.front();
    if (method) {
      method_ = nullptr;
      std::string known;
      for (const auto &m : campaign_.methods) {
        if (m.label == *method || campaign::to_string(m.kind) == *method) method_ = method_ ? method_ : &m;
        known += (known.empty() ? "" : ", ") + m.label;
      }
      if (!method_) throw InputError("method: '" + *method + "' is not a method of the campaign (" + known + ")");
    }
    seed_ = seed ? *seed : campaign_.seeds.front();
  }

  void start(const campaign::ProposerSpace &space, const std::optional<fs::path> &out, bool resume) {
    costs_ = space.costs;
    num_predicates_ = campaign_.model.type == campaign::ModelType::per_predicate ? space.num_predicates : 0;
    std::unique_ptr<campaign::Proposer> proposer;
    if (method_->kind != campaign::MethodKind::random) proposer = campaign::make_proposer(campaign_, *method_, space, registry_, seed_, &stop_);
    campaign::EngineConfig config = campaign::engine_config(campaign_, *method_, seed_, space.lower, space.upper, space.costs);
    config.prefix_levels = space.prefix_levels;
    engine_ = std::make_unique<campaign::Engine>(std::move(config), std::move(proposer));
    if (!out) return;
    journal_file_ = campaign::run_dir(*out, method_->label, seed_) / "journal.jsonl";
    journal_ = campaign::open_run_journal(*journal_file_, campaign_, *method_, seed_, resume, *engine_);
  }

  std::string stopped_text() const {
    return "mfal.Engine.ask stopped: nothing of the broken-off proposal is kept, ask() again makes it anew" +
           (journal_file_ ? "; the journal " + journal_file_->string() +
                                " holds every evaluation told, and mfal.Engine(..., resume=True) continues it"
                          : std::string());
  }

  plugin::Registry registry_;
  campaign::Campaign campaign_;
  const campaign::MethodSpec *method_ = nullptr;
  uint64_t seed_ = 0;
  std::atomic<bool> stop_{false};  // set by Ctrl-C during ask or evaluate; the proposer and the system look at it
  std::unique_ptr<campaign::System> system_;
  std::unique_ptr<CampaignEvaluator> evaluator_;  // after system_: destroyed before it
  std::map<size_t, Request> asked_;  // what ask() handed out, by index
  std::unique_ptr<campaign::Engine> engine_;
  std::vector<double> costs_;
  size_t num_predicates_ = 0;
  std::optional<fs::path> journal_file_;
  std::unique_ptr<campaign::JournalWriter> journal_;
};

}  // namespace

void bind_engine(py::module_ &m) {
  py::class_<Request>(m, "Request", "One evaluation the engine asks for.")
      .def_property_readonly("x", [](const Request &r) { return to_array(r.x); }, "the searched point (numpy)")
      .def_readonly("level", &Request::level, "fidelity level, 0 = lowest")
      .def_readonly("seed", &Request::seed, "the evaluation seed")
      .def_property_readonly("phase", [](const Request &r) { return std::string(campaign::to_string(r.phase)); },
                             "'initial', 'search' or 'confirm'")
      .def_readonly("iteration", &Request::iteration, "search iteration (1-based); 0 in the initial design")
      .def_readonly("confirms", &Request::confirms, "confirm: index of the evaluation it confirms")
      .def_readonly("proposal_failure", &Request::proposal_failure,
                    "search: why the proposal failed ('' if it did not); x is then the random method's point")
      .def("__repr__", [](const Request &r) {
        std::string x;
        for (double v : r.x) x += (x.empty() ? "" : ", ") + std::to_string(v);
        return "<mfal.Request " + std::string(campaign::to_string(r.phase)) + " level " + std::to_string(r.level) + " x [" + x + "] seed " +
               std::to_string(r.seed) + ">";
      });

  py::class_<PyEngine>(m, "Engine",
                       "Ask/tell over one run (one method, one seed) of mfal's search: ask() a request, evaluate it, "
                       "tell() its robustness; ask() returns None when the budget is spent.")
      .def(py::init([](py::handle campaign, std::optional<std::string> method, std::optional<uint64_t> seed,
                       std::optional<fs::path> out, bool resume) {
             return std::make_unique<PyEngine>(to_campaign(campaign), method, seed, out, resume);
           }),
           py::arg("campaign"), py::arg("method") = py::none(), py::arg("seed") = py::none(),
           py::arg("out") = py::none(), py::arg("resume") = false,
           "The engine of one run of a campaign (path, dict or Campaign): method by label or name (default the "
           "first), seed (default the first). With out, journals into out/runs/<label>/seed-<s>/ as `mfal run`; "
           "resume=True continues that journal.")
      .def_static(
          "box",
          [](py::handle lower, py::handle upper, py::handle costs, py::handle options, std::optional<std::string> method,
             std::optional<uint64_t> seed, std::optional<fs::path> out, bool resume) {
            return std::make_unique<PyEngine>(to_vector(lower, "lower"), to_vector(upper, "upper"),
                                              to_vector(costs, "costs"),
                                              options.is_none() ? nlohmann::json::object() : json_from_python(options),
                                              method, seed, out, resume);
          },
          py::arg("lower"), py::arg("upper"), py::arg("costs"), py::arg("options") = py::none(),
          py::arg("method") = py::none(), py::arg("seed") = py::none(), py::arg("out") = py::none(),
          py::arg("resume") = false,
          "An engine over a plain box with one cost per level (lowest fidelity first) and no plugins but the "
          "acquisition: options are a campaign document without 'system' (method, model, initial, budget, ...).")
      .def("ask", &PyEngine::ask,
           "The next request, or None when the run is complete; asking again before tell returns the same one. "
           "Ctrl-C stops a proposal within about a second with KeyboardInterrupt; asking again makes it anew.")
      .def("tell", &PyEngine::tell, py::arg("request"), py::arg("robustness"), py::arg("predicates") = py::none(),
           "Records a request's robustness (and per-predicate values); journals it when the engine has out.")
      .def("tell_failure", &PyEngine::tell_failure, py::arg("request"), py::arg("message"),
           py::arg("reason") = "plugin-error",
           "Records that a request could not be evaluated (reason: crash, timeout, non-finite, plugin-error); "
           "its cost is charged and the run goes on, as `mfal run` does with a failed evaluation.")
      .def(
          "evaluate",
          [](PyEngine &e, const Request &r, bool tell) {
            const campaign::EvalResult result = e.evaluate(r);
            if (tell) e.tell_result(r, result);
            return result_dict(result);
          },
          py::arg("request"), py::arg("tell") = true,
          "Campaign engines: runs the campaign's system on the request as `mfal run` does (the campaign's "
          "evaluation.isolation and timeout: a plugin fault, crash or hang is a failed result) and tells the "
          "result unless tell=False. Ctrl-C stops it within about a second with KeyboardInterrupt, the request not told.")
      .def_property_readonly("evaluations",
                             [](const PyEngine &e) {
                               py::list out;
                               for (const auto &ev : e.engine().evaluations())
                                 out.append(json_to_python(campaign::to_json(ev)));
                               return out;
                             },
                             "Every evaluation told, as journal entries (dicts).")
      .def_property_readonly("search_cost", [](const PyEngine &e) { return e.engine().search_cost(); })
      .def_property_readonly("iterations_done", [](const PyEngine &e) { return e.engine().iterations_done(); })
      .def_property_readonly("lower", [](const PyEngine &e) { return to_array(e.engine().config().lower); })
      .def_property_readonly("upper", [](const PyEngine &e) { return to_array(e.engine().config().upper); })
      .def_property_readonly("costs", [](const PyEngine &e) { return to_array(e.engine().config().costs); })
      .def_property_readonly("method", [](const PyEngine &e) { return e.method().label; })
      .def_property_readonly("seed", &PyEngine::seed)
      .def_property_readonly("journal", [](const PyEngine &e) {
        const auto f = e.journal_file();
        return f ? py::object(py::str(f->string())) : py::object(py::none());
      })
      .def("close", &PyEngine::close, "Closes the journal (also on deletion).")
      .def("__enter__", [](PyEngine &e) -> PyEngine & { return e; }, py::return_value_policy::reference)
      .def("__exit__", [](PyEngine &e, py::args) { e.close(); });
}

}  // namespace mfal::python
