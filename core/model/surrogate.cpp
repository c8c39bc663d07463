#include "model/surrogate.hpp"

#include "model/cholesky.hpp"

#include <Eigen/Core>

#include <random>
#include <vector>

namespace mfal::model {

void Surrogate::sample(const double *xs, const uint32_t *levels, size_t n, size_t num_samples, uint64_t seed,
                       double *out) const {
  if (n == 0 || num_samples == 0) return;
  Eigen::VectorXd mean(static_cast<Eigen::Index>(n));
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cov(n, n);
  joint(xs, levels, n, mean.data(), cov.data());
  Eigen::MatrixXd lower;
  robust_cholesky(cov, lower);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd z(static_cast<Eigen::Index>(n));
  for (size_t s = 0; s < num_samples; ++s) {
    for (Eigen::Index j = 0; j < z.size(); ++j) z[j] = normal(rng);
    Eigen::Map<Eigen::VectorXd>(out + s * n, static_cast<Eigen::Index>(n)) = mean + lower * z;
  }
}

void Surrogate::predict_batch(const double *xs, const uint32_t *levels, size_t n, double *mean, double *var) const {
  const size_t d = dim();
  for (size_t i = 0; i < n; ++i) predict(xs + i * d, levels[i], mean[i], var[i], nullptr, nullptr);
}

void Surrogate::cross_covariance_batch(const double *xs, const uint32_t *levels, size_t n, const double *rs,
                                       const uint32_t *rs_levels, size_t r, double *cov) const {
  const size_t d = dim();
  for (size_t i = 0; i < n; ++i) cross_covariance(xs + i * d, levels[i], rs, rs_levels, r, cov + i * r, nullptr);
}

double Surrogate::posterior_mean(const double *x, uint32_t level) const {
  double mean = 0.0, var = 0.0;
  predict(x, level, mean, var, nullptr, nullptr);
  return mean;
}

bool find_incumbent(const Surrogate &model, double *x, double &mean) {
  const uint32_t top = model.num_levels() - 1;
  const size_t d = model.dim();
  std::vector<double> xi(d);
  bool found = false;
  for (size_t i = 0; i < model.num_observations(); ++i) {
    uint32_t level = 0;
    double y = 0.0;
    model.observation(i, xi.data(), level, y);
    if (level != top) continue;
    const double m = model.posterior_mean(xi.data(), top);
    if (!found || m < mean) {
      found = true;
      mean = m;
      std::copy(xi.begin(), xi.end(), x);
    }
  }
  return found;
}

}  // namespace mfal::model
