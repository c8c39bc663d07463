#include "mlp.hpp"

#include <cmath>

namespace mfal::train {

double uniform01(std::mt19937_64 &rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double normal(std::mt19937_64 &rng) {
  const double u1 = 1.0 - uniform01(rng), u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

Mlp::Mlp(const std::vector<int> &sizes, Activation hidden, double out_gain, std::mt19937_64 &rng) : hidden_(hidden) {
  for (size_t k = 0; k + 1 < sizes.size(); ++k) {
    const bool last = k + 2 == sizes.size();
    const double gain = last ? out_gain : (hidden == Activation::relu ? std::sqrt(2.0) : 1.0);
    const double sd = gain / std::sqrt(static_cast<double>(sizes[k]));
    Eigen::MatrixXd w(sizes[k + 1], sizes[k]);
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = sd * normal(rng);
    w_.push_back(w);
    b_.push_back(Eigen::VectorXd::Zero(sizes[k + 1]));
  }
  zero_grad();
  a_.resize(w_.size() + 1);
}

const Eigen::MatrixXd &Mlp::forward(const Eigen::MatrixXd &x) {
  a_[0] = x;
  for (size_t k = 0; k < w_.size(); ++k) {
    Eigen::MatrixXd z = w_[k] * a_[k];
    z.colwise() += b_[k];
    switch (activation(k)) {
      case Activation::tanh: a_[k + 1] = z.array().tanh().matrix(); break;
      case Activation::relu: a_[k + 1] = z.cwiseMax(0.0); break;
      case Activation::linear: a_[k + 1] = std::move(z); break;
      case Activation::sigmoid: a_[k + 1] = (1.0 + (-z.array()).exp()).inverse().matrix(); break;
    }
  }
  return a_.back();
}

Eigen::MatrixXd Mlp::backward(const Eigen::MatrixXd &d_out, bool accumulate) {
  Eigen::MatrixXd d = d_out;  // gradient with respect to a_[k + 1]
  for (size_t k = w_.size(); k-- > 0;) {
    switch (activation(k)) {  // to the gradient with respect to z_k
      case Activation::tanh: d.array() *= 1.0 - a_[k + 1].array().square(); break;
      case Activation::relu: d.array() *= (a_[k + 1].array() > 0.0).cast<double>(); break;
      case Activation::linear: break;
      case Activation::sigmoid: d.array() *= a_[k + 1].array() * (1.0 - a_[k + 1].array()); break;
    }
    if (accumulate) {
      gw_[k].noalias() += d * a_[k].transpose();
      gb_[k] += d.rowwise().sum();
    }
    d = w_[k].transpose() * d;
  }
  return d;
}

void Mlp::zero_grad() {
  gw_.resize(w_.size());
  gb_.resize(b_.size());
  for (size_t k = 0; k < w_.size(); ++k) {
    gw_[k] = Eigen::MatrixXd::Zero(w_[k].rows(), w_[k].cols());
    gb_[k] = Eigen::VectorXd::Zero(b_[k].size());
  }
}

size_t Mlp::num_params() const {
  size_t n = 0;
  for (size_t k = 0; k < w_.size(); ++k) n += static_cast<size_t>(w_[k].size() + b_[k].size());
  return n;
}

namespace {
// Visits every parameter tensor (weights then bias per layer) with its flat offset.
template <class W, class B, class F>
void each_tensor(W &w, B &b, F &&f) {
  Eigen::Index at = 0;
  for (size_t k = 0; k < w.size(); ++k) {
    f(w[k].data(), w[k].size(), at);
    at += w[k].size();
    f(b[k].data(), b[k].size(), at);
    at += b[k].size();
  }
}
}  // namespace

Eigen::VectorXd Mlp::params() const {
  Eigen::VectorXd theta(static_cast<Eigen::Index>(num_params()));
  each_tensor(w_, b_, [&](const double *p, Eigen::Index n, Eigen::Index at) {
    theta.segment(at, n) = Eigen::Map<const Eigen::VectorXd>(p, n);
  });
  return theta;
}

void Mlp::set_params(const Eigen::VectorXd &theta) {
  each_tensor(w_, b_, [&](double *p, Eigen::Index n, Eigen::Index at) {
    Eigen::Map<Eigen::VectorXd>(p, n) = theta.segment(at, n);
  });
}

Eigen::VectorXd Mlp::grads() const {
  Eigen::VectorXd g(static_cast<Eigen::Index>(num_params()));
  each_tensor(gw_, gb_, [&](const double *p, Eigen::Index n, Eigen::Index at) {
    g.segment(at, n) = Eigen::Map<const Eigen::VectorXd>(p, n);
  });
  return g;
}

void Mlp::soft_update(const Mlp &other, double tau) {
  for (size_t k = 0; k < w_.size(); ++k) {
    w_[k] = tau * other.w_[k] + (1.0 - tau) * w_[k];
    b_[k] = tau * other.b_[k] + (1.0 - tau) * b_[k];
  }
}

void Adam::step(Eigen::VectorXd &theta, Eigen::VectorXd g, double max_norm) {
  if (max_norm > 0.0) {
    const double norm = g.norm();
    if (norm > max_norm) g *= max_norm / norm;
  }
  ++t_;
  m_ = b1_ * m_ + (1.0 - b1_) * g;
  v_ = b2_ * v_ + (1.0 - b2_) * g.cwiseProduct(g);
  const double c1 = 1.0 - std::pow(b1_, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(b2_, static_cast<double>(t_));
  theta.array() -= lr_ * (m_.array() / c1) / ((v_.array() / c2).sqrt() + eps_);
}

void Adam::step(Mlp &net, double max_norm) {
  Eigen::VectorXd theta = net.params();
  step(theta, net.grads(), max_norm);
  net.set_params(theta);
}

}  // namespace mfal::train
