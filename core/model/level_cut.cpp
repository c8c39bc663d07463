#include "model/level_cut.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::model {

std::vector<HeldOutSign> held_out_signs(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                        const FitOptions &options) {
  std::vector<HeldOutSign> s;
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
    HeldOutSign h;
    held_out.predict(gp.inputs().row(i).data(), level, h.mean, h.var, nullptr, nullptr);
    h.top_fails = gp.targets()[i] < 0.0;
    s.push_back(h);
  }
  return s;
}

SignAgreement sign_agreement(const std::vector<HeldOutSign> &signs) {
  SignAgreement s;
  for (const HeldOutSign &h : signs) {
    if (h.mean * h.mean < std::max(h.var, 0.0)) continue;  // not decisive
    const bool level_fails = h.mean < 0.0;
    if (level_fails || h.top_fails) (level_fails == h.top_fails ? s.agree : s.disagree) += 1;
  }
  return s;
}

SignAgreement held_out_sign_agreement(const MultiFidelityGp &gp, uint32_t level, const Eigen::VectorXd &box_width,
                                      const FitOptions &options) {
  return sign_agreement(held_out_signs(gp, level, box_width, options));
}

double log_evidence_against(const std::vector<HeldOutSign> &signs) {
  // q_i = P(f_l(x_i) < 0); an exact prediction (sd 0) gives 0, 1 or (mean 0) 1/2.
  std::vector<double> q;
  for (const HeldOutSign &h : signs) {
    const double sd = std::sqrt(std::max(h.var, 0.0));
    q.push_back(sd > 0.0 ? 0.5 * std::erfc(h.mean / (sd * std::sqrt(2.0))) : h.mean < 0.0 ? 1.0 : h.mean > 0.0 ? 0.0 : 0.5);
  }
  // log P(outcomes | a, pi) on a midpoint grid of (0, 1)^2, and at a = 0.
  constexpr int kGrid = 64;
  auto log_likelihood = [&](double a, double pi) {
    double sum = 0.0;
    for (size_t i = 0; i < q.size(); ++i)
      sum += std::log(signs[i].top_fails ? a * q[i] + (1.0 - a) * pi : a * (1.0 - q[i]) + (1.0 - a) * (1.0 - pi));
    return sum;
  };
  std::vector<double> follows, ignores;
  for (int ip = 0; ip < kGrid; ++ip) {
    const double pi = (ip + 0.5) / kGrid;
    ignores.push_back(log_likelihood(0.0, pi));
    for (int ia = 0; ia < kGrid; ++ia) follows.push_back(log_likelihood((ia + 0.5) / kGrid, pi));
  }
  // log of the grid's mean of exp(values), by log-sum-exp.
  auto log_mean_exp = [](const std::vector<double> &v) {
    const double peak = *std::max_element(v.begin(), v.end());
    double sum = 0.0;
    for (double x : v) sum += std::exp(x - peak);
    return peak + std::log(sum / static_cast<double>(v.size()));
  };
  return log_mean_exp(ignores) - log_mean_exp(follows);
}

bool cuts(LevelCut rule, const std::vector<HeldOutSign> &signs) {
  switch (rule) {
    case LevelCut::none:
      return false;
    case LevelCut::sign:
      return sign_agreement(signs).cut();
    case LevelCut::calibrated:
      return log_evidence_against(signs) > std::log(kEvidenceToCut);
  }
  return false;
}

std::vector<bool> levels_to_cut(const MultiFidelityGp &gp, const std::vector<bool> &exempt, const Eigen::VectorXd &box_width,
                                const FitOptions &options, LevelCut rule) {
  if (rule == LevelCut::none) return {};  // no held-out fits for a rule that cuts nothing
  std::vector<bool> cut(gp.num_levels(), false);
  bool any = false;
  for (uint32_t l = 0; l + 1 < gp.num_levels(); ++l) {
    if (l < exempt.size() && exempt[l]) continue;
    if (cuts(rule, held_out_signs(gp, l, box_width, options))) any = cut[l + 1] = true;
  }
  return any ? cut : std::vector<bool>{};
}

std::vector<bool> fit_cutting_levels(MultiFidelityGp &gp, const Eigen::VectorXd &box_width, FitOptions options,
                                     const std::vector<bool> &exempt, LevelCut rule) {
  fit_hyperparameters(gp, box_width, options);
  std::vector<bool> cut = levels_to_cut(gp, exempt, box_width, options, rule);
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
