// A trainable multilayer perceptron on Eigen, batch in columns: X is
// inputs x batch. Forward keeps what backward needs; backward accumulates
// parameter gradients (for optimisers) and returns the input gradient (for
// TD3's actor update through the critic).
#pragma once

#include "policy.hpp"  // Activation

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace mfal::plugins::mlp {
NLOHMANN_JSON_SERIALIZE_ENUM(Activation, {{Activation::tanh, "tanh"}, {Activation::relu, "relu"}, {Activation::linear, "linear"}, {Activation::sigmoid, "sigmoid"}})
}  // namespace mfal::plugins::mlp

namespace mfal::train {

using mfal::plugins::mlp::Activation;

class Mlp {
 public:
  Mlp() = default;
  // sizes = {inputs, hidden..., outputs}; `hidden` is the activation of every
  // hidden layer, the last layer is linear. Weights ~ N(0, gain^2 / fan_in)
  // (gain sqrt(2) for relu, 1 otherwise; `out_gain` for the last layer),
  // biases 0.
  Mlp(const std::vector<int> &sizes, Activation hidden, double out_gain, std::mt19937_64 &rng);

  int inputs() const { return static_cast<int>(w_.front().cols()); }
  int outputs() const { return static_cast<int>(w_.back().rows()); }
  size_t num_layers() const { return w_.size(); }
  const Eigen::MatrixXd &weights(size_t k) const { return w_[k]; }
  const Eigen::VectorXd &bias(size_t k) const { return b_[k]; }
  Activation activation(size_t k) const { return k + 1 < w_.size() ? hidden_ : Activation::linear; }

  // Returns the outputs (outputs x batch); valid until the next forward.
  const Eigen::MatrixXd &forward(const Eigen::MatrixXd &x);
  // Gradient of a loss with respect to the last forward's outputs → adds the
  // parameter gradients (if accumulate) and returns d loss / d inputs.
  Eigen::MatrixXd backward(const Eigen::MatrixXd &d_out, bool accumulate = true);

  void zero_grad();
  // Flat views for optimisers and search methods (same order everywhere).
  size_t num_params() const;
  Eigen::VectorXd params() const;
  void set_params(const Eigen::VectorXd &theta);
  Eigen::VectorXd grads() const;
  // theta <- tau * other + (1 - tau) * theta (Polyak averaging of targets).
  void soft_update(const Mlp &other, double tau);

 private:
  Activation hidden_ = Activation::tanh;
  std::vector<Eigen::MatrixXd> w_, gw_;
  std::vector<Eigen::VectorXd> b_, gb_;
  std::vector<Eigen::MatrixXd> a_;  // a_[0] = input, a_[k+1] = output of layer k
};

// Adam (Kingma & Ba 2015, Algorithm 1) over a flat parameter vector, with an
// optional global gradient-norm clip.
class Adam {
 public:
  Adam() = default;
  Adam(size_t n, double lr, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8)
      : lr_(lr), b1_(beta1), b2_(beta2), eps_(eps), m_(Eigen::VectorXd::Zero(n)), v_(Eigen::VectorXd::Zero(n)) {}
  void set_lr(double lr) { lr_ = lr; }
  void step(Eigen::VectorXd &theta, Eigen::VectorXd grad, double max_norm = 0.0);
  // Steps the parameters of `net` with its accumulated gradients.
  void step(Mlp &net, double max_norm = 0.0);

 private:
  double lr_ = 1e-3, b1_ = 0.9, b2_ = 0.999, eps_ = 1e-8;
  Eigen::VectorXd m_, v_;
  int64_t t_ = 0;
};

// Standard normal draws from a 64-bit Mersenne Twister by Box-Muller, so the
// numbers do not depend on the standard library's distributions.
double normal(std::mt19937_64 &rng);
double uniform01(std::mt19937_64 &rng);

}  // namespace mfal::train
