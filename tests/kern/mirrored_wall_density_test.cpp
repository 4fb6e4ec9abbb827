#include "sphflume/kern/mirrored_wall_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "sphflume/kern/kernels.hpp"

namespace sphflume {
namespace {

constexpr double kDx = 0.02, kH = 1.75 * kDx, kMass = 1000.0 * kDx * kDx;

// A linear density field, rho = 1000 + 30 x - 50 z (kg/m^3, x and z in m).
double linear_rho(double x, double z) { return 1000.0 + 30.0 * x - 50.0 * z; }

// The sums at a node (xg, zg) over a lattice of fluid particles filling z >= z_lo (spacing dx, each moved by
// up to +-jitter/2 of it), carrying the linear field.
GhostNodeSums sums_over_fluid(double xg, double zg, double z_lo, double z_hi, double jitter) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-0.5 * jitter, 0.5 * jitter);
  GhostNodeSums s;
  for (int i = -10; i <= 10; ++i)
    for (int k = 0; k < 20; ++k) {
      const double x = xg + i * kDx + off(rng) * kDx, z = z_lo + (k + 0.5) * kDx + off(rng) * kDx;
      if (z > z_hi) continue;
      const double rx = xg - x, rz = zg - z, r = std::hypot(rx, rz);
      if (r >= WendlandC2::support * kH) continue;
      const double rho = linear_rho(x, z);
      s.add(kMass, rho, WendlandC2::W(r, kH), WendlandC2::dWdr_over_r(r, kH), rx, rz);
    }
  return s;
}

// The interpolation is first-order consistent: on a disordered set of particles it returns a linear field's
// value at the node exactly, deep in the water and at the half-filled support of a node next to a wall,
// where the Shepard mean is off by the field's change across the support.
TEST(MirroredWallDensity, TheGhostNodeTakesALinearFieldExactlyOnDisorderedParticles) {
  for (double zg : {0.5 * kDx, 1.5 * kDx, 3.5 * kDx, 6.0 * kDx}) {
    const GhostNodeSums s = sums_over_fluid(0.013, zg, 0.0, 1.0, 0.3);
    const double exact = linear_rho(0.013, zg);
    EXPECT_NEAR(english_2022_ghost_density(s, 1000.0), exact, 1e-9 * exact) << zg;
  }
  const GhostNodeSums wall = sums_over_fluid(0.0, 0.5 * kDx, 0.0, 1.0, 0.3);
  EXPECT_GT(std::abs(wall.b[0] / wall.a[0][0] - linear_rho(0.0, 0.5 * kDx)), 0.01);  // Shepard's bias
}

// The determinant: about 1 for a full support, far above the limit still with the support half filled (a
// node at a straight free surface), and zero for one neighbour, which takes the Shepard mean: its density.
TEST(MirroredWallDensity, AThinSupportFallsBackToTheShepardMean) {
  const GhostNodeSums full = sums_over_fluid(0.0, 8.0 * kDx, 0.0, 1.0, 0.0);
  EXPECT_NEAR(ghost_node_determinant(full), 1.0, 0.05);
  const GhostNodeSums half = sums_over_fluid(0.0, 8.0 * kDx, 0.0, 8.0 * kDx, 0.0);
  EXPECT_GT(std::abs(ghost_node_determinant(half)), 20.0 * kGhostDeterminantLimit);
  EXPECT_NEAR(english_2022_ghost_density(half, 1000.0), linear_rho(0.0, 8.0 * kDx), 1e-9 * 1000.0);

  GhostNodeSums one;
  one.add(kMass, 1003.0, WendlandC2::W(0.5 * kDx, kH), WendlandC2::dWdr_over_r(0.5 * kDx, kH), 0.0, 0.5 * kDx);
  EXPECT_EQ(ghost_node_determinant(one), 0.0);
  EXPECT_NEAR(english_2022_ghost_density(one, 1000.0), 1003.0, 1e-9);
  EXPECT_EQ(english_2022_ghost_density(GhostNodeSums{}, 1000.0), 1000.0);  // no fluid: rest
}

// A node whose neighbours all lie to one side, in two rows 0.8 and 1.4 spacings above it, each row's densities
// 8 kg/m^3 apart: the fit passes the determinant's limit and extrapolates the rows' difference down to the
// node, beyond every neighbour's density; the interpolation stops at the neighbours' largest.
TEST(MirroredWallDensity, AOneSidedFitIsKeptWithinItsNeighboursDensities) {
  GhostNodeSums s;
  for (int i = -3; i <= 3; ++i)
    for (const auto& [z, rho] : {std::pair{0.8 * kDx, 1008.0}, std::pair{1.4 * kDx, 1000.0}}) {
      const double rx = -i * kDx, rz = -z, r = std::hypot(rx, rz);
      if (r >= WendlandC2::support * kH) continue;
      s.add(kMass, rho, WendlandC2::W(r, kH), WendlandC2::dWdr_over_r(r, kH), rx, rz);
    }
  ASSERT_GT(std::abs(ghost_node_determinant(s)), kGhostDeterminantLimit);
  EXPECT_DOUBLE_EQ(s.rho_max, 1008.0);
  EXPECT_DOUBLE_EQ(english_2022_ghost_density(s, 1000.0), 1008.0);
}

}  // namespace
}  // namespace sphflume
