// Evaluations in worker processes on this machine: the default, because a
// third-party plugin that crashes, aborts, calls exit() or hangs must cost
// one evaluation, not the campaign.
//
// Each worker's plugins are loaded and created once per worker (not per
// evaluation), and a restarted worker starts from the same fresh instances.
// A worker that dies or overruns the timeout is killed and reaped; its task
// comes back as a failed outcome (crash / timeout, with the signal or exit
// status) and the slot gets a new worker on its next task. Plugin errors
// and NaN/Inf are judged inside the worker exactly as in process
// (run_guarded), so both evaluators give identical outcomes for a healthy
// plugin.
//
// Every worker is started by posix_spawn of the mfal-worker binary
// (ExecWorker, exec_worker.hpp), never by a bare fork() of this process:
// mfal runs several threads (--jobs, MPI's heartbeat, a test's threads),
// and a fork copies only the calling thread, so any lock
// another thread holds at that moment (the allocator's, a plugin library's,
// an interpreter's) stays locked forever in the child. posix_spawn runs
// nothing of this process in the child (glibc: a vfork-style clone that
// only applies the descriptor actions and execs), so no worker can inherit
// a held lock, a thread-less interpreter or a stray descriptor. Each
// worker builds its own System from the setup frame, once per worker; one
// that cannot is an error at construction and a crash outcome for its task
// after a restart.
//
// Workers get SIGKILL when the thread that started them ends
// (PR_SET_PDEATHSIG), so keep a pool on one thread; the pool kills its
// workers when destroyed. Each worker leads its own process group, and the
// pool ends the whole group: what a plugin forked dies with its worker.
//
// A worker killed by a signal that no plugin raises on itself (SIGKILL,
// SIGTERM, SIGINT, SIGHUP, SIGQUIT: the OOM killer, an operator) that the
// pool did not send is taken for a kill from outside: its task runs once
// more on a fresh worker, and the outcome's result.retried says so. A
// second such kill is a crash like any.
//
// Deadlines: a fixed timeout, none, or (automatic) one derived per level
// from the first evaluations: kAutoDeadlineBefore until kAutoDeadlineSamples
// evaluations of the level have come back, then kAutoDeadlineFactor times
// the longest of them, and never less than kAutoDeadlineFloor. An
// evaluation still running after kLongEvaluationNote (or half its deadline,
// when that is sooner) gets a line on stderr, and another each time its
// running time doubles.
#pragma once

#include "evaluation/evaluator.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/worker_process.hpp"

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <memory>
#include <vector>

#include <sys/types.h>

namespace mfal::evaluation {

inline constexpr double kAutoDeadlineBefore = 600.0;  // seconds
inline constexpr size_t kAutoDeadlineSamples = 3;
inline constexpr double kAutoDeadlineFactor = 50.0;
inline constexpr double kAutoDeadlineFloor = 10.0;     // seconds
inline constexpr double kLongEvaluationNote = 10.0;    // seconds

// How long an evaluation may take.
struct Deadline {
  std::optional<double> seconds;  // a fixed deadline (positive)
  bool automatic = false;         // without one: derived per level (above)
  // Per level, the times of first evaluations seen before this pool (the
  // runs' first kAutoDeadlineSamples of each level, for the replays after
  // them): the automatic deadline starts from them instead of from
  // kAutoDeadlineBefore.
  std::vector<std::vector<double>> seen;
};

class WorkerHub;

class WorkerPool : public Evaluator {
 public:
  // workers: processes (the capacity, at least 1); timeout: seconds one
  // evaluation may take (nothing: no limit); exec: the worker binary and
  // the setup it gets. `system` must outlive the pool and is never
  // evaluated on in this process (the workers build their own). hub: when
  // set, workers come from it (idle ones of the same setup) and the healthy
  // ones go back to it when the pool ends (worker_hub.hpp); it must
  // outlive the pool.
  WorkerPool(campaign::System &system, size_t workers, std::optional<double> timeout, ExecWorker exec,
             WorkerHub *hub = nullptr);
  WorkerPool(campaign::System &system, size_t workers, Deadline deadline, ExecWorker exec, WorkerHub *hub = nullptr);
  ~WorkerPool() override;
  WorkerPool(const WorkerPool &) = delete;
  WorkerPool &operator=(const WorkerPool &) = delete;

  size_t capacity() const override { return workers_.size(); }
  size_t in_flight() const override;
  void submit(Task task) override;
  std::optional<Outcome> wait_for(std::chrono::milliseconds limit) override;
  // An outcome queued, or a busy worker's socket readable or closed.
  bool has_ready() const override;

  // Worker processes this pool started, restarts included (not those it
  // took from its hub).
  size_t started() const { return started_; }

 private:
  // pid -1: none running (not started yet, or dead and reaped).
  struct Worker : WorkerProcess {
    std::optional<Task> task;
    std::chrono::steady_clock::time_point started;
    std::string retried;  // why the task is on its second worker (empty: its first)
    double next_note = 0.0;  // seconds of running after which the next stderr line is due
  };
  // Starts a worker process and sends it its setup. Throws RuntimeError
  // when the machine cannot start a process.
  void launch(Worker &w);
  // Nothing when the launched worker is ready, else why it is not (the
  // worker is then stopped).
  std::optional<std::string> await_ready(Worker &w);
  std::optional<std::string> start(Worker &w);
  Outcome fail(Worker &w, FailureReason reason, const std::string &message);
  std::optional<double> seconds_allowed(uint32_t level) const;
  std::optional<std::chrono::steady_clock::time_point> deadline(const Worker &w) const;
  // Sends the worker its task (a fresh worker when the last one is gone);
  // false when a failed outcome for it was queued instead.
  bool hand_over(Worker &w);
  // A line on stderr for an evaluation that runs long.
  void note_long_running(Worker &w, std::chrono::steady_clock::time_point now);
  // After a kill from outside (not by us, not a fault): the task goes to a
  // fresh worker once; false when that is not the case or already done.
  bool retry_after_outside_kill(Worker &w, int status);
  static std::string retried_text(const Worker &w);
  // Records how long an evaluation took (for the automatic deadline).
  void observe(uint32_t level, double seconds);

  campaign::System &system_;
  Deadline deadline_;
  std::vector<std::vector<double>> first_times_;  // per level: the first evaluations' times
  ExecWorker exec_;
  WorkerHub *hub_;
  std::vector<Worker> workers_;
  std::deque<Outcome> ready_;  // outcomes known before wait_any (found by the last poll, or a worker that could not take its task)
  size_t started_ = 0;
  std::chrono::steady_clock::time_point last_sweep_{};  // when wait_any last checked the silent workers
};

// Starts one worker with `exec`'s setup, lets it load and create every
// plugin of the system, and stops it (its whole process group). Returns how
// it died when it died (or hung) before answering; nothing when it answered
// (ready, or with its own error message, which the same checks in this
// process report again).
std::optional<std::string> worker_setup_crash(const ExecWorker &exec);

}  // namespace mfal::evaluation
