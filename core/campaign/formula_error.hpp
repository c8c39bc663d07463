// A formula error shown where it is: the specification plugin's message for
// a formula that does not parse or names an unknown signal contains
// "formula:LINE:COLUMN: what"; this returns "formula:LINE:COLUMN: what"
// followed by the offending line and a caret under the column (what
// `mfal spec eval` and campaign errors print), or nothing when the message
// has no such position.
#pragma once

#include <optional>
#include <string>

namespace mfal::campaign {

std::optional<std::string> formula_error_with_caret(const std::string &message, const std::string &formula);

}  // namespace mfal::campaign
