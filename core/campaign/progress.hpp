// Progress of a campaign on stderr: on a terminal one live line rewritten in
// place; otherwise plain lines, at most one every few seconds plus one per
// finished run. Thread-safe (runs of a campaign report from several threads).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace mfal::campaign {

struct ProgressUpdate {
  std::string label;
  uint64_t seed = 0;
  std::string phase;
  int iteration = 0, iterations = 0;  // search iteration and budget
  uint32_t level = 0;
  double best = 0.0;       // lowest top-level robustness so far (NaN: none)
  int counterexamples = 0; // paper count so far
  double cost = 0.0;
  bool finished = false;   // the run is complete
};

class Progress {
 public:
  // total_evaluations: planned evaluations of the whole campaign (for the
  // remaining-time estimate); quiet: print nothing.
  Progress(size_t runs, size_t total_evaluations, bool quiet, std::FILE *out = stderr);
  void update(const ProgressUpdate &u);
  // A line of its own (a failed evaluation), unless quiet.
  void note(const std::string &line);
  // Ends the live line.
  void finish();

 private:
  std::mutex mutex_;
  std::FILE *out_;
  bool tty_, quiet_, dirty_ = false;
  size_t runs_, runs_done_ = 0, total_, done_ = 0;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace mfal::campaign
