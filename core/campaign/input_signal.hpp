// Input signals as search parameters: a campaign declares a time-varying
// input u(t) of the simulator by its range and a parametrisation (shape and
// number of control points, or the spacing between them); the engine
// searches the control points as box parameters and computes u at every
// step from them.
//
//   piecewise-constant, n points over horizon T: u(t) = c_j on
//     [j L, (j+1) L), L = T / n (or the given segment), the last value
//     holding to the end;
//   piecewise-linear, n points: the c_j sit at t_j = j L, L = T / (n - 1),
//     u linear in between and constant past the last.
//
// A minimum dwell (ARCH-COMP's "at least D seconds between changes") is
// checked against the parametrisation: the segments of a piecewise-constant
// input must be at least that long.
//
// Searched switching times (piecewise-constant only): the n values c_j
// change at m = n - 1 times that are searched too, as m more box
// parameters w_1..w_m in [0, 1] after the values. With dwell D (0 without
// min_dwell) and free time F = T - (m - 1) D > 0, w maps to the times by
// normalised increments:
//   s_0 = 0,  s_k = s_{k-1} + (1 - s_{k-1}) (1 - (1 - w_k)^(1 / (m - k + 1))),
//   t_k = (k - 1) D + F s_k,
// and u(t) = c_0 before t_1, c_k on [t_k, t_{k+1}), c_m from t_m on. So
// 0 <= t_1, t_{k+1} - t_k >= D (consecutive switches at least the dwell
// apart; the first and the last piece may be shorter), t_m <= T, for every
// point of the box, corners included (w_k = 0: the switch a dwell after the
// previous one; w_k = 1: it and the later ones packed against T). Switch k
// depends on w_1..w_k only, and w uniform on the cube gives s_1..s_m the
// law of m sorted uniform points: every admissible schedule equally likely.
// A simulator sees an input held over each of its steps, so a switch takes
// effect at the first step at or after t_k.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mfal::campaign {

// Campaign key "space/inputs/NAME/shape".
enum class SignalShape {
  piecewise_constant,  // "piecewise-constant"
  piecewise_linear,    // "piecewise-linear"
};
inline const char *to_string(SignalShape s) {
  return s == SignalShape::piecewise_linear ? "piecewise-linear" : "piecewise-constant";
}

// Campaign key "space/inputs/NAME/switch_times".
enum class SwitchTimes {
  grid,      // "grid": evenly spaced (or every segment seconds)
  searched,  // "searched": box parameters of their own (above)
};
inline const char *to_string(SwitchTimes s) { return s == SwitchTimes::searched ? "searched" : "grid"; }

// An input as the campaign writes it (everything optional is defaulted when
// the system is built: the range from the simulator, the horizon from the
// episode length).
struct InputSpec {
  std::string name;
  std::optional<double> lower, upper;
  SignalShape shape = SignalShape::piecewise_constant;
  std::optional<size_t> control_points;
  std::optional<double> segment;    // seconds between control points
  std::optional<double> min_dwell;  // seconds; piecewise-constant only
  std::optional<double> horizon;    // seconds the control points span
  SwitchTimes switch_times = SwitchTimes::grid;
};

// One input with every choice made.
class InputSignal {
 public:
  // Throws InputError (message without a location) when the parametrisation
  // is impossible: no control points, a linear signal with one point, a
  // segment shorter than the dwell, a non-positive horizon or segment,
  // searched times on a linear signal or with a segment, switches whose
  // dwells do not fit in the horizon.
  InputSignal(const InputSpec &spec, double lower, double upper, double horizon);

  const std::string &name() const { return name_; }
  SignalShape shape() const { return shape_; }
  SwitchTimes switch_times() const { return switch_times_; }
  size_t points() const { return points_; }  // values c_j
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  double spacing() const { return spacing_; }  // grid: seconds between control points
  double min_dwell() const { return dwell_; }  // 0 when none
  double horizon() const { return horizon_; }

  // The box parameters: the values "NAME[0]", ..., "NAME[n-1]" in
  // [lower, upper], then (searched times) "NAME.switch[1]", ...,
  // "NAME.switch[n-1]" in [0, 1].
  size_t parameters() const;
  std::vector<std::string> parameter_names() const;
  double parameter_lower(size_t i) const;
  double parameter_upper(size_t i) const;

  // The m switching times t_1..t_m from the input's parameters p
  // (parameters() values): the mapping above, or the grid's j L.
  std::vector<double> switching_times(const double *p) const;
  // u(t) from the input's parameters p and their switching_times(p), which
  // an evaluation computes once (searched times take a pow each); t < 0 is
  // t = 0.
  double value(const double *p, const std::vector<double> &switches, double t) const;

 private:
  double free_time() const;  // F = T - (m - 1) D
  // t_k from s_{k-1} (updated to s_k in place).
  double next_switch(const double *p, size_t k, double &s) const;

  std::string name_;
  SignalShape shape_;
  SwitchTimes switch_times_;
  size_t points_;
  double lower_, upper_, spacing_, dwell_ = 0.0, horizon_;
};

}  // namespace mfal::campaign
