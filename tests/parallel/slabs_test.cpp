#include "sphflume/parallel/slabs.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

std::vector<double> row(int n, double dx) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back((i + 0.5) * dx);
  return x;
}

TEST(Slabs, OneRankHasNoCutAndOwnsEverything) {
  const Slabs s = balanced_slabs(row(10, 0.1), std::vector<double>(10, 1.0), 1, 0.0);
  EXPECT_EQ(s.count(), 1);
  EXPECT_EQ(s.owner(-1e9), 0);
  EXPECT_EQ(s.owner(1e9), 0);
  EXPECT_TRUE(std::isinf(s.left(0)) && std::isinf(s.right(0)));
}

TEST(Slabs, EqualWeightsCutEqualCountsHalfwayBetweenParticles) {
  const auto x = row(12, 0.1);
  const Slabs s = balanced_slabs(x, std::vector<double>(12, 1.0), 3, 0.2);
  ASSERT_EQ(s.count(), 3);
  EXPECT_NEAR(s.cuts[0], 0.4, 1e-12);  // between the 4th (0.35) and 5th (0.45) particle
  EXPECT_NEAR(s.cuts[1], 0.8, 1e-12);
  std::vector<int> n(3, 0);
  for (double xi : x) ++n[s.owner(xi)];
  EXPECT_EQ(n, (std::vector<int>{4, 4, 4}));
  EXPECT_EQ(s.owner(0.4), 1);  // a cut belongs to the slab on its right
  EXPECT_DOUBLE_EQ(s.right(0), s.left(1));
}

TEST(Slabs, HeavyParticlesGetNarrowerSlabs) {
  // the left half carries three times the work per particle: its slab holds fewer particles
  const auto x = row(40, 0.1);
  std::vector<double> w(40, 1.0);
  for (int i = 0; i < 20; ++i) w[i] = 3.0;
  const Slabs s = balanced_slabs(x, w, 2, 0.1);
  double left = 0.0, right = 0.0;
  for (int i = 0; i < 40; ++i) (s.owner(x[i]) == 0 ? left : right) += w[i];
  EXPECT_LT(s.cuts[0], 2.0);
  EXPECT_NEAR(left, 0.5 * (left + right), 3.0);  // half the work, within one heavy particle
}

TEST(Slabs, ParticlesAtOnePositionStayTogether) {
  std::vector<double> x = {0.1, 0.2, 0.2, 0.2, 0.3, 0.4};
  const Slabs s = balanced_slabs(x, std::vector<double>(6, 1.0), 2, 0.0);
  int at_02 = 0;
  for (double xi : x) at_02 += xi == 0.2 && s.owner(xi) == s.owner(0.2);
  EXPECT_EQ(at_02, 3);
  EXPECT_NEAR(s.cuts[0], 0.25, 1e-12);  // the half-way target falls among them: the cut follows the last
}

TEST(Slabs, ASlabNarrowerThanTheHaloIsRefusedWithTheWidths) {
  try {
    balanced_slabs(row(10, 0.1), std::vector<double>(10, 1.0), 4, 0.5);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("4 slabs"), std::string::npos) << m;
    EXPECT_NE(m.find("0.5 m"), std::string::npos) << m;
  }
}

TEST(Slabs, TheHaloBandFacesOnlyExistingNeighbours) {
  Slabs s;
  s.cuts = {1.0, 2.0};
  const double w = 0.25;
  EXPECT_FALSE(halo_sides(s, 0, 0.1, w).left);     // no slab left of the first
  EXPECT_FALSE(halo_sides(s, 0, 0.7, w).right);
  EXPECT_TRUE(halo_sides(s, 0, 0.8, w).right);     // within 0.25 m of the cut at 1.0
  EXPECT_TRUE(halo_sides(s, 1, 1.1, w).left);
  EXPECT_FALSE(halo_sides(s, 1, 1.5, w).left || halo_sides(s, 1, 1.5, w).right);
  EXPECT_TRUE(halo_sides(s, 1, 1.9, w).right);
  EXPECT_FALSE(halo_sides(s, 2, 5.0, w).right);    // no slab right of the last
  EXPECT_TRUE(halo_sides(s, 2, 2.2, w).left);
}

TEST(Slabs, TheHaloReachesThreeSupportsAndTheMargin) { EXPECT_DOUBLE_EQ(halo_width(0.07, 0.02), 0.23); }

TEST(Slabs, RebalancingMovesACutTowardsEqualWorkByAtMostHalfASlab) {
  // work 1 per 0.1 m bin over [0, 4) m, three times that over [2, 4): equal shares cut at 2.667 m
  std::vector<double> work(40, 1.0);
  for (int b = 20; b < 40; ++b) work[b] = 3.0;
  Slabs s;
  s.cuts = {2.0};
  const Slabs once = rebalanced_slabs(s, work, 0.0, 0.1, 0.3);
  EXPECT_NEAR(once.cuts[0], 2.7, 1e-12);  // the bin edge nearest the share (2.667 m), within the half-slab limit
  s.cuts = {1.0};  // far from the share: half the right slab's width at most, 1.5 m on
  const Slabs limited = rebalanced_slabs(s, work, 0.0, 0.1, 0.3);
  EXPECT_NEAR(limited.cuts[0], 2.5, 1e-12);
  EXPECT_NEAR(rebalanced_slabs(limited, work, 0.0, 0.1, 0.3).cuts[0], 2.7, 1e-12) << "the next rebalance gets there";
}

TEST(Slabs, RebalancingKeepsEverySlabAsWideAsTheHalo) {
  std::vector<double> work(40, 0.0);
  work[5] = 100.0;  // all the work in one bin: the cuts would crowd into it
  Slabs s;
  s.cuts = {1.0, 2.0, 3.0};
  const Slabs next = rebalanced_slabs(s, work, 0.0, 0.1, 0.4);
  for (int r = 1; r + 1 < next.count(); ++r) EXPECT_GE(next.right(r) - next.left(r), 0.4 - 1e-12);
  for (std::size_t k = 1; k < next.cuts.size(); ++k) EXPECT_GT(next.cuts[k], next.cuts[k - 1]);
}

}  // namespace
}  // namespace sphflume
