#include "sphflume/sweep/support_list.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace sphflume {
namespace {

// A cloud of candidates around particle 0 at the origin, some outside the support (radius 1), one on top
// of it, a third of them walls.
struct Cloud {
  std::vector<double> x, z;
  std::vector<Kind> kind;
};

Cloud cloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-1.6, 1.6);
  Cloud c;
  for (std::size_t k = 0; k < n; ++k) {
    c.x.push_back(k == 0 || k == 7 ? 0.0 : pos(rng));  // candidate 7 sits on particle 0: r = 0, not a pair
    c.z.push_back(k == 0 || k == 7 ? 0.0 : pos(rng));
    c.kind.push_back(rng() % 3 == 0 ? Kind::boundary : (rng() % 7 == 0 ? Kind::paddle : Kind::fluid));
  }
  return c;
}

struct Entries {
  std::vector<std::uint32_t> j;
  std::vector<double> fj, dx, dz, r2;
  explicit Entries(std::size_t n) : j(n), fj(n), dx(n), dz(n), r2(n) {}
  SupportList list() { return {j.data(), fj.data(), dx.data(), dz.data(), r2.data()}; }
};

TEST(SupportList, PackFourKeepsWhatFourPackOneKeep) {
  for (const Kind ki : {Kind::fluid, Kind::boundary}) {
    Cloud c = cloud(403, 11);
    c.kind[0] = ki;
    const bool fluid_i = ki == Kind::fluid;
    Entries four(c.x.size() + 4), one(c.x.size() + 4);
    std::uint32_t n4 = 0, n1 = 0;
    for (std::uint32_t j = 1; j + 4 <= c.x.size(); j += 4) {
      n4 = pack_four(four.list(), n4, j, c.x.data(), c.z.data(), c.kind.data(), 0.0, 0.0, 1.0, fluid_i);
      for (std::uint32_t k = j; k < j + 4; ++k)
        n1 = pack_one(one.list(), n1, k, c.x.data(), c.z.data(), c.kind.data(), 0.0, 0.0, 1.0, fluid_i);
    }
    ASSERT_EQ(n4, n1);
    EXPECT_GT(n4, 40u);
    for (std::uint32_t k = 0; k < n4; ++k) {
      EXPECT_EQ(four.j[k], one.j[k]);
      EXPECT_EQ(four.fj[k], one.fj[k]);
      EXPECT_EQ(four.dx[k], one.dx[k]);
      EXPECT_EQ(four.dz[k], one.dz[k]);
      EXPECT_NEAR(four.r2[k], one.r2[k], 1e-15);  // with or without a fused multiply-add
    }
  }
}

// Against the definition, candidate by candidate: every j of both runs with 0 < r^2 < support^2, none of two
// walls, in order, with r_ij = r_i - r_j, handed over in blocks of at most kBlock.
TEST(SupportList, ListsEveryCandidateInsideTheSupportInOrderInBlocks) {
  for (const Kind ki : {Kind::fluid, Kind::paddle}) {
    Cloud c = cloud(301, 5);
    c.x[0] = 0.1;
    c.z[0] = -0.2;
    c.kind[0] = ki;
    c.x[7] = 0.1;
    c.z[7] = -0.2;
    const std::uint32_t runs[2][2] = {{1, 130}, {141, 298}};  // lengths 129 and 157: tails of 1 and 1
    std::vector<std::uint32_t> expected;
    for (const auto& run : runs)
      for (std::uint32_t j = run[0]; j < run[1]; ++j) {
        const double dx = c.x[0] - c.x[j], dz = c.z[0] - c.z[j], r2 = dx * dx + dz * dz;
        if (r2 > 0.0 && r2 < 1.0 && (ki == Kind::fluid || c.kind[j] == Kind::fluid)) expected.push_back(j);
      }
    constexpr std::uint32_t kBlock = 8;
    Entries block(kBlock);
    std::vector<std::uint32_t> listed;
    int blocks = 0;
    list_within_support<kBlock>(block.list(), runs, c.x.data(), c.z.data(), c.kind.data(), 0, 1.0,
                                [&](std::uint32_t n) {
                                  ASSERT_GT(n, 0u);
                                  ASSERT_LE(n, kBlock);
                                  ++blocks;
                                  for (std::uint32_t k = 0; k < n; ++k) {
                                    const std::uint32_t j = block.j[k];
                                    listed.push_back(j);
                                    EXPECT_EQ(block.dx[k], c.x[0] - c.x[j]);
                                    EXPECT_EQ(block.dz[k], c.z[0] - c.z[j]);
                                    EXPECT_EQ(block.fj[k], c.kind[j] == Kind::fluid ? 1.0 : 0.0);
                                  }
                                });
    EXPECT_EQ(listed, expected);
    EXPECT_GE(blocks, static_cast<int>(expected.size() / kBlock));
    EXPECT_GT(expected.size(), 20u);
  }
}

}  // namespace
}  // namespace sphflume
