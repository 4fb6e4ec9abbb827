#include "sphflume/solver/shifting.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/solver/rates.hpp"

namespace sphflume {
namespace {

TEST(Shifting, NoShiftingPassForRepulsiveWalls) {
  EXPECT_EQ(select_rates(KernelKind::wendland_c2, BoundaryModelKind::repulsive, DiffusionKind::none, true), nullptr);
  EXPECT_NE(select_rates(KernelKind::cubic_spline, BoundaryModelKind::dynamic, DiffusionKind::fourtakas_2019, true), nullptr);
  EXPECT_NE(select_rates(KernelKind::wendland_c2, BoundaryModelKind::extrapolated, DiffusionKind::none, true), nullptr);
}

// A block of fluid on a wall of boundary particles: a square lattice, its top row the free surface.
struct Block {
  Particles p;
  NeighbourGrid g;
  double dx = 0.02;
  int nx = 40, nz = 15;
  Block(double jitter, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5 * jitter * dx, 0.5 * jitter * dx);
    for (int i = 0; i < nx; ++i)
      for (int k = -3; k < nz; ++k) {
        const double x = (i + 0.5) * dx, z = (k + 0.5) * dx;
        if (k < 0) { p.add(x, z, 1000.0, Kind::boundary); continue; }
        const bool edge = i < 3 || i >= nx - 3;  // the side columns stay put: no side walls here
        p.add(x + (edge ? 0.0 : u(rng)), z + (edge || k == nz - 1 ? 0.0 : u(rng)), 1000.0, Kind::fluid);
      }
    p.mass = 1000.0 * dx * dx;
    p.finalise();
    g = NeighbourGrid(-0.1, nx * dx + 0.1, -0.1, nz * dx + 0.1, 2.0 * 1.5 * dx);
    g.sort(p);
  }
  ShiftParams params() const { return ShiftParams{1.5 * dx, dx, 2.0, 1.5, KernelKind::wendland_c2}; }
  // One shift as the integrator does it: the sums from the rates pass, then the shift.
  void shift(ParticleShifter& s, double dt) {
    RateParams prm;
    prm.h = 1.5 * dx;
    prm.eos = TaitEos{1000.0, 20.0, 7.0};
    prm.shift = s.sums(p.size());
    select_rates(KernelKind::wendland_c2, BoundaryModelKind::dynamic, DiffusionKind::none, true)(p, g, prm);
    s.apply(p, g, dt);
  }
  // Spread of the kernel sum sum_j V_j W_ij over the interior fluid particles: 0 on a perfect lattice.
  double kernel_sum_spread() const {
    const double h = 1.5 * dx;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fluid || p.x[i] < 6 * dx || p.x[i] > (nx - 6) * dx || p.z[i] > (nz - 4) * dx) continue;
      double s = WendlandC2::W(0.0, h) * dx * dx;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (j != i) s += WendlandC2::W(std::hypot(p.x[i] - p.x[j], p.z[i] - p.z[j]), h) * dx * dx;
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return hi - lo;
  }
};

TEST(Shifting, RegularisesAJitteredBlock) {
  Block b(0.4, 3);
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.u[i] = 1.0;  // D grows with the speed
  const double before = b.kernel_sum_spread();
  ParticleShifter s(b.params());
  for (int it = 0; it < 40; ++it) {
    b.shift(s, 2e-4);
    b.g.sort(b.p);
  }
  const double after = b.kernel_sum_spread();
  EXPECT_GT(before, 0.05);
  EXPECT_LT(after, 0.5 * before) << "before " << before << " after " << after;
}

TEST(Shifting, LeavesALatticeAndResting) {
  Block b(0.0, 1);
  const Particles before = b.p;
  ParticleShifter s(b.params());
  b.shift(s, 1e-3);  // no velocity: no shift anywhere
  for (std::size_t i = 0; i < b.p.size(); ++i) EXPECT_EQ(b.p.z[i], before.z[i]);
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.u[i] = 1.0;
  b.shift(s, 1e-3);
  double interior = 0.0;
  for (std::size_t i = 0; i < b.p.size(); ++i)
    if (b.p.kind[i] == Kind::fluid && b.p.x[i] > 6 * b.dx && b.p.x[i] < (b.nx - 6) * b.dx && b.p.z[i] > 3 * b.dx &&
        b.p.z[i] < (b.nz - 4) * b.dx)
      interior = std::max(interior, std::hypot(b.p.x[i] - before.x[i], b.p.z[i] - before.z[i]));
  EXPECT_LT(interior, 1e-6 * b.dx);  // grad C vanishes inside a uniform lattice (float sums: ~1e-8 dx)
}

TEST(Shifting, SurfaceParticlesMoveOnlyAlongTheSurface) {
  Block b(0.4, 5);
  for (std::size_t i = 0; i < b.p.size(); ++i) b.p.u[i] = 1.0;
  std::vector<double> z0 = b.p.z;
  std::vector<std::int32_t> id0 = b.p.id;
  ParticleShifter s(b.params());
  b.shift(s, 1e-3);
  const auto& div = s.position_divergence();
  int surface = 0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    if (b.p.kind[i] != Kind::fluid || b.p.x[i] < 6 * b.dx || b.p.x[i] > (b.nx - 6) * b.dx) continue;
    if (std::abs(z0[i] - (b.nz - 0.5) * b.dx) < 1e-12) {  // the flat top row
      ++surface;
      EXPECT_LT(div[i], 1.5) << "top particle not detected as surface";
      EXPECT_NEAR(b.p.z[i], z0[i], 1e-3 * b.dx);
    } else if (z0[i] < (b.nz - 5) * b.dx) {
      EXPECT_GT(div[i], 1.5) << "interior particle taken for surface at z = " << z0[i];
    }
  }
  EXPECT_GT(surface, 20);
}

// In a uniform shear u = u0 + s z the shifted particle takes the flow's velocity where it lands
// (Lind et al. 2012): u - (u0 + s z) stays at the float sums' level, while without the correction it is the
// shift times the shear.
TEST(Shifting, CarriesTheVelocityOfTheFlowToTheShiftedPosition) {
  const double u0 = 1.0, shear = 5.0;
  double worst[2] = {0.0, 0.0}, moved = 0.0;
  for (int correct = 0; correct < 2; ++correct) {
    Block b(0.4, 7);
    for (std::size_t i = 0; i < b.p.size(); ++i) b.p.u[i] = b.p.kind[i] == Kind::fluid ? u0 + shear * b.p.z[i] : 0.0;
    const Particles before = b.p;
    ShiftParams prm = b.params();
    prm.correct_velocity = correct == 1;
    ParticleShifter s(prm);
    b.shift(s, 1e-3);
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      // away from the bed and the surface, where the kernel is whole
      if (b.p.kind[i] != Kind::fluid || b.p.x[i] < 6 * b.dx || b.p.x[i] > (b.nx - 6) * b.dx || b.p.z[i] < 3 * b.dx ||
          b.p.z[i] > (b.nz - 4) * b.dx)
        continue;
      moved = std::max(moved, std::abs(b.p.z[i] - before.z[i]));
      worst[correct] = std::max(worst[correct], std::abs(b.p.u[i] - (u0 + shear * b.p.z[i])));
    }
  }
  EXPECT_GT(moved, 1e-3 * 0.02);                 // the shift moved particles vertically
  EXPECT_GT(worst[0], 0.5 * shear * moved);      // uncorrected: off by the shift times the shear
  EXPECT_LT(worst[1], 0.01 * worst[0]);          // corrected: exact for a linear field but for float sums
}

}  // namespace
}  // namespace sphflume
