// ABI 1.2 batched calls, each against the single-point path it replaces,
// measured in the same run (the "ratio" counter = single time / batched
// CPU time, so > 1 is a speed-up):
//   candidates/<id>/n   next_point's candidate phase alone: 256 candidates
//                       at both levels of a fitted 7-D two-level GP with n
//                       observations, through evaluate_batch vs evaluate
//   predict/n           the host's predict_batch on 256 points vs 256 predict
//                       calls
// Single-threaded; run it alone on the machine.
#include "acquisition/space_filling.hpp"
#include "model/fit.hpp"
#include "model/model_api.hpp"
#include "plugin/registry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <time.h>

namespace {

constexpr size_t kDim = 7, kCandidates = 256;

double top(const double *x) {
  double f = 0.0;
  for (size_t j = 0; j < kDim; ++j) f += std::sin(3.0 * x[j] + 0.5 * j) + 0.5 * (x[j] - 0.3) * (x[j] - 0.3);
  return f;
}

struct Setup {
  std::shared_ptr<mfal::model::MultiFidelityGp> gp;
  std::unique_ptr<mfal::model::HostModel> host;
};

Setup &setup(size_t n) {
  static std::map<size_t, Setup> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const std::vector<double> pts = mfal::acquisition::latin_hypercube(n, kDim, 1);
  mfal::model::RowMatrix x(n, kDim);
  std::vector<uint32_t> levels;
  Eigen::VectorXd y(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < kDim; ++j) x(i, j) = pts[i * kDim + j];
    levels.push_back(i % 3 == 0 ? 1 : 0);
    y[i] = levels.back() == 1 ? top(&pts[i * kDim]) : 0.8 * top(&pts[i * kDim]) + 0.3 * pts[i * kDim];
  }
  Setup s;
  s.gp = std::make_shared<mfal::model::MultiFidelityGp>(kDim, 2);
  s.gp->set_data(x, levels, y);
  mfal::model::fit_hyperparameters(*s.gp, Eigen::VectorXd::Ones(kDim));
  s.host = std::make_unique<mfal::model::HostModel>(s.gp, std::vector<double>{1.0, 5.0},
                                                    std::vector<double>(kDim, 0.0), std::vector<double>(kDim, 1.0));
  return cache.emplace(n, std::move(s)).first->second;
}

const mfal::plugin::Registry &registry() {
  static const mfal::plugin::Registry r(std::vector<std::filesystem::path>{MFAL_PLUGIN_DIR});
  return r;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of one call of f, best of `repeats` (CPU time, so that the
// ratio holds on a loaded machine too).
template <class F>
double seconds(F &&f, int repeats = 7) {
  double best = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = thread_cpu_seconds();
    f();
    best = std::min(best, thread_cpu_seconds() - t0);
  }
  return best;
}

void candidates(benchmark::State &state, const char *id) {
  Setup &s = setup(static_cast<size_t>(state.range(0)));
  auto acq = registry().create_acquisition(id);
  acq.prepare(*s.host->api(), 3);
  const std::vector<double> xs = mfal::acquisition::latin_hypercube(kCandidates, kDim, 9);
  std::vector<uint32_t> levels(2 * kCandidates);
  std::vector<double> both(2 * kCandidates * kDim), values(2 * kCandidates);
  const uint32_t low = acq.top_level_only() ? 1u : 0u;
  for (size_t i = 0; i < 2 * kCandidates; ++i) {
    std::copy(&xs[(i % kCandidates) * kDim], &xs[(i % kCandidates) * kDim] + kDim, &both[i * kDim]);
    levels[i] = i < kCandidates ? low : 1u;
  }
  auto single = [&] {
    for (size_t i = 0; i < levels.size(); ++i) values[i] = acq.evaluate(&both[i * kDim], kDim, levels[i], nullptr);
  };
  auto batched = [&] { acq.evaluate_batch(both.data(), levels.size(), kDim, levels.data(), values.data(), nullptr); };
  const double t_single = seconds(single);
  for (auto _ : state) batched();
  state.counters["single_ms"] = 1e3 * t_single;
  state.counters["ratio"] = t_single / seconds(batched);
}

void predict(benchmark::State &state) {
  Setup &s = setup(static_cast<size_t>(state.range(0)));
  const mfal_model_api &api = *s.host->api();
  const std::vector<double> xs = mfal::acquisition::latin_hypercube(kCandidates, kDim, 9);
  const std::vector<uint32_t> levels(kCandidates, 1u);
  std::vector<double> mean(kCandidates), var(kCandidates);
  auto single = [&] {
    for (size_t i = 0; i < kCandidates; ++i)
      api.predict(api.model, &xs[i * kDim], 1u, &mean[i], &var[i], nullptr, nullptr);
  };
  auto batched = [&] { api.predict_batch(api.model, xs.data(), levels.data(), kCandidates, mean.data(), var.data()); };
  const double t_single = seconds(single);
  for (auto _ : state) batched();
  state.counters["single_ms"] = 1e3 * t_single;
  state.counters["ratio"] = t_single / seconds(batched);
}

}  // namespace

#define MFAL_BENCH_BATCH(name, id) \
  BENCHMARK_CAPTURE(candidates, name, id)->Arg(60)->Arg(200)->Unit(benchmark::kMillisecond);
MFAL_BENCH_BATCH(entropy_search, "entropy-search")
MFAL_BENCH_BATCH(mes, "mes")
MFAL_BENCH_BATCH(ei, "ei")
MFAL_BENCH_BATCH(lcb, "lcb")
BENCHMARK(predict)->Arg(60)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
