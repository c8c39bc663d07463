// A controller plugin that calls a Python policy through the embedded
// interpreter (plugins/python-bridge): a trained Stable-Baselines3 model's
// `predict`, a torch module, any callable — no conversion needed. The config
// (README.md):
//   "policy": "module:attribute"   the callable, or the factory with "create"
//   "create": true                  call it with "kwargs" to build the policy
//   "kwargs": {...}
//   "method": "predict"             call this method instead of the object
//   "call_kwargs": {...}            passed to every call (SB3: {"deterministic": true})
//   "obs_dtype": "float64" | "float32"
//   "python_path": [folders], relative to the manifest's folder
// The call gets the observation as a 1-D numpy array and returns the action
// (a tuple's first item is taken: SB3's (action, state)). Discrete: one
// integer in [0, n); continuous: action_dim numbers. A Python exception fails
// that act with MFAL_ERR_INTERNAL and the traceback as last error.
#include "embedded_python.hpp"

#include <mfal/plugin.hpp>
#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>

#include <cmath>
#include <string>
#include <vector>

namespace mfal::plugins::python_policy {

namespace py = pybind11;
namespace bridge = python_bridge;
using Json = nlohmann::json;

class PythonPolicy : public sdk::Controller {
 public:
  PythonPolicy(const sdk::CreateContext &ctx, const sdk::Layout &layout) : layout_(layout) {
    Json cfg;
    try {
      cfg = Json::parse(ctx.config_json());
    } catch (const Json::exception &e) {
      throw sdk::InvalidArgument(std::string("config: not JSON: ") + e.what());
    }
    sdk::Config(ctx.config_json(),
                {"policy", "create", "kwargs", "method", "call_kwargs", "obs_dtype", "python_path"});
    if (!cfg.contains("policy") || !cfg.at("policy").is_string())
      throw sdk::InvalidArgument("config: /policy must name the policy, \"module:attribute\"");
    const std::string dtype = cfg.value("obs_dtype", std::string("float64"));
    if (dtype != "float64" && dtype != "float32")
      throw sdk::InvalidArgument("config: /obs_dtype: expected \"float64\" or \"float32\"");
    float32_obs_ = dtype == "float32";
    bridge::ensure_interpreter();
    bridge::with_python("create", MFAL_ERR_INVALID_ARGUMENT, [&] {
      std::vector<std::string> path;
      if (cfg.contains("python_path")) path = cfg.at("python_path").get<std::vector<std::string>>();
      bridge::add_to_sys_path(path, ctx.resource_dir());
      py::object policy = bridge::resolve(cfg.at("policy").get<std::string>(), "/policy");
      if (cfg.value("create", false)) {
        const py::dict kwargs = cfg.contains("kwargs") ? py::dict(bridge::to_python(cfg.at("kwargs"))) : py::dict();
        policy = policy(**kwargs);
      }
      call_ = cfg.contains("method") ? py::object(policy.attr(cfg.at("method").get<std::string>().c_str())) : policy;
      call_kwargs_ = cfg.contains("call_kwargs") ? py::dict(bridge::to_python(cfg.at("call_kwargs"))) : py::dict();
    });
  }

  ~PythonPolicy() override {
    if (!Py_IsInitialized()) {  // past Python's finalisation: nothing to release
      call_.release(), call_kwargs_.release();
      return;
    }
    py::gil_scoped_acquire gil;
    call_ = py::object(), call_kwargs_ = py::object();
  }

  void act(const double *obs, double *action) override {
    bridge::with_python("act", MFAL_ERR_INTERNAL, [&] {
      py::array_t<double> o(layout_.obs_dim(), obs);
      py::object result = call_(float32_obs_ ? py::object(o.attr("astype")("float32")) : py::object(o), **call_kwargs_);
      if (py::isinstance<py::tuple>(result)) result = result.cast<py::tuple>()[0];
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
      if (!a) throw sdk::InvalidArgument("act: the policy returned no array of numbers");
      if (static_cast<size_t>(a.size()) != layout_.action_dim())
        throw sdk::InvalidArgument("act: the policy returned " + std::to_string(a.size()) + " values, the simulator takes " +
                                   std::to_string(layout_.action_dim()));
      for (size_t i = 0; i < layout_.action_dim(); ++i) action[i] = a.data()[i];
    });
    if (layout_.discrete && !(action[0] == std::floor(action[0]) && action[0] >= 0 && action[0] < double(layout_.num_actions)))
      throw sdk::InvalidArgument("act: the policy returned " + std::to_string(action[0]) +
                                 ", not a discrete action in [0, " + std::to_string(layout_.num_actions) + ")");
  }

 private:
  sdk::Layout layout_;
  bool float32_obs_ = false;
  py::object call_, call_kwargs_;
};

}  // namespace mfal::plugins::python_policy

MFAL_PLUGIN(mfal::plugins::python_policy::PythonPolicy, "python-policy", "1.0.0",
            "A Python policy (a callable, e.g. a Stable-Baselines3 model's predict) hosted by an embedded interpreter")
