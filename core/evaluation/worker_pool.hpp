// Evaluations in worker processes on this machine: the default, because a
// third-party plugin that crashes, aborts, calls exit() or hangs must cost
// one evaluation, not the campaign.
//
// Each worker is a fork() of this process taken after `system` was built,
// so its plugins are loaded and created once per worker (not per
// evaluation), and a restarted worker starts from the same fresh instances.
// A worker that dies or overruns the timeout is killed and reaped; its task
// comes back as a failed outcome (crash / timeout, with the signal or exit
// status) and the slot gets a new worker on its next task. Plugin errors
// and NaN/Inf are judged inside the worker exactly as in process
// (run_guarded), so both evaluators give identical outcomes for a healthy
// plugin.
//
// Caveats of fork without exec: a plugin that starts threads while being
// created (an interpreter, a thread pool) has no threads in the workers.
// Such a plugin says so in its manifest ("fork_safe": false, as the Python
// bridges do); make_evaluator then never builds a pool for its system and
// check_campaign refuses isolation "process" or a timeout for it. Workers get SIGKILL when the
// thread that started them ends (PR_SET_PDEATHSIG), so keep a pool on one
// thread; the pool kills its workers when destroyed.
#pragma once

#include "evaluation/evaluator.hpp"

#include <chrono>
#include <deque>
#include <optional>
#include <vector>

#include <sys/types.h>

namespace mfal::evaluation {

class WorkerPool : public Evaluator {
 public:
  // workers: processes (the capacity, at least 1); timeout: seconds one
  // evaluation may take (nothing: no limit). `system` must outlive the pool
  // and is never evaluated on in this process.
  WorkerPool(campaign::System &system, size_t workers, std::optional<double> timeout);
  ~WorkerPool() override;
  WorkerPool(const WorkerPool &) = delete;
  WorkerPool &operator=(const WorkerPool &) = delete;

  size_t capacity() const override { return workers_.size(); }
  size_t in_flight() const override;
  void submit(Task task) override;
  Outcome wait_any() override;

  // Worker processes started so far, restarts included.
  size_t started() const { return started_; }

 private:
  struct Worker {
    pid_t pid = -1;  // -1: none running (not started yet, or dead and reaped)
    int fd = -1;     // this side of the worker's socket
    std::optional<Task> task;
    std::chrono::steady_clock::time_point started;
  };
  void start(Worker &w);
  // Kills (if asked) and reaps the worker; returns its wait status.
  int stop(Worker &w, bool kill_first);
  Outcome fail(Worker &w, FailureReason reason, const std::string &message);
  std::optional<std::chrono::steady_clock::time_point> deadline(const Worker &w) const;

  campaign::System &system_;
  std::optional<std::chrono::duration<double>> timeout_;
  std::vector<Worker> workers_;
  std::deque<Outcome> ready_;  // outcomes known before wait_any (a worker that could not take its task)
  size_t started_ = 0;
};

}  // namespace mfal::evaluation
