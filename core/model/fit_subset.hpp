// The observations a sparse model's hyperparameters are fitted on: a subset
// of the data fitted with the exact likelihood (fit.hpp), the "subset of
// data" estimate that Chalupka, Williams & Murray (2013) found a strong
// baseline for the hyperparameters of large GPs. The exact fit keeps its
// analytic gradient, priors, polish and refit test (refit_gain.hpp) at a cost
// set by the subset's size, not the data's; Titsias's bound would cost
// O(n m²) per evaluation, and with inducing points chosen by the covariance
// (sparse_gp.hpp) it is not a smooth function of the hyperparameters.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mfal::model {

// Rows (ascending) of a data set with the given levels: at most `budget`,
// split over the levels as evenly as their counts allow (a level with fewer
// rows than its share gives the rest to the others). Within a level, the
// rows of lowest priority, a fixed hash of the row's index (bottom-k
// sampling): a uniform sample of the run, early space-filling rows and
// later focused ones alike, that is stable as the data grow. A new row
// enters only when its priority is among the lowest, and then pushes out
// one row, so successive refits fit nearly the same data and a refit
// started from the previous optimum (fit.hpp: from_previous_optimum)
// converges in a few evaluations. All rows when there are at most `budget`.
std::vector<size_t> fit_subset(const std::vector<uint32_t> &levels, uint32_t num_levels, size_t budget);

}  // namespace mfal::model
