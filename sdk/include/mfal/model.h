/*
 * mfal plugin ABI — the host model API that acquisitions see.
 *
 * The host owns a surrogate of the robustness over every fidelity level
 * (a GP on one level or an AR1 multi-fidelity GP). Acquisitions reach it only
 * through this function table, so that a third-party acquisition needs no
 * C++. Levels are numbered 0 (lowest fidelity) .. num_levels-1 (the target).
 * The search MINIMISES the top level: counterexamples have robustness < 0.
 * All values are in the units of the observations (not normalised).
 *
 * Lifetime: the table and its model handle are valid for the duration of
 * the acquisition call that receives them (prepare or evaluate) and for
 * every later call until the next prepare; the host never changes the model
 * between a prepare and the evaluates that follow it.
 * Threading: every function is read-only and [thread-safe] for one model.
 */
#ifndef MFAL_MODEL_H
#define MFAL_MODEL_H

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mfal_model mfal_model; /* opaque host object */

typedef struct mfal_model_api {
  size_t struct_size; /* MFAL_STRUCT_SIZE(mfal_model_api, last_error) for 1.0; distinct_tolerance since 1.1; cross_covariance_batch since 1.2 */
  mfal_model *model;  /* pass as the first argument of every function */

  size_t (*dim)(const mfal_model *m);           /* input dimension d */
  uint32_t (*num_levels)(const mfal_model *m);  /* q >= 1 */
  /* Cost of one evaluation at `level` (the manifest's cost). */
  double (*cost)(const mfal_model *m, uint32_t level);
  /* The search box: d values each into lower and upper. */
  void (*bounds)(const mfal_model *m, double *out_lower, double *out_upper);

  /* Observed data. */
  size_t (*num_observations)(const mfal_model *m);
  /* Writes observation i: x (d values), its level and observed value.
     Errors: MFAL_ERR_INVALID_ARGUMENT for i out of range. */
  mfal_status (*observation)(const mfal_model *m, size_t i, double *out_x,
                             uint32_t *out_level, double *out_y);

  /* Posterior mean and variance of the latent function at (x, level).
     out_grad_mean / out_grad_var (d values each) may be NULL; when given,
     they receive the gradients with respect to x. */
  mfal_status (*predict)(const mfal_model *m, const double *x, uint32_t level,
                         double *out_mean, double *out_var,
                         double *out_grad_mean, double *out_grad_var);

  /* Joint posterior of n points xs (n x d, row-major) at levels[n]:
     out_mean (n) and out_cov (n x n, row-major). */
  mfal_status (*joint)(const mfal_model *m, const double *xs, const uint32_t *levels,
                       size_t n, double *out_mean, double *out_cov);

  /* Posterior covariance between one point (x, level) and n points (xs,
     levels): out_cov (n). out_grad (n x d, row-major; may be NULL) receives
     d cov_j / d x. */
  mfal_status (*cross_covariance)(const mfal_model *m, const double *x, uint32_t level,
                                  const double *xs, const uint32_t *levels, size_t n,
                                  double *out_cov, double *out_grad);

  /* num_samples joint posterior draws of the latent function at the n
     points, from a generator seeded by `seed`: out (num_samples x n,
     row-major). Deterministic for a given seed. */
  mfal_status (*sample)(const mfal_model *m, const double *xs, const uint32_t *levels,
                        size_t n, size_t num_samples, uint64_t seed, double *out);

  /* The incumbent on the top level: the observed top-level point with the
     lowest posterior mean (x: d values, its mean into out_mean). Errors:
     MFAL_ERR_STATE when there is no top-level observation. */
  mfal_status (*incumbent)(const mfal_model *m, double *out_x, double *out_mean);

  /* Noise variance of an observation at `level` (in observation units). */
  double (*noise_variance)(const mfal_model *m, uint32_t level);

  /* Message of the last failed call on this model; never NULL. Owned by
     the host; valid until the calling thread's next last_error call. */
  const char *(*last_error)(const mfal_model *m);

  /* ---- since 1.1: the campaign's confirmed counterexamples ----
     Present when struct_size >= MFAL_STRUCT_SIZE(mfal_model_api,
     distinct_tolerance); a 1.0 host stops at last_error, so read these
     only after checking (mfal::sdk::ModelView::has_confirmed does). They
     let an acquisition seek distinct failures: a confirmed counterexample
     is a top-level evaluation (search or confirmation) with robustness
     < 0; the list keeps one per point under the campaign's distinctness
     rule, in journal order (the rule of counterexamples.json). Coordinates
     are those of the searched box, robustness in observation units. */

  /* Number of distinct confirmed counterexamples (0 before the first). */
  size_t (*num_confirmed)(const mfal_model *m);
  /* Writes confirmed counterexample i: x (d values) and its top-level
     robustness (< 0). Errors: MFAL_ERR_INVALID_ARGUMENT for i out of range
     or a NULL output. */
  mfal_status (*confirmed)(const mfal_model *m, size_t i, double *out_x, double *out_y);
  /* The campaign's distinctness rule: two points are one counterexample
     when every coordinate differs by at most this fraction of the box's
     width along it. 0 when the host has no campaign (every point is
     distinct). */
  double (*distinct_tolerance)(const mfal_model *m);

  /* --- since 1.2 (present when struct_size >= MFAL_STRUCT_SIZE(
     mfal_model_api, cross_covariance_batch)) --- */

  /* predict at n points at once (xs: n x d row-major, levels[n]): out_mean
     and out_var (n each). Same values as n predict calls (up to rounding),
     computed as matrix products. Errors: as predict. */
  mfal_status (*predict_batch)(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n,
                               double *out_mean, double *out_var);

  /* Posterior covariance of each of n points (xs, levels) with each of r
     points (rs, rs_levels): out_cov (n x r, row-major), row i being what
     cross_covariance(xs[i], levels[i], rs, rs_levels, r) returns. */
  mfal_status (*cross_covariance_batch)(const mfal_model *m, const double *xs, const uint32_t *levels, size_t n,
                                        const double *rs, const uint32_t *rs_levels, size_t r, double *out_cov);
} mfal_model_api;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MFAL_MODEL_H */
