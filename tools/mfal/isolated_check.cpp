#include "isolated_check.hpp"

#include "common/errors.hpp"
#include "config/paths.hpp"
#include "evaluation/shared_note.hpp"
#include "evaluation/worker_process.hpp"
#include "plugin_check.hpp"

#include <chrono>
#include <csignal>

#include <sys/prctl.h>
#include <sys/wait.h>

namespace mfal::cli {

int run_isolated(const std::vector<std::string> &args, const std::string &what, double stall_seconds) {
  std::vector<std::string> argv = {config::executable_path().string()};
  argv.insert(argv.end(), args.begin(), args.end());
  evaluation::WorkerProcess check = evaluation::spawn_noted(argv);
  const auto status = evaluation::wait_unless_stalled(check, std::chrono::duration<double>(stall_seconds));
  if (!status)
    throw InputError(what + ": the plugin hung" + check.note->where() + ": no call into a plugin returned for " +
                     num(stall_seconds) + " s; the check process was killed (--timeout sets the limit)");
  if (WIFEXITED(*status)) return WEXITSTATUS(*status);
  throw InputError(what + ": the plugin crashed: " + evaluation::describe_status(*status, "the check", "the check process") +
                   check.note->where());
}

void enter_worker_mode() {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  evaluation::attach_shared_note(evaluation::exec_worker_note_fd);
}

}  // namespace mfal::cli
