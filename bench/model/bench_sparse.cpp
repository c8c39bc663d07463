// The sparse GP (model/sparse_gp.hpp) against the exact GP, measured in the
// same run: CPU milliseconds per proposal (the model's build from data and
// hyperparameters — for the sparse model as campaigns do it: built at the
// refit's data, then grown by one row per proposal until the next refit,
// SparseGp::appended — then next_point with an acquisition plugin at the
// optimiser's campaign defaults: 256 candidates, 4 + 2 local searches of at
// most 100 evaluations), the hyperparameter fit (sparse: the exact fit on
// fit_points observations, model/fit_subset.hpp) amortised as campaigns
// schedule it: a refit every refit_every proposals, from the previous
// refit's optimum (model/fit.hpp: from_previous_optimum), and every
// full_fit_every-th refit from the full start set; heap bytes per
// observation (glibc's mallinfo2 growth while building) and the process's
// peak resident set; where the exact GP is measured, how far the sparse
// posterior is from it (mean-rms: RMS of the mean difference over 500
// points, in units of the data's standard deviation; sd-err: median
// relative error of the posterior sd), and for the sparse model always how
// far its mean is from the function itself (truth-rms, same units: what the
// fit's hyperparameters and the inducing points together give up; the
// model of the last proposal before the next refit, at the hyperparameters
// of a refit from the previous optimum, the end of a chain of --warm-steps
// of them from a full fit; full-rms: the same at the full start set's
// hyperparameters on the same data). Two levels (a third of the points on
// the top one), RBF kernels, data on a Latin hypercube of a smooth
// function.
//
//   mfal_bench_sparse [--sizes N:D,N:D,...] [--exact-up-to N]
//                     [--exact-fit-up-to N] [--inducing M]
//                     [--fit-points K] [--refit-every R] [--full-fit-every F]
//                     [--warm-steps W] [--acquisition ID] [--proposals P]
//
// The exact GP is measured up to --exact-up-to observations (default 2,000:
// at 10,000 it needs two 800 MB matrices), at the sparse model's
// hyperparameters; its own fit (the full start set on all the data) up to
// --exact-fit-up-to (default 1,000), amortised over refit_every; past it
// the exact figures leave the fit out, which only flatters the exact GP.
// CPU time, not wall time: the figures hold on a loaded machine.
#include "acquisition/next_point.hpp"
#include "acquisition/space_filling.hpp"
#include "model/fit.hpp"
#include "model/fit_subset.hpp"
#include "model/model_api.hpp"
#include "model/multifidelity_gp.hpp"
#include "model/sparse_gp.hpp"
#include "plugin/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <malloc.h>
#include <memory>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace {

using namespace mfal::model;

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

double top(const double *x, size_t d) {
  double f = 0.0;
  for (size_t j = 0; j < d; ++j) f += std::sin(3.0 * x[j] + 0.5 * static_cast<double>(j)) + 0.5 * (x[j] - 0.3) * (x[j] - 0.3);
  return f;
}

struct Data {
  RowMatrix x;
  std::vector<uint32_t> levels;
  Eigen::VectorXd y;
};

Data make_data(size_t n, size_t d) {
  const std::vector<double> pts = mfal::acquisition::latin_hypercube(n, d, 1);
  Data s{RowMatrix(n, d), {}, Eigen::VectorXd(n)};
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < d; ++j) s.x(i, j) = pts[i * d + j];
    s.levels.push_back(i % 3 == 0 ? 1 : 0);
    s.y[i] = s.levels.back() == 1 ? top(&pts[i * d], d) : 0.8 * top(&pts[i * d], d) + 0.3 * pts[i * d];
  }
  return s;
}

struct Options {
  std::vector<std::pair<size_t, size_t>> sizes{{500, 14}, {2000, 14}, {10000, 20}};
  size_t exact_up_to = 2000;
  size_t exact_fit_up_to = 1000;
  size_t inducing = 256;
  size_t fit_points = 256;
  int refit_every = 10;
  int full_fit_every = 10;  // core/campaign/model_step.cpp: kFullFitEvery
  int warm_steps = 3;
  std::string acquisition = "ei";
  int proposals = 3;
};

struct Figures {
  double build_ms = 0, proposal_ms = 0, bytes_per_obs = 0;
  std::shared_ptr<const Surrogate> model;
};

// How far the sparse posterior is from the exact one at 500 random
// top-level points: RMS of the mean difference in units of the data's
// standard deviation, and the median of |sd_sparse / sd_exact - 1|.
std::pair<double, double> accuracy(const Surrogate &sparse, const Surrogate &exact, size_t d, double y_sd) {
  const std::vector<double> pts = mfal::acquisition::latin_hypercube(500, d, 99);
  double sq = 0.0;
  std::vector<double> sd_err;
  for (size_t i = 0; i < 500; ++i) {
    double ms, vs, me, ve;
    sparse.predict(&pts[i * d], 1, ms, vs, nullptr, nullptr);
    exact.predict(&pts[i * d], 1, me, ve, nullptr, nullptr);
    sq += (ms - me) * (ms - me);
    sd_err.push_back(std::abs(std::sqrt(vs / ve) - 1.0));
  }
  std::nth_element(sd_err.begin(), sd_err.begin() + 250, sd_err.end());
  return {std::sqrt(sq / 500.0) / y_sd, sd_err[250]};
}

// RMS of the top-level posterior mean minus the function at the 500 points
// of accuracy(), in units of the data's standard deviation.
double truth_error(const Surrogate &model, size_t d, double y_sd) {
  const std::vector<double> pts = mfal::acquisition::latin_hypercube(500, d, 99);
  double sq = 0.0;
  for (size_t i = 0; i < 500; ++i) {
    const double e = model.posterior_mean(&pts[i * d], 1) - top(&pts[i * d], d);
    sq += e * e;
  }
  return std::sqrt(sq / 500.0) / y_sd;
}

// Builds the model `repeats` times (keeps the last) and proposes `proposals`
// times on it (seeds 1..P); medians are not needed at these repeat counts:
// means of CPU time.
Figures measure(const std::function<std::shared_ptr<const Surrogate>()> &build, size_t d, const Options &o,
                const mfal::plugin::Registry &registry) {
  Figures f;
  const double heap0 = heap_bytes();
  double t = cpu_ms();
  std::shared_ptr<const Surrogate> model = build();
  f.build_ms = cpu_ms() - t;
  f.bytes_per_obs = (heap_bytes() - heap0) / static_cast<double>(model->num_observations());
  HostModel host(model, {1.0, 5.0}, std::vector<double>(d, 0.0), std::vector<double>(d, 1.0));
  auto acq = registry.create_acquisition(o.acquisition);
  mfal::acquisition::NextPointOptions np;
  t = cpu_ms();
  for (int p = 1; p <= o.proposals; ++p) {
    np.seed = static_cast<uint64_t>(p);
    mfal::acquisition::next_point(*host.api(), acq, np);
  }
  f.proposal_ms = (cpu_ms() - t) / o.proposals;
  f.model = model;
  return f;
}

std::vector<std::pair<size_t, size_t>> parse_sizes(const std::string &s) {
  std::vector<std::pair<size_t, size_t>> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto colon = item.find(':');
    out.emplace_back(std::stoul(item.substr(0, colon)), std::stoul(item.substr(colon + 1)));
  }
  return out;
}

}  // namespace

int main(int argc, char **argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--sizes") o.sizes = parse_sizes(v);
    else if (a == "--exact-up-to") o.exact_up_to = std::stoul(v);
    else if (a == "--exact-fit-up-to") o.exact_fit_up_to = std::stoul(v);
    else if (a == "--inducing") o.inducing = std::stoul(v);
    else if (a == "--fit-points") o.fit_points = std::stoul(v);
    else if (a == "--refit-every") o.refit_every = std::stoi(v);
    else if (a == "--full-fit-every") o.full_fit_every = std::stoi(v);
    else if (a == "--warm-steps") o.warm_steps = std::stoi(v);
    else if (a == "--acquisition") o.acquisition = v;
    else if (a == "--proposals") o.proposals = std::stoi(v);
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  const mfal::plugin::Registry registry(std::vector<std::filesystem::path>{MFAL_PLUGIN_DIR});
  std::printf("sparse GP vs exact GP, 2 levels, acquisition %s, m <= %zu inducing, fit on <= %zu points, "
              "a refit every %d proposals, from the previous optimum but every %d-th; CPU ms\n",
              o.acquisition.c_str(), o.inducing, o.fit_points, o.refit_every, o.full_fit_every);
  std::printf("%7s %3s | %9s %9s %9s %9s %9s %9s %11s %9s | %9s %9s %9s %11s %9s | %7s | %9s %9s %9s %9s\n", "n", "d",
              "full-fit", "warm-fit", "fit/prop", "build", "append", "acquire", "per-prop", "B/obs", "x-fit", "x-build",
              "x-acquire", "x-per-prop", "x-B/obs", "ratio", "mean-rms", "sd-err", "truth-rms", "full-rms");
  for (const auto &[n, d] : o.sizes) {
    const Data data = make_data(n, d);
    // The campaign's fit (model.restarts 2, polished) on these rows, CPU ms;
    // from `start` alone when given (a refit from the previous optimum).
    auto fit_ms_on = [&](const RowMatrix &fx, const std::vector<uint32_t> &fl, const Eigen::VectorXd &fy,
                         const Ar1Hyperparameters *start, Ar1Hyperparameters *out) {
      const double t0 = cpu_ms();
      MultiFidelityGp fitted(d, 2);
      if (start) fitted.set_hyperparameters(*start);
      fitted.set_data(fx, fl, fy);
      FitOptions fo;
      fo.polish_evaluations = FitOptions::kCampaignPolishEvaluations;
      fit_hyperparameters(fitted, Eigen::VectorXd::Ones(static_cast<Eigen::Index>(d)),
                          start ? from_previous_optimum(fo) : fo);
      if (out) *out = fitted.hyperparameters();
      return cpu_ms() - t0;
    };
    // The sparse model's refit at the data of the first `count` rows: on
    // their fit subset.
    auto sparse_fit_ms = [&](size_t count, const Ar1Hyperparameters *start, Ar1Hyperparameters *out) {
      const std::vector<size_t> rows =
          fit_subset(std::vector<uint32_t>(data.levels.begin(), data.levels.begin() + static_cast<long>(count)), 2,
                     o.fit_points);
      RowMatrix xs(rows.size(), d);
      std::vector<uint32_t> ls;
      Eigen::VectorXd ys(rows.size());
      for (size_t r = 0; r < rows.size(); ++r) {
        xs.row(r) = data.x.row(rows[r]);
        ls.push_back(data.levels[rows[r]]);
        ys[r] = data.y[rows[r]];
      }
      return fit_ms_on(xs, ls, ys, start, out);
    };
    // The refit of the last proposal's model: the rows before the last
    // refit_every - 1, reached by warm_steps refits from the previous
    // optimum after a full one; the full start set's on the same rows.
    const size_t refit_every = static_cast<size_t>(o.refit_every);
    const size_t grown = std::min<size_t>(n - 1, refit_every - 1), anchor_rows = n - grown;
    const size_t steps = std::min<size_t>(static_cast<size_t>(o.warm_steps), (anchor_rows - 1) / refit_every);
    Ar1Hyperparameters h(KernelType::Rbf, d, 2), h_full(KernelType::Rbf, d, 2);
    sparse_fit_ms(anchor_rows - steps * refit_every, nullptr, &h);
    double warm_ms = 0.0;
    for (size_t k = steps; k-- > 0;) {
      const Ar1Hyperparameters previous = h;
      warm_ms += sparse_fit_ms(anchor_rows - k * refit_every, &previous, &h);
    }
    warm_ms /= static_cast<double>(std::max<size_t>(steps, 1));
    const double fit_ms = sparse_fit_ms(anchor_rows, nullptr, &h_full);
    if (steps == 0) {
      h = h_full;
      warm_ms = fit_ms;
    }
    const double full_every = static_cast<double>(o.full_fit_every);
    const double fit_per_prop = (fit_ms + (full_every - 1.0) * warm_ms) / (full_every * static_cast<double>(refit_every));

    // Built on all but the last refit_every - 1 rows, which then join one
    // at a time: the model of the last proposal before the next refit.
    auto grown_model = [&](const Ar1Hyperparameters &hyper, double *anchor_ms, double *append_ms) {
      SparseOptions so;
      so.max_inducing = o.inducing;
      const Eigen::Index first = static_cast<Eigen::Index>(anchor_rows);
      double t0 = cpu_ms();
      auto gp = std::make_shared<SparseGp>(d, 2, KernelType::Rbf, so);
      gp->set_hyperparameters(hyper);
      gp->set_data(data.x.topRows(first), std::vector<uint32_t>(data.levels.begin(), data.levels.begin() + first),
                   data.y.head(first));
      if (anchor_ms) *anchor_ms = cpu_ms() - t0;
      t0 = cpu_ms();
      for (Eigen::Index r = first; r < static_cast<Eigen::Index>(n); ++r)
        gp = gp->appended(data.x.middleRows(r, 1), {data.levels[static_cast<size_t>(r)]}, data.y.segment(r, 1));
      if (append_ms) *append_ms = grown > 0 ? (cpu_ms() - t0) / static_cast<double>(grown) : 0.0;
      return gp;
    };
    double anchor_ms = 0.0, append_ms = 0.0;
    const Figures s = measure([&] { return grown_model(h, &anchor_ms, &append_ms); }, d, o, registry);
    const double y_sd = std::sqrt((data.y.array() - data.y.mean()).square().mean());
    const double truth_rms = truth_error(*s.model, d, y_sd);
    const double full_rms = truth_error(*grown_model(h_full, nullptr, nullptr), d, y_sd);
    const double r_every = static_cast<double>(o.refit_every);
    const double build_per_prop = (anchor_ms + (r_every - 1.0) * append_ms) / r_every;
    const double per_prop = fit_per_prop + build_per_prop + s.proposal_ms;
    std::printf("%7zu %3zu | %9.1f %9.1f %9.1f %9.1f %9.2f %9.1f %11.1f %9.0f |", n, d, fit_ms, warm_ms, fit_per_prop,
                anchor_ms, append_ms, s.proposal_ms, per_prop, s.bytes_per_obs);
    if (n <= o.exact_up_to) {
      const Figures e = measure(
          [&] {
            auto gp = std::make_shared<MultiFidelityGp>(d, 2);
            gp->set_hyperparameters(h);
            gp->set_data(data.x, data.levels, data.y);
            return gp;
          },
          d, o, registry);
      const double exact_fit = n <= o.exact_fit_up_to ? fit_ms_on(data.x, data.levels, data.y, nullptr, nullptr) : 0.0;
      const double exact_per_prop = exact_fit / o.refit_every + e.build_ms + e.proposal_ms;
      const auto [mean_err, sd_err] = accuracy(*s.model, *e.model, d, y_sd);
      std::printf(" %9s %9.1f %9.1f %11.1f %9.0f | %7.3f | %9.2e %9.2e %9.3f %9.3f\n",
                  n <= o.exact_fit_up_to ? std::to_string(static_cast<long>(exact_fit)).c_str() : "-", e.build_ms,
                  e.proposal_ms, exact_per_prop, e.bytes_per_obs, per_prop / exact_per_prop, mean_err, sd_err,
                  truth_rms, full_rms);
    } else {
      std::printf(" %9s %9s %9s %11s %9s | %7s | %9s %9s %9.3f %9.3f\n", "-", "-", "-", "-", "-", "-", "-", "-", truth_rms,
                  full_rms);
    }
    std::fflush(stdout);
  }
  std::printf("peak resident set: %.0f MB\n", peak_rss_mb());
  return 0;
}
