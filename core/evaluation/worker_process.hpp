// One mfal-worker process on a socket, the pieces every user of worker
// processes shares (the evaluation pool, the hub that keeps idle workers
// between runs, the create-probe, the proposal worker, the isolated plugin
// check): starting it, telling how it ended, ending its group.
#pragma once

#include "evaluation/shared_note.hpp"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace mfal::evaluation {

// A worker gets this long to load its plugins and build what it serves.
inline constexpr auto kWorkerSetupTimeout = std::chrono::seconds(120);

// A worker started on one end of a fresh socket pair: its pid and our end.
struct Connected {
  pid_t pid;
  int fd;
};

// A running worker as the pool and the hub hold it.
struct WorkerProcess {
  pid_t pid = -1;  // -1: none running
  int fd = -1;     // this side of the worker's socket
  std::unique_ptr<SharedNote> note;  // the plugin call it is in (kept across restarts)
};
// `binary <parent pid>` with its end of the socket on exec_worker_fd, `note`
// on exec_worker_note_fd, stdout on stderr and every other descriptor
// closed; in its own process group (pgid = its pid), so that what a plugin
// forked can be ended with it. Throws RuntimeError when it cannot start.
Connected spawn_connected(const std::filesystem::path &binary, int note);

// "the worker process was killed by signal 11 (Segmentation fault)", or
// the exit status "in the middle of <during>"; `process` names the process.
std::string describe_status(int status, const char *during = "the evaluation",
                            const char *process = "the worker process");

// Whether the wait status is a signal no plugin raises on itself by
// faulting (SIGKILL, SIGTERM, SIGINT, SIGHUP, SIGQUIT): someone outside sent it.
bool killed_from_outside(int status);

// Ends what is left of a worker's process group (the worker itself, a
// plugin's children). Call it before reaping: while the zombie stays, its
// pid (the group's id) cannot be reused.
void end_group(pid_t pid);

// Whether the worker has ended, without reaping it (its zombie keeps the id).
bool has_died(pid_t pid);

// Reaps the worker; its wait status.
int reap(pid_t pid);

// Waits up to 2 s for a worker that closed its socket to finish dying
// (unless `kill_first`), then ends its group and reaps it. Its wait status;
// *killed_here: whether the signal that ended it was ours.
int stop_worker(pid_t pid, bool kill_first, bool *killed_here = nullptr);

// stop_worker on the worker, if one runs, then closes our socket end: it
// holds none after. Its wait status (0 when none ran).
int end_worker(WorkerProcess &w, bool kill_first = true, bool *killed_here = nullptr);

// A process that notes its plugin calls in a fresh note (on
// exec_worker_note_fd) and talks through its standard streams, not a
// socket: `argv`, leading its own process group, with 0-2 inherited.
// Throws RuntimeError when it cannot start.
WorkerProcess spawn_noted(const std::vector<std::string> &argv);

// Waits for `w` to end while its plugin calls keep returning, at least one
// every `stall`: its wait status (reaped), or nothing when none returned in
// time (its group is then ended and reaped).
std::optional<int> wait_unless_stalled(WorkerProcess &w, std::chrono::duration<double> stall);

}  // namespace mfal::evaluation
