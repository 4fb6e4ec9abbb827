#pragma once
// XSPH velocity correction, Monaghan (1989), J. Comput. Phys. 82, 1:
// u^_i = u_i + eps sum_j (m_j / rho_ij) (u_j - u_i) W_ij.

namespace sphflume {

// One pair's term of sum_j (m_j / rho_ij) (u_j - u_i) W_ij for one velocity component, from m_j W_ij / rho_ij.
inline double monaghan_1989_xsph_pair(double m_W_over_rho_mean, double du_ji) { return m_W_over_rho_mean * du_ji; }

// The advection velocity from the particle's velocity and its XSPH sum.
inline double monaghan_1989_xsph_velocity(double u, double epsilon, double xsph_sum) { return u + epsilon * xsph_sum; }

}  // namespace sphflume
