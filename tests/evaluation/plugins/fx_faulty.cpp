// Fixture: a simulator that misbehaves on request. Parameter "mode" picks
// what step() does (its integer part): 0 behave (signal = y), 1 a NaN
// signal, 2 throw, 3 SIGSEGV, 4 abort(), 5 exit(7), 6 hang, and exactly 7
// (the box's edge, which sampling never hits) signal = the number of open
// file descriptors above 4 (what a worker inherited besides its socket and
// its call note). A parameter, not a config, so one campaign meets every
// fault. Config "reset_crash_above" / "reset_hang_above": reset crashes /
// hangs when mode is above the number (what `plugins check` probes find);
// "step_seconds": each step sleeps that long (a slow simulator, for Ctrl-C).
// Config "rerun_dir" with "rerun_crash_below" / "rerun_hang_below": reset
// leaves a mark in that folder for each (params, seed) it meets, and
// crashes / hangs when it meets one a second time with y below the number
// (a plugin that fails when an episode is run again: a replay).
#include <mfal/plugin.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <thread>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <dirent.h>

namespace {

class Faulty : public mfal::sdk::Simulator {
 public:
  explicit Faulty(const mfal::sdk::CreateContext &ctx) {
    const mfal::sdk::Config c(ctx.config_json(), {"reset_crash_above", "reset_hang_above", "step_seconds", "rerun_dir",
                                                  "rerun_crash_below", "rerun_hang_below"});
    crash_above_ = c.number("reset_crash_above", HUGE_VAL);
    hang_above_ = c.number("reset_hang_above", HUGE_VAL);
    step_seconds_ = c.number("step_seconds", 0.0);
    rerun_dir_ = c.text("rerun_dir", "");
    rerun_crash_below_ = c.number("rerun_crash_below", -HUGE_VAL);
    rerun_hang_below_ = c.number("rerun_hang_below", -HUGE_VAL);
  }
  mfal::sdk::SimulatorDescription describe() const override {
    mfal::sdk::SimulatorDescription d;
    d.params = {{"mode", 0.0, 7.0, 0.0}, {"y", -1.0, 1.0, 0.5}};
    d.layout.obs_names = {"y"};
    d.signal_names = {"y"};
    d.time_step = 1.0;
    d.max_steps = 3;
    return d;
  }
  void reset(const double *params, uint64_t seed, double *obs) override {
    if (params[0] > crash_above_) std::raise(SIGSEGV);
    if (!rerun_dir_.empty() && seen_before(params, seed)) {
      if (params[1] < rerun_crash_below_) std::raise(SIGSEGV);
      if (params[1] < rerun_hang_below_)
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (params[0] > hang_above_)
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    mode_ = static_cast<int>(params[0]);
    y_ = params[1];
    obs[0] = y_;
  }
  mfal::sdk::StepOutcome step(const double *, double *obs) override {
    if (step_seconds_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(step_seconds_));
    switch (mode_) {
      case 1: y_ = std::numeric_limits<double>::quiet_NaN(); break;
      case 2: throw std::runtime_error("fx-faulty: asked to throw");
      case 3: std::raise(SIGSEGV); break;
      case 4: std::abort();
      case 5: std::exit(7);
      case 6: for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      case 7: y_ = static_cast<double>(descriptors_above_4()); break;
      default: break;
    }
    obs[0] = 0.0;
    return {};
  }
  void signals(double *out) const override { out[0] = y_; }

 private:
  // Entries of /proc/self/fd above 4, less the one the listing itself opens
  // (whichever number it got: 3 in a process started with only 0-2 open).
  static int descriptors_above_4() {
    DIR *listing = ::opendir("/proc/self/fd");
    if (listing == nullptr) throw std::runtime_error("cannot list /proc/self/fd");
    int n = 0;
    while (const dirent *entry = ::readdir(listing)) {
      if (entry->d_name[0] == '.') continue;
      const int fd = std::atoi(entry->d_name);
      n += fd > 4 && fd != ::dirfd(listing);
    }
    ::closedir(listing);
    return n;
  }

  // Whether reset met these params and seed before (in any process): the
  // mark is a file named by their bits.
  bool seen_before(const double *params, uint64_t seed) const {
    uint64_t bits[2];
    std::memcpy(&bits[0], &params[0], sizeof bits[0]);
    std::memcpy(&bits[1], &params[1], sizeof bits[1]);
    char name[64];
    std::snprintf(name, sizeof name, "/%016llx-%016llx-%llu", static_cast<unsigned long long>(bits[0]),
                  static_cast<unsigned long long>(bits[1]), static_cast<unsigned long long>(seed));
    const std::string mark = rerun_dir_ + name;
    if (std::ifstream(mark).good()) return true;
    std::ofstream(mark) << "seen\n";
    return false;
  }

  double crash_above_ = HUGE_VAL, hang_above_ = HUGE_VAL, step_seconds_ = 0.0;
  std::string rerun_dir_;
  double rerun_crash_below_ = -HUGE_VAL, rerun_hang_below_ = -HUGE_VAL;
  int mode_ = 0;
  double y_ = 0.0;
};

}  // namespace

MFAL_PLUGIN(Faulty, "fx-faulty", "1.0.0", "fixture: NaN, throw, crash, abort, exit or hang on request")
