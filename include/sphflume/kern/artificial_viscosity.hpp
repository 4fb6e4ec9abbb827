#pragma once
// Per-pair viscous terms. Pure inline functions: no state, reusable by a GPU backend.

namespace sphflume {

// mu_ij = h u_ij.r_ij / (r_ij^2 + 0.01 h^2), Monaghan (1992); also the pair term of the Monaghan & Kos (1999)
// viscous time-step limit.
inline double monaghan_mu(double h, double uij_dot_rij, double r2) { return h * uij_dot_rij / (r2 + 0.01 * h * h); }

// Artificial viscosity Pi_ij = -alpha c_ij mu_ij / rho_ij, Monaghan (1992), from mu_ij and 1/rho_ij (the pair
// loop shares them with other terms).
inline double monaghan_pi(double alpha, double c_mean, double mu, double inv_rho_mean) {
  return -alpha * c_mean * mu * inv_rho_mean;
}

// The same, only for approaching pairs (u_ij.r_ij < 0), else 0; c_ij and rho_ij are the pair means.
inline double monaghan_artificial_viscosity(double alpha, double h, double uij_dot_rij, double r2,
                                            double c_mean, double rho_mean) {
  if (uij_dot_rij >= 0.0) return 0.0;
  return monaghan_pi(alpha, c_mean, monaghan_mu(h, uij_dot_rij, r2), 1.0 / rho_mean);
}

}  // namespace sphflume
