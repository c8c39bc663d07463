// The F-16's aerodynamic and engine data (Stevens & Lewis, "Aircraft
// Control and Simulation", 2nd ed., Appendix A; Morelli 1998, "Global
// nonlinear parametric modeling with application to F-16 aerodynamics"),
// as the ARCH-COMP F16 benchmark's AeroBenchVV uses them: Morelli's
// polynomial force and moment coefficients plus the book's tabulated
// damping derivatives, its standard atmosphere, engine gearing, thrust
// tables and first-order power lag.
#pragma once

#include <array>

namespace mfal::plugins::arch::f16 {

// Body-axis force (x, y, z) and moment (roll, pitch, yaw) coefficients.
struct Coefficients {
  double cx, cy, cz, cl, cm, cn;
};

// Morelli's model: angles and surface deflections in rad, body rates in
// rad/s, airspeed in ft/s (the centre of gravity at its reference, 0.35).
Coefficients morelli(double alpha, double beta, double elevator, double aileron, double rudder, double p, double q,
                     double r, double vt);

// The nine damping derivatives (Cxq, Cyr, Cyp, Czq, Clr, Clp, Cmq, Cnr, Cnp)
// at an angle of attack in degrees, interpolated linearly in the 5-degree
// table from -10 to 45 degrees and extrapolated past its ends.
std::array<double, 9> damping(double alpha_deg);

struct AirData {
  double mach;
  double qbar;  // dynamic pressure, lbf/ft^2
};
AirData air_data(double vt, double altitude);

// Commanded power (percent) for a throttle in [0, 1].
double gearing(double throttle);
// d(power)/dt towards the commanded power (the engine's lag).
double power_rate(double power, double commanded);
// Thrust (lbf) at a power level (percent), altitude (ft) and Mach number.
double thrust(double power, double altitude, double mach);

}  // namespace mfal::plugins::arch::f16
