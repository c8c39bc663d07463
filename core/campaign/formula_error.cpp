#include "campaign/formula_error.hpp"

#include <cstdio>
#include <sstream>

namespace mfal::campaign {

std::optional<std::string> formula_error_with_caret(const std::string &message, const std::string &formula) {
  const size_t at = message.find("formula:");
  size_t line = 0, column = 0;
  if (at == std::string::npos || std::sscanf(message.c_str() + at, "formula:%zu:%zu:", &line, &column) != 2)
    return std::nullopt;
  std::istringstream in(formula);
  std::string text;
  for (size_t k = 0; k < line && std::getline(in, text); ++k) {
  }
  return message.substr(at) + "\n  " + text + "\n  " + std::string(column > 0 ? column - 1 : 0, ' ') + "^";
}

}  // namespace mfal::campaign
