// Validation: still water with the repulsive boundary force of Monaghan & Kos (1999). It does not meet the
// hydrostatic bar yet (see docs/validation/still_water.md for the measured numbers and the cause), so it
// runs in the validation tier, where it is reported, rather than being dropped or loosened.
#include "../integration/still_water_run.hpp"

namespace sphflume {
namespace {

TEST(StillWaterValidation, RepulsiveBoundaryIsHydrostatic) {
  const auto r = testing::run_still_water({"boundary.model=repulsive"});
  std::printf("repulsive: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  EXPECT_TRUE(testing::meets_still_water_bar(r));
}

}  // namespace
}  // namespace sphflume
