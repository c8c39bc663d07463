// A worker process's loop, the same in a forked worker and in mfal-worker:
// task frames in, result frames out (worker_protocol.hpp), each evaluation
// judged by run_guarded exactly as in process.
#pragma once

#include "campaign/system.hpp"

namespace mfal::evaluation {

// Serves tasks on socket `fd` until the pool closes it; returns the exit
// status for the process (0: closed; 2: a malformed task; 3: an exception
// escaped, which run_guarded leaves only for a host error).
int serve_tasks(campaign::System &system, int fd);

}  // namespace mfal::evaluation
