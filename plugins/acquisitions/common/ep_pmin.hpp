// p_min: the probability that each of N jointly Gaussian values f ~ N(mu,
// Sigma) is the smallest, by expectation propagation (Hennig & Schuler 2012,
// "Entropy search for information-efficient global optimization", JMLR 13,
// sec. 2.8; EP for Gaussian probabilities: Cunningham, Hennig & Lacoste-
// Julien 2011, "Gaussian probabilities and expectation propagation").
//
// For each k, P[f_k = min] = ∫ N(f; mu, Sigma) Π_{l≠k} [f_l - f_k >= 0] df,
// an integral of a Gaussian over a polyhedron. EP replaces each step factor
// by a Gaussian site t_l(f) = S_l exp(-p_l (c_l'f)²/2 + m_l c_l'f) along
// c_l = (e_l - e_k)/√2 and iterates moment matching with the truncated
// one-dimensional cavity until the sites settle; log P is then the log
// normaliser of N(f; mu, Sigma) Π t_l(f), in closed form.
//
// The converged sites are kept (SiteSet): with them frozen, log P_k is a
// closed-form function of (mu, Sigma), which entropy search uses to update
// p_min cheaply after a hypothetical observation (frozen_update.hpp).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace mfal::plugins::acquisition {

struct EpOptions {
  int max_sweeps = 50;        // passes over all sites
  double tolerance = 1e-3;    // stop when a sweep changes the standardised sites by less (sum of |change|)
  double damping = 1.0;       // gamma in (0, 1]: fraction of each site update taken
};

// The EP approximation of "f_k is the minimum".
struct MinSites {
  int k = 0;
  bool failed = false;            // P[f_k = min] is negligible (EP left the stable range)
  Eigen::VectorXd precision;      // p_l, one per l ≠ k (in index order, k skipped)
  Eigen::VectorXd precision_mean; // m_l ("mean times precision")
  double log_normaliser_sum = 0;  // Σ log S_l
  double log_z = 0;               // log P[f_k = min] (unnormalised over k)
};

struct PminResult {
  Eigen::VectorXd log_p;        // normalised: log Σ exp(log_p) = 0
  std::vector<MinSites> sites;  // one per k
};

// Sigma must be symmetric positive semi-definite (add jitter before).
PminResult ep_pmin(const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma, const EpOptions &options = {});

// The sites in matrix form: h = C m (n values) and R = C diag(√p) (n × n-1),
// C's columns c_l = (e_l - e_k)/√2 for l ≠ k.
Eigen::VectorXd site_h_vector(const MinSites &sites, int n);
Eigen::MatrixXd site_r(const MinSites &sites, int n);

// log P of the Gaussian restricted by frozen sites:
//   log ∫ N(f; mu, Sigma) Π_l t_l(f) df
// = Σ log S_l - ½ Σ m_l²/p_l + mu'h + ½ h'Σh - ½ b'R G⁻¹ R'b - ½ log|G|,
// h = C m, R = C diag(√p), G = I + R'ΣR, b = mu + Σh  (C: columns c_l).
// ep_pmin's log_z is this at its own (mu, Sigma).
double frozen_log_z(const MinSites &sites, const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma);

// Normalises log values in place so that Σ exp = 1; -inf stays -inf.
void normalise_log(Eigen::VectorXd &log_p);

}  // namespace mfal::plugins::acquisition
