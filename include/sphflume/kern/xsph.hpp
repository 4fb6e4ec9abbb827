#pragma once
// XSPH velocity correction, Monaghan (1989): u^_i = u_i + eps sum_j (m_j / rho_ij) (u_j - u_i) W_ij.

namespace sphflume {

// One pair's contribution to sum_j (m_j / rho_ij) (u_j - u_i) W_ij, per velocity component, from m_j / rho_ij.
inline double xsph_pair(double m_over_rho_mean, double du_ji, double W) { return m_over_rho_mean * du_ji * W; }

}  // namespace sphflume
