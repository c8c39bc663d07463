// The closed sets a campaign names by string — the method's kind, a
// request's phase, when confirmations run — as enums. The parser (and the
// journal reader) turn the strings into these once; the strings come back
// only at output (journal, summary.json, report), through to_string.
// Header-only pure data, like evaluation/failure.hpp.
#pragma once

#include <optional>
#include <string>

namespace mfal::campaign {

// Campaign key "methods[].name".
enum class MethodKind {
  mfbo,    // "mfbo": multi-fidelity BO, confirmations on the top level
  bo,      // "bo": single-fidelity BO on the top level
  random,  // "random": uniform points on the top level, no model
};

// Why a request was made (journal key "phase").
enum class Phase {
  initial,  // "initial": the initial design
  search,   // "search": a search iteration
  confirm,  // "confirm": a top-level run of a lower-level counterexample
};

// Campaign key "confirm".
enum class ConfirmWhen {
  end,          // "end": after the search
  immediately,  // "immediately": right after each lower-level counterexample
  never,        // "never"
};

inline const char *to_string(MethodKind k) {
  switch (k) {
    case MethodKind::mfbo: return "mfbo";
    case MethodKind::bo: return "bo";
    case MethodKind::random: return "random";
  }
  return "mfbo";
}

inline const char *to_string(Phase p) {
  switch (p) {
    case Phase::initial: return "initial";
    case Phase::search: return "search";
    case Phase::confirm: return "confirm";
  }
  return "initial";
}

inline const char *to_string(ConfirmWhen w) {
  switch (w) {
    case ConfirmWhen::end: return "end";
    case ConfirmWhen::immediately: return "immediately";
    case ConfirmWhen::never: return "never";
  }
  return "end";
}

// The value to_string names, or nothing for an unknown name.
inline std::optional<MethodKind> parse_method_kind(const std::string &name) {
  for (auto k : {MethodKind::mfbo, MethodKind::bo, MethodKind::random})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

inline std::optional<Phase> parse_phase(const std::string &name) {
  for (auto p : {Phase::initial, Phase::search, Phase::confirm})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

inline std::optional<ConfirmWhen> parse_confirm_when(const std::string &name) {
  for (auto w : {ConfirmWhen::end, ConfirmWhen::immediately, ConfirmWhen::never})
    if (name == to_string(w)) return w;
  return std::nullopt;
}

}  // namespace mfal::campaign
