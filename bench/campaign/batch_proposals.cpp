// What a batch of q proposals costs against q single proposals: BO with EI
// on the sleep simulator (no sleep, d = 8), n = 64 results told, then the
// engine asked for q requests at once (batch q: each decision conditions on
// the requests before it as pending points, kriging believer); the same
// data with q = 1 asked once gives the single proposal's cost. Prints, per
// q, the batch's wall and CPU time, its split into model (fit and
// believer) and acquisition, and the ratio to q single proposals, with the
// hyperparameters refit at every decision (refit_every 1, the default) and
// once per batch (refit_every q: the q picks share one fit). The pending
// points join the model by a low-rank update of its factor (the exact GP's
// Cholesky grows by their rows; the sparse GP's G and B by theirs,
// model/sparse_gp.hpp: appended), not a refactorisation. --sparse M runs
// the sparse model with M inducing points (model.approximation "sparse").
//
//   batch_proposals [--q 8,32,64] [--n 64] [--dim 8] [--sparse M]
#include "campaign/engine.hpp"
#include "campaign/model_step.hpp"
#include "campaign/system.hpp"
#include "plugin/registry.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace mfal;
using Clock = std::chrono::steady_clock;

double cpu_now() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Cost {
  double wall = 0.0, cpu = 0.0, model = 0.0, acquisition = 0.0;
  size_t proposals = 0;
};

// Tells the run's first n requests (evaluated here), then times one ask of q.
Cost batch_cost(const plugin::Registry &registry, size_t q, int n, int dim, size_t refit_every, int sparse) {
  nlohmann::json doc{
      {"name", "batch"},
      {"system",
       {{"levels", {{{"simulator", "sleep-high"}, {"config", {{"seconds", 0.0}, {"dim", dim}}}}}},
        {"specification", {{"formula", "always (y >= 0)"}}}}},
      {"method", {{"name", "bo"}, {"acquisition", "ei"}, {"batch", q}}},
      {"initial", {{"points", {n}}}},
      {"model", {{"refit_every", refit_every}}},
      {"budget", {{"iterations", 1000}}},
      {"seeds", {1}},
      {"evaluation", {{"isolation", "in-process"}}}};
  if (sparse > 0) {
    doc["model"]["approximation"] = "sparse";
    doc["model"]["inducing_points"] = sparse;
  }
  const campaign::Campaign c = campaign::parse_campaign(doc, "batch.json");
  campaign::System system(c, registry);
  const campaign::MethodSpec &m = c.methods.at(0);
  campaign::Engine engine(campaign::engine_config(c, m, 1, system.space().lower, system.space().upper, system.costs()),
                          campaign::make_proposer(c, m, system, registry, 1));
  // The design, told in order; then the search requests up to the window
  // (q - 1 pending), so the timed batch is a steady-state one.
  for (int told = 0; told < n;) {
    for (const auto &r : engine.ask(static_cast<size_t>(n - told))) {
      engine.tell(r, system.evaluate(r.x, r.level, r.seed));
      ++told;
    }
  }
  Cost cost;
  const double cpu0 = cpu_now();
  const auto t0 = Clock::now();
  const auto asked = engine.ask(q);
  cost.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  cost.cpu = cpu_now() - cpu0;
  for (const auto &r : asked) {
    cost.model += r.fit_time;
    cost.acquisition += r.acq_time;
  }
  cost.proposals = asked.size();
  return cost;
}

}  // namespace

int main(int argc, char **argv) {
  std::vector<size_t> qs{8, 32, 64};
  int n = 64, dim = 8, sparse = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--q") {
      qs.clear();
      std::stringstream ss(v);
      for (std::string x; std::getline(ss, x, ',');) qs.push_back(std::stoul(x));
    } else if (k == "--n") n = std::stoi(v);
    else if (k == "--dim") dim = std::stoi(v);
    else if (k == "--sparse") sparse = std::stoi(v);
    else {
      std::fprintf(stderr, "batch_proposals: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  const plugin::Registry registry({MFAL_PLUGIN_DIR});
  const Cost one = batch_cost(registry, 1, n, dim, 1, sparse);
  if (sparse > 0) std::printf("sparse GP, %d inducing points; ", sparse);
  std::printf("BO, EI, d = %d, n = %d results; one proposal (q = 1): %.1f ms CPU (model %.1f, acquisition %.1f ms)\n",
              dim, n, 1e3 * one.cpu, 1e3 * one.model, 1e3 * one.acquisition);
  std::printf("%5s %12s %10s %12s %12s %12s %14s %18s\n", "q", "refit_every", "proposals", "wall ms", "CPU ms",
              "model ms", "acquisition ms", "CPU / (q x one)");
  for (size_t q : qs)
    for (size_t every : {size_t{1}, q}) {
      const Cost b = batch_cost(registry, q, n, dim, every, sparse);
      std::printf("%5zu %12zu %10zu %12.1f %12.1f %12.1f %14.1f %18.2f\n", q, every, b.proposals, 1e3 * b.wall,
                  1e3 * b.cpu, 1e3 * b.model, 1e3 * b.acquisition,
                  b.cpu / (static_cast<double>(b.proposals) * one.cpu));
    }
  return 0;
}
