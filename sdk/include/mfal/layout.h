/*
 * mfal plugin ABI — the observation/action layout a simulator declares and a
 * controller checks against.
 */
#ifndef MFAL_LAYOUT_H
#define MFAL_LAYOUT_H

#include "base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mfal_action_type {
  /* One action value that is an integer index in [0, num_actions),
     passed as a double (action_dim == 1). */
  MFAL_ACTION_DISCRETE = 0,
  /* action_dim real values within [action_lower, action_upper]. The host
     checks every action a controller returns against the simulator's
     layout and never clips: a value outside the bounds (by any margin) or a
     discrete value that is not an index fails that evaluation (reason
     plugin-error) and never reaches the simulator. A controller whose
     output can leave the bounds clamps it itself. */
  MFAL_ACTION_CONTINUOUS = 1
} mfal_action_type;

/*
 * Observation and action layout. Arrays are owned by whoever filled the
 * struct (the simulator instance) and valid for as long as that says.
 */
typedef struct mfal_io_layout {
  size_t struct_size;              /* MFAL_STRUCT_SIZE(mfal_io_layout, action_upper) */
  size_t obs_dim;
  const char *const *obs_names;    /* obs_dim names, in observation order */
  size_t action_dim;               /* 1 for discrete actions */
  int32_t action_type;             /* mfal_action_type */
  int64_t num_actions;             /* discrete only; 0 otherwise */
  const double *action_lower;      /* action_dim values (continuous only; may be NULL for discrete) */
  const double *action_upper;      /* action_dim values */
} mfal_io_layout;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* MFAL_LAYOUT_H */
