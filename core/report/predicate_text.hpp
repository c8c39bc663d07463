// What the report's charts read from a predicate's text in the STL plugin's
// normalised form: which signals it names and which rows its leading
// bounded temporal operators read.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace mfal::campaign {

// Whether `predicate` names `signal` as a whole name ("x" is not in "max").
bool mentions(const std::string &predicate, const std::string &signal);

// The rows a predicate reads, from its leading temporal operators in the
// STL plugin's normalised text: "always[20,60] ..." reads rows 20..60, and
// nested ones add up ("always[0,10] eventually[0,5] p": 0..15). Nothing for
// a predicate read over the whole trace (no bounds), one that starts with
// anything else, or an `until` (its window is not one stretch).
struct Window {
  size_t from = 0;
  std::optional<size_t> to;  // none: to the end of the trace
  std::string operators;     // "always[20,60]"
};
std::optional<Window> predicate_window(const std::string &predicate);
// "always[20,60] = 0.4–1.2 s" (in steps alone without a time step), noting
// a window that starts past the trace's last row.
std::string window_label(const Window &w, double dt, size_t last_row);

}  // namespace mfal::campaign
