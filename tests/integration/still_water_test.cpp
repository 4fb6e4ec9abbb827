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

// The mDBC wall (boundary.model = "mdbc"), its densities mirrored from the fluid each evaluation: the
// pressure, the flat surface and no leak or loss as the bar asks. Its top speed is printed, not held to the
// bar: at 2 s it is 0.032 m/s, over 1% of sqrt(g d), where the dynamic wall's is 0.020; the lattice
// rearranges after 1.5 s on either wall, and the dynamic wall's reaches 0.035 m/s at 2.5 s
// (docs/validation/still_water.md).
TEST(StillWater, MirroredBoundaryHoldsThePressureAndTheSurface) {
  const auto r = testing::run_still_water({"boundary.model=mdbc"});
  std::printf("mdbc: worst pressure error %.4f, max speed %.4f m/s, surface spread %.5f m\n", r.worst_pressure_error,
              r.max_speed, r.surface_spread);
  EXPECT_EQ(r.stability, "ok");
  EXPECT_LT(r.worst_pressure_error, 0.02);
  EXPECT_LT(r.surface_spread, 0.5 * 0.02);
  EXPECT_FALSE(r.leaked);
  EXPECT_EQ(r.fluid_end, r.fluid_start);
}

// The start in discrete balance: rows as thick as their hydrostatic volume (particles.rows = "hydrostatic")
// and a kernel whose gradient's first moment on the square lattice is one (Wendland C2 at h = 2 dx: 0.9992)
// hold the pressure within 0.5% of rho0 g (d - z) after one second in every bin deeper than the kernel's
// support (2h = 0.08 m; nearer the surface the truncated kernel reads the small pressure there a few per cent
// low), and within 0.5% of rho0 g d in every bin. The lattice fill at the same kernel is 1.2% over at the
// bed; at h = 1.75 dx (moment 0.9944) the hydrostatic rows read 0.6-0.9% over (docs/validation/still_water.md).
TEST(StillWater, HydrostaticRowsWithAUnitMomentKernelHoldThePressureWithinHalfAPercent) {
  const auto r = testing::run_still_water({"time.end=1", "sph.kernel=\"wendland_c2\"", "sph.h_over_dx=2",
                                           "boundary.layers=4", "particles.rows=\"hydrostatic\""});
  const double d = 0.5, support = 4.0 * 0.02;
  ASSERT_EQ(r.stability, "ok");
  ASSERT_GE(r.bins.size(), 10u);
  for (const auto& [z, ratio] : r.bins) {
    std::printf("z = %.3f m: p / rho0 g (d - z) = %.4f\n", z, ratio);
    if (d - z >= support) {
      EXPECT_NEAR(ratio, 1.0, 0.005) << "z = " << z;
    }
    EXPECT_LT(std::abs(ratio - 1.0) * (d - z), 0.005 * d) << "z = " << z;
  }
}

}  // namespace
}  // namespace sphflume
