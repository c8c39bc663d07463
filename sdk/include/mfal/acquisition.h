/*
 * mfal plugin ABI — acquisition functions (interface id "mfal.acquisition.v1").
 *
 * Each BO iteration the host calls prepare once with the current model, then
 * evaluate many times while its optimiser searches the box at every level it
 * allows; the (x, level) with the largest value is evaluated next. The value
 * is "utility per unit of cost" when the acquisition is cost-aware (the
 * paper's entropy search divided by the level's cost). Larger is better.
 * An acquisition must be deterministic for a given prepare seed.
 */
#ifndef MFAL_ACQUISITION_H
#define MFAL_ACQUISITION_H

#include "base.h"
#include "model.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MFAL_ACQUISITION_INTERFACE_V1 "mfal.acquisition.v1"

typedef struct mfal_acquisition mfal_acquisition; /* opaque instance */

enum {
  /* evaluate can fill out_gradient. */
  MFAL_ACQ_HAS_GRADIENT = 1u << 0,
  /* The acquisition only makes sense on the top level (EI, LCB): the host
     evaluates it there alone. */
  MFAL_ACQ_TOP_LEVEL_ONLY = 1u << 1,
  /* The value already accounts for the level's cost. */
  MFAL_ACQ_COST_AWARE = 1u << 2
};

typedef struct mfal_acquisition_info {
  size_t struct_size; /* MFAL_STRUCT_SIZE(mfal_acquisition_info, flags) */
  uint32_t flags;     /* MFAL_ACQ_* bits */
} mfal_acquisition_info;

typedef struct mfal_acquisition_v1 {
  size_t struct_size; /* MFAL_STRUCT_SIZE(mfal_acquisition_v1, evaluate) for 1.0, .. evaluate_batch) since 1.2, .. set_pending) since 1.3 */

  /* Creates an instance from info->config_json. On failure *out stays NULL
     and the reason goes to info->error_buffer. [thread-safe] */
  mfal_status (*create)(const mfal_create_info *info, mfal_acquisition **out);

  /* Destroys the instance; NULL is a no-op. [instance-thread] */
  void (*destroy)(mfal_acquisition *acq);

  /* Message of the last failed call, or ""; owned by the instance, valid
     until the next call on it. [instance-thread] */
  const char *(*last_error)(const mfal_acquisition *acq);

  /* Writes the acquisition's flags. [instance-thread] */
  mfal_status (*describe)(mfal_acquisition *acq, mfal_acquisition_info *out_info);

  /* Called once per iteration before any evaluate, with the model that the
     following evaluates will see (the table stays valid until the next
     prepare) and a seed from which every random draw of this iteration
     derives (representer points, samples of the minimum, ...).
     Errors: MFAL_ERR_NUMERICAL when the model makes the computation fail.
     [instance-thread] */
  mfal_status (*prepare)(mfal_acquisition *acq, const mfal_model_api *model, uint64_t seed);

  /* Value at (x, level) into *out_value; when out_gradient is not NULL and
     the acquisition has MFAL_ACQ_HAS_GRADIENT, d value / d x (dim values).
     Errors: MFAL_ERR_STATE before prepare; MFAL_ERR_INVALID_ARGUMENT for a
     wrong dimension or level; MFAL_ERR_NUMERICAL for a failure at this x.
     [instance-thread] */
  mfal_status (*evaluate)(mfal_acquisition *acq, const double *x, size_t dim, uint32_t level,
                          double *out_value, double *out_gradient);

  /* --- since 1.2 (present when struct_size >= MFAL_STRUCT_SIZE(
     mfal_acquisition_v1, evaluate_batch); may be NULL) --- */

  /* Values at n points in one call: point i is xs[i*dim .. i*dim+dim) at
     levels[i]; out_values (n) receives what evaluate would return there,
     out_gradients (n x dim, row-major; may be NULL, and is only filled by
     an acquisition with MFAL_ACQ_HAS_GRADIENT) the gradients. Lets the
     host's candidate phase be a few matrix products (with the model's
     batched predictions) instead of n calls. Buffers are caller-owned and
     only read / written during the call. Errors: as evaluate; a failure at
     any point fails the whole call (outputs undefined). n == 0 is a no-op.
     [instance-thread] */
  mfal_status (*evaluate_batch)(mfal_acquisition *acq, const double *xs, size_t n, size_t dim,
                                const uint32_t *levels, double *out_values, double *out_gradients);

  /* --- since 1.3 (present when struct_size >= MFAL_STRUCT_SIZE(
     mfal_acquisition_v1, set_pending); may be NULL) --- */

  /* Batch proposals. When NULL or absent, the acquisition sees pending
     points only through the model (below).

     Called before every prepare with the n points (xs: n x dim, row-major;
     levels: n) that have been proposed but not yet observed: the other
     members of the batch and the evaluations still running. n = 0 when
     there are none. The arrays are borrowed for the call; copy them.
     The model handed to the following prepare already holds these points
     as its LAST n observations, with the kriging believer's value (the
     posterior mean given the real observations), so an acquisition that
     does nothing here still avoids them (their variance has collapsed); one
     with its own batch rule (local penalisation, q-EI, ...) can use the list
     to tell them from real observations.
     Errors: MFAL_ERR_INVALID_ARGUMENT for a wrong dimension or level.
     [instance-thread] */
  mfal_status (*set_pending)(mfal_acquisition *acq, const double *xs, size_t dim, const uint32_t *levels,
                             size_t n);
} mfal_acquisition_v1;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MFAL_ACQUISITION_H */
