// The cost of isolation: one evaluation in process against the same
// evaluation in a worker process (mfal-worker, started by posix_spawn; a
// socket round trip per evaluation; workers start once, so plugin loading
// is not counted), on a benchmark function (one step: the overhead alone),
// on cart-pole with its PPO policy (up to 500 steps: a real episode) and on
// the numpy cart-pole behind the Python bridge. Prints the per-evaluation overhead and the
// ratio to in-process after the runs (medians with repetitions), and what
// starting one worker costs (once per worker, and again after each crash).
#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/in_process.hpp"
#include "evaluation/worker_pool.hpp"
#include "plugin/registry.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>

namespace {

using namespace mfal;

const plugin::Registry &registry() {
  static const plugin::Registry r({MFAL_PLUGIN_DIR});
  return r;
}

campaign::Campaign forrester() {
  return campaign::parse_campaign(
      {{"system", {{"levels", {"forrester-high"}}, {"specification", {{"formula", "always (y >= 0)"}}}}}}, "bench.json");
}

campaign::Campaign cartpole_with(const char *simulator) {
  return campaign::parse_campaign({{"system",
                                    {{"levels", {simulator}},
                                     {"controller", "policy-cartpole"},
                                     {"specification", "spec-cartpole"}}}},
                                  "bench.json");
}
campaign::Campaign cartpole() { return cartpole_with("cartpole"); }
campaign::Campaign python_cartpole() { return cartpole_with("python-cartpole"); }

enum class Where { in_process, exec };

// The evaluator for `where` on `system` (of campaign `c`).
std::unique_ptr<evaluation::Evaluator> evaluator(const campaign::Campaign &c, campaign::System &system, Where where) {
  if (where == Where::in_process) return std::make_unique<evaluation::InProcessEvaluator>(system);
  return std::make_unique<evaluation::WorkerPool>(
      system, 1, std::nullopt, evaluation::ExecWorker{MFAL_WORKER_BINARY, evaluation::encode_setup(c, registry())});
}

// A campaign and its system; nothing (the benchmark skipped) when it
// cannot be built (python-cartpole: built without Python).
struct Subject {
  campaign::Campaign c;
  campaign::System system;
};
std::unique_ptr<Subject> subject(benchmark::State &state, campaign::Campaign (*make)()) {
  try {
    campaign::Campaign c = make();
    campaign::System system(c, registry());
    return std::make_unique<Subject>(Subject{std::move(c), std::move(system)});
  } catch (const std::exception &e) {
    state.SkipWithError(e.what());
    return nullptr;
  }
}

// One evaluation per iteration (workers started before the timing).
void Evaluate(benchmark::State &state, campaign::Campaign (*make)(), Where where) {
  const auto s = subject(state, make);
  if (!s) return;
  const campaign::Space &space = s->system.space();
  const auto ev = evaluator(s->c, s->system, where);
  std::vector<double> x(space.dim());
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * (space.lower[i] + space.upper[i]);
  uint64_t seed = 0;
  for (auto _ : state) {
    const auto r = evaluation::evaluate(*ev, {seed, x, 0, seed});
    if (!r.ok()) state.SkipWithError("evaluation failed");
    benchmark::DoNotOptimize(r.robustness);
    ++seed;
  }
  state.SetItemsProcessed(state.iterations());
}

// Starting (and stopping) one worker: what a crash or timeout costs on top
// of its evaluation, and what each worker costs once per run.
void Start(benchmark::State &state, campaign::Campaign (*make)(), Where where) {
  const auto s = subject(state, make);
  if (!s) return;
  for (auto _ : state) benchmark::DoNotOptimize(evaluator(s->c, s->system, where).get());
}

#define MFAL_BENCH_EVALUATION(name, make, where)                                  \
  void name(benchmark::State &s) { Evaluate(s, make, where); }                   \
  BENCHMARK(name)->UseRealTime()->Unit(benchmark::kMicrosecond)

MFAL_BENCH_EVALUATION(InProcessForrester, forrester, Where::in_process);
MFAL_BENCH_EVALUATION(ExecForrester, forrester, Where::exec);
MFAL_BENCH_EVALUATION(InProcessCartpole, cartpole, Where::in_process);
MFAL_BENCH_EVALUATION(ExecCartpole, cartpole, Where::exec);
MFAL_BENCH_EVALUATION(InProcessPythonCartpole, python_cartpole, Where::in_process);
MFAL_BENCH_EVALUATION(ExecPythonCartpole, python_cartpole, Where::exec);

#define MFAL_BENCH_START(name, make, where)                                       \
  void name(benchmark::State &s) { Start(s, make, where); }                      \
  BENCHMARK(name)->UseRealTime()->Unit(benchmark::kMillisecond)

MFAL_BENCH_START(StartExecCartpole, cartpole, Where::exec);
MFAL_BENCH_START(StartExecPythonCartpole, python_cartpole, Where::exec);

// Collects each benchmark's real time per iteration for the ratios: the
// median over repetitions when there are several (the machine is shared:
// use --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true).
class Ratios : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run> &runs) override {
    for (const auto &r : runs)
      if (!r.error_occurred && (r.run_type == Run::RT_Iteration || r.aggregate_name == "median"))
        times_[r.run_name.function_name] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const char *what : {"Forrester", "Cartpole", "PythonCartpole"}) {
      const auto in = times_.find(std::string("InProcess") + what);
      if (in == times_.end()) continue;
      const auto w = times_.find(std::string("Exec") + what);
      if (w == times_.end()) continue;
      std::printf("%-14s in-process %9.2f us, worker %9.2f us: overhead %8.2f us per evaluation, ratio %.2f\n", what,
                  in->second, w->second, w->second - in->second, w->second / in->second);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  Ratios reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
