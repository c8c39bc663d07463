#include "ep_pmin.hpp"

#include "gaussian.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mfal::plugins::acquisition {
namespace {

constexpr double kTiny = 1.1920929e-07;  // smallest site update in standardised units (float epsilon, as Hennig)
// Outside |z| <= 6 the truncated cavity is either negligible mass (z < -6:
// f_k is almost surely not below f_l, so P[f_k = min] ~ 0) or no truncation
// at all (z > 6: the site is removed).
constexpr double kZLimit = 6.0;

int other(int j, int k) { return j < k ? j : j + 1; }

// Column l of the symmetric v, of which only the lower triangle is kept.
double at(const Eigen::MatrixXd &v, int i, int l) { return i >= l ? v(i, l) : v(l, i); }

// One EP sweep over the sites of factor k; returns the summed change, or NaN
// when the factor left the stable range. v is symmetric and only its lower
// triangle is read and updated (the rank-one updates cost half).
double sweep(MinSites &s, Eigen::VectorXd &m, Eigen::MatrixXd &v, double damping, Eigen::VectorXd &log_s) {
  const int k = s.k;
  const int n = static_cast<int>(m.size());
  Eigen::VectorXd vc(n);
  double total = 0.0;
  for (int j = 0; j < n - 1; ++j) {
    const int l = other(j, k);
    double &p = s.precision[j];
    double &mp = s.precision_mean[j];
    // Marginal of c'f, c = (e_l - e_k)/√2, under the current approximation.
    const double cvc = 0.5 * (v(l, l) - 2.0 * at(v, k, l) + v(k, k));
    for (int i = 0; i < n; ++i) vc[i] = (at(v, i, l) - at(v, i, k)) / kSqrt2;
    const double cm = (m[l] - m[k]) / kSqrt2;
    // Cavity: remove this site's (p, mp).
    const double cav_var = std::max(cvc / (1.0 - p * cvc), 0.0);
    const double cav_mean = cm + cav_var * (p * cm - mp);
    double z = cav_mean / std::sqrt(cav_var);
    if (std::isnan(z)) z = -std::numeric_limits<double>::infinity();
    if (z < -kZLimit) return std::numeric_limits<double>::quiet_NaN();

    double dp, dmp;
    if (z > kZLimit) {  // the step is (almost) surely satisfied: drop the site
      dp = -p;
      dmp = -mp;
      log_s[j] = 0.0;
    } else {
      // Moments of the cavity times [c'f >= 0] (a one-sided truncated normal).
      const NormalTail tail = normal_tail(z);  // log Phi and the hazard from one erfc
      const double log_cdf = tail.log_cdf;
      const double alpha = tail.hazard / std::sqrt(cav_var);
      const double beta = alpha * (alpha * cav_var + cav_mean);
      const double r = beta / (1.0 - beta);
      const double p_new = r / cav_var;
      const double mp_new = r * (alpha + cav_mean / cav_var) + alpha;
      dp = std::max(-p + kTiny, damping * (p_new - p));
      dmp = std::max(-mp + kTiny, damping * (mp_new - mp));
      const double p_site = p + dp;
      log_s[j] = log_cdf - 0.5 * (std::log(beta) - std::log(p_site) - std::log(cav_var)) +
                 alpha * alpha * cav_var / (2.0 * beta);
    }
    total += std::abs(std::max(dp, dmp));
    p += dp;
    mp += dmp;
    // Rank-one update of the approximate posterior.
    const double denom = 1.0 + dp * cvc;
    v.selfadjointView<Eigen::Lower>().rankUpdate(vc, -dp / denom);
    m += ((dmp - cm * dp) / denom) * vc;
    if (!std::isfinite(m[k])) return std::numeric_limits<double>::quiet_NaN();
  }
  return total;
}

// h = C m and R = C diag(√p) applied implicitly: columns c_j = (e_l - e_k)/√2.
Eigen::VectorXd site_h(const MinSites &s, int n) {
  Eigen::VectorXd h = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n - 1; ++j) {
    const double v = s.precision_mean[j] / kSqrt2;
    h[other(j, s.k)] += v;
    h[s.k] -= v;
  }
  return h;
}

}  // namespace

Eigen::MatrixXd site_r(const MinSites &s, int n) {
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, n - 1);
  for (int j = 0; j < n - 1; ++j) {
    const double v = std::sqrt(s.precision[j]) / kSqrt2;
    r(other(j, s.k), j) = v;
    r(s.k, j) = -v;
  }
  return r;
}

Eigen::VectorXd site_h_vector(const MinSites &s, int n) { return site_h(s, n); }

double frozen_log_z(const MinSites &s, const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma) {
  if (s.failed) return -std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(mu.size());
  if (n == 1) return 0.0;
  const Eigen::VectorXd h = site_h(s, n);
  const Eigen::MatrixXd r = site_r(s, n);
  const Eigen::MatrixXd sr = sigma * r;
  Eigen::MatrixXd g = r.transpose() * sr;
  g.diagonal().array() += 1.0;
  Eigen::LLT<Eigen::MatrixXd> llt(g);
  const Eigen::VectorXd b = mu + sigma * h;
  const Eigen::VectorXd rb = r.transpose() * b;
  double log_det = 0.0;
  for (int i = 0; i < n - 1; ++i) log_det += 2.0 * std::log(llt.matrixL()(i, i));
  double mpm = 0.0;
  for (int j = 0; j < n - 1; ++j)
    if (s.precision_mean[j] != 0.0) mpm += s.precision_mean[j] * s.precision_mean[j] / s.precision[j];
  return s.log_normaliser_sum - 0.5 * mpm + mu.dot(h) + 0.5 * h.dot(sigma * h) - 0.5 * rb.dot(llt.solve(rb)) -
         0.5 * log_det;
}

void normalise_log(Eigen::VectorXd &log_p) {
  const double top = log_p.maxCoeff();
  if (!std::isfinite(top)) {  // every factor failed: nothing is known, be uniform
    log_p.setConstant(-std::log(static_cast<double>(log_p.size())));
    return;
  }
  const double log_sum = top + std::log((log_p.array() - top).exp().sum());
  log_p.array() -= log_sum;
}

PminResult ep_pmin(const Eigen::VectorXd &mu, const Eigen::MatrixXd &sigma, const EpOptions &options) {
  const int n = static_cast<int>(mu.size());
  PminResult out;
  out.log_p.resize(n);
  out.sites.resize(n);
  if (n == 0) return out;
  // EP runs on standardised values g = (f - centre) / scale, so that its
  // smallest site update and its convergence tolerance mean the same at any
  // unit of f. p_min is invariant under that map, and so is each site's
  // normaliser; the sites convert back exactly because every c_l sums to
  // zero (c_l'f = scale c_l'g): p_f = p_g / scale², m_f = m_g / scale.
  const double mean_variance = sigma.diagonal().mean();
  const double scale = mean_variance > 0.0 && std::isfinite(mean_variance) ? std::sqrt(mean_variance) : 1.0;
  const Eigen::VectorXd mu_std = (mu.array() - mu.mean()) / scale;
  const Eigen::MatrixXd sigma_std = sigma / (scale * scale);
  Eigen::VectorXd m(n), log_s(std::max(n - 1, 0));
  Eigen::MatrixXd v(n, n);
  for (int k = 0; k < n; ++k) {
    MinSites &s = out.sites[k];
    s.k = k;
    s.precision = Eigen::VectorXd::Zero(n - 1);
    s.precision_mean = Eigen::VectorXd::Zero(n - 1);
    log_s.setZero();
    m = mu_std;
    v = sigma_std;
    for (int it = 0; it < options.max_sweeps; ++it) {
      const double change = sweep(s, m, v, options.damping, log_s);
      if (std::isnan(change)) {
        s.failed = true;
        break;
      }
      if (change < options.tolerance) break;
    }
    s.log_normaliser_sum = log_s.sum();
    s.precision /= scale * scale;
    s.precision_mean /= scale;
    s.log_z = s.failed ? -std::numeric_limits<double>::infinity() : frozen_log_z(s, mu, sigma);
    out.log_p[k] = s.log_z;
  }
  normalise_log(out.log_p);
  return out;
}

}  // namespace mfal::plugins::acquisition
