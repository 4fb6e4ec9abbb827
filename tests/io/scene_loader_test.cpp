#include "sphflume/io/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "io/minimal_scene.hpp"
#include "io/scene_error_of.hpp"

namespace sphflume {
namespace {

const char* const kMinimal = testing::kMinimalScene;

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  return testing::scene_error_of(text, "scene.toml", sets);
}

TEST(SceneLoader, MinimalSceneResolvesDefaults) {
  const auto ls = load_scene_text(kMinimal, "scene.toml");
  const Scene& s = ls.scene;
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.numerics.h, 1.3 * 0.02);
  EXPECT_NEAR(s.numerics.c0, 10.0 * std::sqrt(9.81 * 0.5), 1e-12);
  EXPECT_EQ(s.numerics.kernel, KernelKind::cubic_spline);
  EXPECT_EQ(s.numerics.boundary, BoundaryModelKind::dynamic);
  EXPECT_EQ(s.numerics.diffusion, DiffusionKind::none);
  EXPECT_EQ(s.time.integrator, IntegratorKind::predictor_corrector);
  EXPECT_FALSE(s.time.fixed_dt.has_value());
  EXPECT_EQ(s.tank.bed.size(), 2u);
  EXPECT_TRUE(ls.warnings.empty());
}

TEST(SceneLoader, UnknownKeyNamesLineAndAllowedKeys) {
  const std::string e = error_of(std::string(kMinimal) + "[sph]\nkernal = \"wendland_c2\"\n");
  EXPECT_NE(e.find("scene.toml:12:1"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'sph.kernal'"), std::string::npos) << e;
  EXPECT_NE(e.find("kernel"), std::string::npos) << e;
}

TEST(SceneLoader, UnknownTopLevelTable) {
  const std::string e = error_of(std::string(kMinimal) + "[paddel]\nx = 1\n");
  EXPECT_NE(e.find("unknown key 'paddel'"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:11:"), std::string::npos) << e;
}

TEST(SceneLoader, WrongTypeNamesKeyValueAndExpectedType) {
  std::string text = kMinimal;
  text.replace(text.find("dx = 0.02"), 9, "dx = \"fine\"");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("scene.toml:8:6"), std::string::npos) << e;
  EXPECT_NE(e.find("'particles.dx'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"fine\""), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(SceneLoader, MissingRequiredKey) {
  std::string text = kMinimal;
  text.replace(text.find("end = 1.0"), 9, "");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("'time.end' is missing"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:9:"), std::string::npos) << e;  // the [time] table
}

TEST(SceneLoader, OutOfRangeNamesAllowedRange) {
  std::string text = kMinimal;
  text.replace(text.find("dx = 0.02"), 9, "dx = -0.02");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("scene.toml:8:6"), std::string::npos) << e;
  EXPECT_NE(e.find("'particles.dx' = -0.02: allowed (0, 0.2]"), std::string::npos) << e;
}

TEST(SceneLoader, ShiftingIsOnWhenItsTableIsPresent) {
  EXPECT_FALSE(load_scene_text(kMinimal, "scene.toml").scene.numerics.shifting);
  const auto ls = load_scene_text(std::string(kMinimal) + "[shifting]\nevery = 4\n", "scene.toml");
  EXPECT_TRUE(ls.scene.numerics.shifting);
  EXPECT_EQ(ls.scene.numerics.shift_every, 4);
  EXPECT_DOUBLE_EQ(ls.scene.numerics.shift_coefficient, 2.0);
  EXPECT_DOUBLE_EQ(ls.scene.numerics.shift_surface_threshold, 1.5);
  const std::string e = error_of(std::string(kMinimal) + "[shifting]\ncoefficient = 0\n");
  EXPECT_NE(e.find("scene.toml:12:15"), std::string::npos) << e;
  EXPECT_NE(e.find("'shifting.coefficient' = 0: allowed (0, 10]"), std::string::npos) << e;
  EXPECT_NE(error_of(std::string(kMinimal) + "[shifting]\nevery = 0\n").find("'shifting.every' = 0"), std::string::npos);
  const std::string rep = error_of(std::string(kMinimal) + "[shifting]\n[boundary]\nmodel = \"repulsive\"\n");
  EXPECT_NE(rep.find("'boundary.model' = \"repulsive\": [shifting] needs a boundary of wall particles"), std::string::npos) << rep;
  EXPECT_TRUE(load_scene_text(std::string(kMinimal) + "[shifting]\n[boundary]\nmodel = \"extrapolated\"\n", "scene.toml")
                  .scene.numerics.shifting);
}

TEST(SceneLoader, TurbulenceIsOnWhenItsTableIsPresent) {
  EXPECT_FALSE(load_scene_text(kMinimal, "scene.toml").scene.numerics.k_epsilon);
  const Numerics n = load_scene_text(std::string(kMinimal) + "[turbulence]\n", "scene.toml").scene.numerics;
  EXPECT_TRUE(n.k_epsilon);
  EXPECT_EQ(n.turbulence_production, TurbulenceProduction::vorticity);
  EXPECT_DOUBLE_EQ(n.turbulence_k_min, 1e-6);
  EXPECT_DOUBLE_EQ(n.turbulence_viscosity_min, 1e-6);
  EXPECT_EQ(load_scene_text(std::string(kMinimal) + "[turbulence]\nproduction = \"strain\"\n", "scene.toml")
                .scene.numerics.turbulence_production,
            TurbulenceProduction::strain);
  const std::string e = error_of(std::string(kMinimal) + "[turbulence]\nk_min = 0\n");
  EXPECT_NE(e.find("'turbulence.k_min' = 0: allowed (0, 1]"), std::string::npos) << e;
  const std::string c = error_of(std::string(kMinimal) + "[turbulence]\nproduction = \"shear\"\n");
  EXPECT_NE(c.find("\"vorticity\", \"strain\""), std::string::npos) << c;
}

TEST(SceneLoader, TheBreakingModelIsOnWhenItsTableIsPresent) {
  EXPECT_FALSE(load_scene_text(kMinimal, "scene.toml").scene.numerics.breaking);
  const Numerics n = load_scene_text(std::string(kMinimal) + "[breaking]\nonset = 0.35\n", "scene.toml").scene.numerics;
  EXPECT_TRUE(n.breaking);
  EXPECT_DOUBLE_EQ(n.breaking_constants.onset, 0.35);
  EXPECT_DOUBLE_EQ(n.breaking_constants.mixing, 1.2);
  EXPECT_DOUBLE_EQ(n.breaking_constants.continuation, 0.15);
  EXPECT_DOUBLE_EQ(n.breaking_constants.duration, 5.0);
  const std::string e = error_of(std::string(kMinimal) + "[breaking]\nonset = 0.3\ncontinuation = 0.4\n");
  const auto line = std::count(kMinimal, kMinimal + std::strlen(kMinimal), '\n') + 3;  // the continuation's
  EXPECT_NE(e.find("scene.toml:" + std::to_string(line) + ":"), std::string::npos) << e;
  EXPECT_NE(e.find("'breaking.continuation' = 0.4: allowed at most breaking.onset = 0.3"), std::string::npos) << e;
}

TEST(SceneLoader, TheBreakingStressActsOnParticlesUnlessTheSceneAsksForTheDepthIntegratedTerm) {
  EXPECT_EQ(load_scene_text(std::string(kMinimal) + "[breaking]\n", "scene.toml").scene.numerics.breaking_stress,
            BreakingStress::particle_viscosity);
  const std::string depth = std::string(kMinimal) + "[breaking]\nstress = \"depth_integrated\"\n";
  EXPECT_EQ(load_scene_text(depth, "scene.toml").scene.numerics.breaking_stress, BreakingStress::depth_integrated);
  const std::string e = error_of(std::string(kMinimal) + "[breaking]\nstress = \"column\"\n");
  EXPECT_NE(e.find("'breaking.stress' = \"column\": allowed \"particle_viscosity\", \"depth_integrated\""),
            std::string::npos)
      << e;
}

TEST(SceneLoader, BadChoiceListsAllowedValues) {
  const std::string e = error_of(std::string(kMinimal) + "[boundary]\nmodel = \"ghost\"\n");
  EXPECT_NE(e.find("scene.toml:12:9"), std::string::npos) << e;
  EXPECT_NE(e.find("\"dynamic\", \"mdbc\", \"extrapolated\", \"repulsive\""), std::string::npos) << e;
}

TEST(SceneLoader, BoundaryLayersDefaultToTheKernelSupportAndZeroOnlyForTheRepulsiveWall) {
  auto layers = [](const std::vector<std::string>& sets) {
    return load_scene_text(kMinimal, "scene.toml", sets).scene.numerics.boundary_layers;
  };
  EXPECT_EQ(layers({}), 2);
  EXPECT_EQ(layers({"boundary.model=repulsive"}), 2);                        // h = 1.3 dx: 2h - dx/2 = 2.1 dx
  EXPECT_EQ(layers({"boundary.model=repulsive", "sph.h_over_dx=2.0"}), 3);   // 3.5 dx behind the wall
  EXPECT_EQ(layers({"boundary.model=repulsive", "boundary.layers=0"}), 0);   // the force-only wall
  EXPECT_EQ(layers({"boundary.model=extrapolated", "sph.h_over_dx=2.0"}), 3);
  EXPECT_EQ(layers({"boundary.model=mdbc", "sph.h_over_dx=2.0"}), 3);  // the first fluid row's support, as extrapolated
  EXPECT_EQ(layers({"sph.h_over_dx=2.0"}), 2);  // the dynamic model's default is the scene's to change
  const std::string e = error_of(std::string(kMinimal) + "[boundary]\nlayers = 0\n");
  EXPECT_NE(e.find("scene.toml:12:10"), std::string::npos) << e;
  EXPECT_NE(e.find("'boundary.layers' = 0: allowed an integer in [1, 6]"), std::string::npos) << e;
}

TEST(SceneLoader, LeakedParticlesStopTheRunUnlessTheSceneSaysRemove) {
  EXPECT_EQ(load_scene_text(kMinimal, "scene.toml").scene.stability.leaked, LeakAction::stop);
  const auto ls = load_scene_text(std::string(kMinimal) + "[stability]\nleaked = \"remove\"\n", "scene.toml");
  EXPECT_EQ(ls.scene.stability.leaked, LeakAction::remove);
  const std::string e = error_of(std::string(kMinimal) + "[stability]\nleaked = \"ignore\"\n");
  EXPECT_NE(e.find("scene.toml:12:10"), std::string::npos) << e;
  EXPECT_NE(e.find("\"stop\", \"remove\""), std::string::npos) << e;
}

TEST(SceneLoader, ConflictingKeys) {
  const std::string e = error_of(std::string(kMinimal) + "[sph]\nh = 0.03\nh_over_dx = 1.5\n");
  EXPECT_NE(e.find("conflicts with sph.h"), std::string::npos) << e;
  EXPECT_NE(e.find("scene.toml:13:"), std::string::npos) << e;
}

TEST(SceneLoader, SyntaxErrorHasLine) {
  const std::string e = error_of(std::string(kMinimal) + "[time\n");
  EXPECT_NE(e.find("scene.toml:11:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(SceneLoader, BedMustIncreaseAndCoverTheTank) {
  std::string text = kMinimal;
  text.replace(text.find("height = 0.8"), 12, "height = 0.8\nbed = [[0.0, 0.0], [0.6, 0.1], [0.5, 0.1]]");
  std::string e = error_of(text);
  EXPECT_NE(e.find("x must increase strictly"), std::string::npos) << e;
  text = kMinimal;
  text.replace(text.find("height = 0.8"), 12, "height = 0.8\nbed = [[0.0, 0.0], [0.6, 0.1]]");
  e = error_of(text);
  EXPECT_NE(e.find("must cover the tank"), std::string::npos) << e;
}

TEST(SceneLoader, SuspectChoicesAreWarnings) {
  const auto ls = load_scene_text(std::string(kMinimal) + "[sph]\nh_over_dx = 0.8\n[eos]\nc0 = 5.0\n", "scene.toml");
  ASSERT_EQ(ls.warnings.size(), 2u);
  EXPECT_NE(ls.warnings[0].find("h/dx = 0.8"), std::string::npos);
  EXPECT_NE(ls.warnings[1].find("c0 = 5"), std::string::npos);
}

// Still water against the right wall needs a tank of whole spacings, else it starts with a gap at the wall;
// a dry far end (a beach) does not.
TEST(SceneLoader, ATankOfPartSpacingsBehindStillWaterIsAWarningNamingTheLengthsThatFit) {
  const auto ls = load_scene_text(kMinimal, "scene.toml", {"tank.length=1.01"});
  ASSERT_EQ(ls.warnings.size(), 1u);
  const std::string& w = ls.warnings[0];
  EXPECT_NE(w.find("key 'tank.length' = 1.01 is 50.5 spacings of particles.dx = 0.02"), std::string::npos) << w;
  EXPECT_NE(w.find("0.5 dx short of the right wall"), std::string::npos) << w;
  EXPECT_NE(w.find("1 or 1.02 m starts at rest"), std::string::npos) << w;
  EXPECT_TRUE(load_scene_text(kMinimal, "scene.toml", {"tank.length=1.02"}).warnings.empty());
  EXPECT_TRUE(load_scene_text(kMinimal, "scene.toml", {"tank.length=1.01", "tank.bed=[[0.0, 0.0], [1.01, 0.6]]"})
                  .warnings.empty());
}

TEST(SceneLoader, SetOverridesByDottedPath) {
  const auto ls = load_scene_text(kMinimal, "scene.toml",
                                  {"sph.kernel=wendland_c2", "particles.dx=0.01", "time.dt=1e-4", "boundary.model=repulsive"});
  EXPECT_EQ(ls.scene.numerics.kernel, KernelKind::wendland_c2);
  EXPECT_DOUBLE_EQ(ls.scene.numerics.dx, 0.01);
  EXPECT_DOUBLE_EQ(ls.scene.time.fixed_dt.value(), 1e-4);
  EXPECT_EQ(ls.scene.numerics.boundary, BoundaryModelKind::repulsive);
  const std::string e = error_of(kMinimal, {"particles.dx=0"});
  EXPECT_NE(e.find("(--set): key 'particles.dx' = 0: allowed"), std::string::npos) << e;
  EXPECT_NE(error_of(kMinimal, {"sph.hh=3"}).find("unknown key 'sph.hh'"), std::string::npos);
}

TEST(SceneLoader, TooManyParticlesRefusedBeforeAllocation) {
  const std::string e = error_of(kMinimal, {"particles.dx=0.0001"});
  EXPECT_NE(e.find("'particles.dx'"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 5e7"), std::string::npos) << e;
}

TEST(SceneLoader, FluidBlocks) {
  const auto ls = load_scene_text(R"(
[tank]
length = 2.0
height = 1.0
[fluid]
[[fluid.block]]
x_max = 0.5
z_max = 0.6
[particles]
dx = 0.05
[time]
end = 0.5
)", "db.toml");
  ASSERT_EQ(ls.scene.fluid.blocks.size(), 1u);
  EXPECT_DOUBLE_EQ(ls.scene.fluid.blocks[0].x_min, 0.0);
  EXPECT_DOUBLE_EQ(ls.scene.max_depth(), 0.6);
  EXPECT_EQ(ls.scene.name, "db");
}

}  // namespace
}  // namespace sphflume

namespace sphflume {
namespace {

const char* kFlume = R"(name = "f"
[tank]
length = 10.0
height = 0.8
bed = [[0.0, 0.0], [4.0, 0.0], [10.0, 0.9]]
[fluid]
level = 0.5
[particles]
dx = 0.02
[time]
end = 10.0
)";

std::string flume_error(const std::string& extra, const std::vector<std::string>& sets = {}) {
  return testing::scene_error_of(std::string(kFlume) + extra, "flume.toml", sets);
}

TEST(SceneFlumeKeys, GaugeWhereTheBedIsAboveTheTankIsRefused) {
  const std::string e = flume_error("[[gauge]]\nname = \"a\"\nx = 9.9\n");
  EXPECT_NE(e.find("flume.toml:14:5: key 'gauge[0].x' = 9.9"), std::string::npos) << e;
  EXPECT_NE(e.find("above the tank"), std::string::npos) << e;
}

TEST(SceneFlumeKeys, ProbeBelowTheBedOrAboveTheTankIsRefused) {
  std::string e = flume_error("[[gauge]]\nname = \"a\"\nx = 7.0\nvelocity_heights = [0.1, 0.5]\n");
  EXPECT_NE(e.find("key 'gauge[0].velocity_heights[1]' = 0.5: allowed (0, 0.35) above the bed at x = 7"),
            std::string::npos) << e;
  EXPECT_NE(e.find("flume.toml:15:"), std::string::npos) << e;
  e = flume_error("[[gauge]]\nname = \"a\"\nx = 1.0\nvelocity_heights = [-0.1]\n");
  EXPECT_NE(e.find("'gauge[0].velocity_heights[0]' = -0.1"), std::string::npos) << e;
}

TEST(SceneFlumeKeys, PressureSensorsLoadAndOneBelowTheBedOrNamedTwiceIsRefused) {
  const auto ok = load_scene_text(std::string(kFlume) + "[[pressure_sensor]]\nname = \"wall\"\nx = 0.0\nz = 0.1\n",
                                  "flume.toml");
  ASSERT_EQ(ok.scene.pressure_sensors.size(), 1u);
  EXPECT_EQ(ok.scene.pressure_sensors[0].name, "wall");
  EXPECT_DOUBLE_EQ(ok.scene.pressure_sensors[0].z, 0.1);
  std::string e = flume_error("[[pressure_sensor]]\nname = \"s\"\nx = 7.0\nz = 0.3\n");  // the bed is at 0.45
  EXPECT_NE(e.find("flume.toml:15:5: key 'pressure_sensor[0].z' = 0.3"), std::string::npos) << e;
  EXPECT_NE(e.find("0.45"), std::string::npos) << e;
  e = flume_error("[[pressure_sensor]]\nname = \"s\"\nx = 1.0\nz = 0.1\n[[pressure_sensor]]\nname = \"s\"\nx = 2.0\nz = 0.1\n");
  EXPECT_NE(e.find("key 'pressure_sensor[1].name' = \"s\": pressure sensor names must be unique (first at flume.toml:13:8)"),
            std::string::npos) << e;
  e = flume_error("[[pressure_sensor]]\nname = \"s\"\nx = 1.0\nheight = 0.1\n");
  EXPECT_NE(e.find("flume.toml:12:1: key 'pressure_sensor[0].z' is missing"), std::string::npos) << e;
  e = flume_error("[[pressure_sensor]]\nname = \"s\"\nx = 1.0\nz = 0.1\nheight = 0.1\n");
  EXPECT_NE(e.find("flume.toml:16:10: unknown key 'pressure_sensor[0].height'; allowed in [pressure_sensor[0]]: name, x, z"),
            std::string::npos) << e;
}

TEST(SceneFlumeKeys, DampingLongerThanTheTankIsRefused) {
  const std::string e = flume_error("[damping]\nlength = 12.0\n");
  EXPECT_NE(e.find("flume.toml:13:10: key 'damping.length' = 12: allowed up to the tank length 10"), std::string::npos) << e;
  const auto ok = load_scene_text(std::string(kFlume) + "[damping]\nlength = 2.0\nstrength = 5\n", "flume.toml");
  ASSERT_TRUE(ok.scene.damping.has_value());
  EXPECT_DOUBLE_EQ(ok.scene.damping->x_start, 8.0);
  EXPECT_DOUBLE_EQ(ok.scene.damping->x_end, 10.0);
  EXPECT_DOUBLE_EQ(ok.scene.damping->strength, 5.0);
}

TEST(SceneFlumeKeys, GaugeWindowDefaultsToTheSecondHalf) {
  const auto ls = load_scene_text(kFlume, "flume.toml");
  EXPECT_DOUBLE_EQ(ls.scene.gauge_settings.analysis_start, 5.0);
  EXPECT_DOUBLE_EQ(ls.scene.gauge_settings.analysis_end, 10.0);
  EXPECT_NE(flume_error("[gauges]\nanalysis_start = 6\nanalysis_end = 4\n").find("must exceed gauges.analysis_start"),
            std::string::npos);
}

// A window set for a longer run (the preset's 15-25 s under --set time.end=2) is clipped to the run with a
// warning naming the key, so that varying the run's length does not make the scene invalid.
TEST(SceneFlumeKeys, AGaugeWindowPastAShorterRunIsClippedWithAWarning) {
  const auto ls = load_scene_text(std::string(kFlume) + "[gauges]\nanalysis_start = 15\nanalysis_end = 25\n", "flume.toml");
  EXPECT_DOUBLE_EQ(ls.scene.gauge_settings.analysis_start, 5.0);
  EXPECT_DOUBLE_EQ(ls.scene.gauge_settings.analysis_end, 10.0);
  std::string all;
  for (const auto& w : ls.warnings) all += w + "\n";
  EXPECT_NE(all.find("flume.toml:14:16: key 'gauges.analysis_end' = 25 lies past time.end = 10: the statistics' window ends at 10"),
            std::string::npos) << all;
  EXPECT_NE(all.find("key 'gauges.analysis_start' = 15 lies at or past time.end = 10: the statistics' window is the run's second half, [5, 10]"),
            std::string::npos) << all;
  const auto kept = load_scene_text(std::string(kFlume) + "[gauges]\nanalysis_start = 2\nanalysis_end = 25\n", "flume.toml");
  EXPECT_DOUBLE_EQ(kept.scene.gauge_settings.analysis_start, 2.0);
  EXPECT_DOUBLE_EQ(kept.scene.gauge_settings.analysis_end, 10.0);
}

// The core loader reads the core's sections only: a [paddle] is the paddle section's (coupling/).
TEST(SceneFlumeKeys, WithoutThePaddleSectionAPaddleTableIsAnUnknownKey) {
  const std::string e = flume_error("[paddle]\nstroke_limit = 0.2\n");
  EXPECT_NE(e.find("flume.toml:12:1: unknown key 'paddle'; allowed at top level: "), std::string::npos) << e;
  EXPECT_EQ(e.find("paddle,"), std::string::npos) << e;
}

}  // namespace
}  // namespace sphflume
