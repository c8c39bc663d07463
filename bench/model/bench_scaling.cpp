// How one BO iteration scales with the number of observations n (50 ..
// 1,000) and the dimension d (1 .. 20); two levels (a third of the points
// on the top one), RBF kernels, hyperparameters fitted once at setup.
//   Factorise/n/d   set_data: the n × n covariance and its Cholesky factor
//   Likelihood/n/d  one log marginal likelihood + gradient (what the fit
//                   repeats; counter fit_evals = evaluations a default refit
//                   used at setup, so fit time ≈ fit_evals × this)
//   Acquisition/n/d next_point with EI (batched candidate phase, L-BFGS)
// Counters: bytes_per_obs = bytes held per observation by the GP
// (model_bytes_per_obs) and by the likelihood's cache of pairwise squared
// distances, O(n²·d) (likelihood_bytes_per_obs): the growth of glibc's
// heap in use (mallinfo2: arena + mmapped blocks) while building them.
#include "acquisition/next_point.hpp"
#include "acquisition/space_filling.hpp"
#include "model/fit.hpp"
#include "model/likelihood.hpp"
#include "model/model_api.hpp"
#include "plugin/registry.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <malloc.h>


namespace {

using namespace mfal::model;

double heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

double top(const double *x, size_t d) {
  double f = 0.0;
  for (size_t j = 0; j < d; ++j) f += std::sin(3.0 * x[j] + 0.5 * j) + 0.5 * (x[j] - 0.3) * (x[j] - 0.3);
  return f;
}

struct Setup {
  std::shared_ptr<MultiFidelityGp> gp;
  std::unique_ptr<HostModel> host;
  unsigned fit_evals = 0;
  double model_bytes = 0.0;
};

Setup &setup(size_t n, size_t d) {
  static std::map<std::pair<size_t, size_t>, Setup> cache;
  auto it = cache.find({n, d});
  if (it != cache.end()) return it->second;
  const std::vector<double> pts = mfal::acquisition::latin_hypercube(n, d, 1);
  RowMatrix x(n, d);
  std::vector<uint32_t> levels;
  Eigen::VectorXd y(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < d; ++j) x(i, j) = pts[i * d + j];
    levels.push_back(i % 3 == 0 ? 1 : 0);
    y[i] = levels.back() == 1 ? top(&pts[i * d], d) : 0.8 * top(&pts[i * d], d) + 0.3 * pts[i * d];
  }
  Setup s;
  const double before = heap_bytes();
  s.gp = std::make_shared<MultiFidelityGp>(d, 2);
  s.gp->set_data(x, levels, y);
  s.model_bytes = heap_bytes() - before;
  // One cheap fit for realistic hyperparameters (a single start past
  // n = 200, where a full refit takes too long for a benchmark setup).
  FitOptions fo;
  if (n > 200) fo.random_starts = 0, fo.optimised_starts = 0, fo.max_evaluations = 20;
  s.fit_evals = fit_hyperparameters(*s.gp, Eigen::VectorXd::Ones(static_cast<Eigen::Index>(d)), fo).evaluations;
  if (n > 200) s.fit_evals = 0;  // not a default refit: no count to report
  s.host = std::make_unique<HostModel>(s.gp, std::vector<double>{1.0, 5.0}, std::vector<double>(d, 0.0),
                                       std::vector<double>(d, 1.0));
  return cache.emplace(std::make_pair(n, d), std::move(s)).first->second;
}

const mfal::plugin::Registry &registry() {
  static const mfal::plugin::Registry r(std::vector<std::filesystem::path>{MFAL_PLUGIN_DIR});
  return r;
}

size_t arg_n(const benchmark::State &state) { return static_cast<size_t>(state.range(0)); }
size_t arg_d(const benchmark::State &state) { return static_cast<size_t>(state.range(1)); }

void Factorise(benchmark::State &state) {
  Setup &s = setup(arg_n(state), arg_d(state));
  for (auto _ : state) {
    MultiFidelityGp gp(arg_d(state), 2);
    gp.set_hyperparameters(s.gp->hyperparameters());
    gp.set_data(s.gp->inputs(), s.gp->levels(), s.gp->targets());
    benchmark::DoNotOptimize(gp.jitter());
  }
  state.counters["model_bytes_per_obs"] = s.model_bytes / static_cast<double>(arg_n(state));
}

void Likelihood(benchmark::State &state) {
  Setup &s = setup(arg_n(state), arg_d(state));
  const double before = heap_bytes();
  Ar1Likelihood lik(s.gp->inputs(), s.gp->levels(), s.gp->normalised_targets(), KernelType::Rbf, 2);
  const double bytes = heap_bytes() - before;
  std::vector<double> params(lik.num_params()), grad(lik.num_params());
  s.gp->hyperparameters().pack(params.data());
  for (auto _ : state) benchmark::DoNotOptimize(lik.evaluate(params.data(), grad.data()));
  state.counters["likelihood_bytes_per_obs"] = bytes / static_cast<double>(arg_n(state));
  state.counters["fit_evals"] = s.fit_evals;
}

void Acquisition(benchmark::State &state) {
  Setup &s = setup(arg_n(state), arg_d(state));
  auto acq = registry().create_acquisition("ei");
  mfal::acquisition::NextPointOptions options;
  for (auto _ : state) {
    ++options.seed;
    benchmark::DoNotOptimize(mfal::acquisition::next_point(*s.host->api(), acq, options));
  }
}

// n at d = 7, then d at n = 100.
void sizes(benchmark::internal::Benchmark *b) {
  for (int n : {50, 100, 200, 500, 1000}) b->Args({n, 7});
  for (int d : {1, 2, 5, 10, 20}) b->Args({100, d});
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(Factorise)->Apply(sizes);
BENCHMARK(Likelihood)->Apply(sizes);
BENCHMARK(Acquisition)->Apply(sizes);

BENCHMARK_MAIN();
