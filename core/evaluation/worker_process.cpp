#include "evaluation/worker_process.hpp"

#include "common/errors.hpp"
#include "evaluation/exec_worker.hpp"
#include "evaluation/shared_note.hpp"
#include "evaluation/spawn_process.hpp"

#include <cerrno>
#include <cstring>
#include <mutex>
#include <thread>

#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfal::evaluation {

namespace {

// Held from socketpair to closing the child's end in the parent, so that no
// other thread's worker inherits this worker's end: a worker's death must
// close its socket, or the pool would not see it.
std::mutex spawn_mutex;

// `binary <parent pid>` with `fd` on exec_worker_fd, `note` on
// exec_worker_note_fd, stdout on stderr and every other descriptor closed; in
// its own process group (pgid = its pid), so that the pool can end whatever a
// plugin forked along with the worker.
pid_t spawn_worker(const std::filesystem::path &binary, int fd, int note) {
  try {
    return spawn_process({binary.string(), std::to_string(::getpid())},
                         {{fd, exec_worker_fd}, {note, exec_worker_note_fd}}, /*stdout_on_stderr=*/true,
                         /*own_group=*/true);
  } catch (const RuntimeError &e) {
    throw RuntimeError(std::string("worker pool: ") + e.what());
  }
}

}  // namespace

Connected spawn_connected(const std::filesystem::path &binary, int note) {
  int fds[2];
  std::lock_guard<std::mutex> lock(spawn_mutex);
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw RuntimeError(std::string("worker pool: socketpair failed: ") + std::strerror(errno));
  pid_t pid = -1;
  try {
    pid = spawn_worker(binary, fds[1], note);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  return {pid, fds[0]};
}

std::string describe_status(int status, const char *during, const char *process) {
  const std::string who = process;
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return who + " was killed by signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
  }
  if (WIFEXITED(status))
    return who + " exited with status " + std::to_string(WEXITSTATUS(status)) + " in the middle of " + during;
  return who + " ended (wait status " + std::to_string(status) + ")";
}

bool killed_from_outside(int status) {
  if (!WIFSIGNALED(status)) return false;
  const int sig = WTERMSIG(status);
  return sig == SIGKILL || sig == SIGTERM || sig == SIGINT || sig == SIGHUP || sig == SIGQUIT;
}

void end_group(pid_t pid) { ::kill(-pid, SIGKILL); }

bool has_died(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

int reap(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

int stop_worker(pid_t pid, bool kill_first, bool *killed_here) {
  bool died = false;
  // A worker that closed its socket gets a moment to finish dying, so that
  // its own signal or exit status is what is reported.
  for (int i = 0; !kill_first && !died && i < 400; ++i) {
    died = has_died(pid);
    if (!died) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (killed_here) *killed_here = !died;
  end_group(pid);  // the worker if it lives, and what a plugin forked either way
  return reap(pid);
}

int end_worker(WorkerProcess &w, bool kill_first, bool *killed_here) {
  const int status = w.pid > 0 ? stop_worker(w.pid, kill_first, killed_here) : 0;
  if (w.fd >= 0) ::close(w.fd);
  w.pid = -1;
  w.fd = -1;
  return status;
}

WorkerProcess spawn_noted(const std::vector<std::string> &argv) {
  WorkerProcess w;
  w.note = std::make_unique<SharedNote>();
  w.pid = spawn_process(argv, {{w.note->fd(), exec_worker_note_fd}}, /*stdout_on_stderr=*/false, /*own_group=*/true);
  return w;
}

std::optional<int> wait_unless_stalled(WorkerProcess &w, std::chrono::duration<double> stall) {
  using Clock = std::chrono::steady_clock;
  uint64_t calls = w.note->calls();
  auto progress = Clock::now();
  for (;;) {
    if (has_died(w.pid)) return end_worker(w, /*kill_first=*/true);  // what it forked goes with it
    if (w.note->calls() != calls) {
      calls = w.note->calls();
      progress = Clock::now();
    } else if (Clock::now() - progress > stall) {
      end_worker(w, /*kill_first=*/true);
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace mfal::evaluation
