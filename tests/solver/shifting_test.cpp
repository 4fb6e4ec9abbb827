#include "sphflume/solver/shifting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  // Every particle at horizontal speed u: the shift's diffusivity grows with the speed.
  void move_at(double u) { std::fill(p.u.begin(), p.u.end(), u); }
  // One shift as the integrator does it: the sums from the rates pass, then the shift.
  void shift(ParticleShifter& s, double dt) {
    RateParams prm;
    prm.h = 1.5 * dx;
    prm.eos = TaitEos{1000.0, 20.0, 7.0};
    prm.shift = s.sums(p.size());
    select_rates(KernelKind::wendland_c2, BoundaryModelKind::dynamic, DiffusionKind::none, true)(p, g, prm, {});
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
  b.move_at(1.0);  // D grows with the speed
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
  b.move_at(1.0);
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
  b.move_at(1.0);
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

// With update_density the shift changes each density inside the water as the continuity equation takes a
// motion, which to first order in the shift is the change of the kernel-sum density sum_j m W_ij that the
// move makes: the density follows the space the particles take. Without it the density does not move at all.
double kernel_sum_density(const Particles& p, std::size_t i, double h) {
  double s = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) s += p.mass * WendlandC2::W(std::hypot(p.x[i] - p.x[j], p.z[i] - p.z[j]), h);
  return s;
}

TEST(Shifting, UpdateDensityFollowsTheKernelSumOfTheMove) {
  for (int update = 0; update < 2; ++update) {
    Block b(0.4, 11);
    b.move_at(1.0);
    ShiftParams prm = b.params();
    prm.update_density = update == 1;
    ParticleShifter s(prm);
    const double h = 1.5 * b.dx;
    std::vector<double> sum_before(b.p.size()), rho_before = b.p.rho;
    for (std::size_t i = 0; i < b.p.size(); ++i) sum_before[i] = kernel_sum_density(b.p, i, h);
    const std::vector<std::int32_t> id = b.p.id;
    b.shift(s, 2e-4);  // moves of up to 0.03 dx: the first-order regime
    double worst = 0.0, largest = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < b.p.size(); ++i) {
      ASSERT_EQ(b.p.id[i], id[i]);  // no sort in between: the same order
      // inside the water: away from the cut-off kernels at the sides and the surface, and from the bed
      if (b.p.kind[i] != Kind::fluid || b.p.x[i] < 6 * b.dx || b.p.x[i] > (b.nx - 6) * b.dx || b.p.z[i] > (b.nz - 4) * b.dx ||
          b.p.z[i] < 3.5 * b.dx)
        continue;
      const double moved = kernel_sum_density(b.p, i, h) - sum_before[i], changed = b.p.rho[i] - rho_before[i];
      largest = std::max(largest, std::abs(moved));
      worst = std::max(worst, std::abs(changed - (update ? moved : 0.0)));
      ++n;
    }
    ASSERT_GT(n, 200);  // about 28 columns x 7 rows
    EXPECT_GT(largest, 0.5);  // the shift moved the kernel-sum density by at least 0.5 kg/m^3 somewhere
    if (update) EXPECT_LT(worst, 0.05 * largest) << "first order: " << worst << " of " << largest;
    else EXPECT_EQ(worst, 0.0);
  }
}

// With along_walls a particle within reach of the bed keeps only the part of its shift along the wall (its
// normal taken from the wall neighbours, tilted by the jitter of each particle over the wall's lattice): the
// fluid next to the bed, taken together, is not moved towards or away from it.
TEST(Shifting, AlongWallsKeepsTheShiftParallelToTheBed) {
  double net[2] = {0.0, 0.0}, gross[2] = {0.0, 0.0};
  for (int along = 0; along < 2; ++along) {
    Block b(0.4, 13);
    b.move_at(1.0);
    ShiftParams prm = b.params();
    prm.along_walls = along == 1;
    ParticleShifter s(prm);
    const std::vector<double> z0 = b.p.z;
    b.shift(s, 2e-4);
    for (std::size_t i = 0; i < b.p.size(); ++i)
      if (b.p.kind[i] == Kind::fluid && z0[i] < 1.5 * b.dx && b.p.x[i] > 6 * b.dx && b.p.x[i] < (b.nx - 6) * b.dx) {
        net[along] += b.p.z[i] - z0[i];
        gross[along] += std::abs(b.p.z[i] - z0[i]);
      }
  }
  std::printf("first row's vertical shifts, summed and summed in size: %.3g / %.3g m, along the wall %.3g / %.3g m\n",
              net[0], gross[0], net[1], gross[1]);
  EXPECT_GT(std::abs(net[0]), 0.2 * gross[0]);  // without: the row as a whole moves towards or off the bed
  EXPECT_LT(std::abs(net[1]), 0.1 * std::abs(net[0]));
  EXPECT_LT(gross[1], 0.5 * gross[0]);
}

}  // namespace
}  // namespace sphflume
