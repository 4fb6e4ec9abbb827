// Integration: the shipped dam break runs to T = 4 and its front behaves as a dam-break front must.
#include <gtest/gtest.h>

#include "dam_break_front.hpp"

namespace sphflume {
namespace {

TEST(DamBreak, ShippedCaseRunsPastT3WithAPhysicalFront) {
  const auto f = testing::run_dam_break();
  ASSERT_EQ(f.run.status, RunStatus::ok) << f.run.stability();
  ASSERT_FALSE(f.T.empty());
  EXPECT_GE(f.T.back(), 3.0);
  EXPECT_EQ(f.run.fluid, 1800u);  // 30 x 60 cells of a / 30: the column is a wide and 2a high
  // Until it meets the far wall (Z = 5) the front only advances.
  std::size_t receded = 0;
  for (std::size_t k = 1; k < f.Z.size() && f.T[k] <= 3.0; ++k) receded += f.Z[k] < f.Z[k - 1] - 1e-9;
  EXPECT_EQ(receded, 0u);
  // Ritter's ideal-fluid front, Z = 1 + 2 T (front speed 2 sqrt(g 2a)), bounds any real front from above;
  // the column must have started to collapse by T = 1.
  for (double T : {1.0, 2.0, 3.0}) {
    EXPECT_LT(f.at(T), 1.0 + 2.0 * T) << T;
    EXPECT_GT(f.at(T), 1.2) << T;
  }
  std::printf("front Z at T = 1, 2, 3: %.3f %.3f %.3f (%ld steps, %.2f s wall)\n", f.at(1.0), f.at(2.0), f.at(3.0),
              f.run.steps, f.run.wall_seconds);
}

}  // namespace
}  // namespace sphflume
