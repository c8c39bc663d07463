// A hand-made model behind the host model API for the failure-search tests:
// 1-D, every posterior quantity chosen by the test (no GP), each value
// multiplied by an output scale so that scale invariance can be checked.
#pragma once

#include <mfal/model.h>

#include <cmath>
#include <functional>
#include <vector>

namespace mfal::acquisition::test {

struct Belief {
  double mean, var;
};

class HandMadeModel {
 public:
  std::vector<std::function<Belief(double)>> belief;       // per level: posterior of f_l(x)
  std::vector<std::function<double(double)>> cov_with_top;  // per level: cov(f_T(x), f_l(x)), served by joint
  std::vector<double> costs, noise;                         // per level
  std::vector<double> confirmed;                            // confirmed counterexamples (x)
  struct Obs {
    double x;
    uint32_t level;
    double y;
  };
  std::vector<Obs> observations;
  double scale = 1.0;          // robustness units: means x scale, variances x scale^2
  bool serves_confirmed = true;  // false: a 1.0 table (struct_size up to last_error)

  const mfal_model_api *api() {
    api_ = mfal_model_api{};
    api_.struct_size = serves_confirmed ? MFAL_STRUCT_SIZE(mfal_model_api, distinct_tolerance)
                                        : MFAL_STRUCT_SIZE(mfal_model_api, last_error);
    api_.model = reinterpret_cast<mfal_model *>(this);
    api_.dim = [](const mfal_model *) -> size_t { return 1; };
    api_.num_levels = [](const mfal_model *m) { return static_cast<uint32_t>(self(m).costs.size()); };
    api_.cost = [](const mfal_model *m, uint32_t l) { return self(m).costs.at(l); };
    api_.bounds = [](const mfal_model *, double *lo, double *hi) {
      if (lo) *lo = 0.0;
      if (hi) *hi = 1.0;
    };
    api_.num_observations = [](const mfal_model *m) { return self(m).observations.size(); };
    api_.observation = [](const mfal_model *m, size_t i, double *x, uint32_t *level, double *y) -> mfal_status {
      const Obs &o = self(m).observations.at(i);
      *x = o.x;
      *level = o.level;
      *y = o.y * self(m).scale;
      return MFAL_OK;
    };
    api_.predict = [](const mfal_model *m, const double *x, uint32_t level, double *mean, double *var, double *,
                      double *) -> mfal_status {
      const HandMadeModel &h = self(m);
      const Belief b = h.belief.at(level)(*x);
      *mean = b.mean * h.scale;
      *var = b.var * h.scale * h.scale;
      return MFAL_OK;
    };
    api_.cross_covariance = [](const mfal_model *, const double *, uint32_t, const double *, const uint32_t *,
                               size_t, double *, double *) -> mfal_status { return MFAL_ERR_STATE; };
    api_.joint = [](const mfal_model *m, const double *xs, const uint32_t *levels, size_t n, double *mean,
                    double *cov) -> mfal_status {
      const HandMadeModel &h = self(m);
      // Only what the acquisition asks: one level at x, then the top level at x.
      const uint32_t top = static_cast<uint32_t>(h.costs.size() - 1);
      if (n != 2 || levels[1] != top || xs[0] != xs[1]) return MFAL_ERR_INVALID_ARGUMENT;
      const Belief l = h.belief.at(levels[0])(xs[0]), t = h.belief.at(top)(xs[0]);
      mean[0] = l.mean * h.scale;
      mean[1] = t.mean * h.scale;
      cov[0] = l.var * h.scale * h.scale;
      cov[1] = cov[2] = h.cov_with_top.at(levels[0])(xs[0]) * h.scale * h.scale;
      cov[3] = t.var * h.scale * h.scale;
      return MFAL_OK;
    };
    api_.sample = [](const mfal_model *, const double *, const uint32_t *, size_t, size_t, uint64_t, double *) -> mfal_status {
      return MFAL_ERR_STATE;
    };
    api_.incumbent = [](const mfal_model *, double *, double *) -> mfal_status { return MFAL_ERR_STATE; };
    api_.noise_variance = [](const mfal_model *m, uint32_t l) {
      return self(m).noise.at(l) * self(m).scale * self(m).scale;
    };
    api_.last_error = [](const mfal_model *) { return "hand-made model: not served"; };
    api_.num_confirmed = [](const mfal_model *m) { return self(m).confirmed.size(); };
    api_.confirmed = [](const mfal_model *m, size_t i, double *x, double *y) -> mfal_status {
      *x = self(m).confirmed.at(i);
      *y = -1.0 * self(m).scale;
      return MFAL_OK;
    };
    api_.distinct_tolerance = [](const mfal_model *) { return 0.01; };
    return &api_;
  }

 private:
  static const HandMadeModel &self(const mfal_model *m) { return *reinterpret_cast<const HandMadeModel *>(m); }
  mfal_model_api api_{};
};

}  // namespace mfal::acquisition::test
