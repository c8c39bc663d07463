// How the AR1 model scales level l-1 into level l (ar1_prior.hpp), apart
// from the model itself, so that a campaign can name the form without Eigen
// or the model library.
//   constant: f_l = eta_l f_{l-1} + g_l (Kennedy & O'Hagan 2000);
//   linear:   f_l = rho_l(x) f_{l-1} + g_l with rho_l(x) = eta_l + s_lᵀ u(x),
//             u = (x - centre) / width, in [-1/2, 1/2] on the search box
//             (a regression scale, Le Gratiet & Garnier 2014): a cheap level
//             can be trusted in one part of the box and not in another.
#pragma once

#include <mfal/cpp/errors.hpp>

#include <string>
#include <vector>

namespace mfal::model {

enum class LevelScale { constant, linear };

inline const char *level_scale_name(LevelScale s) { return s == LevelScale::constant ? "constant" : "linear"; }

// "constant" / "linear"; throws sdk::InvalidArgument on anything else.
inline LevelScale parse_level_scale(const std::string &name) {
  if (name == "constant") return LevelScale::constant;
  if (name == "linear") return LevelScale::linear;
  throw sdk::InvalidArgument("unknown level scale \"" + name + "\" (expected \"constant\" or \"linear\")");
}

// What a campaign asks for: one of the forms, or "auto", both fitted at
// every refit and the one the data support kept (level_scale_choice.hpp).
enum class LevelScaleSetting { constant, linear, automatic };

inline const char *level_scale_setting_name(LevelScaleSetting s) {
  return s == LevelScaleSetting::constant ? "constant" : s == LevelScaleSetting::linear ? "linear" : "auto";
}

// "constant" / "linear" / "auto"; throws sdk::InvalidArgument on anything else.
inline LevelScaleSetting parse_level_scale_setting(const std::string &name) {
  if (name == "auto") return LevelScaleSetting::automatic;
  try {
    return parse_level_scale(name) == LevelScale::constant ? LevelScaleSetting::constant : LevelScaleSetting::linear;
  } catch (const sdk::InvalidArgument &) {
    throw sdk::InvalidArgument("unknown level scale \"" + name + "\" (expected \"constant\", \"linear\" or \"auto\")");
  }
}

// Whether a lower level the top level's data contradict is cut from the
// levels above it (level_cut.hpp): never, by a margin of held-out sign
// disagreements, or by the posterior of how often the top level follows the
// level's calibrated held-out sign.
enum class LevelCut { none, sign, calibrated };

inline const char *level_cut_name(LevelCut c) {
  return c == LevelCut::none ? "none" : c == LevelCut::sign ? "sign" : "calibrated";
}

// "none" / "sign" / "calibrated"; throws sdk::InvalidArgument on anything else.
inline LevelCut parse_level_cut(const std::string &name) {
  if (name == "none") return LevelCut::none;
  if (name == "sign") return LevelCut::sign;
  if (name == "calibrated") return LevelCut::calibrated;
  throw sdk::InvalidArgument("unknown level cut \"" + name + "\" (expected \"none\", \"sign\" or \"calibrated\")");
}

// The form and, for "linear", the box that u(x) is measured in (empty
// centre: u = x).
struct LevelScaleForm {
  LevelScale kind = LevelScale::constant;
  std::vector<double> centre, width;
};

}  // namespace mfal::model
