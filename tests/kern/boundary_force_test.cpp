#include "sphflume/kern/boundary_force.hpp"

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(MonaghanKos, RepulsionHandValue) {
  // psi = 0.01, h = 0.025: q = 0.2, A = 0.01 * 400 / 0.025 = 160, R = 160 * 0.8 / sqrt(0.2)
  EXPECT_NEAR(monaghan_kos_1999_R(0.01, 0.025, 20.0), 160.0 * 0.8 / std::sqrt(0.2), 1e-9);
  EXPECT_EQ(monaghan_kos_1999_R(0.05, 0.025, 20.0), 0.0);
  EXPECT_GT(monaghan_kos_1999_R(0.001, 0.025, 20.0), monaghan_kos_1999_R(0.01, 0.025, 20.0));
}

TEST(MonaghanKos, TangentialWeightsSumToOneAlongAWall) {
  const double db = 0.01;
  for (double xi = 0.0; xi < 0.03; xi += 0.0013) {
    double s = 0.0;
    for (int k = -5; k <= 5; ++k) s += monaghan_kos_1999_P(xi - k * db, db);
    EXPECT_NEAR(s, 1.0, 1e-12) << xi;
  }
}

TEST(MonaghanKos, DepthAndApproachModulation) {
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(0.1, 0.5, 0.0, 20.0), 0.02);           // above still water
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(-0.25, 0.5, 0.0, 20.0), 0.52);         // half depth
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(-0.6, 0.5, 0.0, 20.0), 1.0);           // below d0
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(-0.25, 0.5, -0.5, 20.0), 0.52 + 0.5);  // approaching at c0/40
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(-0.25, 0.5, -5.0, 20.0), 1.52);        // capped
  EXPECT_DOUBLE_EQ(monaghan_kos_1999_eps(-0.25, 0.5, 0.5, 20.0), 0.52);         // receding
}

// Lo & Shao (2002): the wall friction factor m 4 nu / (rho_f + rho0) F r^2 / (r^2 + eta^2) by hand; it opposes the
// velocity difference (F < 0) and vanishes without viscosity.
TEST(LoShaoWallFriction, ByHand) {
  const double m = 0.4, nu = 2e-4, F = -3000.0, r2 = 4e-4, eta2 = 9e-6;
  EXPECT_DOUBLE_EQ(lo_shao_2002_wall_friction(m, nu, 1010.0, 1000.0, F, r2, eta2),
                   m * 4.0 * nu / 2010.0 * F * r2 / (r2 + eta2));
  EXPECT_LT(lo_shao_2002_wall_friction(m, nu, 1010.0, 1000.0, F, r2, eta2), 0.0);
  EXPECT_EQ(lo_shao_2002_wall_friction(m, 0.0, 1010.0, 1000.0, F, r2, eta2), 0.0);
}

}  // namespace
}  // namespace sphflume
