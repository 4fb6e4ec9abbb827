// The rates pass against analytic fields, so that a wrong sign, a missing factor or a lost pair shows: on an
// interior lattice the SPH continuity term gives -rho div u of a linear velocity field, the pressure term the
// gradient of a linear pressure field, and the pair forces cancel in total (momentum conserved to round-off).
#include <cmath>

#include <gtest/gtest.h>

#include "solver/lattice_block.hpp"

#include "sphflume/kern/eos.hpp"
#include "sphflume/solver/rates.hpp"

namespace sphflume {
namespace {

using testing::kLatticeDx;
constexpr double kDx = kLatticeDx, kRho0 = testing::kLatticeRho0;
constexpr int kN = testing::kLatticeN;
using Block = testing::LatticeBlock;

RateParams params(double alpha = 0.0) {
  RateParams prm;
  prm.h = 1.75 * kDx;
  prm.alpha = alpha;
  prm.gravity = 0.0;
  prm.eos = TaitEos{kRho0, 20.0, 7.0};
  return prm;
}

void rates(Block& b, const RateParams& prm) {
  select_rates(KernelKind::wendland_c2, BoundaryModelKind::dynamic, DiffusionKind::none, false, false)(b.p, b.g, prm, {});
}

TEST(RatesAgainstAnalyticFields, ContinuityGivesMinusRhoDivUOfALinearVelocityField) {
  Block b;
  // div u = 0.5 - 0.1 = 0.4 1/s, with shear in both components
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    b.p.u[i] = 0.5 * b.p.x[i] + 0.2 * b.p.z[i];
    b.p.w[i] = 0.3 * b.p.x[i] - 0.1 * b.p.z[i];
  }
  rates(b, params());
  int n = 0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    if (!b.interior(i)) continue;
    EXPECT_NEAR(b.p.drho[i], -kRho0 * 0.4, 0.01 * kRho0 * 0.4) << i;
    ++n;
  }
  EXPECT_GT(n, 100);
}

// Within 1.5%, the sum of the two errors the symmetric pressure term makes here: the kernel's first moment on
// this lattice at h = 1.75 dx (0.994), and about 3 p / (rho0 c0^2) that the pressure itself adds with equal
// masses and the Tait density (measured -2.0% at p = 2000 Pa and -15% at 20 kPa with c0 = 20 m/s); so the field
// is centred on the block, abs(p) <= 600 Pa.
TEST(RatesAgainstAnalyticFields, PressureTermGivesTheGradientOfALinearPressureField) {
  Block b;
  const TaitEos eos{kRho0, 20.0, 7.0};
  const double G = -3000.0, Gz = 1000.0, c = 0.5 * kN * kDx;  // [Pa/m], the block's centre [m]
  for (std::size_t i = 0; i < b.p.size(); ++i)
    b.p.rho[i] = tait_density(eos, G * (b.p.x[i] - c) + Gz * (b.p.z[i] - c));
  rates(b, params());
  int n = 0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    if (!b.interior(i)) continue;
    EXPECT_NEAR(b.p.ax[i], -G / b.p.rho[i], 0.015 * std::abs(G) / kRho0) << i;
    EXPECT_NEAR(b.p.az[i], -Gz / b.p.rho[i], 0.015 * std::abs(G) / kRho0) << i;
    ++n;
  }
  EXPECT_GT(n, 100);
}

// Jittered particles, random velocities and densities, artificial viscosity on: every pair force is equal and
// opposite, so the total rate of momentum of a free block is zero to round-off.
TEST(RatesAgainstAnalyticFields, PairForcesConserveMomentumToRoundOff) {
  Block b(0.4, 7);
  b.randomise(3);
  rates(b, params(0.1));
  double fx = 0.0, fz = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    fx += b.p.mass * b.p.ax[i], fz += b.p.mass * b.p.az[i];
    scale += b.p.mass * std::hypot(b.p.ax[i], b.p.az[i]);
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(std::abs(fx), 1e-12 * scale);
  EXPECT_LT(std::abs(fz), 1e-12 * scale);
}

}  // namespace
}  // namespace sphflume
