// An evaluation result as Python sees it (mfal.System and mfal.Engine).
#pragma once

#include "bindings.hpp"

#include "campaign/system.hpp"

namespace mfal::python {

// {"robustness", "predicates", "steps", "cost", "wall_time"} (+ "trace").
py::dict result_dict(const campaign::EvalResult &r, const campaign::Trace *trace = nullptr);

}  // namespace mfal::python
