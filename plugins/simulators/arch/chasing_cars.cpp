#include "chasing_cars.hpp"

namespace mfal::plugins::arch {

std::vector<sdk::InputSignal> ChasingCars::inputs() const { return {{"throttle", 0.0, 1.0}, {"brake", 0.0, 1.0}}; }

std::vector<std::string> ChasingCars::outputs() const { return {"y1", "y2", "y3", "y4", "y5"}; }

void ChasingCars::reset(const double *) {
  s_ = {0.0, 10.0, 20.0, 30.0, 40.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  mode_.fill(Mode::keeping);
}

ChasingCars::State ChasingCars::derivative(const State &s, double throttle, double brake) const {
  State d{};
  d[0] = s[5];
  d[5] = -throttle - brake * s[5];
  for (size_t k = 1; k < 5; ++k) {
    const double v = s[5 + k];
    switch (mode_[k]) {
      case Mode::keeping: d[k] = v; d[5 + k] = 0.0; break;
      case Mode::chasing: d[k] = -v; d[5 + k] = 1.0; break;
      case Mode::braking: d[k] = -v; d[5 + k] = -v; break;
    }
  }
  return d;
}

namespace {

// Whether the guard out of `m` holds at this gap.
bool guard(ChasingCars::Mode m, double gap) {
  switch (m) {
    case ChasingCars::Mode::keeping: return gap >= 15.0 || gap <= 5.0;
    case ChasingCars::Mode::chasing: return gap <= 10.0;
    case ChasingCars::Mode::braking: return gap >= 20.0;
  }
  return false;
}

}  // namespace

bool ChasingCars::any_guard(const State &s) const {
  for (size_t k = 1; k < 5; ++k)
    if (guard(mode_[k], s[k] - s[k - 1])) return true;
  return false;
}

void ChasingCars::switch_modes() {
  for (size_t k = 1; k < 5; ++k) {
    const double gap = s_[k] - s_[k - 1];
    Mode &m = mode_[k];
    if (!guard(m, gap)) continue;
    if (m == Mode::keeping) m = gap >= 15.0 ? Mode::chasing : Mode::braking;
    else if (m == Mode::chasing) m = Mode::keeping;
    else m = Mode::chasing;
  }
}

ChasingCars::State ChasingCars::rk4(const State &s, double h, double throttle, double brake) const {
  auto add = [](const State &a, const State &b, double w) {
    State r;
    for (size_t i = 0; i < r.size(); ++i) r[i] = a[i] + w * b[i];
    return r;
  };
  const State k1 = derivative(s, throttle, brake);
  const State k2 = derivative(add(s, k1, h / 2), throttle, brake);
  const State k3 = derivative(add(s, k2, h / 2), throttle, brake);
  const State k4 = derivative(add(s, k3, h), throttle, brake);
  State r;
  for (size_t j = 0; j < s.size(); ++j) r[j] = s[j] + h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  return r;
}

void ChasingCars::advance(const double *u, double h, int substeps) {
  const double throttle = u[0], brake = u[1];
  for (int i = 0; i < substeps; ++i) {
    double left = h;
    // Each switch inside the step: the earliest time a guard holds, to
    // the switch tolerance (1e-12 s by default); the rest of the step goes
    // on in the new modes. At speed the followers switch every few
    // hundredths of a second, so a long step holds many; past kMaxSwitches
    // the rest of the step is taken whole, so no guard can stall the clock.
    constexpr int kMaxSwitches = 1000;
    for (int switches = 0; left > 0.0; ++switches) {
      const State end = rk4(s_, left, throttle, brake);
      if (switches == kMaxSwitches || !any_guard(end)) {
        s_ = end;
        break;
      }
      double lo = 0.0, hi = left;
      State at_hi = end;  // the state at `hi`, kept as the bracket shrinks
      while (hi - lo > tolerance_) {
        const double mid = 0.5 * (lo + hi);
        const State at_mid = rk4(s_, mid, throttle, brake);
        if (any_guard(at_mid)) {
          hi = mid;
          at_hi = at_mid;
        } else {
          lo = mid;
        }
      }
      s_ = at_hi;
      left -= hi;
      switch_modes();
    }
    switch_modes();
  }
}

void ChasingCars::read(double *out) const {
  for (size_t k = 0; k < 5; ++k) out[k] = s_[k];
}

}  // namespace mfal::plugins::arch
