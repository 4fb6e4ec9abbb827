// Integration: still water (cases/still_water.toml) with either boundary model.
#include "still_water_run.hpp"

namespace sphflume {
namespace {

TEST(StillWater, DynamicBoundaryIsHydrostatic) {
  const auto r = testing::run_still_water({});
  std::printf("dynamic: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  EXPECT_TRUE(testing::meets_still_water_bar(r));
}

// The second time stepping of the issue, the symplectic position Verlet, on the same tank.
TEST(StillWater, SymplecticSteppingIsHydrostatic) {
  const auto r = testing::run_still_water({"time.integrator=symplectic"});
  std::printf("symplectic: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n",
              r.worst_pressure_error, r.max_speed, r.surface_spread);
  EXPECT_TRUE(testing::meets_still_water_bar(r));
}

// The repulsive wall with its kernel-completion rows (the force-only wall of boundary.layers = 0 leaves the
// fluid's kernel truncated: 16.5% off, docs/validation/still_water.md).
TEST(StillWater, RepulsiveBoundaryIsHydrostatic) {
  const auto r = testing::run_still_water({"boundary.model=repulsive"});
  std::printf("repulsive: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  EXPECT_TRUE(testing::meets_still_water_bar(r));
}

}  // namespace
}  // namespace sphflume
