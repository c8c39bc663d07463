// Information below a millionth of a nat (the entropy of p_min over 40
// representers is log 40 ≈ 3.7 nats) is rounding and approximation noise,
// not a reason to prefer one point over another. The information measures
// report it as exactly 0, so that a confident model gives an acquisition the
// optimiser recognises as flat (next_point.hpp) whatever the unit of y.
#pragma once

namespace mfal::plugins::acquisition {

constexpr double kNegligibleNats = 1e-6;

inline double information_or_zero(double nats) { return nats > kNegligibleNats ? nats : 0.0; }

}  // namespace mfal::plugins::acquisition
