// The cost of isolation: one evaluation in process against the same
// evaluation in a worker process (a pipe round trip per evaluation; the
// worker is forked once, so plugin loading is not counted), on a benchmark
// function (one step: the overhead alone) and on cart-pole with its PPO
// policy (up to 500 steps: a real episode). Prints the per-evaluation
// overhead and the ratio worker / in-process after the runs.
#include "campaign/campaign.hpp"
#include "campaign/system.hpp"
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

campaign::Campaign cartpole() {
  return campaign::parse_campaign({{"system",
                                    {{"levels", {"cartpole"}},
                                     {"controller", "policy-cartpole"},
                                     {"specification", "spec-cartpole"}}}},
                                  "bench.json");
}

template <bool Worker>
void Evaluate(benchmark::State &state, campaign::Campaign (*make)(), const char *name) {
  campaign::System system(make(), registry());
  std::unique_ptr<evaluation::Evaluator> ev;
  if (Worker) ev = std::make_unique<evaluation::WorkerPool>(system, 1, std::nullopt);
  else ev = std::make_unique<evaluation::InProcessEvaluator>(system);
  std::vector<double> x(system.space().dim());
  for (size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * (system.space().lower[i] + system.space().upper[i]);
  uint64_t seed = 0;
  for (auto _ : state) {
    const auto r = evaluation::evaluate(*ev, {seed, x, 0, seed});
    if (!r.ok()) state.SkipWithError("evaluation failed");
    benchmark::DoNotOptimize(r.robustness);
    ++seed;
  }
  state.SetItemsProcessed(state.iterations());
  
}

void InProcessForrester(benchmark::State &s) { Evaluate<false>(s, forrester, "forrester"); }
void WorkerForrester(benchmark::State &s) { Evaluate<true>(s, forrester, "forrester"); }
void InProcessCartpole(benchmark::State &s) { Evaluate<false>(s, cartpole, "cartpole"); }
void WorkerCartpole(benchmark::State &s) { Evaluate<true>(s, cartpole, "cartpole"); }
BENCHMARK(InProcessForrester)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(WorkerForrester)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(InProcessCartpole)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(WorkerCartpole)->UseRealTime()->Unit(benchmark::kMicrosecond);

// Collects each run's real time per iteration for the ratios.
class Ratios : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run> &runs) override {
    for (const auto &r : runs)
      if (!r.error_occurred) times_[r.run_name.function_name] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const char *what : {"Forrester", "Cartpole"}) {
      const auto in = times_.find(std::string("InProcess") + what), w = times_.find(std::string("Worker") + what);
      if (in == times_.end() || w == times_.end()) continue;
      std::printf("%-10s in-process %9.2f us, worker %9.2f us: overhead %8.2f us per evaluation, ratio %.2f\n", what,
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
