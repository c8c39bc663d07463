#include "network.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::plugins::mlp {

PolicyNetwork::PolicyNetwork(Policy policy) : policy_(std::move(policy)) {
  if (policy_.head == HeadType::continuous && policy_.action_low.size() != policy_.output_dim())
    throw PolicyError("PolicyNetwork: continuous action bounds are not set (call bind_to_layout)");
  input_.resize(static_cast<Eigen::Index>(policy_.obs_dim()));
  for (const Layer &l : policy_.layers) activations_.emplace_back(l.bias.size());
}

void PolicyNetwork::act(const double *obs, double *action) {
  const Eigen::Index n = input_.size();
  input_ = ((Eigen::Map<const Eigen::VectorXd>(obs, n) - policy_.obs_mean).array() / policy_.obs_std.array()).matrix();
  if (policy_.obs_clip > 0.0) input_ = input_.cwiseMax(-policy_.obs_clip).cwiseMin(policy_.obs_clip);

  const Eigen::VectorXd *x = &input_;
  for (size_t k = 0; k < policy_.layers.size(); ++k) {
    const Layer &l = policy_.layers[k];
    Eigen::VectorXd &y = activations_[k];
    y.noalias() = l.weights * *x;
    y += l.bias;
    switch (l.activation) {
      case Activation::tanh: y = y.array().tanh().matrix(); break;
      case Activation::relu: y = y.cwiseMax(0.0); break;
      case Activation::linear: break;
      case Activation::sigmoid: y = (1.0 + (-y.array()).exp()).inverse().matrix(); break;
    }
    x = &y;
  }

  const Eigen::VectorXd &z = *x;
  if (policy_.head == HeadType::discrete) {
    Eigen::Index best = 0;
    for (Eigen::Index i = 1; i < z.size(); ++i)
      if (z[i] > z[best]) best = i;  // strict: the first index wins ties
    action[0] = static_cast<double>(best);
    return;
  }
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    const double lo = policy_.action_low[static_cast<size_t>(i)], hi = policy_.action_high[static_cast<size_t>(i)];
    const double a = policy_.bounding == Bounding::squash ? lo + 0.5 * (std::tanh(z[i]) + 1.0) * (hi - lo) : z[i];
    action[i] = std::clamp(a, lo, hi);  // also guards squash against rounding past a bound
  }
}

}  // namespace mfal::plugins::mlp
