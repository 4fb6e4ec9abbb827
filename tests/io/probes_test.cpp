#include "sphflume/io/probes.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

struct Lattice {
  Scene scene;
  Flume flume;
  NeighbourGrid grid;
  ProbeContext ctx;
};

Lattice still_lattice(const std::string& kernel) {
  Lattice L;
  L.scene = load_scene_text(R"(
[tank]
length = 1.0
height = 0.8
[fluid]
level = 0.4
[particles]
dx = 0.02
[sph]
kernel = ")" + kernel + R"("
h_over_dx = 1.5
[time]
end = 1.0
)", "p.toml").scene;
  L.flume = build_flume(L.scene);
  L.grid = NeighbourGrid(-0.2, 1.2, -0.2, 1.0, 2.0 * L.scene.numerics.h);
  L.grid.sort(L.flume.particles);
  L.ctx = {L.scene.numerics.kernel, L.scene.numerics.h, L.scene.numerics.dx, scene_eos(L.scene)};
  return L;
}

TEST(Probes, FluidFractionIsOneInsideAndZeroAbove) {
  for (const char* k : {"cubic_spline", "wendland_c2"}) {
    const auto L = still_lattice(k);
    EXPECT_NEAR(sample_point(L.ctx, L.flume.particles, L.grid, 0.5, 0.2).phi, 1.0, 0.01) << k;
    EXPECT_EQ(sample_point(L.ctx, L.flume.particles, L.grid, 0.5, 0.5).phi, 0.0) << k;
  }
}

TEST(Probes, GaugeFindsTheStillWaterLevel) {
  // The lattice's top row is at 0.39; its cells end at the level 0.40, where phi crosses 0.5 within dx/10.
  for (const char* k : {"cubic_spline", "wendland_c2"}) {
    const auto L = still_lattice(k);
    for (double x : {0.2, 0.51, 0.8})
      EXPECT_NEAR(free_surface_z(L.ctx, L.flume.particles, L.grid, x, 0.0, 0.8), 0.4, 0.002) << k << " x = " << x;
  }
}

TEST(Probes, ShepardVelocityReproducesAUniformFlowAndIsDryAboveTheSurface) {
  auto L = still_lattice("cubic_spline");
  Particles& p = L.flume.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fluid) { p.u[i] = 0.3; p.w[i] = -0.1; }
  const ProbeSample s = sample_point(L.ctx, p, L.grid, 0.5, 0.385);  // near the surface: phi < 1, still exact
  EXPECT_NEAR(s.u, 0.3, 1e-12);
  EXPECT_NEAR(s.w, -0.1, 1e-12);
  const ProbeSample dry = sample_point(L.ctx, p, L.grid, 0.5, 0.43);
  EXPECT_TRUE(std::isnan(dry.u));
  EXPECT_LT(dry.phi, 0.5);
}

TEST(Probes, PressureSensorReadsTheHydrostaticPressureInsideAndOnAWallAndTheAtmosphereWhenDry) {
  // The fill's density is hydrostatic, P = rho0 g (0.4 - z). Inside and on the end walls' faces (fluid on one
  // side only, symmetric in z) the Shepard mean is that; on the bed's face the fluid is all above the sensor,
  // so it reads the pressure of the kernel-weighted fluid there, lower by rho0 g times about a spacing.
  for (const char* k : {"cubic_spline", "wendland_c2"}) {
    const auto L = still_lattice(k);
    const double rg = 1000.0 * 9.81;
    for (double x : {0.0, 0.31, 1.0})
      for (double z : {0.1, 0.25})
        EXPECT_NEAR(sensor_pressure(L.ctx, L.flume.particles, L.grid, x, z), rg * (0.4 - z), 0.005 * rg * (0.4 - z))
            << k << " at (" << x << ", " << z << ")";
    const double bed = sensor_pressure(L.ctx, L.flume.particles, L.grid, 0.5, 0.0);
    EXPECT_LT(bed, rg * 0.4);
    EXPECT_GT(bed, rg * (0.4 - 1.5 * L.scene.numerics.dx));
    EXPECT_EQ(sensor_pressure(L.ctx, L.flume.particles, L.grid, 0.5, 0.4 + 2.0 * L.scene.numerics.h), 0.0) << k;
  }
}

}  // namespace
}  // namespace sphflume
