#include "sphflume/sweep/neighbour_grid.hpp"

#include <algorithm>
#include <random>
#include <set>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

TEST(NeighbourGrid, StencilFindsEveryPairWithinSupport) {
  Particles p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uz(0.0, 0.5);
  for (int i = 0; i < 800; ++i) p.add(ux(rng), uz(rng), 1000.0, Kind::fluid);
  p.add(-5.0, 3.0, 1000.0, Kind::fluid);  // outside the grid: clamped into an edge cell
  p.finalise();
  const double radius = 0.06;
  NeighbourGrid g(0.0, 1.0, 0.0, 0.5, radius);
  EXPECT_TRUE(g.sort(p));
  for (std::size_t k = 1; k < p.size(); ++k) EXPECT_LE(g.cell_of[k - 1], g.cell_of[k]);
  std::size_t found = 0, brute = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<std::size_t> mine;
    NeighbourGrid::Range r[3];
    g.stencil(static_cast<int>(g.cell_of[i]) / g.ncz, static_cast<int>(g.cell_of[i]) % g.ncz, r);
    for (auto& rg : r)
      for (auto j = rg.begin; j < rg.end; ++j)
        if (j != i && std::hypot(p.x[i] - p.x[j], p.z[i] - p.z[j]) < radius) mine.insert(j);
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && std::hypot(p.x[i] - p.x[j], p.z[i] - p.z[j]) < radius) {
        ++brute;
        EXPECT_TRUE(mine.count(j)) << i << " misses " << j;
      }
    found += mine.size();
  }
  EXPECT_EQ(found, brute);
  EXPECT_GT(brute, 0u);
}

TEST(NeighbourGrid, SortKeepsParticlesTogetherWithTheirIds) {
  Particles p;
  for (int i = 0; i < 50; ++i) p.add(1.0 - 0.02 * i, 0.01 * (i % 5), 1000.0 + i, Kind::fluid);
  p.finalise();
  NeighbourGrid g(0.0, 1.0, 0.0, 0.1, 0.05);
  std::vector<double> extra(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) extra[i] = p.rho[i];
  g.sort(p, {&extra});
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_DOUBLE_EQ(p.rho[i], 1000.0 + p.id[i]);
    EXPECT_DOUBLE_EQ(extra[i], p.rho[i]);
    EXPECT_DOUBLE_EQ(p.x[i], 1.0 - 0.02 * p.id[i]);
  }
  EXPECT_FALSE(g.sort(p));  // nothing moved: no re-sort
}

}  // namespace
}  // namespace sphflume
