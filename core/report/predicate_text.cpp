#include "report/predicate_text.hpp"

#include "report/svg_plot.hpp"

#include <cctype>
#include <regex>

namespace mfal::campaign {

namespace {

bool identifier_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

}  // namespace

bool mentions(const std::string &predicate, const std::string &signal) {
  if (signal.empty()) return false;
  for (size_t at = predicate.find(signal); at != std::string::npos; at = predicate.find(signal, at + 1)) {
    const size_t end = at + signal.size();
    if ((at == 0 || !identifier_char(predicate[at - 1])) && (end == predicate.size() || !identifier_char(predicate[end])))
      return true;
  }
  return false;
}

std::string window_label(const Window &w, double dt, size_t last_row) {
  std::string text = w.operators;
  if (dt > 0) {
    const double to = static_cast<double>(w.to ? *w.to : last_row) * dt;
    text += " = " + short_number(static_cast<double>(w.from) * dt) + "\u2013" + short_number(to) + " s";
  }
  if (w.from > last_row) text += " (past the end: its last row)";
  return text;
}

std::optional<Window> predicate_window(const std::string &predicate) {
  static const std::regex op(R"((?:\(|not\s+)*(always|eventually)(?:\[([0-9]+),([0-9]+|inf)\])?\s*)");
  Window w;
  bool any = false, open_end = false;
  size_t to = 0;
  std::smatch m;
  for (auto it = predicate.cbegin();
       std::regex_search(it, predicate.cend(), m, op, std::regex_constants::match_continuous); it = m[0].second) {
    any = true;
    w.operators += (w.operators.empty() ? "" : " ") + m[1].str();
    if (!m[2].matched) {
      open_end = true;
      continue;
    }
    w.operators += "[" + m[2].str() + "," + m[3].str() + "]";
    w.from += std::stoul(m[2].str());
    if (m[3].str() == "inf") open_end = true;
    else to += std::stoul(m[3].str());
  }
  if (!any || (w.from == 0 && open_end)) return std::nullopt;
  if (!open_end) w.to = to;
  return w;
}

}  // namespace mfal::campaign
