#include "acquisition/local_search.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <cstring>
#include <exception>

namespace mfal::acquisition {
namespace {

struct Context {
  const UnitObjective *f;
  const std::vector<double> *u0;  // the start, whose value without gradient is value0
  double value0;
  LocalResult best;
  std::vector<double> u;
  std::exception_ptr error;
  nlopt::opt *opt;
  double scale;  // NLopt sees f / scale
};

double trampoline(unsigned n, const double *x, double *grad, void *data) {
  auto *c = static_cast<Context *>(data);
  try {
    c->u.assign(x, x + n);
    // BOBYQA's first point is the start itself: its value is known, bit
    // for bit what f would return.
    const bool at_start = !grad && std::memcmp(x, c->u0->data(), n * sizeof(double)) == 0;
    const double v = at_start ? c->value0 : (*c->f)(c->u, grad);
    if (v > c->best.value) c->best = {c->u, v};
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] /= c->scale;
    return v / c->scale;
  } catch (...) {  // NLopt is C underneath: stop it and rethrow after optimize
    c->error = std::current_exception();
    c->opt->force_stop();
    return 0.0;
  }
}

}  // namespace

LocalResult maximise_locally(const UnitObjective &f, bool use_gradient, const std::vector<double> &u0, double value0,
                             size_t max_evaluations) {
  const unsigned d = static_cast<unsigned>(u0.size());
  // BOBYQA needs at least two dimensions' worth of interpolation points; in
  // 1-D NLopt substitutes it internally, which is fine.
  nlopt::opt opt(use_gradient ? nlopt::LD_LBFGS : nlopt::LN_BOBYQA, d);
  // L-BFGS (Luksan's) also stops once no gradient component exceeds 1e-8,
  // an absolute test that NLopt does not expose: in the objective's unit
  // (EI and LCB are in y's) it stopped a campaign at output scale 1e-6 up to
  // 1e-6 of the box short of where the 1x campaign stopped. Divided by the
  // start's magnitude, that test is relative like the others.
  const double scale = use_gradient && std::isfinite(value0) && value0 != 0.0 ? std::abs(value0) : 1.0;
  Context c{&f, &u0, value0, {u0, value0}, {}, nullptr, &opt, scale};
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  opt.set_max_objective(trampoline, &c);
  opt.set_maxeval(static_cast<int>(max_evaluations));
  opt.set_xtol_rel(1e-8);
  opt.set_ftol_rel(1e-10);
  if (!use_gradient) opt.set_initial_step(0.05);
  std::vector<double> x = u0;
  double value = value0 / scale;
  try {
    opt.optimize(x, value);
  } catch (const nlopt::forced_stop &) {
  } catch (const nlopt::roundoff_limited &) {
  } catch (const std::runtime_error &) {  // "nlopt failure": keep the best point seen
  }
  if (c.error) std::rethrow_exception(c.error);
  return c.best;
}

}  // namespace mfal::acquisition
