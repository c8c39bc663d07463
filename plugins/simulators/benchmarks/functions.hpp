// The standard multi-fidelity benchmark problems (minimisation form), with
// their usual bounds and low-fidelity forms. Sources: S. Surjanovic and
// D. Bingham, Virtual Library of Simulation Experiments
// (https://www.sfu.ca/~ssurjano/, "multi-fidelity" section), and emukit's
// emukit/test_functions/multi_fidelity (Paleyes et al. 2019), which uses the
// same forms.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace mfal::plugins::benchmarks {

struct Problem {
  std::string name;                     // "forrester", "currin", ...
  std::vector<std::string> param_names; // one per input
  std::vector<double> lower, upper;     // the usual box
  std::vector<std::string> levels;      // lowest fidelity first; the last is the target
  // Value of level `level` (index into levels) at x (param_names.size() values).
  double (*evaluate)(std::size_t level, const double *x);
  // The failure region x belongs to (0-based, the same partition on every
  // level), for problems with several known failure regions; else null.
  int (*region)(const double *x) = nullptr;
};

// All problems, in a fixed order.
const std::vector<Problem> &problems();
// Throws std::invalid_argument naming the known problems.
const Problem &find_problem(const std::string &name);

}  // namespace mfal::plugins::benchmarks
