#include "sphflume/kern/kernels.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicSpline, WendlandC2>;
TYPED_TEST_SUITE(KernelTest, Kernels);

// Kernel sums on an interior square lattice of spacing dx, particle at the origin.
template <class K>
void lattice_sums(double h_over_dx, double& sumW, double& gx, double& gz) {
  const double dx = 0.01, h = h_over_dx * dx, V = dx * dx;
  sumW = gx = gz = 0.0;
  for (int i = -8; i <= 8; ++i)
    for (int j = -8; j <= 8; ++j) {
      const double rx = -i * dx, rz = -j * dx + 0.0;  // r_ij = r_i - r_j with r_i at the origin
      const double r = std::hypot(rx, rz);
      sumW += V * K::W(r, h);
      const double F = K::dWdr_over_r(r, h);
      if (r > 0) { gx += V * F * rx; gz += V * F * rz; }
    }
}

TYPED_TEST(KernelTest, IntegratesToOne) {
  // 2 pi int_0^2h W(r) r dr by composite Simpson: the normalisation 15/(7 pi h^2) or 7/(4 pi h^2).
  const double h = 0.037;
  const int n = 20000;
  const double b = 2.0 * h, step = b / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * step;
    const double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += wgt * TypeParam::W(r, h) * r;
  }
  s *= step / 3.0 * 2.0 * std::numbers::pi;
  EXPECT_NEAR(s, 1.0, 1e-6);
}

TYPED_TEST(KernelTest, VanishesOutsideSupportAndIsPositiveInside) {
  const double h = 0.02;
  EXPECT_EQ(TypeParam::W(2.0 * h, h), 0.0);
  EXPECT_EQ(TypeParam::W(3.0 * h, h), 0.0);
  EXPECT_EQ(TypeParam::dWdr_over_r(2.0 * h, h), 0.0);
  for (double q = 0.0; q < 2.0; q += 0.05) EXPECT_GT(TypeParam::W(q * h, h), 0.0) << q;
}

TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifference) {
  const double h = 0.03;
  for (double q = 0.05; q < 1.99; q += 0.07) {
    const double r = q * h, e = 1e-7 * h;
    const double fd = (TypeParam::W(r + e, h) - TypeParam::W(r - e, h)) / (2 * e);
    EXPECT_NEAR(TypeParam::dWdr_over_r(r, h) * r, fd, 1e-5 * std::abs(TypeParam::W(0, h) / h)) << "q = " << q;
  }
}

TYPED_TEST(KernelTest, LatticeGradientSumVanishes) {
  double sW, gx, gz;
  lattice_sums<TypeParam>(1.3, sW, gx, gz);
  EXPECT_NEAR(gx, 0.0, 1e-9);
  EXPECT_NEAR(gz, 0.0, 1e-9);
}

TYPED_TEST(KernelTest, LatticeSumIsOneAtHOverDx2) {
  double sW, gx, gz;
  lattice_sums<TypeParam>(2.0, sW, gx, gz);
  EXPECT_NEAR(sW, 1.0, 0.01);
}

// grad_i W_ij = F r_ij (F = dW/dr / r) against central differences of W(|r_i - r_j|) in r_i, and
// grad_j W_ji from the same differences in r_j: equal and opposite, for pairs inside and outside q = 1.
TYPED_TEST(KernelTest, GradientIsAntisymmetric) {
  using K = TypeParam;
  const double h = 0.025, e = 1e-7;
  const double xi = 0.011, zi = -0.004;
  const auto W_at = [h](double ax, double az, double bx, double bz) { return K::W(std::hypot(ax - bx, az - bz), h); };
  for (const auto& [xj, zj] : {std::pair{-0.013, 0.017}, std::pair{0.02, 0.001}, std::pair{0.0, -0.03}}) {
    const double rij_x = xi - xj, rij_z = zi - zj, F = K::dWdr_over_r(std::hypot(rij_x, rij_z), h);
    const double gi_x = (W_at(xi + e, zi, xj, zj) - W_at(xi - e, zi, xj, zj)) / (2 * e);
    const double gi_z = (W_at(xi, zi + e, xj, zj) - W_at(xi, zi - e, xj, zj)) / (2 * e);
    const double gj_x = (W_at(xj + e, zj, xi, zi) - W_at(xj - e, zj, xi, zi)) / (2 * e);
    const double gj_z = (W_at(xj, zj + e, xi, zi) - W_at(xj, zj - e, xi, zi)) / (2 * e);
    const double scale = std::abs(F) * h;
    EXPECT_NEAR(F * rij_x, gi_x, 1e-6 * scale) << "q = " << std::hypot(rij_x, rij_z) / h;
    EXPECT_NEAR(F * rij_z, gi_z, 1e-6 * scale);
    EXPECT_NEAR(gj_x, -gi_x, 1e-6 * scale);
    EXPECT_NEAR(gj_z, -gi_z, 1e-6 * scale);
    EXPECT_LT(F, 0.0);  // W decreases outwards, so grad_i W_ij points from i to j
  }
}

// The pair loop's branch-free form against the plain W and dW/dr / r, on both sides of q = 1 and at the edge.
TYPED_TEST(KernelTest, PairLoopFormMatchesWAndDerivative) {
  using K = TypeParam;
  const double h = 0.03, a = K::norm(h), b = K::norm(h) / (h * h);
  for (double q : {0.01, 0.3, 0.999, 1.0, 1.001, 1.5, 1.999, 2.0, 2.3}) {
    double W, F;
    K::W_and_F(q, 1.0 / q, a, b, W, F);
    EXPECT_NEAR(W, K::W(q * h, h), 1e-12 * a) << "q = " << q;
    EXPECT_NEAR(F, K::dWdr_over_r(q * h, h), 1e-10 * b) << "q = " << q;
    double Wl, Fl;  // the form the vectorised block of pairs takes: the same numbers
    K::template W_and_F<true>(q, 1.0 / q, a, b, Wl, Fl);
    EXPECT_EQ(Wl, W) << "q = " << q;
    EXPECT_EQ(Fl, F) << "q = " << q;
  }
}

TEST(CubicSpline, LatticeSumWithinOnePercentAtPaperAndDefaultResolutions) {
  for (double hdx : {1.0, 1.3, 1.3864, 1.5}) {
    double sW, gx, gz;
    lattice_sums<CubicSpline>(hdx, sW, gx, gz);
    EXPECT_NEAR(sW, 1.0, 0.01) << "h/dx = " << hdx;
  }
}

TEST(WendlandC2, LatticeSumWithinOnePercentFromHOverDx1_4) {
  for (double hdx : {1.4, 1.5, 2.0}) {
    double sW, gx, gz;
    lattice_sums<WendlandC2>(hdx, sW, gx, gz);
    EXPECT_NEAR(sW, 1.0, 0.01) << "h/dx = " << hdx;
  }
  // Below that the Wendland kernel overestimates the sum: measured 1.0105 at h/dx = 1.3.
  double sW, gx, gz;
  lattice_sums<WendlandC2>(1.3, sW, gx, gz);
  EXPECT_GT(sW, 1.01);
}

// The gradient's first moment on the lattice, -sum_j V_j (x_j - x_i) dW/dx_i, 1 in the continuum: what a
// linear pressure field's SPH gradient comes out as (docs/validation/still_water.md: the still tank's
// constant start-up force). Computed here from the kernels' formulas.
double lattice_gradient_moment(double (*F)(double, double), double h_over_dx) {
  const double dx = 0.01, h = h_over_dx * dx, V = dx * dx;
  double m = 0.0;
  for (int i = -8; i <= 8; ++i)
    for (int j = -8; j <= 8; ++j) {
      const double rx = -i * dx, rz = -j * dx, r = std::hypot(rx, rz);
      if (r > 0) m += V * rx * F(r, h) * rx;  // (x_i - x_j) dW/dx_i, x_i = 0
    }
  return -m;
}

TEST(CubicSpline, LatticeGradientMomentIsOnePercentHighAtHOverDx1_3) {
  EXPECT_NEAR(lattice_gradient_moment(&CubicSpline::dWdr_over_r, 1.3), 1.0105, 5e-4);
  EXPECT_NEAR(lattice_gradient_moment(&CubicSpline::dWdr_over_r, 2.0), 1.0, 0.003);
}

TEST(WendlandC2, LatticeGradientMomentApproachesOneWithH) {
  EXPECT_NEAR(lattice_gradient_moment(&WendlandC2::dWdr_over_r, 1.75), 0.9944, 5e-4);
  EXPECT_NEAR(lattice_gradient_moment(&WendlandC2::dWdr_over_r, 2.0), 0.9992, 5e-4);
}

TEST(CubicSpline, HandValues) {
  const double h = 0.1, a = 15.0 / (7.0 * std::numbers::pi * h * h);
  EXPECT_NEAR(CubicSpline::W(0.0, h), a * 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(CubicSpline::W(0.5 * h, h), a * (2.0 / 3.0 - 0.25 + 0.0625), 1e-9);
  EXPECT_NEAR(CubicSpline::W(1.5 * h, h), a * 0.125 / 6.0, 1e-9);
}

TEST(WendlandC2, HandValues) {
  const double h = 0.1, a = 7.0 / (4.0 * std::numbers::pi * h * h);
  EXPECT_NEAR(WendlandC2::W(0.0, h), a, 1e-9);
  EXPECT_NEAR(WendlandC2::W(h, h), a * 0.0625 * 3.0, 1e-9);
}

}  // namespace
}  // namespace sphflume
