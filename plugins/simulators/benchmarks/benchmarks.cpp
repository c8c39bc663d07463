// The benchmark functions as a simulator: a one-step episode whose
// observation is the function value at the parameters. reset(x) computes
// y = f_level(x); the one step (a single discrete action) ends the episode
// with the same observation. Signals: y, then every x component, then (for
// the reliability problems, which know their failure regions) `region`, the
// 0-based failure region the point belongs to. Reward 0.
// A falsification specification is then simply about y ("always y >= 0").
//
// Config: {"problem": "forrester" | "currin" | "park" | "borehole" |
// "hartmann3" | "four-branch" | "multimodal", "level": "low" | "medium" |
// "high"} (medium only for hartmann3), and optionally "delay_ms": wall time
// each reset sleeps, to stand in for a slow simulator (scaling measurements,
// tests of evaluation workers); any other key is refused.
#include "common/config.hpp"
#include "functions.hpp"

#include <mfal/plugin.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <thread>
#include <cmath>
#include <string>
#include <vector>

namespace mfal::plugins::benchmarks {

class BenchmarkSimulator : public mfal::sdk::Simulator {
 public:
  explicit BenchmarkSimulator(const mfal::sdk::CreateContext &ctx) {
    const auto config = simulators::parse_config(ctx.config_json());
    simulators::check_keys(config, "", {"problem", "level", "delay_ms"});
    if (!config.contains("problem") || !config["problem"].is_string())
      throw mfal::sdk::InvalidArgument("config: /problem must be a string naming the benchmark problem");
    problem_ = &find_problem(config["problem"].get<std::string>());
    const std::string level = config.value("level", problem_->levels.back());
    const auto it = std::find(problem_->levels.begin(), problem_->levels.end(), level);
    if (it == problem_->levels.end())
      throw mfal::sdk::InvalidArgument("config: /level '" + level + "' is not a level of '" + problem_->name + "'");
    level_ = static_cast<std::size_t>(it - problem_->levels.begin());
    x_.assign(problem_->param_names.size(), 0.0);
    const double delay = config.value("delay_ms", 0.0);
    if (!(delay >= 0.0 && delay <= 3.6e6)) throw mfal::sdk::InvalidArgument("config: /delay_ms must be in [0, 3600000]");
    delay_ = std::chrono::duration<double, std::milli>(delay);
  }

  mfal::sdk::SimulatorDescription describe() const override {
    mfal::sdk::SimulatorDescription d;
    for (std::size_t i = 0; i < problem_->param_names.size(); ++i)
      d.params.push_back({problem_->param_names[i], problem_->lower[i], problem_->upper[i],
                          0.5 * (problem_->lower[i] + problem_->upper[i])});
    d.layout.obs_names = {"y"};
    d.layout.discrete = true;
    d.layout.num_actions = 1;
    d.signal_names = {"y"};
    for (const auto &n : problem_->param_names) d.signal_names.push_back(n);
    if (problem_->region) d.signal_names.push_back("region");
    d.time_step = 0.0;
    d.max_steps = 1;
    return d;
  }

  void reset(const double *params, uint64_t /*seed*/, double *obs) override {
    if (delay_.count() > 0.0) std::this_thread::sleep_for(delay_);
    std::copy(params, params + x_.size(), x_.begin());
    y_ = problem_->evaluate(level_, x_.data());
    if (!std::isfinite(y_)) throw mfal::sdk::NumericalError("the function value is not finite at these parameters");
    obs[0] = y_;
  }

  mfal::sdk::StepOutcome step(const double * /*action*/, double *obs) override {
    obs[0] = y_;
    mfal::sdk::StepOutcome outcome;
    outcome.terminated = true;
    return outcome;
  }

  void signals(double *out) const override {
    out[0] = y_;
    std::copy(x_.begin(), x_.end(), out + 1);
    if (problem_->region) out[1 + x_.size()] = problem_->region(x_.data());
  }

 private:
  const Problem *problem_ = nullptr;
  std::size_t level_ = 0;
  std::vector<double> x_;
  double y_ = 0.0;
  std::chrono::duration<double, std::milli> delay_{0.0};
};

}  // namespace mfal::plugins::benchmarks

MFAL_PLUGIN(mfal::plugins::benchmarks::BenchmarkSimulator, "benchmarks", "1.0.0",
            "Standard multi-fidelity benchmark functions (Forrester, Currin, Park, Borehole, Hartmann-3) as one-step simulators")
