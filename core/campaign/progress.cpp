#include "campaign/progress.hpp"

#include <algorithm>
#include <cmath>

#include <unistd.h>

namespace mfal::campaign {

double budget_spent(const Engine &engine) {
  const EngineConfig &c = engine.config();
  size_t planned = static_cast<size_t>(std::max(0, c.budget.iterations));
  if (c.method == MethodKind::mfbo)
    for (int p : c.initial.points) planned += static_cast<size_t>(p);
  else
    planned += static_cast<size_t>(c.initial.points.at(c.top_level()));
  size_t done = 0;
  for (const auto &e : engine.evaluations()) done += e.request.phase != Phase::confirm;
  double spent = planned ? static_cast<double>(done) / static_cast<double>(planned) : 1.0;
  if (c.budget.cost && *c.budget.cost > 0) spent = std::max(spent, engine.search_cost() / *c.budget.cost);
  if (c.budget.total_cost && *c.budget.total_cost > 0)
    spent = std::max(spent, engine.total_cost() / *c.budget.total_cost);
  return std::clamp(spent, 0.0, 1.0);
}

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Progress::Progress(size_t runs, bool quiet, std::FILE *out, std::function<double()> clock)
    : out_(out), tty_(::isatty(::fileno(out)) != 0), quiet_(quiet), runs_(runs), spent_(runs, 0.0),
      spent_at_start_(runs, 0.0), clock_(clock ? std::move(clock) : steady_seconds), start_(clock_()),
      last_print_(start_) {}

void Progress::start(size_t run, double spent) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (run >= runs_) return;
  spent_[run] = spent_at_start_[run] = spent;
}

double Progress::remaining(double elapsed) const {
  double now = 0, at_start = 0, left = 0;
  for (size_t i = 0; i < runs_; ++i) {
    now += spent_[i];
    at_start += spent_at_start_[i];
    left += 1.0 - spent_[i];
  }
  if (!(now > at_start) || !(elapsed > 0)) return NAN;
  return left * elapsed / (now - at_start);
}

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
  if (u.run < runs_) spent_[u.run] = u.finished ? 1.0 : std::max(spent_[u.run], u.spent);
  if (quiet_) return;
  const double now = clock_();
  const double elapsed = now - start_;
  char best[32];
  if (std::isnan(u.best)) std::snprintf(best, sizeof best, "-");
  else std::snprintf(best, sizeof best, "%.4g", u.best);
  char line[512];
  if (u.finished)
    std::snprintf(line, sizeof line,
                  "[run %zu/%zu done] %s seed %llu: best top rho %s, counterexamples %d, cost %.1f | elapsed %s, "
                  "remaining ~%s",
                  runs_done_, runs_, u.label.c_str(), static_cast<unsigned long long>(u.seed), best, u.counterexamples,
                  u.cost, duration(elapsed).c_str(), duration(remaining(elapsed)).c_str());
  else
    std::snprintf(line, sizeof line,
                  "[run %zu/%zu] %s seed %llu: %s %d/%d level %u | %.0f%% of its budget | best top rho %s | "
                  "counterexamples %d | cost %.1f | elapsed %s, remaining ~%s",
                  runs_done_ + 1 > runs_ ? runs_ : runs_done_ + 1, runs_, u.label.c_str(),
                  static_cast<unsigned long long>(u.seed), to_string(u.phase), u.iteration, u.iterations, u.level,
                  100.0 * u.spent, best, u.counterexamples, u.cost, duration(elapsed).c_str(),
                  duration(remaining(elapsed)).c_str());
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s", line);
    dirty_ = !u.finished;
    if (u.finished) std::fprintf(out_, "\n");
  } else if (u.finished || now - last_print_ >= 2.0) {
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
