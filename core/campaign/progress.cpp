#include "campaign/progress.hpp"

#include <cmath>

#include <unistd.h>

namespace mfal::campaign {

Progress::Progress(size_t runs, size_t total_evaluations, bool quiet, std::FILE *out)
    : out_(out), tty_(::isatty(::fileno(out)) != 0), quiet_(quiet), runs_(runs), total_(total_evaluations),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

namespace {

std::string duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, static_cast<int>(s) / 60 % 60);
  return buf;
}

}  // namespace

void Progress::update(const ProgressUpdate &u) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (u.finished) ++runs_done_;
  else ++done_;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double remaining = done_ ? elapsed / static_cast<double>(done_) *
                                       static_cast<double>(total_ > done_ ? total_ - done_ : 0)
                                 : NAN;
  char best[32];
  if (std::isnan(u.best)) std::snprintf(best, sizeof best, "-");
  else std::snprintf(best, sizeof best, "%.4g", u.best);
  char line[512];
  if (u.finished)
    std::snprintf(line, sizeof line, "[run %zu/%zu done] %s seed %llu: best top rho %s, counterexamples %d, cost %.1f",
                  runs_done_, runs_, u.label.c_str(), static_cast<unsigned long long>(u.seed), best, u.counterexamples,
                  u.cost);
  else
    std::snprintf(line, sizeof line,
                  "[run %zu/%zu] %s seed %llu: %s %d/%d level %u | best top rho %s | counterexamples %d | cost %.1f | "
                  "elapsed %s, remaining ~%s",
                  runs_done_ + 1 > runs_ ? runs_ : runs_done_ + 1, runs_, u.label.c_str(),
                  static_cast<unsigned long long>(u.seed), u.phase.c_str(), u.iteration, u.iterations, u.level, best,
                  u.counterexamples, u.cost, duration(elapsed).c_str(), duration(remaining).c_str());
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s", line);
    dirty_ = !u.finished;
    if (u.finished) std::fprintf(out_, "\n");
  } else if (u.finished || std::chrono::duration<double>(now - last_print_).count() >= 2.0) {
    std::fprintf(out_, "%s\n", line);
    last_print_ = now;
  }
  std::fflush(out_);
}

void Progress::note(const std::string &line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_) return;
  if (dirty_ && tty_) std::fprintf(out_, "\r\033[K");
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (dirty_ && tty_ && !quiet_) std::fprintf(out_, "\n");
  dirty_ = false;
}

}  // namespace mfal::campaign
