// Integration: still water with dynamic boundary particles (cases/still_water.toml).
#include "still_water_run.hpp"

namespace sphflume {
namespace {

TEST(StillWater, DynamicBoundaryIsHydrostatic) {
  const auto r = testing::run_still_water({});
  std::printf("dynamic: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  // the still-water bar: pressure within 2% in every bin, max speed under 1% of sqrt(g d), surface flat
  // within dx/2, nothing lost or leaked
  EXPECT_EQ(r.stability, "ok");
  EXPECT_LT(r.worst_pressure_error, 0.02);
  EXPECT_LT(r.max_speed, 0.01 * std::sqrt(9.81 * 0.5));
  EXPECT_LT(r.surface_spread, 0.5 * 0.02);
  EXPECT_FALSE(r.leaked);
  EXPECT_EQ(r.fluid_end, r.fluid_start);
}

}  // namespace
}  // namespace sphflume
