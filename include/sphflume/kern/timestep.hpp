#pragma once
// Variable time step of Monaghan & Kos (1999):
// dt = CFL min( min_i sqrt(h/|f_i|), min_i h/(c_i + max_j |h u_ij.r_ij/(r_ij^2+0.01h^2)|) ).
#include <algorithm>
#include <cmath>
#include <limits>

namespace sphflume {

// Force condition for one particle; |f| = 0 gives no limit.
inline double dt_force(double h, double accel_magnitude) {
  return accel_magnitude > 0.0 ? std::sqrt(h / accel_magnitude) : std::numeric_limits<double>::infinity();
}

// Courant-viscous condition for one particle, with max_mu = max_j |mu_ij|.
inline double dt_courant_viscous(double h, double c_i, double max_mu) { return h / (c_i + max_mu); }

inline double monaghan_kos_1999_dt(double cfl, double dt_f_min, double dt_cv_min) {
  return cfl * std::min(dt_f_min, dt_cv_min);
}

}  // namespace sphflume
