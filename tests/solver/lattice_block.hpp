#pragma once
// A 30 x 30 block of fluid particles on a square lattice (dx = 0.02, rho0, optionally jittered), no walls,
// sorted into a grid for h = 1.75 dx: the stage of the rate tests against analytic fields.
#include <random>

#include "sphflume/sweep/neighbour_grid.hpp"
#include "sphflume/sweep/particles.hpp"

namespace sphflume::testing {

constexpr double kLatticeDx = 0.02, kLatticeRho0 = 1000.0, kLatticeH = 1.75 * kLatticeDx;
constexpr int kLatticeN = 30;

struct LatticeBlock {
  Particles p;
  NeighbourGrid g;
  explicit LatticeBlock(double jitter = 0.0, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.5 * jitter * kLatticeDx, 0.5 * jitter * kLatticeDx);
    for (int i = 0; i < kLatticeN; ++i)
      for (int k = 0; k < kLatticeN; ++k)
        p.add((i + 0.5) * kLatticeDx + u(rng), (k + 0.5) * kLatticeDx + u(rng), kLatticeRho0, Kind::fluid);
    p.mass = kLatticeRho0 * kLatticeDx * kLatticeDx;
    p.finalise();
    g = NeighbourGrid(-0.1, kLatticeN * kLatticeDx + 0.1, -0.1, kLatticeN * kLatticeDx + 0.1, 2.0 * kLatticeH);
    g.sort(p);
  }
  // Particles whose kernel support, `supports` times over, lies inside the block.
  bool interior(std::size_t i, int supports = 1) const {
    const double m = supports * 2.0 * kLatticeH + kLatticeDx, L = kLatticeN * kLatticeDx;
    return p.x[i] > m && p.x[i] < L - m && p.z[i] > m && p.z[i] < L - m;
  }
  // Random velocities in [-0.5, 0.5] m/s and densities within 5 kg/m^3 of rho0 (the momentum tests).
  void randomise(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> v(-0.5, 0.5), r(-5.0, 5.0);
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = v(rng), p.w[i] = v(rng), p.rho[i] = kLatticeRho0 + r(rng);
  }
};

}  // namespace sphflume::testing
