#pragma once
// Physical viscosity and the sub-particle-scale (SPS) turbulence closure, per pair and per particle: the
// laminar viscous term of Lo & Shao (2002) and the Smagorinsky eddy viscosity with the SPS stress of
// Dalrymple & Rogers (2006), Coastal Eng. 53, 141, the breaking-wave closure of the SPHysics family. Pure
// inline functions; the sweeps that call them are solver/viscous_stress.hpp.
#include <cmath>

namespace sphflume {

// The laminar viscous term of a pair: i's acceleration gains this times u_ij = u_i - u_j,
// m 4 nu / (rho_i + rho_j) F r^2 / (r^2 + eta^2), F = dW/dr / r < 0 (Lo & Shao 2002, Appl. Ocean Res. 24, 275;
// Morris et al. 1997's form of nu laplacian(u), exact for a quadratic velocity field on a full support).
inline double lo_shao_2002_laminar_pair(double m, double nu, double rho_i, double rho_j, double F, double r2,
                                        double eta2) {
  return m * 4.0 * nu / (rho_i + rho_j) * F * r2 / (r2 + eta2);
}

// The strain rate S = (grad u + grad u^T) / 2 in 2-D, from the velocity gradient (du/dx, du/dz, dw/dx, dw/dz).
struct StrainRate {
  double xx = 0.0, xz = 0.0, zz = 0.0;
};
inline StrainRate strain_rate(double udx, double udz, double wdx, double wdz) {
  return {udx, 0.5 * (udz + wdx), wdz};
}

// |S| = sqrt(2 S_ab S_ab), the strain-rate magnitude of the Smagorinsky model.
inline double strain_rate_magnitude(const StrainRate& s) {
  return std::sqrt(2.0 * (s.xx * s.xx + s.zz * s.zz + 2.0 * s.xz * s.xz));
}

// The Smagorinsky (1963) eddy viscosity nu_t = (C_s Delta)^2 |S|, Delta the particle spacing (Dalrymple &
// Rogers 2006, eq. 10; C_s = 0.12 there).
inline double smagorinsky_eddy_viscosity(double cs, double delta, double S) {
  const double l = cs * delta;
  return l * l * S;
}

// The SPS stress over the density, tau_ab / rho = 2 nu_t S_ab - (2/3) C_I Delta^2 |S|^2 delta_ab (Dalrymple &
// Rogers 2006, eq. 9 with the isotropic part of Yoshizawa's model, C_I = 0.0066; the SPS turbulent kinetic
// energy term is left in that isotropic part, as their paper does).
struct SpsStress {
  double xx = 0.0, xz = 0.0, zz = 0.0;
};
inline SpsStress dalrymple_rogers_2006_sps_stress(double cs, double ci, double delta, const StrainRate& s) {
  const double S = strain_rate_magnitude(s);
  const double two_nu_t = 2.0 * smagorinsky_eddy_viscosity(cs, delta, S);
  const double iso = (2.0 / 3.0) * ci * delta * delta * S * S;
  return {two_nu_t * s.xx - iso, two_nu_t * s.xz, two_nu_t * s.zz - iso};
}

// The SPS stress term of a pair in i's acceleration, sum_j m (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W
// (Dalrymple & Rogers 2006, eq. 11), from each particle's tau / rho^2 (its SpsStress over its density) and
// grad_i W = F r_ij: (ax, az) = m F [(tau_i / rho_i^2 + tau_j / rho_j^2) . r_ij]; j takes the opposite.
inline void sps_stress_pair(double m, double F, const SpsStress& ti_over_rho2, const SpsStress& tj_over_rho2,
                            double dx, double dz, double& ax, double& az) {
  const double sxx = ti_over_rho2.xx + tj_over_rho2.xx, sxz = ti_over_rho2.xz + tj_over_rho2.xz,
               szz = ti_over_rho2.zz + tj_over_rho2.zz;
  ax = m * F * (sxx * dx + sxz * dz);
  az = m * F * (sxz * dx + szz * dz);
}

// The explicit time-step limit of a viscous term, dt <= 0.125 h^2 / nu (Morris et al. 1997).
inline double dt_viscous_diffusion(double h, double nu) { return nu > 0.0 ? 0.125 * h * h / nu : INFINITY; }

}  // namespace sphflume
