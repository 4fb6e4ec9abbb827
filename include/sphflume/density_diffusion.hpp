#pragma once
// Density diffusion terms added to the continuity equation (delta-SPH). Pure inline per-pair functions.
#include <cmath>

namespace sphflume {

// Molteni & Colagrossi (2009): D_i += delta h c0 sum_j 2 (rho_j - rho_i) (r_ji . grad_i W_ij)/|r_ij|^2 V_j.
// With grad_i W_ij = F r_ij (F = dW/dr / r) and r_ji = -r_ij this is -2 (rho_j - rho_i) F r^2/(r^2+eta^2) V_j;
// the 0.01 h^2 guard of Monaghan (1992) keeps coincident particles finite.
inline double molteni_colagrossi_pair(double delta_h_c0, double drho_ji, double F, double r2, double h2,
                                      double V_j) {
  return -delta_h_c0 * 2.0 * drho_ji * F * r2 / (r2 + 0.01 * h2) * V_j;
}

// (1 + x)^a - 1 by its binomial series where |x| < 0.01 (6 terms, relative error under 1e-12), else pow:
// the pair loop evaluates it for every fluid pair, where x = rho0 g dz / B is of order 1e-3.
inline double pow_one_plus_minus_one(double x, double a) {
  if (std::abs(x) >= 0.01) return std::pow(1.0 + x, a) - 1.0;
  double term = a * x, sum = term;
  for (int k = 1; k < 6; ++k) {
    term *= (a - k) * x / (k + 1);
    sum += term;
  }
  return sum;
}

// Hydrostatic density difference rho^H_j - rho^H_i for the Tait law, Fourtakas et al. (2019):
// rho0 ((1 + rho0 g (z_i - z_j)/B)^(1/gamma) - 1).
inline double fourtakas_hydrostatic_drho(double rho0, double g, double B, double gamma, double zi_minus_zj) {
  return rho0 * pow_one_plus_minus_one(rho0 * g * zi_minus_zj / B, 1.0 / gamma);
}

}  // namespace sphflume
