#include "sphflume/kern/artificial_viscosity.hpp"

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(MonaghanArtificialViscosity, HandComputedApproachingPair) {
  // h = 0.02, u_ij.r_ij = -0.001, r^2 = 4e-4: mu = 0.02 * -0.001 / (4e-4 + 4e-6) = -0.0495049...
  const double mu = monaghan_1992_mu(0.02, -0.001, 1.0 / (4e-4 + 0.01 * 0.02 * 0.02));
  EXPECT_NEAR(mu, -0.02 * 0.001 / 4.04e-4, 1e-15);
  // Pi = -alpha c mu / rho = -0.1 * 20 * mu / 1000
  const double pi = monaghan_1992_pi_approaching(0.1, 20.0, mu, 1.0 / 1000.0);
  EXPECT_NEAR(pi, 0.1 * 20.0 * 0.02 * 0.001 / 4.04e-4 / 1000.0, 1e-15);
  EXPECT_GT(pi, 0.0);
  EXPECT_EQ(pi, monaghan_1992_pi(0.1, 20.0, mu, 1.0 / 1000.0));
}

TEST(MonaghanArtificialViscosity, ZeroForSeparatingPairs) {
  const double inv_e = 1.0 / 4.04e-4;
  EXPECT_EQ(monaghan_1992_pi_approaching(0.1, 20.0, monaghan_1992_mu(0.02, 0.001, inv_e), 1e-3), 0.0);
  EXPECT_EQ(monaghan_1992_pi_approaching(0.1, 20.0, monaghan_1992_mu(0.02, 0.0, inv_e), 1e-3), 0.0);
  EXPECT_LT(monaghan_1992_pi(0.1, 20.0, monaghan_1992_mu(0.02, 0.001, inv_e), 1e-3), 0.0);
}

TEST(MonaghanArtificialViscosity, FiniteForCoincidentParticles) {
  EXPECT_NEAR(monaghan_1992_mu(0.02, -1e-6, 1.0 / (0.01 * 0.02 * 0.02)), 0.02 * -1e-6 / 4e-6, 1e-15);
}

}  // namespace
}  // namespace sphflume
