// What a failed evaluation is. An evaluation either gives a robustness (ok)
// or fails for one of these reasons; a failure is recorded with its reason
// and message, costed, and never fed to the model as a number. Header-only
// pure data: the journal, the engine and the evaluators all speak it.
#pragma once

#include <optional>
#include <string>

namespace mfal::evaluation {

enum class FailureReason {
  crash,         // the worker process died: signal, abort, exit()
  timeout,       // no result within evaluation.timeout (the worker is killed)
  non_finite,    // a plugin returned NaN or Inf (observation, action, signal, robustness)
  plugin_error,  // a plugin call returned an error status or threw
};

struct Failure {
  FailureReason reason = FailureReason::plugin_error;
  std::string message;  // what happened, in the plugin's or the host's words
};

// What a campaign makes of a failed evaluation (campaign key
// evaluation.on_failure): leave it out of the counts, or count it as a
// counterexample (a simulator blow-up is often the failure searched for).
enum class OnFailure { skip, counterexample };

inline const char *to_string(FailureReason r) {
  switch (r) {
    case FailureReason::crash: return "crash";
    case FailureReason::timeout: return "timeout";
    case FailureReason::non_finite: return "non-finite";
    case FailureReason::plugin_error: return "plugin-error";
  }
  return "plugin-error";
}

// The reason named by to_string, or nothing for an unknown name.
inline std::optional<FailureReason> failure_reason(const std::string &name) {
  for (auto r : {FailureReason::crash, FailureReason::timeout, FailureReason::non_finite, FailureReason::plugin_error})
    if (name == to_string(r)) return r;
  return std::nullopt;
}

}  // namespace mfal::evaluation
