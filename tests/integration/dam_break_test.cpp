// Integration: the shipped dam break runs to T = 4 and its front behaves as a dam-break front must.
#include <cmath>
#include <cstdio>
#include <string>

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

// Lobovsky et al. (2014), H = 300 mm: the surge reaches their far-wall sensor P1 at t sqrt(g/H) = 2.43 (the
// first sample of its record above 0.1 rho g H; tests/validation reads the record itself). The front's mean
// speed over the 1.61 m sets the arrival, so a front 10% too fast or too slow misses the 5% bar. Each wall
// model must carry the surge there and through the first 0.1 s of the impact without losing a particle into
// the bed or the wall: the extrapolated wall (Adami et al. 2012) did, at t = 0.44 s, before its wall pairs
// stopped pulling fluid in tension.
void expect_lobovsky_arrival(const std::string& model) {
  const auto f = testing::run_dam_break("dam_break_lobovsky", {"time.end=0.55", "boundary.model=" + model});
  ASSERT_EQ(f.run.status, RunStatus::ok) << model << ": " << f.run.stability();
  const double time_scale = std::sqrt(f.gravity / f.column_height);
  const double arrival = f.first_time_at(f.tank_length, f.dx) * time_scale;
  std::printf("%s wall: arrival t sqrt(g/H) %.3f (Lobovsky 2.43), %ld steps, %.1f s wall\n", model.c_str(), arrival,
              f.run.steps, f.run.wall_seconds);
  EXPECT_NEAR(arrival, 2.43, 0.05 * 2.43) << model;
}

TEST(DamBreak, LobovskySurgeArrivesOnTimeWithTheDynamicWall) { expect_lobovsky_arrival("dynamic"); }
TEST(DamBreak, LobovskySurgeArrivesOnTimeWithTheExtrapolatedWall) { expect_lobovsky_arrival("extrapolated"); }

}  // namespace
}  // namespace sphflume
