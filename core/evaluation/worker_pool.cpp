#include "evaluation/worker_pool.hpp"

#include "common/errors.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/shared_note.hpp"
#include "evaluation/spawn_process.hpp"
#include "evaluation/worker_hub.hpp"
#include "evaluation/worker_process.hpp"
#include "evaluation/worker_protocol.hpp"

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfal::evaluation {

namespace {

using Clock = std::chrono::steady_clock;

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", s);
  return buf;
}

}  // namespace

WorkerPool::WorkerPool(campaign::System &system, size_t workers, std::optional<double> timeout, ExecWorker exec,
                       WorkerHub *hub)
    : WorkerPool(system, workers, Deadline{timeout, false}, std::move(exec), hub) {}

WorkerPool::WorkerPool(campaign::System &system, size_t workers, Deadline deadline, ExecWorker exec, WorkerHub *hub)
    : system_(system), deadline_(deadline), first_times_(system.num_levels()), exec_(std::move(exec)), hub_(hub),
      workers_(std::max<size_t>(1, workers)) {
  if (deadline_.seconds && (!(*deadline_.seconds > 0.0) || !std::isfinite(*deadline_.seconds)))
    throw InputError("evaluation timeout must be a positive number of seconds");
  for (size_t l = 0; l < deadline_.seen.size() && l < first_times_.size(); ++l) first_times_[l] = deadline_.seen[l];
  try {
    // Idle workers of the same setup first; the others all at once: they
    // set up (load their plugins) in parallel.
    std::vector<Worker *> launched;
    for (auto &w : workers_) {
      if (auto idle = hub_ ? hub_->take(exec_) : std::nullopt) {
        static_cast<WorkerProcess &>(w) = std::move(*idle);
        continue;
      }
      launch(w);
      launched.push_back(&w);
    }
    for (Worker *w : launched)
      if (const auto why = await_ready(*w)) throw RuntimeError(*why);
  } catch (...) {
    for (auto &w : workers_)  // no destructor runs for a pool that was never made
      if (w.pid > 0) end_worker(w, true);
    throw;
  }
}

WorkerPool::~WorkerPool() {
  for (auto &w : workers_) {
    if (w.pid <= 0) continue;
    if (hub_ && !w.task) {
      // Between tasks and alive: the next run of this setup takes it.
      hub_->give_back(exec_, std::move(static_cast<WorkerProcess &>(w)));
      w.pid = -1;
      w.fd = -1;
      continue;
    }
    end_worker(w, true);
  }
}

size_t WorkerPool::in_flight() const {
  size_t n = ready_.size();
  for (const auto &w : workers_) n += w.task.has_value();
  return n;
}

std::optional<std::string> WorkerPool::start(Worker &w) {
  launch(w);
  return await_ready(w);
}

void WorkerPool::launch(Worker &w) {
  if (!w.note) w.note = std::make_unique<SharedNote>();
  const Connected c = spawn_connected(exec_.binary, w.note->fd());
  w.pid = c.pid;
  w.fd = c.fd;
  ++started_;
  if (hub_) hub_->count_start();
  // A worker that died already is seen by await_ready.
  protocol::send_frame(w.fd, exec_.setup);
}

std::optional<std::string> WorkerPool::await_ready(Worker &w) {
  const auto reply = protocol::receive_frame(w.fd, Clock::now() + kWorkerSetupTimeout);
  if (reply && reply->empty()) return std::nullopt;
  // The worker's own message, or how it ended (a crash while loading a plugin).
  const std::string why = reply ? *reply : describe_status(end_worker(w, false), "its setup") + w.note->where();
  if (w.pid > 0) end_worker(w, true);
  return "the worker process " + exec_.binary.string() + " could not set up: " + why;
}

Outcome WorkerPool::fail(Worker &w, FailureReason reason, const std::string &message) {
  Outcome o;
  o.ticket = w.task->ticket;
  o.result.robustness = std::numeric_limits<double>::quiet_NaN();
  o.result.cost = system_.cost(w.task->level);
  o.result.wall_time = std::chrono::duration<double>(Clock::now() - w.started).count();
  // A crash or a hang happened in some plugin call: the worker noted which.
  const bool died = reason == FailureReason::crash || reason == FailureReason::timeout;
  o.result.failure = Failure{reason, died && w.note ? message + w.note->where() : message};
  w.task.reset();
  return o;
}

std::optional<double> WorkerPool::seconds_allowed(uint32_t level) const {
  if (deadline_.seconds) return deadline_.seconds;
  if (!deadline_.automatic) return std::nullopt;
  const auto &times = first_times_.at(level);
  if (times.size() < kAutoDeadlineSamples) return kAutoDeadlineBefore;
  return std::max(kAutoDeadlineFloor, kAutoDeadlineFactor * *std::max_element(times.begin(), times.end()));
}

std::optional<Clock::time_point> WorkerPool::deadline(const Worker &w) const {
  const auto seconds = seconds_allowed(w.task->level);
  if (!seconds) return std::nullopt;
  return w.started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*seconds));
}

void WorkerPool::observe(uint32_t level, double seconds) {
  auto &times = first_times_.at(level);
  if (times.size() < kAutoDeadlineSamples) times.push_back(seconds);
}

void WorkerPool::note_long_running(Worker &w, Clock::time_point now) {
  const double running = std::chrono::duration<double>(now - w.started).count();
  if (running < w.next_note) return;
  const auto allowed = seconds_allowed(w.task->level);
  std::cerr << "mfal: an evaluation at level " << w.task->level << " (request " << w.task->ticket
            << ") has been running for " << seconds_text(running) << " s; "
            << (allowed ? "it is stopped after " + seconds_text(*allowed) + " s (evaluation.timeout)"
                        : std::string("it has no deadline (evaluation.timeout is null)"))
            << "\n";
  w.next_note = 2.0 * running;
}

bool WorkerPool::hand_over(Worker &w) {
  // A worker that cannot set up costs this task (its time: from now).
  w.started = Clock::now();
  auto restart = [&] {
    const auto why = start(w);
    if (why) ready_.push_back(fail(w, FailureReason::crash, *why));
    w.started = Clock::now();  // the timeout counts from here: setting up is not the evaluation
    return !why;
  };
  if (w.pid < 0 && !restart()) return false;
  w.note->clear();  // what the last task called is no part of this one
  if (!protocol::send_frame(w.fd, protocol::encode(*w.task))) {
    // The worker died between tasks (nothing of ours was running): a fresh one gets the task.
    end_worker(w, false);
    if (!restart()) return false;
    if (!protocol::send_frame(w.fd, protocol::encode(*w.task))) {
      const int status = end_worker(w, true);
      ready_.push_back(fail(w, FailureReason::crash, "a fresh worker process could not take the task: " + describe_status(status)));
      return false;
    }
  }
  const auto allowed = seconds_allowed(w.task->level);
  w.next_note = std::min(kLongEvaluationNote, allowed ? *allowed / 2.0 : kLongEvaluationNote);
  return true;
}

void WorkerPool::submit(Task task) {
  if (in_flight() >= capacity()) throw RuntimeError("worker pool: submit with every worker busy");
  if (task.level >= system_.num_levels())
    throw InputError("level " + std::to_string(task.level) + " out of range (the campaign has " +
                     std::to_string(system_.num_levels()) + " levels)");
  system_.space().check(task.x);
  Worker *idle = nullptr;
  for (auto &w : workers_)
    if (!w.task) {
      idle = &w;
      break;
    }
  idle->task = std::move(task);
  idle->retried.clear();
  hand_over(*idle);
}

bool WorkerPool::has_ready() const {
  if (!ready_.empty()) return true;
  std::vector<pollfd> fds;
  for (const auto &w : workers_)
    if (w.task && w.fd >= 0) fds.push_back({w.fd, POLLIN, 0});
  return !fds.empty() && ::poll(fds.data(), fds.size(), 0) > 0;
}

std::optional<Outcome> WorkerPool::wait_for(std::chrono::milliseconds limit) {
  if (!ready_.empty()) {
    Outcome o = std::move(ready_.front());
    ready_.pop_front();
    return o;
  }
  if (in_flight() == 0) throw RuntimeError("worker pool: wait with nothing in flight");
  const auto until = Clock::now() + limit;
  for (;;) {
    if (!ready_.empty()) {  // what the last poll found, or a retried task whose fresh worker could not start
      Outcome o = std::move(ready_.front());
      ready_.pop_front();
      return o;
    }
    const auto now = Clock::now();
    std::vector<pollfd> fds;
    std::vector<Worker *> who;
    // Slices of at most 100 ms: a worker whose socket a grandchild keeps
    // open is still noticed when it dies.
    if (now >= until) return std::nullopt;
    auto wake = std::min(now + std::chrono::milliseconds(100), until);
    for (auto &w : workers_) {
      if (!w.task) continue;
      if (const auto d = deadline(w)) {
        if (*d <= now) {
          const double allowed = *seconds_allowed(w.task->level);
          end_worker(w, true);
          return fail(w, FailureReason::timeout,
                      "no result within the evaluation timeout of " + seconds_text(allowed) + " s" +
                          (deadline_.seconds ? "" : " (derived from the level's first evaluations)") +
                          "; the worker process was killed (a new one takes the next evaluation)");
        }
        wake = std::min(wake, *d);
      }
      note_long_running(w, now);
      fds.push_back({w.fd, POLLIN, 0});
      who.push_back(&w);
    }
    const int ms = static_cast<int>(
        std::max<long long>(1, std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count() + 1));
    const int n = ::poll(fds.data(), fds.size(), ms);
    if (n < 0 && errno != EINTR) throw RuntimeError(std::string("worker pool: poll failed: ") + std::strerror(errno));
    // The silent workers are asked whether they died once per slice, not
    // on every result: with hundreds of workers that is hundreds of
    // system calls per result.
    const auto polled = Clock::now();
    const bool sweep = n == 0 || polled - last_sweep_ >= std::chrono::milliseconds(100);
    if (sweep) last_sweep_ = polled;
    for (size_t i = 0; i < fds.size(); ++i) {
      Worker &w = *who[i];
      int status = 0;
      if (fds[i].revents == 0) {
        if (sweep && has_died(w.pid)) {
          status = end_worker(w, /*kill_first=*/true);
          if (!retry_after_outside_kill(w, status))
            ready_.push_back(fail(w, FailureReason::crash, describe_status(status) + retried_text(w)));
        }
        continue;
      }
      // A frame has started: it is written at once, so a second is plenty.
      bool oversized = false;
      const auto frame = protocol::receive_frame(w.fd, Clock::now() + std::chrono::seconds(1), &oversized);
      if (oversized) {
        end_worker(w, true);
        ready_.push_back(fail(w, FailureReason::crash,
                              "the worker process sent a frame longer than the protocol allows (something in it "
                              "wrote to its socket, descriptor 3); mfal killed it"));
        continue;
      }
      const auto outcome = frame ? protocol::decode_outcome(*frame) : std::nullopt;
      if (!outcome || outcome->ticket != w.task->ticket) {
        const bool garbled = frame.has_value();
        bool killed_here = false;
        status = end_worker(w, garbled, &killed_here);
        if (!garbled && !killed_here && retry_after_outside_kill(w, status)) continue;
        ready_.push_back(fail(w, FailureReason::crash,
                              garbled ? "the worker process sent a malformed result (killed)"
                                      : describe_status(status) + retried_text(w)));
        continue;
      }
      Outcome o = *outcome;
      o.result.cost = system_.cost(w.task->level);
      o.result.retried = w.retried;
      if (o.result.ok()) observe(w.task->level, o.result.wall_time);
      w.task.reset();
      // Every worker that answered in this poll, not only the first: the
      // next calls return them without polling hundreds of sockets again.
      ready_.push_back(std::move(o));
    }
  }
}

bool WorkerPool::retry_after_outside_kill(Worker &w, int status) {
  if (!killed_from_outside(status) || !w.retried.empty()) return false;
  w.retried = describe_status(status) + ", not by mfal and not by a fault of the plugin (the OOM killer, an "
              "operator?); the evaluation was run again on a fresh worker process";
  std::cerr << "mfal: request " << w.task->ticket << ": " << w.retried << "\n";
  // A fresh worker gets the task; when none can start, hand_over queued its failure.
  hand_over(w);
  return true;
}

std::string WorkerPool::retried_text(const Worker &w) {
  return w.retried.empty() ? std::string() : " (on its second worker process: the first " + w.retried + ")";
}

std::optional<std::string> worker_setup_crash(const ExecWorker &exec) {
  const SharedNote note;  // the plugin call the setup is in, if it dies there
  const auto [pid, fd] = spawn_connected(exec.binary, note.fd());
  protocol::send_frame(fd, exec.setup);
  const auto reply = protocol::receive_frame(fd, Clock::now() + kWorkerSetupTimeout);
  ::close(fd);  // a worker that is ready ends when its socket closes
  // One that died gets a moment to finish dying, so that its own signal is what we report.
  bool killed_here = false;
  const int status = stop_worker(pid, reply.has_value(), &killed_here);
  if (reply) return std::nullopt;
  if (killed_here)
    return "the worker process did not finish loading and creating the plugins within " +
           std::to_string(kWorkerSetupTimeout.count()) + " s (killed)";
  return describe_status(status, "its setup (loading and creating the plugins)") + note.where();
}

}  // namespace mfal::evaluation
