// Integration: still water with dynamic boundary particles (cases/still_water.toml).
#include "still_water_run.hpp"

namespace sphflume {
namespace {

TEST(StillWater, DynamicBoundaryIsHydrostatic) {
  const auto r = testing::run_still_water({});
  std::printf("dynamic: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  EXPECT_TRUE(testing::meets_still_water_bar(r));
}

}  // namespace
}  // namespace sphflume
