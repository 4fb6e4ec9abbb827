#include "sphflume/solver/stability.hpp"

#include <gtest/gtest.h>

namespace sphflume {
namespace {

FlumeParameters tank() {
  FlumeParameters s;
  s.tank.length = 2.0;
  s.tank.height = 1.0;
  s.tank.bed = {{0.0, 0.0}, {2.0, 0.0}};
  s.numerics.dx = 0.02;
  return s;
}

Particles one_fluid_particle(double x, double z) {
  Particles p;
  p.add(x, z, 1000.0, Kind::fluid);
  p.mass = 0.4;
  p.finalise();
  return p;
}

// The paddle's face moves: a particle behind it is outside the fluid region on the forward stroke (face at
// X > 0) as well as on the backward one.
TEST(StabilityWatch, AParticleBehindThePaddleFaceIsALeakOnEitherStroke) {
  const FlumeParameters s = tank();
  StabilityWatch w(s);
  const Particles behind = one_fluid_particle(0.02, 0.3);
  w.set_paddle_face(0.05);  // forward: 3 cm into the tank
  ASSERT_EQ(w.leaked(behind).size(), 1u);
  EXPECT_STREQ(w.leaked(behind).front().where, "outside the tank");
  EXPECT_TRUE(w.check(behind, 1e-4, 1, 0.1).has_value());
  w.set_paddle_face(-0.05);  // backward: the same particle is in the water in front of the face
  EXPECT_TRUE(w.leaked(behind).empty());
  const Particles further = one_fluid_particle(-0.08, 0.3);
  EXPECT_EQ(w.leaked(further).size(), 1u);
}

// Within half a spacing of the face is contact, not a leak.
TEST(StabilityWatch, AParticleAtThePaddleFaceIsNotALeak) {
  const FlumeParameters s = tank();
  StabilityWatch w(s);
  w.set_paddle_face(0.05);
  EXPECT_TRUE(w.leaked(one_fluid_particle(0.045, 0.3)).empty());
  EXPECT_FALSE(w.check(one_fluid_particle(0.045, 0.3), 1e-4, 1, 0.1).has_value());
}

// A wall particle whose density has run away (the dynamic boundary's corner pocket) stops the run as a fluid
// one does, and the largest deviations of fluid and walls are kept with where they were.
TEST(StabilityWatch, WatchesTheWallsDensityAndKeepsTheLargestDeviations) {
  const FlumeParameters s = tank();
  StabilityWatch w(s);
  Particles p;
  p.add(0.5, 0.3, 1004.0, Kind::fluid);
  p.add(0.6, 0.3, 990.0, Kind::fluid);
  p.add(0.5, -0.01, 1060.0, Kind::boundary);
  p.mass = 0.4;
  p.finalise();
  DensityExtremes seen;
  w.check(p, 1e-4, 1, 0.25, &seen);
  EXPECT_NEAR(seen.fluid.deviation, 0.010, 1e-12);
  EXPECT_DOUBLE_EQ(seen.fluid.x, 0.6);
  EXPECT_NEAR(seen.walls.deviation, 0.060, 1e-12);
  EXPECT_DOUBLE_EQ(seen.walls.t, 0.25);
  EXPECT_EQ(seen.walls.id, p.id[2]);
  EXPECT_FALSE(w.check(p, 1e-4, 1, 0.25).has_value());  // 6% is inside the 30% band
  p.rho[1] = 1000.0, p.rho[2] = 1000.0;
  w.check(p, 1e-4, 2, 0.5, &seen);  // smaller later: the maxima stay
  EXPECT_NEAR(seen.walls.deviation, 0.060, 1e-12);
  EXPECT_DOUBLE_EQ(seen.walls.t, 0.25);
  p.rho[2] = 1400.0;
  const auto bad = w.check(p, 1e-4, 2, 0.5);
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->cause.find("wall particle density outside the band"), std::string::npos) << bad->cause;
}

// Under boundary.no_suction = "pressure" a wall the water has left sits under rho0 with no pressure (down to
// about 0.55 rho0 next to the bed): that is no fault, and its density counts as rho0 in the walls' largest
// deviation; under the density floor the same wall density stops the run. A wall too dense stops both.
TEST(StabilityWatch, UnderThePressureFloorADryWallUnderRho0IsNoFault) {
  FlumeParameters s = tank();
  s.numerics.wall_guard = WallSuctionGuard::pressure;
  StabilityWatch w(s);
  Particles p;
  p.add(0.5, 0.3, 1004.0, Kind::fluid);
  p.add(0.5, -0.01, 560.0, Kind::boundary);
  p.add(0.6, -0.01, 1020.0, Kind::boundary);
  p.mass = 0.4;
  p.finalise();
  DensityExtremes seen;
  EXPECT_FALSE(w.check(p, 1e-4, 1, 0.25, &seen).has_value());
  EXPECT_NEAR(seen.walls.deviation, 0.020, 1e-12);
  EXPECT_EQ(seen.walls.id, p.id[2]);
  const FlumeParameters floored = tank();
  StabilityWatch v(floored);
  const auto bad = v.check(p, 1e-4, 1, 0.25);
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->cause.find("wall particle density outside the band"), std::string::npos) << bad->cause;
  p.rho[1] = 1400.0;
  EXPECT_TRUE(w.check(p, 1e-4, 2, 0.5).has_value());
}

}  // namespace
}  // namespace sphflume
