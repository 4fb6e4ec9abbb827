// The same scene stepped in one process and shared among the ranks of this mpiexec: every rank steps the
// whole flume alone as the reference, then its slab with the others, and compares its own particles with the
// reference's by id. They differ by round-off only: the sums over a particle's neighbours run in another
// order where the halo copies sit in the cells.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/parallel/slab_exchange.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/integrator.hpp"
#include "sphflume/sweep/neighbour_grid.hpp"

namespace sphflume {
namespace {

struct Difference {
  double position = 0.0, velocity = 0.0, density = 0.0;  // largest over the owned particles and the ranks
  int owned = 0;                                         // owned particles, summed over the ranks
  int fluid_moved = 0;                                   // fluid particles owned by another rank than at the start
  double imbalance = 0.0;  // the largest rank's pair candidates over the mean rank's, at the end
  bool cuts_moved = false;
  double overlapped = 0.0;  // the share of the owned particles whose pairs are evaluated while the halo travels
};

// The cuts: at `cuts` (one list for each rank count, from 2 ranks on), or equal particle counts when empty
// (and on one rank). The halo: `halo_supports` kernel supports and dx.
Difference shared_against_single(const std::string& case_file, const std::vector<std::string>& sets, int steps,
                                 const std::vector<std::vector<double>>& cuts = {}, double halo_supports = 3.0,
                                 long balance_every = 0) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/" + case_file, sets);
  const Scene& s = ls.scene;
  Integrator single(s, build_flume(s));
  Integrator shared(s, build_flume(s));
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const Particles& P0 = shared.particles();
  const double width = halo_supports * 2.0 * s.numerics.h + s.numerics.dx;
  Slabs slabs;
  if (cuts.empty() || ranks == 1) slabs = balanced_slabs(P0.x, std::vector<double>(P0.size(), 1.0), ranks, width);
  else slabs.cuts = cuts.at(ranks - 2);
  SlabExchange ex(MPI_COMM_WORLD, slabs, width, balance_every);
  std::map<int, int> start_owner;
  for (std::size_t i = 0; i < P0.size(); ++i) start_owner[P0.id[i]] = ex.slabs().owner(P0.x[i]);
  shared.share(ex);
  for (int k = 0; k < steps; ++k) {
    single.step();
    shared.step();
  }
  EXPECT_NEAR(single.time(), shared.time(), 1e-9 * single.time()) << "the time step is the minimum over the ranks";
  std::map<int, std::size_t> ref;
  for (std::size_t i = 0; i < single.particles().size(); ++i) ref[single.particles().id[i]] = i;
  Difference d;
  const Particles& A = single.particles();
  const Particles& B = shared.particles();
  for (std::size_t i = 0; i < B.size(); ++i) {
    if (!shared.owns(i)) continue;
    const std::size_t j = ref.at(B.id[i]);
    ++d.owned;
    d.position = std::max({d.position, std::abs(A.x[j] - B.x[i]), std::abs(A.z[j] - B.z[i])});
    d.velocity = std::max({d.velocity, std::abs(A.u[j] - B.u[i]), std::abs(A.w[j] - B.w[i])});
    d.density = std::max(d.density, std::abs(A.rho[j] - B.rho[i]));
    d.fluid_moved += B.kind[i] == Kind::fluid && start_owner.at(B.id[i]) != ex.rank();
  }
  // each owned particle's pair candidates: the particles in its 3 x 3 cells
  const NeighbourGrid& g = shared.grid();
  double work = 0.0;
  for (std::size_t i = 0; i < B.size(); ++i) {
    if (!shared.owns(i)) continue;
    NeighbourGrid::Range r[3];
    g.stencil(static_cast<int>(g.cell_of[i]) / g.ncz, static_cast<int>(g.cell_of[i]) % g.ncz, r);
    for (const auto& q : r) work += q.end - q.begin;
  }
  std::vector<double> counts{static_cast<double>(shared.overlapped_particles()), static_cast<double>(ex.owned())};
  ex.sum_over_parts(counts);
  d.overlapped = counts[0] / counts[1];
  const double most = ex.max_over_parts(work);
  std::vector<double> total{work};
  ex.sum_over_parts(total);
  d.imbalance = most / (total[0] / ranks);
  d.cuts_moved = ex.slabs().cuts != slabs.cuts;
  for (double* v : {&d.position, &d.velocity, &d.density}) MPI_Allreduce(MPI_IN_PLACE, v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  for (int* v : {&d.owned, &d.fluid_moved}) MPI_Allreduce(MPI_IN_PLACE, v, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(d.owned, static_cast<int>(A.size())) << "every particle has one owner";
  if (ex.rank() == 0)
    std::printf("%d ranks, %d steps to t = %.4f s: largest difference %.3g m, %.3g m/s, %.3g kg/m^3; %d fluid "
                "particles changed owner; the largest rank's work %.3f of the mean; %.3f of the owned particles overlapped "
                "with the halo's refresh\n", ranks, steps, shared.time(), d.position, d.velocity, d.density, d.fluid_moved,
                d.imbalance, d.overlapped);
  return d;
}

// The dam break's column (0.146 m wide) collapses across cuts inside it and at its toe, 0.07 m apart:
// migration, the halo and the dynamic walls' densities on each rank. 1500 steps: 0.15 s, the front past the
// toe. The halo is the narrowest these rates allow, one support and dx: its copies' own rates are then
// wrong everywhere, and only the refresh before the half step keeps them right. Half (3 ranks) to three
// quarters (2) of the owned particles have their pairs evaluated while that refresh travels (the narrow
// column has few cell columns per slab).
TEST(SharedRun, TheDamBreakOnSeveralRanksIsTheSingleProcessRun) {
  const Difference d = shared_against_single("cases/dam_break.toml", {"particles.dx=0.0073"}, 1500,
                                             {{0.09}, {0.075, 0.145}}, 1.0);
  EXPECT_GT(d.fluid_moved, 0) << "no fluid particle crossed a cut: the test would not see migration";
  EXPECT_GT(d.overlapped, 0.4) << "the test would not see the interior's pairs evaluated while the halo travels";
  EXPECT_LT(d.position, 1e-10);  // [m], against a dx of 7.3e-3 m
  EXPECT_LT(d.velocity, 1e-8);   // [m/s]
  EXPECT_LT(d.density, 1e-6);    // [kg/m^3]
}

// Shifting on the collapsing column: the shift reads the halo's sums and corrected positions two supports
// deep and changes the densities deeper still. Its sums are single precision and its surface test a
// threshold, so round-off grows faster here: 4e-10 m by 700 steps (1e-8 m by 1000, and 2e-5 m by 1500 steps,
// when a particle's surface flag flips; a single-process run with the particles stored in reverse order
// differs from the plain one by 2e-5 m there too). At 700 steps a halo of two supports misses by 6e-6 m/s
// and 5e-4 kg/m^3, one and a half by 2e-5 m.
TEST(SharedRun, AShiftedDamBreakOnSeveralRanksIsTheSingleProcessRun) {
  const Difference d = shared_against_single(
      "cases/dam_break.toml",
      {"particles.dx=0.0073", "shifting.coefficient=2", "shifting.every=2", "shifting.update_density=true"}, 700,
      {{0.09}, {0.075, 0.145}});
  EXPECT_GT(d.fluid_moved, 0);
  EXPECT_LT(d.position, 1e-8);
  EXPECT_LT(d.velocity, 1e-6);
  EXPECT_LT(d.density, 1e-4);
}

// Load balance: the column collapses to the right, and every 100 steps the cuts follow the pair work (from
// cuts at the column's middle, all the work on rank 0's side of them at first). The run stays the
// single-process run, and the largest rank's work ends nearer the mean than with the cuts held.
TEST(SharedRun, TheCutsFollowTheWorkAndTheRunStaysTheSame) {
  const std::vector<std::vector<double>> cuts{{0.12}, {0.1, 0.2}};
  const Difference held = shared_against_single("cases/dam_break.toml", {"particles.dx=0.0073"}, 1500, cuts, 1.0);
  const Difference moved = shared_against_single("cases/dam_break.toml", {"particles.dx=0.0073"}, 1500, cuts, 1.0, 100);
  EXPECT_FALSE(held.cuts_moved);
  EXPECT_TRUE(moved.cuts_moved);
  EXPECT_LT(moved.imbalance, held.imbalance);
  EXPECT_LT(moved.position, 1e-10);
  EXPECT_LT(moved.velocity, 1e-8);
  EXPECT_LT(moved.density, 1e-6);
}

// The physical viscous stresses (laminar and Smagorinsky's SPS stress) and the k-epsilon closure: their
// velocity gradients read the halo two supports deep, k and epsilon travel and refresh with the particles,
// and the viscous time step takes the largest eddy viscosity over the owned particles of every rank.
TEST(SharedRun, TheViscousStressesAndTheKEpsilonClosureOnSeveralRanksAreTheSingleProcessRun) {
  const std::vector<std::vector<double>> cuts{{0.09}, {0.075, 0.145}};
  const Difference sps = shared_against_single(
      "cases/dam_break.toml", {"particles.dx=0.0073", "viscosity.laminar=1e-6", "viscosity.smagorinsky=0.12"}, 1000, cuts);
  EXPECT_LT(sps.position, 1e-10);
  EXPECT_LT(sps.velocity, 1e-8);
  EXPECT_LT(sps.density, 1e-6);
  const Difference ke = shared_against_single("cases/examples/dam_break_k_epsilon.toml", {"particles.dx=0.0073"}, 1000, cuts);
  EXPECT_LT(ke.position, 1e-10);
  EXPECT_LT(ke.velocity, 1e-8);
  EXPECT_LT(ke.density, 1e-6);
}

// The regular-slope preset's numerics (Wendland C2, four wall rows, shifting with its density update) on a
// still tank, over its whole bed and walls.
TEST(SharedRun, AShiftedStillTankOnSeveralRanksIsTheSingleProcessRun) {
  const Difference d = shared_against_single(
      "cases/still_water.toml",
      {"sph.kernel=\"wendland_c2\"", "sph.h_over_dx=1.75", "boundary.layers=4", "sph.xsph_epsilon=0",
       "shifting.coefficient=2", "shifting.every=4", "shifting.update_density=true", "particles.dx=0.025"},
      400);
  EXPECT_LT(d.position, 1e-10);
  EXPECT_LT(d.velocity, 1e-8);
  EXPECT_LT(d.density, 1e-6);
}

}  // namespace
}  // namespace sphflume

