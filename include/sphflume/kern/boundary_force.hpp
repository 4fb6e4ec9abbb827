#pragma once
// Repulsive boundary force of Monaghan & Kos (1999), J. Waterway Port Coastal Ocean Eng. 125, 145, with the depth and approach-speed modulation used in
// SPHysics (Gomez-Gesteira et al. 2012): f = n R(psi) P(xi) eps(z, u_perp), per unit mass of the fluid particle.
#include <cmath>
#include <numbers>

#include "sphflume/kern/laminar_sps.hpp"

namespace sphflume {

// R(psi) = A (1 - q)/sqrt(q), q = psi/(2h), A = 0.01 c_i^2 / h, for 0 < q < 1.
inline double monaghan_kos_1999_R(double psi, double h, double c_i) {
  const double q = psi / (2.0 * h);
  if (q >= 1.0) return 0.0;
  const double qq = std::max(q, 1e-3);  // guards a particle sitting on the wall line
  return 0.01 * c_i * c_i / h * (1.0 - qq) / std::sqrt(qq);
}

// P(xi) = (1 + cos(pi xi / db))/2 for |xi| < db. The paper prints 2 pi; with pi the weights of neighbouring
// wall particles sum to exactly 1 along a straight wall, which is the property the paper asks of P.
inline double monaghan_kos_1999_P(double xi, double db) {
  if (std::abs(xi) >= db) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * xi / db));
}

// eps(z) grows from 0.02 at the still-water level to 1 at depth d0 (z = height above still water, negative
// below); eps(u_perp) adds |20 u_perp|/c0 (at most 1) for a particle moving towards the wall (u_perp < 0).
inline double monaghan_kos_1999_eps(double z, double d0, double u_perp, double c0) {
  double ez = 0.02;
  if (z < 0.0) ez = (-z < d0) ? -z / d0 + 0.02 : 1.0;
  double eu = 0.0;
  if (u_perp < 0.0) eu = std::min(1.0, 20.0 * -u_perp / c0);
  return ez + eu;
}

// Laminar friction of a wall particle b on fluid particle f, as the factor of the velocity difference
// u_f - u_b in f's acceleration: m 4 nu / (rho_f + rho0) F r^2 / (r^2 + eta^2) (Lo & Shao 2002, Appl. Ocean
// Res. 24, 275, with the wall's kinematic viscosity nu; F = dW/dr / r, eta^2 = 0.01 h^2).
inline double lo_shao_2002_wall_friction(double m, double nu, double rho_f, double rho0, double F, double r2,
                                         double eta2) {
  return lo_shao_2002_laminar_pair(m, nu, rho_f, rho0, F, r2, eta2);
}

}  // namespace sphflume
