#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994 for WCSPH): P = B((rho/rho0)^gamma - 1).
#include <cmath>

namespace sphflume {

struct TaitEos {
  double rho0 = 1000.0;
  double c0 = 20.0;
  double gamma = 7.0;
};

// B = c0^2 rho0 / gamma, so that dP/drho = c0^2 at rho0.
inline double tait_B(const TaitEos& e) { return e.c0 * e.c0 * e.rho0 / e.gamma; }

inline double ipow7(double x) { const double x2 = x * x; const double x3 = x2 * x; return x3 * x3 * x; }

inline double tait_pressure(const TaitEos& e, double rho) {
  const double r = rho / e.rho0;
  const double rg = e.gamma == 7.0 ? ipow7(r) : std::pow(r, e.gamma);
  return tait_B(e) * (rg - 1.0);
}

// Local sound speed c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2).
inline double tait_sound_speed(const TaitEos& e, double rho) {
  const double r = rho / e.rho0;
  return e.gamma == 7.0 ? e.c0 * r * r * r : e.c0 * std::pow(r, 0.5 * (e.gamma - 1.0));
}

// Inverse of the Tait law: the density that carries pressure p.
inline double tait_density(const TaitEos& e, double p) {
  return e.rho0 * std::pow(1.0 + p / tait_B(e), 1.0 / e.gamma);
}

}  // namespace sphflume
