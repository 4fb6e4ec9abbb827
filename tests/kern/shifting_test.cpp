#include "sphflume/kern/shifting.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(Shifting, DiffusivityIsAhSpeedDt) { EXPECT_DOUBLE_EQ(skillen_2013_shifting_diffusivity(2.0, 0.03, 0.5, 1e-4), 3e-6); }

TEST(Shifting, TensileWeightIsOnePlusFifthOfFourthPower) {
  EXPECT_DOUBLE_EQ(lind_2012_tensile_weight(0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(lind_2012_tensile_weight(1.0, 1.0), 1.2);
  EXPECT_DOUBLE_EQ(lind_2012_tensile_weight(2.0, 1.0), 1.0 + 0.2 * 16.0);
}

TEST(Shifting, RemovingTheNormalPartLeavesTheTangent) {
  double sx = 3.0, sz = 4.0;
  remove_normal_part(sx, sz, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(sx, 3.0);
  EXPECT_DOUBLE_EQ(sz, 0.0);
  sx = 1.0; sz = 1.0;
  remove_normal_part(sx, sz, std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_NEAR(sx, 0.0, 1e-15);
  EXPECT_NEAR(sz, 0.0, 1e-15);
}

TEST(Shifting, RenormalisedTaylorStepInvertsTheKernelGradientMatrix) {
  double du, dw;
  bonet_lok_1999_taylor_step(0.1, 0.2, 1.0, 2.0, 3.0, 4.0, 1.0, 0.0, 1.0, du, dw);  // L = I
  EXPECT_DOUBLE_EQ(du, 0.1 * 1.0 + 0.2 * 2.0);
  EXPECT_DOUBLE_EQ(dw, 0.1 * 3.0 + 0.2 * 4.0);
  // a truncated support, L = [0.8 0.1; 0.1 0.6]: the raw gradient G = grad u . L is undone
  const double lxx = 0.8, lxz = 0.1, lzz = 0.6, ux = 1.5, uz = -0.5;
  bonet_lok_1999_taylor_step(0.1, 0.2, ux * lxx + uz * lxz, ux * lxz + uz * lzz, 0.0, 0.0, lxx, lxz, lzz, du, dw);
  EXPECT_NEAR(du, 0.1 * ux + 0.2 * uz, 1e-15);
  EXPECT_DOUBLE_EQ(dw, 0.0);
  bonet_lok_1999_taylor_step(0.1, 0.2, 1.0, 2.0, 3.0, 4.0, 0.3, 0.0, 0.5, du, dw);  // det 0.15: too few neighbours
  EXPECT_EQ(du, 0.0);
  EXPECT_EQ(dw, 0.0);
}

// One pair's shifting term, by hand: W = 0.5 W(dx), F = -2, r_ij = (0.03, -0.04), u_ij = (0.1, 0.2).
TEST(Shifting, PairTermByHand) {
  const double F = -2.0, dx = 0.03, dz = -0.04, r2 = dx * dx + dz * dz;
  const ShiftSum s = shift_pair_term(0.5, 1.0, F, dx, dz, r2, 0.1, 0.2);
  const double t = (1.0 + 0.2 * 0.0625) * F;
  EXPECT_DOUBLE_EQ(s.gx, t * dx);
  EXPECT_DOUBLE_EQ(s.gz, t * dz);
  EXPECT_DOUBLE_EQ(s.div, -F * r2);  // div r = -sum V r_ij . grad W: positive for F < 0
  EXPECT_DOUBLE_EQ(s.udx, -0.1 * F * dx);
  EXPECT_DOUBLE_EQ(s.wdz, -0.2 * F * dz);
  EXPECT_DOUBLE_EQ(s.lxx, -F * dx * dx);
  EXPECT_DOUBLE_EQ(s.lxz, -F * dx * dz);
}

// Seen from j the concentration gradient flips (r_ji = -r_ij); div r, grad u and L do not (two factors flip).
TEST(Shifting, SeenFromJFlipsOnlyTheConcentrationGradient) {
  const ShiftSum s{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const ShiftSum j = s.seen_from_j();
  EXPECT_EQ(j.gx, -1.0);
  EXPECT_EQ(j.gz, -2.0);
  EXPECT_EQ(j.div, 3.0);
  EXPECT_EQ(j.udx, 4.0);
  EXPECT_EQ(j.lxz, 9.0);
  ShiftSum acc;
  acc.add_scaled(s, 2.0);
  acc.add_scaled(s.scaled(0.5), 2.0);
  EXPECT_EQ(acc.gx, 3.0);
  EXPECT_EQ(acc.wdz, 21.0);
  EXPECT_EQ(acc.lxx, 24.0);
}

// In a uniform lattice the sums over a full support are those of the continuum: grad C = 0, div r = 2 (2D),
// L = I, a linear velocity field's gradient exact after renormalisation.
TEST(Shifting, LatticeSumsMatchTheContinuum) {
  const double dx = 0.02, h = 1.5 * dx, m_over_rho = dx * dx;
  const double a = 7.0 / (4.0 * 3.14159265358979323846 * h * h);
  auto W = [&](double r) { const double q = r / h; const double t = 1.0 - 0.5 * q; return q < 2.0 ? a * t * t * t * t * (2.0 * q + 1.0) : 0.0; };
  auto F = [&](double r) { const double q = r / h; const double t = 1.0 - 0.5 * q; return q < 2.0 ? -5.0 * a * t * t * t / (h * h) : 0.0; };
  ShiftSum sum;
  const double gu[2][2] = {{0.3, -0.7}, {1.1, 0.2}};  // du/dx, du/dz; dw/dx, dw/dz
  for (int i = -4; i <= 4; ++i)
    for (int k = -4; k <= 4; ++k) {
      if (i == 0 && k == 0) continue;
      const double rx = -i * dx, rz = -k * dx, r = std::hypot(rx, rz);  // r_ij = r_i - r_j, j at (i dx, k dx)
      const double du = -(gu[0][0] * i * dx + gu[0][1] * k * dx), dw = -(gu[1][0] * i * dx + gu[1][1] * k * dx);
      sum.add_scaled(shift_pair_term(W(r), W(dx), F(r), rx, rz, r * r, du, dw), m_over_rho);
    }
  EXPECT_NEAR(sum.gx, 0.0, 1e-9);
  EXPECT_NEAR(sum.gz, 0.0, 1e-9);
  EXPECT_NEAR(sum.div, 2.0, 0.01);
  EXPECT_NEAR(sum.lxx, 1.0, 0.01);
  EXPECT_NEAR(sum.lxz, 0.0, 1e-9);
  double du, dw;
  bonet_lok_1999_taylor_step(0.001, 0.002, sum.udx, sum.udz, sum.wdx, sum.wdz, sum.lxx, sum.lxz, sum.div - sum.lxx, du, dw);
  EXPECT_NEAR(du, 0.3 * 0.001 - 0.7 * 0.002, 1e-12);
  EXPECT_NEAR(dw, 1.1 * 0.001 + 0.2 * 0.002, 1e-12);
}

}  // namespace
}  // namespace sphflume
