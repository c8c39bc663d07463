#include "innovation_information.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::plugins::acquisition {

namespace {
// log Z of a failed factor: finite, so that the vector arithmetic stays
// NaN-free, and below every real one.
constexpr double kFailedLogZ = -1e300;
// The floor of log Z relative to the largest: exp is under 1e-300 there
// (the vectorised exp returns the smallest double rather than 0 further
// down, so p log p must not meet kFailedLogZ).
constexpr double kLogZFloor = -800.0;
}  // namespace

double InnovationInformation::operator()(const FrozenPmin::Update &u) {
  // No live factor: p_min stays uniform at every innovation, no information.
  if (u.size() == 0) return 0.0;
  // log Z_k(w) = log Z_k + ĥw - ĥ²/2 - tq - t²s/2 - (q + ts)²/(2δ) - ½log δ,
  // t = w - ĥ, e = q - ĥs, in powers of w.
  const Eigen::ArrayXd &h = u.h_c.array(), &q = u.q.array(), &s = u.s.array(), &delta = u.delta.array();
  const Eigen::ArrayXd e = q - h * s;
  constant_ = (u.log_z.array() > -HUGE_VAL)
                  .select(u.log_z.array() - 0.5 * h * h + h * q - 0.5 * h * h * s - 0.5 * e * e / delta -
                              0.5 * delta.log(),
                          kFailedLogZ);
  linear_ = h - q + h * s - e * s / delta;
  quadratic_ = -0.5 * s - 0.5 * s * s / delta;
  mixture_.setZero(constant_.size());
  double mean_entropy = 0.0;
  for (size_t j = 0; j < quadrature_.nodes.size(); ++j) {
    const double w = quadrature_.nodes[j];
    // Every factor failed: all sit at the top and p is uniform.
    log_z_ = constant_ + w * (linear_ + w * quadratic_);
    log_z_ = (log_z_ - log_z_.maxCoeff()).max(kLogZFloor);
    p_ = log_z_.exp();
    const double z = p_.sum(), share = quadrature_.weights[j] / z;
    // H = -Σ (p/z) (log_z - log z), p unnormalised.
    mean_entropy += quadrature_.weights[j] * std::log(z) - share * (p_ * log_z_).sum();
    mixture_ += share * p_;
  }
  const double prior_entropy = -(mixture_ > 0.0).select(mixture_ * mixture_.log(), 0.0).sum();
  return std::max(prior_entropy - mean_entropy, 0.0);
}

}  // namespace mfal::plugins::acquisition
