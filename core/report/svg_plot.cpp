#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace mfal::campaign {

std::string xml_escape(const std::string &text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

const char *palette(size_t i) {
  static const char *colours[] = {"#2563eb", "#dc2626", "#059669", "#d97706", "#7c3aed", "#0891b2", "#db2777", "#4b5563"};
  return colours[i % (sizeof colours / sizeof *colours)];
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) {
    hi = lo + 1;
    lo -= 1;
  }
  const double raw = (hi - lo) / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

double label_width(size_t chars, double font_px) { return 0.6 * font_px * static_cast<double>(chars); }

namespace {

// Labels inside the plot, each moved up or down a line at a time, as little
// as it takes, until its box meets no label placed before it.
class LabelLayout {
 public:
  LabelLayout(double top, double bottom) : top_(top), bottom_(bottom) {}
  // x: the anchor ("start" or "end"); y: the wanted baseline. Returns the baseline.
  double place(double x, bool anchor_end, double y, size_t chars) {
    const double w = label_width(chars, kFont);
    const double left = anchor_end ? x - w : x;
    for (int k = 0; k < 64; ++k) {
      const double step = (k + 1) / 2 * kLine * (k % 2 ? 1.0 : -1.0);  // 0, +1, -1, +2, -2 lines
      const double at = y + step;
      if (at - kFont < top_ || at > bottom_) continue;
      if (free(left, left + w, at)) {
        boxes_.push_back({left, left + w, at});
        return at;
      }
    }
    boxes_.push_back({left, left + w, y});  // no room: where it was wanted
    return y;
  }

  static constexpr double kFont = 10, kLine = 11;

 private:
  struct Box {
    double left, right, baseline;
  };
  bool free(double left, double right, double baseline) const {
    for (const auto &b : boxes_)
      if (left < b.right && b.left < right && std::abs(baseline - b.baseline) < kLine) return false;
    return true;
  }
  double top_, bottom_;
  std::vector<Box> boxes_;
};

}  // namespace

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string fixed_number(double v, int prec) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(prec);
  os << v;
  return os.str();
}

LineChart::LineChart(std::string title, std::string x_label, std::string y_label, int width, int height)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)), width_(width),
      height_(height) {}

std::string LineChart::svg() const {
  const double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  auto see_y = [&](double v) {
    if (std::isfinite(v)) {
      y0 = std::min(y0, v);
      y1 = std::max(y1, v);
    }
  };
  for (const auto &s : series_) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      see_y(s.y[i]);
      if (!s.lo.empty()) {
        see_y(s.lo[i]);
        see_y(s.hi[i]);
      }
    }
  }
  for (const auto &r : rules_) see_y(r.y);
  for (double v : extra_y_) see_y(v);
  auto see_x = [&](double v) {
    if (std::isfinite(v)) {
      x0 = std::min(x0, v);
      x1 = std::max(x1, v);
    }
  };
  for (const auto &sp : spans_) {
    see_x(sp.from);
    see_x(sp.to);
  }
  for (const auto &m : markers_) see_x(m.x);
  for (double v : extra_x_) see_x(v);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y0 -= 0.5, y1 += 0.5;
  const double pad = (y1 - y0) * 0.06;
  y0 -= pad;
  y1 += pad;
  const auto xt = nice_ticks(x0, x1, 6), yt = nice_ticks(y0, y1, 5);
  const double ml = 58, mr = 14, mt = 30, mb = 44;
  const double pw = width_ - ml - mr, ph = height_ - mt - mb;
  auto px = [&](double x) { return ml + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return mt + (1.0 - (y - y0) / (y1 - y0)) * ph; };
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" << width_ << "\" height=\"" << height_
     << "\" viewBox=\"0 0 " << width_ << " " << height_ << "\" role=\"img\" aria-label=\"" << xml_escape(title_)
     << "\">\n";
  os << "<text x=\"" << ml << "\" y=\"18\" class=\"title\">" << xml_escape(title_) << "</text>\n";
  os << "<rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << pw << "\" height=\"" << ph
     << "\" class=\"plot\"/>\n";
  for (double t : yt) {
    if (t < y0 || t > y1) continue;
    os << "<line x1=\"" << ml << "\" x2=\"" << ml + pw << "\" y1=\"" << py(t) << "\" y2=\"" << py(t)
       << "\" class=\"grid\"/>";
    os << "<text x=\"" << ml - 6 << "\" y=\"" << py(t) + 4 << "\" class=\"tick\" text-anchor=\"end\">"
       << short_number(t) << "</text>\n";
  }
  for (double t : xt) {
    if (t < x0 || t > x1) continue;
    os << "<line y1=\"" << mt << "\" y2=\"" << mt + ph << "\" x1=\"" << px(t) << "\" x2=\"" << px(t)
       << "\" class=\"grid\"/>";
    os << "<text x=\"" << px(t) << "\" y=\"" << mt + ph + 16 << "\" class=\"tick\" text-anchor=\"middle\">"
       << short_number(t) << "</text>\n";
  }
  os << "<text x=\"" << ml + pw / 2 << "\" y=\"" << height_ - 6 << "\" class=\"axis\" text-anchor=\"middle\">"
     << xml_escape(x_label_) << "</text>\n";
  os << "<text transform=\"translate(14," << mt + ph / 2 << ") rotate(-90)\" class=\"axis\" text-anchor=\"middle\">"
     << xml_escape(y_label_) << "</text>\n";
  static int clip_ids = 0;
  const int clip = ++clip_ids;
  os << "<clipPath id=\"clip" << clip << "\"><rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << pw
     << "\" height=\"" << ph << "\"/></clipPath>\n<g clip-path=\"url(#clip" << clip << ")\">\n";
  for (const auto &sp : spans_) {
    const double a = px(std::max(sp.from, x0)), b = px(std::min(sp.to, x1));
    os << "<rect x=\"" << a << "\" y=\"" << mt << "\" width=\"" << std::max(b - a, 1.5) << "\" height=\"" << ph
       << "\" fill=\"" << sp.colour << "\" class=\"window\"/>\n";
  }
  for (const auto &m : markers_)
    os << "<line x1=\"" << px(m.x) << "\" x2=\"" << px(m.x) << "\" y1=\"" << mt << "\" y2=\"" << mt + ph
       << "\" stroke=\"" << m.colour << "\" class=\"marker\"/>\n";
  for (const auto &r : rules_)
    os << "<line x1=\"" << ml << "\" x2=\"" << ml + pw << "\" y1=\"" << py(r.y) << "\" y2=\"" << py(r.y)
       << "\" stroke=\"" << r.colour << "\" class=\"rule\"/>\n";
  auto path = [&](const std::vector<double> &xs, const std::vector<double> &ys, bool step) {
    std::ostringstream p;
    p.setf(std::ios::fixed);
    p.precision(1);
    bool pen = false;
    double last_y = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
      if (!std::isfinite(ys[i])) {
        pen = false;
        continue;
      }
      if (pen && step) p << " L" << px(xs[i]) << "," << py(last_y);
      p << (pen ? " L" : " M") << px(xs[i]) << "," << py(ys[i]);
      pen = true;
      last_y = ys[i];
    }
    return p.str();
  };
  for (const auto &s : series_) {
    if (s.lo.empty()) continue;
    std::ostringstream p;
    p.setf(std::ios::fixed);
    p.precision(1);
    bool first = true;
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.hi[i])) {
        p << (first ? "M" : " L") << px(s.x[i]) << "," << py(s.hi[i]);
        first = false;
      }
    for (size_t i = s.x.size(); i-- > 0;)
      if (std::isfinite(s.lo[i])) p << " L" << px(s.x[i]) << "," << py(s.lo[i]);
    if (!first) os << "<path d=\"" << p.str() << " Z\" fill=\"" << s.colour << "\" class=\"band\"/>\n";
  }
  for (const auto &s : series_) {
    const std::string d = path(s.x, s.y, s.step);
    if (d.empty()) continue;
    os << "<path d=\"" << d << "\" stroke=\"" << s.colour << "\" class=\"line" << (s.dashed ? " dashed" : "")
       << "\"/>\n";
  }
  os << "</g>\n";
  // Labels of spans (top), markers (bottom) and rules (right), kept apart.
  LabelLayout layout(mt + 2, mt + ph - 2);
  auto label = [&](double x, bool anchor_end, double y, const std::string &text, const char *cls,
                   const std::string &colour) {
    // Keep it inside the plot: flip the anchor where the text would run out.
    const double w = label_width(text.size(), LabelLayout::kFont);
    if (!anchor_end && x + w > ml + pw) x -= 6, anchor_end = true;
    else if (anchor_end && x - w < ml) x += 6, anchor_end = false;
    if (anchor_end && x - w < ml) x = ml + 3, anchor_end = false;  // fits neither way: from the plot's left edge
    const double at = layout.place(x, anchor_end, y, text.size());
    os << "<text x=\"" << x << "\" y=\"" << at << "\" class=\"" << cls << "\" fill=\"" << colour
       << "\" text-anchor=\"" << (anchor_end ? "end" : "start") << "\">" << xml_escape(text) << "</text>\n";
  };
  for (const auto &sp : spans_)
    if (!sp.label.empty()) label(px(std::max(sp.from, x0)) + 3, false, mt + 12, sp.label, "windowlabel", sp.colour);
  for (const auto &m : markers_)
    if (!m.label.empty()) label(px(m.x) - 3, true, mt + ph - 5, m.label, "markerlabel", m.colour);
  for (const auto &r : rules_)
    if (!r.label.empty())
      label(ml + pw - 4, true, py(r.y) - mt < 14 ? py(r.y) + 12 : py(r.y) - 4, r.label, "rulelabel", r.colour);
  // Legend, top-left inside the plot, on a white box.
  double ly = mt + 14;
  size_t named = 0, longest = 0;
  for (const auto &s : series_)
    if (!s.name.empty()) {
      ++named;
      longest = std::max(longest, s.name.size());
    }
  if (named)
    os << "<rect x=\"" << ml + 3 << "\" y=\"" << mt + 3 << "\" width=\"" << 36 + 6.2 * static_cast<double>(longest)
       << "\" height=\"" << 15 * named + 4 << "\" fill=\"#ffffff\" fill-opacity=\"0.85\"/>\n";
  for (const auto &s : series_) {
    if (s.name.empty()) continue;
    os << "<line x1=\"" << ml + 8 << "\" x2=\"" << ml + 26 << "\" y1=\"" << ly - 4 << "\" y2=\"" << ly - 4
       << "\" stroke=\"" << s.colour << "\" class=\"line" << (s.dashed ? " dashed" : "") << "\"/>";
    os << "<text x=\"" << ml + 31 << "\" y=\"" << ly << "\" class=\"legend\">" << xml_escape(s.name) << "</text>\n";
    ly += 15;
  }
  os << "</svg>\n";
  return os.str();
}

}  // namespace mfal::campaign
