// The MPI exchange with a handful of particles on 2 or 3 ranks (mpiexec, tests/parallel/CMakeLists.txt): the
// start's split, migration across a cut in each direction, and the halo's copies of their owners' state.
#include "sphflume/parallel/slab_exchange.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mpi.h>

namespace sphflume {
namespace {

constexpr double kHalo = 0.22;  // two particles of the row on either side of a cut

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// One row of particles 0.1 m apart over [0, 3) m, id = index; cuts at every metre for 3 ranks, 1.5 m for 2.
struct Row {
  Particles P;
  std::vector<double> tag;  // a carried array: 1000 + id
  Slabs slabs;
  Row() {
    for (int i = 0; i < 30; ++i) {
      P.add(0.05 + 0.1 * i, 0.0, 1000.0, i % 7 == 0 ? Kind::boundary : Kind::fluid);
      tag.push_back(1000.0 + i);
    }
    P.finalise();
    slabs.cuts = world_size() == 3 ? std::vector<double>{1.0, 2.0} : std::vector<double>{1.5};
  }
};

std::map<int, std::size_t> by_id(const Particles& P) {
  std::map<int, std::size_t> m;
  for (std::size_t i = 0; i < P.size(); ++i) m[P.id[i]] = i;
  return m;
}

int sum_over_ranks(int v) {
  int s = 0;
  MPI_Allreduce(&v, &s, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return s;
}

TEST(SlabExchange, EachRankKeepsItsSlabAndSeesItsNeighboursWithinTheHalo) {
  Row r;
  SlabExchange ex(MPI_COMM_WORLD, r.slabs, kHalo);
  ex.take_own_part(r.P, {&r.tag});
  const int me = ex.rank();
  std::size_t owned = 0;
  for (std::size_t i = 0; i < r.P.size(); ++i) {
    const double x = r.P.x[i];
    EXPECT_DOUBLE_EQ(r.tag[i], 1000.0 + r.P.id[i]) << "the carried array travels with its particle";
    if (ex.owns(i)) {
      ++owned;
      EXPECT_EQ(r.slabs.owner(x), me) << "owned particle at x = " << x;
    } else {
      // a copy of a neighbour's particle within the halo's width of this slab
      const int o = r.slabs.owner(x);
      EXPECT_EQ(std::abs(o - me), 1) << x;
      EXPECT_TRUE(x >= r.slabs.left(me) - kHalo && x < r.slabs.right(me) + kHalo) << x;
    }
  }
  EXPECT_EQ(owned, ex.owned());
  EXPECT_EQ(sum_over_ranks(static_cast<int>(owned)), 30) << "every particle has exactly one owner";
  const std::size_t sides = (me > 0) + (me + 1 < ex.ranks());
  EXPECT_EQ(ex.halo(), 2 * sides);
}

TEST(SlabExchange, ParticlesThatCrossACutMigrateBothWays) {
  Row r;
  SlabExchange ex(MPI_COMM_WORLD, r.slabs, kHalo);
  ex.take_own_part(r.P, {&r.tag});
  const double cut = r.slabs.cuts[0];
  // the owners move particle 9 or 14 (left of the first cut) just right of it and the first particle right
  // of it just left of it
  const int left_id = r.slabs.cuts[0] == 1.0 ? 9 : 14, right_id = left_id + 1;
  for (std::size_t i = 0; i < r.P.size(); ++i) {
    if (!ex.owns(i)) continue;
    if (r.P.id[i] == left_id) r.P.x[i] = cut + 0.01;
    if (r.P.id[i] == right_id) r.P.x[i] = cut - 0.01;
    r.P.u[i] = r.P.id[i];  // state the halo must carry
  }
  ex.redistribute(r.P, {&r.tag});
  EXPECT_EQ(ex.migrated_out(), ex.rank() <= 1 ? 1u : 0u);
  const auto ids = by_id(r.P);
  int owned = 0;
  for (std::size_t i = 0; i < r.P.size(); ++i) {
    EXPECT_EQ(r.P.u[i], r.P.id[i]) << "state travels with a migrating particle and with a halo copy";
    EXPECT_DOUBLE_EQ(r.tag[i], 1000.0 + r.P.id[i]);
    if (ex.owns(i)) {
      ++owned;
      EXPECT_EQ(r.slabs.owner(r.P.x[i]), ex.rank());
    }
  }
  EXPECT_EQ(sum_over_ranks(owned), 30);
  if (ex.rank() == 0) {
    ASSERT_TRUE(ids.count(left_id) && ids.count(right_id));  // the migrant to the right stays in the halo
    EXPECT_FALSE(ex.owns(ids.at(left_id)));
    EXPECT_TRUE(ex.owns(ids.at(right_id)));
  }
  if (ex.rank() == 1) {
    ASSERT_TRUE(ids.count(left_id) && ids.count(right_id));
    EXPECT_TRUE(ex.owns(ids.at(left_id)));
    EXPECT_FALSE(ex.owns(ids.at(right_id)));
  }
}

TEST(SlabExchange, TheHaloTakesItsOwnersStateAfterASort) {
  Row r;
  SlabExchange ex(MPI_COMM_WORLD, r.slabs, kHalo);
  ex.take_own_part(r.P, {&r.tag});
  // reverse the local order, as a cell sort may, carrying the domain's arrays
  std::vector<std::vector<double>*> arrays = ex.sorted_arrays();
  arrays.push_back(&r.tag);
  for (auto* v : arrays) std::reverse(v->begin(), v->end());
  for (auto* v : {&r.P.x, &r.P.z, &r.P.u, &r.P.w, &r.P.rho}) std::reverse(v->begin(), v->end());
  std::reverse(r.P.kind.begin(), r.P.kind.end());
  std::reverse(r.P.id.begin(), r.P.id.end());
  ex.sorted();
  std::vector<double> extra(r.P.size(), -1.0);
  for (std::size_t i = 0; i < r.P.size(); ++i)
    if (ex.owns(i)) {
      r.P.rho[i] = 1000.0 + 0.5 * r.P.id[i];
      r.P.w[i] = -r.P.id[i];
      extra[i] = 7.0 * r.P.id[i];
    }
  ex.refresh_halo(r.P, {&extra});
  for (std::size_t i = 0; i < r.P.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.P.rho[i], 1000.0 + 0.5 * r.P.id[i]) << "id " << r.P.id[i];
    EXPECT_DOUBLE_EQ(r.P.w[i], -r.P.id[i]);
    EXPECT_DOUBLE_EQ(extra[i], 7.0 * r.P.id[i]);
  }
}

// Every rank stops with the same error, naming the particle and the two processes, and nothing has moved.
TEST(SlabExchange, AParticleThatJumpsAWholeSlabIsEveryRanksError) {
  if (world_size() < 3) GTEST_SKIP() << "needs 3 ranks";
  Row r;
  SlabExchange ex(MPI_COMM_WORLD, r.slabs, kHalo);
  ex.take_own_part(r.P, {&r.tag});
  for (std::size_t i = 0; i < r.P.size(); ++i)
    if (ex.owns(i) && r.P.id[i] == 0) r.P.x[i] = 2.5;
  const std::size_t before = r.P.size();
  try {
    ex.redistribute(r.P, {&r.tag});
    ADD_FAILURE() << "no error on rank " << ex.rank();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 0 at x = 2.5 m crossed a whole slab in one step (from process 0 to 2)"),
              std::string::npos) << e.what();
  }
  EXPECT_EQ(r.P.size(), before);
}

}  // namespace
}  // namespace sphflume
