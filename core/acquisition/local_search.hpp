// Bounded local maximisation in the unit cube with NLopt: LD_LBFGS with
// gradients, LN_BOBYQA without (Powell 2009). Keeps the best point it saw,
// so an NLopt failure or round-off stop still returns something useful.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace mfal::acquisition {

// f(u, gradient) → value; gradient is null or has u.size() slots to fill.
using UnitObjective = std::function<double(const std::vector<double> &u, double *gradient)>;

struct LocalResult {
  std::vector<double> u;
  double value;
};

// Starts at u0 (inside [0, 1]^d) whose value is value0, which must be
// f(u0, nullptr) bit for bit: a request for u0 without gradient (BOBYQA's
// first) is answered with it instead of calling f. At most
// max_evaluations calls of f. Exceptions thrown by f propagate.
LocalResult maximise_locally(const UnitObjective &f, bool use_gradient, const std::vector<double> &u0, double value0,
                             size_t max_evaluations);

}  // namespace mfal::acquisition
