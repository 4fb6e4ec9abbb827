#pragma once
// Artificial viscosity of Monaghan (1992), Annu. Rev. Astron. Astrophys. 30, 543, per pair. Pure inline
// functions: no state, reusable by a GPU backend.
#include "sphflume/kern/branchless.hpp"

namespace sphflume {

// mu_ij = h u_ij.r_ij / (r_ij^2 + 0.01 h^2), from inv_e = 1 / (r_ij^2 + 0.01 h^2), which the pair loop shares with
// other terms; also the pair term of the viscous time-step limit of Monaghan & Kos (1999).
inline double monaghan_1992_mu(double h, double uij_dot_rij, double inv_e) { return h * uij_dot_rij * inv_e; }

// Pi_ij = -alpha c_ij mu_ij / rho_ij, from mu_ij and 1/rho_ij, c_ij and rho_ij the pair means.
inline double monaghan_1992_pi(double alpha, double c_mean, double mu, double inv_rho_mean) {
  return -alpha * c_mean * mu * inv_rho_mean;
}

// Pi_ij for approaching pairs only (mu_ij < 0), else 0, taken without a branch: the sign is a coin toss per
// pair in moving water, and a vectorised block of pairs cannot branch.
inline double monaghan_1992_pi_approaching(double alpha, double c_mean, double mu, double inv_rho_mean) {
  return monaghan_1992_pi(alpha, c_mean, negative_part(mu), inv_rho_mean);
}

}  // namespace sphflume
