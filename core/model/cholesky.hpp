// Cholesky factorisation that survives near-singular covariance matrices.
#pragma once

#include <Eigen/Core>

namespace mfal::model {

// Lower factor L of A + jitter·I. Tries jitter 0 first, then escalates from
// 1e-10 to 1e-2 times the mean diagonal (×10 each time) until Eigen's LLT
// reports success. Returns the jitter used; throws mfal::sdk::NumericalError
// when even the largest jitter fails or A holds a non-finite value.
double robust_cholesky(const Eigen::MatrixXd &a, Eigen::MatrixXd &lower);

// log N(y; 0, K) from the quadratic form yᵀK⁻¹y and K's lower Cholesky
// factor: the one expression of the log marginal likelihood that the
// likelihood's fit and the fitted GP share.
double gaussian_log_density(double quadratic_form, const Eigen::MatrixXd &lower);

}  // namespace mfal::model
