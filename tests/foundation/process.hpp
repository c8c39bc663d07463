// Runs a program (no shell) and captures its exit code, stdout and stderr,
// for tests of the mfal command line and of built plugins. Always by
// posix_spawn, never fork(): nothing of the test runs in the child, so a
// lock another thread holds (the sanitizer allocator's, say) cannot hang it.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

extern char **environ;

namespace mfal::test {

struct ProcessResult {
  int exit_code = -1;  // -1: killed by a signal
  std::string out, err;
  long peak_rss = 0;  // bytes: the largest resident set of the child or of a process it waited for
};

// Starts argv[0] (a path; no shell) in the background with stdout and
// stderr written to `out` and `err` (created or truncated); -1 when it
// cannot be started. The caller waits for (or kills) the pid.
inline pid_t start_process(const std::vector<std::string> &argv, const std::string &out = "/dev/null",
                           const std::string &err = "/dev/null") {
  std::vector<std::string> argv_copy = argv;
  std::vector<char *> args;
  for (auto &a : argv_copy) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// env: variables to set (a value) or unset (nullopt) on top of ours.
inline ProcessResult run_process(const std::vector<std::string> &argv,
                                 const std::map<std::string, std::optional<std::string>> &env = {}) {
  char out_name[] = "/tmp/mfal-test-out-XXXXXX", err_name[] = "/tmp/mfal-test-err-XXXXXX";
  const int out_fd = mkstemp(out_name), err_fd = mkstemp(err_name);
  std::vector<std::string> env_strings;
  for (char **e = environ; *e; ++e) {
    const std::string var = *e;
    if (!env.count(var.substr(0, var.find('=')))) env_strings.push_back(var);
  }
  for (const auto &[name, value] : env)
    if (value) env_strings.push_back(name + "=" + *value);
  std::vector<char *> envp, args;
  for (auto &s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (auto &a : argv_copy) args.push_back(a.data());
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  ProcessResult r;
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data()) == 0) {
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);  // this child's usage alone, not every earlier child's
    r.peak_rss = usage.ru_maxrss * 1024L;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  } else {
    r.err = "cannot start " + argv[0];
  }
  posix_spawn_file_actions_destroy(&actions);
  close(out_fd);
  close(err_fd);
  auto slurp = [](const char *name) {
    std::ifstream in(name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out_name);
  r.err += slurp(err_name);
  std::remove(out_name);
  std::remove(err_name);
  return r;
}

}  // namespace mfal::test
