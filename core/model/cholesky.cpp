#include "model/cholesky.hpp"

#include <mfal/cpp/errors.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <string>

namespace mfal::model {

double robust_cholesky(const Eigen::MatrixXd &a, Eigen::MatrixXd &lower) {
  if (!a.allFinite()) throw sdk::NumericalError("covariance matrix holds a non-finite value");
  const Eigen::Index n = a.rows();
  if (n == 0) {
    lower.resize(0, 0);
    return 0.0;
  }
  const double mean_diag = a.diagonal().mean();
  const double scale = mean_diag > 0.0 ? mean_diag : 1.0;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::MatrixXd shifted;
  double jitter = 0.0;
  for (int attempt = 0; attempt <= 9; ++attempt) {
    if (attempt == 0) {
      llt.compute(a);
    } else {
      jitter = scale * std::pow(10.0, attempt - 11);  // 1e-10 .. 1e-2
      shifted = a;
      shifted.diagonal().array() += jitter;
      llt.compute(shifted);
    }
    if (llt.info() == Eigen::Success) {
      lower = llt.matrixL();
      return jitter;
    }
  }
  throw sdk::NumericalError("covariance matrix is not positive definite even with jitter " + std::to_string(jitter));
}

double gaussian_log_density(double quadratic_form, const Eigen::MatrixXd &lower) {
  static const double log_2pi = std::log(2.0 * M_PI);
  return -0.5 * quadratic_form - lower.diagonal().array().log().sum() - 0.5 * static_cast<double>(lower.rows()) * log_2pi;
}

}  // namespace mfal::model
