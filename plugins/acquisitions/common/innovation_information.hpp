// Entropy search's information gain from a frozen-site update (the
// innovation grid): with p_j = p_min at Gauss-Hermite node w_j,
//   I = H[Σ_j ω_j p_j] - Σ_j ω_j H[p_j]   (≥ 0 by concavity),
// in vector form over the factors k that did not fail (a failed one has
// p_min 0 at every node and adds nothing to either entropy): log Z_k(w) of frozen_update.hpp is a
// quadratic in w, expanded once per candidate into three coefficients, so
// each node costs two multiply-adds and one exp per factor (no log but the
// mixture's). Equal to the point-by-point sum over log_z_at up to rounding
// (tests/acquisition/test_ep_pmin.cpp).
#pragma once

#include "frozen_update.hpp"
#include "quadrature.hpp"

#include <Eigen/Core>

#include <utility>

namespace mfal::plugins::acquisition {

class InnovationInformation {
 public:
  explicit InnovationInformation(Quadrature q = {}) : quadrature_(std::move(q)) {}
  double operator()(const FrozenPmin::Update &u);

 private:
  Quadrature quadrature_;
  Eigen::ArrayXd constant_, linear_, quadratic_, log_z_, p_, mixture_;
};

}  // namespace mfal::plugins::acquisition
