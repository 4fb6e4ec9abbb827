#pragma once
// Per-pair viscous terms. Pure inline functions: no state, reusable by a GPU backend.

namespace sphflume {

// mu_ij = h u_ij.r_ij / (r_ij^2 + 0.01 h^2), Monaghan (1992); also the pair term of the Monaghan & Kos (1999)
// viscous time-step limit.
inline double monaghan_mu(double h, double uij_dot_rij, double r2) { return h * uij_dot_rij / (r2 + 0.01 * h * h); }

// Artificial viscosity Pi_ij = -alpha c_ij mu_ij / rho_ij for approaching pairs (u_ij.r_ij < 0), else 0,
// Monaghan (1992); c_ij and rho_ij are the pair means.
inline double monaghan_artificial_viscosity(double alpha, double h, double uij_dot_rij, double r2,
                                            double c_mean, double rho_mean) {
  if (uij_dot_rij >= 0.0) return 0.0;
  return -alpha * c_mean * monaghan_mu(h, uij_dot_rij, r2) / rho_mean;
}

}  // namespace sphflume
