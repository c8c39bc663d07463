#include "model/box_lbfgs.hpp"

#include <mfal/cpp/errors.hpp>

#include <nlopt.h>

#include <cmath>
#include <exception>

namespace mfal::model {

namespace {

// One NLopt run's view of the search: the best point over all runs, and
// whether this run stopped on a failed evaluation. Nothing may unwind
// through NLopt's C frames, so errors are kept and rethrown after it returns.
struct Search {
  const BoxObjective *f;
  nlopt_opt opt = nullptr;
  unsigned evaluations = 0;
  bool failed = false;
  std::exception_ptr error;
  bool found = false;
  double best = -HUGE_VAL;
  Eigen::VectorXd best_x;
};

double callback(unsigned n, const double *x, double *grad, void *data) {
  auto *s = static_cast<Search *>(data);
  ++s->evaluations;
  try {
    const double value = (*s->f)(x, grad);
    if (!std::isfinite(value)) throw sdk::NumericalError("objective is not finite");
    if (value > s->best) {
      s->best = value;
      s->best_x = Eigen::Map<const Eigen::VectorXd>(x, static_cast<Eigen::Index>(n));
      s->found = true;
    }
    return value;
  } catch (const sdk::NumericalError &) {
    s->failed = true;
  } catch (...) {
    s->error = std::current_exception();
  }
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = 0.0;
  nlopt_force_stop(s->opt);
  return -HUGE_VAL;
}

struct NloptHandle {
  explicit NloptHandle(unsigned n) : opt(nlopt_create(NLOPT_LD_LBFGS, n)) {}
  ~NloptHandle() { nlopt_destroy(opt); }
  NloptHandle(const NloptHandle &) = delete;
  NloptHandle &operator=(const NloptHandle &) = delete;
  nlopt_opt opt;
};

}  // namespace

BoxLbfgsOutcome maximise_in_box(const BoxObjective &f, Eigen::VectorXd &x, const Eigen::VectorXd &lower,
                                const Eigen::VectorXd &upper, const BoxLbfgsSettings &settings) {
  const unsigned n = static_cast<unsigned>(x.size());
  BoxLbfgsOutcome out;
  Search search{&f};
  Eigen::VectorXd lo = lower, hi = upper;
  double fraction = 1.0;  // of the whole box's width, around the best point
  bool whole_box = true;
  while (true) {
    const unsigned left = settings.max_evaluations - search.evaluations;
    if (left == 0) {
      out.hit_limit = true;
      break;
    }
    NloptHandle handle(n);  // fresh curvature memory for every run
    nlopt_set_lower_bounds(handle.opt, lo.data());
    nlopt_set_upper_bounds(handle.opt, hi.data());
    nlopt_set_ftol_rel(handle.opt, settings.relative_tolerance);
    nlopt_set_maxeval(handle.opt, static_cast<int>(left));
    nlopt_set_max_objective(handle.opt, callback, &search);
    search.opt = handle.opt;
    search.failed = false;
    Eigen::VectorXd start = search.found ? search.best_x : x;
    double value = -HUGE_VAL;
    const nlopt_result code = nlopt_optimize(handle.opt, start.data(), &value);
    if (search.error) std::rethrow_exception(search.error);
    if (search.failed) {
      // Nothing to step back to when the start itself failed.
      if (!search.found || out.backtracks == settings.max_backtracks) break;
      ++out.backtracks;
      fraction *= 0.5;
      lo = (search.best_x - fraction * (upper - lower)).cwiseMax(lower);
      hi = (search.best_x + fraction * (upper - lower)).cwiseMin(upper);
      whole_box = false;
      continue;
    }
    if (code == NLOPT_MAXEVAL_REACHED) {
      out.hit_limit = true;
      break;
    }
    if (whole_box) break;  // converged (or stopped by roundoff) with nothing failing
    lo = lower;  // past the failure: the optimum may lie beyond the small box
    hi = upper;
    whole_box = true;
  }
  out.evaluations = search.evaluations;
  out.found = search.found;
  if (search.found) {
    x = search.best_x;
    out.value = search.best;
  }
  return out;
}

}  // namespace mfal::model
