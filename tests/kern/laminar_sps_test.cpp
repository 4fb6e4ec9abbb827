// The laminar and SPS stress formulas by hand, on the flows whose stress is known: simple shear, pure
// extension, and the pair term's symmetry.
#include "sphflume/kern/laminar_sps.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

// u = gamma z: S_xz = gamma / 2, |S| = gamma, nu_t = (C_s dx)^2 gamma, tau_xz / rho = nu_t gamma.
TEST(DalrympleRogersSps, SimpleShearGivesTheSmagorinskyShearStress) {
  const double gamma = 3.0, cs = 0.12, ci = 0.0066, dx = 0.02;
  const StrainRate s = strain_rate(0.0, gamma, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(s.xz, 0.5 * gamma);
  EXPECT_DOUBLE_EQ(s.xx, 0.0);
  EXPECT_NEAR(strain_rate_magnitude(s), gamma, 1e-12);
  const double nu_t = (cs * dx) * (cs * dx) * gamma;
  EXPECT_NEAR(smagorinsky_eddy_viscosity(cs, dx, gamma), nu_t, 1e-18);
  const SpsStress t = dalrymple_rogers_2006_sps_stress(cs, ci, dx, s);
  EXPECT_NEAR(t.xz, nu_t * gamma, 1e-15);
  EXPECT_NEAR(t.xx, -(2.0 / 3.0) * ci * dx * dx * gamma * gamma, 1e-15);
  EXPECT_DOUBLE_EQ(t.xx, t.zz);
}

// u = e x, w = -e z: |S| = 2 e, tau_xx / rho - tau_zz / rho = 4 nu_t e, no shear stress.
TEST(DalrympleRogersSps, PureExtensionGivesNormalStressesOnly) {
  const double e = 2.0, cs = 0.12, dx = 0.01;
  const StrainRate s = strain_rate(e, 0.0, 0.0, -e);
  EXPECT_NEAR(strain_rate_magnitude(s), 2.0 * e, 1e-12);
  const SpsStress t = dalrymple_rogers_2006_sps_stress(cs, 0.0, dx, s);
  EXPECT_NEAR(t.xx - t.zz, 4.0 * smagorinsky_eddy_viscosity(cs, dx, 2.0 * e) * e, 1e-15);
  EXPECT_EQ(t.xz, 0.0);
  EXPECT_NEAR(t.xx + t.zz, 0.0, 1e-18);
}

TEST(DalrympleRogersSps, NoStrainNoStress) {
  const SpsStress t = dalrymple_rogers_2006_sps_stress(0.12, 0.0066, 0.02, strain_rate(0.0, 0.0, 0.0, 0.0));
  EXPECT_EQ(t.xx, 0.0);
  EXPECT_EQ(t.xz, 0.0);
  EXPECT_EQ(t.zz, 0.0);
}

// The pair term seen from j (r_ji = -r_ij, the stresses swapped) is the opposite of i's: momentum is kept.
TEST(DalrympleRogersSps, ThePairTermIsEqualAndOpposite) {
  const SpsStress ti{1e-6, -2e-7, 5e-7}, tj{-3e-7, 7e-7, 1e-7};  // tau / rho^2
  const double m = 0.4, F = -2500.0, dx = 0.013, dz = -0.007;
  double axi, azi, axj, azj;
  sps_stress_pair(m, F, ti, tj, dx, dz, axi, azi);
  sps_stress_pair(m, F, tj, ti, -dx, -dz, axj, azj);
  EXPECT_DOUBLE_EQ(axi, -axj);
  EXPECT_DOUBLE_EQ(azi, -azj);
  // by hand: m F (sum_xx dx + sum_xz dz), m F (sum_xz dx + sum_zz dz)
  EXPECT_NEAR(axi, m * F * ((ti.xx + tj.xx) * dx + (ti.xz + tj.xz) * dz), 1e-18);
  EXPECT_NEAR(azi, m * F * ((ti.xz + tj.xz) * dx + (ti.zz + tj.zz) * dz), 1e-18);
}

// m 4 nu / (rho_i + rho_j) F r^2 / (r^2 + eta^2) by hand; it opposes the velocity difference (F < 0), and the
// repulsive wall's friction is the same term with the wall at rho0.
TEST(LoShaoLaminar, ByHandAndAsTheWallFriction) {
  const double m = 0.4, nu = 1e-6, F = -3000.0, r2 = 4e-4, eta2 = 9e-6;
  EXPECT_DOUBLE_EQ(lo_shao_2002_laminar_pair(m, nu, 1010.0, 990.0, F, r2, eta2),
                   m * 4.0 * nu / 2000.0 * F * r2 / (r2 + eta2));
  EXPECT_LT(lo_shao_2002_laminar_pair(m, nu, 1010.0, 990.0, F, r2, eta2), 0.0);
}

TEST(ViscousTimeStep, MorrisLimit) {
  EXPECT_DOUBLE_EQ(dt_viscous_diffusion(0.02, 1e-3), 0.125 * 4e-4 / 1e-3);
  EXPECT_TRUE(std::isinf(dt_viscous_diffusion(0.02, 0.0)));
}

}  // namespace
}  // namespace sphflume
