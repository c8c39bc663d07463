#include "model/level_cut.hpp"

#include <algorithm>

namespace mfal::model {

SignAgreement held_out_sign_agreement(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                      const FitOptions &options) {
  SignAgreement s;
  const uint32_t top = gp.num_levels() - 1;
  if (level >= top) return s;
  const size_t d = gp.dim();
  const Ar1Hyperparameters &h = gp.hyperparameters();
  // The sub-model of levels 0 .. level under the same hyperparameters.
  Ar1Hyperparameters sub(gp.kernel_type(), d, level + 1, h.form);
  for (uint32_t l = 0; l <= level; ++l) {
    sub.kernels[l] = h.kernels[l];
    sub.noise[l] = h.noise[l];
    sub.eta[l] = h.eta[l];
  }
  std::copy(h.slope.begin(), h.slope.begin() + static_cast<long>((level + 1) * d), sub.slope.begin());
  std::vector<long> below, at_top;
  for (size_t i = 0; i < gp.levels().size(); ++i)
    (gp.levels()[i] <= level ? below : at_top).push_back(static_cast<long>(i));
  if (below.empty() || at_top.empty()) return s;
  RowMatrix x(static_cast<long>(below.size()), static_cast<long>(d));
  std::vector<uint32_t> lv;
  Eigen::VectorXd y(static_cast<long>(below.size()));
  for (size_t r = 0; r < below.size(); ++r) {
    x.row(static_cast<long>(r)) = gp.inputs().row(below[r]);
    lv.push_back(gp.levels()[static_cast<size_t>(below[r])]);
    y[static_cast<long>(r)] = gp.targets()[below[r]];
  }
  MultiFidelityGp held_out(d, level + 1, gp.kernel_type(), h.form);
  held_out.set_hyperparameters(sub);
  held_out.set_data(x, lv, y);
  FitOptions own = options;
  own.cut_scale.clear();
  fit_hyperparameters(held_out, box_width, own);
  for (long i : at_top) {
    double mean, var;
    held_out.predict(gp.inputs().row(i).data(), level, mean, var, nullptr, nullptr);
    if (mean * mean < std::max(var, 0.0)) continue;  // not decisive
    const bool level_fails = mean < 0.0, top_fails = gp.targets()[i] < 0.0;
    if (level_fails || top_fails) (level_fails == top_fails ? s.agree : s.disagree) += 1;
  }
  return s;
}

std::vector<bool> levels_to_cut(const MultiFidelityGp &gp, const std::vector<bool> &exempt, const Eigen::VectorXd &box_width,
                                const FitOptions &options) {
  std::vector<bool> cut(gp.num_levels(), false);
  bool any = false;
  for (uint32_t l = 0; l + 1 < gp.num_levels(); ++l) {
    if (l < exempt.size() && exempt[l]) continue;
    if (held_out_sign_agreement(gp, l, box_width, options).cut()) any = cut[l + 1] = true;
  }
  return any ? cut : std::vector<bool>{};
}

std::vector<bool> fit_cutting_levels(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, FitOptions options,
                                     const std::vector<bool> &exempt) {
  fit_hyperparameters(gp, box_width, options);
  std::vector<bool> cut = levels_to_cut(gp, exempt, box_width, options);
  if (cut.empty()) return cut;
  Ar1Hyperparameters h = gp.hyperparameters();
  for (uint32_t l = 1; l < h.num_levels(); ++l)
    if (cut[l]) {
      h.eta[l] = 0.0;
      if (h.varying()) std::fill_n(h.slope.begin() + static_cast<long>(l * h.dim()), h.dim(), 0.0);
    }
  gp.set_hyperparameters(h);
  options.cut_scale = cut;
  fit_hyperparameters(gp, box_width, options);
  return cut;
}

}  // namespace mfal::model
