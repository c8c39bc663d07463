/*
 * mfal plugin ABI — controllers (interface id "mfal.controller.v1").
 *
 * A controller maps observations to actions. It is created against the
 * layout of the simulator it will drive and must refuse a layout it cannot
 * serve (wrong observation size, discrete vs continuous, ...), so that a
 * mismatch is an error at create time, not garbage at run time.
 */
#ifndef MFAL_CONTROLLER_H
#define MFAL_CONTROLLER_H

#include "base.h"
#include "layout.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MFAL_CONTROLLER_INTERFACE_V1 "mfal.controller.v1"

typedef struct mfal_controller mfal_controller; /* opaque instance */

typedef struct mfal_controller_v1 {
  size_t struct_size; /* MFAL_STRUCT_SIZE(mfal_controller_v1, act) */

  /* Creates an instance from info->config_json for a simulator with
     `layout` (borrowed for the call). Errors: MFAL_ERR_INVALID_ARGUMENT for
     a bad config or a layout the controller cannot serve (the message says
     which dimension disagrees); MFAL_ERR_IO if a file named in the config
     cannot be read. On failure *out stays NULL and the reason goes to
     info->error_buffer. [thread-safe] */
  mfal_status (*create)(const mfal_create_info *info, const mfal_io_layout *layout,
                        mfal_controller **out);

  /* Destroys the instance; NULL is a no-op. [instance-thread] */
  void (*destroy)(mfal_controller *ctrl);

  /* Message of the last failed call, or ""; owned by the instance, valid
     until the next call on it. [instance-thread] */
  const char *(*last_error)(const mfal_controller *ctrl);

  /* Starts an episode; a stochastic controller derives its draws from
     `seed`. [instance-thread] */
  mfal_status (*reset)(mfal_controller *ctrl, uint64_t seed);

  /* Computes the action for `obs` (obs_dim values) into out_action
     (action_dim values), inside the layout's action space (the host fails
     the evaluation otherwise, see layout.h). Errors:
     MFAL_ERR_INVALID_ARGUMENT for wrong sizes;
     MFAL_ERR_NUMERICAL for a non-finite observation. [instance-thread] */
  mfal_status (*act)(mfal_controller *ctrl, const double *obs, size_t obs_dim,
                     double *out_action, size_t action_dim);
} mfal_controller_v1;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MFAL_CONTROLLER_H */
