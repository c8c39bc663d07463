#include "campaign/input_signal.hpp"

#include "common/errors.hpp"

#include <algorithm>
#include <cmath>

namespace mfal::campaign {
namespace {

// Control points are placed at multiples of the spacing; a step time that
// is a multiple up to rounding (50 * 0.1 against 5) belongs to the later
// segment.
constexpr double kTimeSlack = 1e-9;

std::string seconds(double s) {
  std::string t = std::to_string(s);
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t + " s";
}

}  // namespace

InputSignal::InputSignal(const InputSpec &spec, double lower, double upper, double horizon)
    : name_(spec.name), shape_(spec.shape), switch_times_(spec.switch_times), lower_(lower), upper_(upper),
      horizon_(horizon) {
  if (!(lower < upper)) throw InputError("input '" + name_ + "': empty range");
  if (!(horizon > 0) || !std::isfinite(horizon)) throw InputError("input '" + name_ + "': the horizon must be positive");
  const bool linear = shape_ == SignalShape::piecewise_linear;
  if (spec.control_points && spec.segment)
    throw InputError("input '" + name_ + "': give control_points or segment, not both");
  if (spec.segment) {
    if (!(*spec.segment > 0)) throw InputError("input '" + name_ + "': segment must be positive");
    spacing_ = *spec.segment;
    const auto pieces = static_cast<size_t>(std::ceil(horizon / spacing_ - kTimeSlack));
    points_ = std::max<size_t>(pieces, 1) + (linear ? 1 : 0);
  } else {
    points_ = spec.control_points.value_or(linear ? 2 : 1);
    if (points_ == 0) throw InputError("input '" + name_ + "': control_points must be at least 1");
    if (linear && points_ < 2) throw InputError("input '" + name_ + "': a piecewise-linear input needs 2 control points");
    spacing_ = linear ? horizon / static_cast<double>(points_ - 1) : horizon / static_cast<double>(points_);
  }
  if (spec.min_dwell) {
    if (linear) throw InputError("input '" + name_ + "': min_dwell applies to piecewise-constant inputs");
    dwell_ = *spec.min_dwell;
  }
  if (switch_times_ == SwitchTimes::searched) {
    if (linear) throw InputError("input '" + name_ + "': searched switch_times apply to piecewise-constant inputs");
    if (spec.segment)
      throw InputError("input '" + name_ + "': searched switch_times take control_points (the number of values), not segment");
    const size_t m = points_ - 1;
    if (m >= 2 && !(free_time() > 0))
      throw InputError("input '" + name_ + "': " + std::to_string(m) + " switches at least min_dwell " + seconds(dwell_) +
                       " apart do not fit in the horizon " + seconds(horizon) + " (use fewer control points)");
  } else if (spec.min_dwell) {
    if (spacing_ + kTimeSlack < *spec.min_dwell)
      throw InputError("input '" + name_ + "': segments of " + seconds(spacing_) + " are shorter than min_dwell " +
                       seconds(*spec.min_dwell) + " (use fewer control points)");
  }
}

double InputSignal::free_time() const {
  const size_t m = points_ - 1;
  return horizon_ - (m > 1 ? static_cast<double>(m - 1) * dwell_ : 0.0);
}

size_t InputSignal::parameters() const {
  return switch_times_ == SwitchTimes::searched ? 2 * points_ - 1 : points_;
}

std::vector<std::string> InputSignal::parameter_names() const {
  std::vector<std::string> out;
  for (size_t j = 0; j < points_; ++j) out.push_back(name_ + "[" + std::to_string(j) + "]");
  if (switch_times_ == SwitchTimes::searched)
    for (size_t k = 1; k < points_; ++k) out.push_back(name_ + ".switch[" + std::to_string(k) + "]");
  return out;
}

double InputSignal::parameter_lower(size_t i) const { return i < points_ ? lower_ : 0.0; }
double InputSignal::parameter_upper(size_t i) const { return i < points_ ? upper_ : 1.0; }

double InputSignal::next_switch(const double *p, size_t k, double &s) const {
  // Normalised increments (header): s_k takes the share of what is left
  // that the least of the m - k + 1 remaining uniform points would.
  const size_t m = points_ - 1;
  const double w = std::min(std::max(p[points_ + k - 1], 0.0), 1.0);
  s += (1.0 - s) * (1.0 - std::pow(1.0 - w, 1.0 / static_cast<double>(m - k + 1)));
  return static_cast<double>(k - 1) * dwell_ + free_time() * std::min(s, 1.0);
}

std::vector<double> InputSignal::switching_times(const double *p) const {
  const size_t m = points_ - 1;
  std::vector<double> t(m);
  double s = 0.0;
  for (size_t k = 1; k <= m; ++k)
    t[k - 1] = switch_times_ == SwitchTimes::grid ? static_cast<double>(k) * spacing_ : next_switch(p, k, s);
  return t;
}

double InputSignal::value(const double *c, const std::vector<double> &switches, double t) const {
  t = std::max(t, 0.0);
  if (switch_times_ == SwitchTimes::searched) {
    size_t j = 0;
    while (j + 1 < points_ && t + kTimeSlack >= switches[j]) ++j;
    return c[j];
  }
  const double s = t / spacing_ + kTimeSlack;
  const size_t last = points_ - 1;
  const auto j = static_cast<size_t>(std::min(std::floor(s), static_cast<double>(last)));
  if (shape_ == SignalShape::piecewise_constant || j == last) return c[j];
  const double w = std::min(std::max(s - kTimeSlack - static_cast<double>(j), 0.0), 1.0);
  return c[j] + w * (c[j + 1] - c[j]);
}

}  // namespace mfal::campaign
