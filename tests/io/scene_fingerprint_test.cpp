#include "sphflume/io/scene_fingerprint.hpp"

#include <string>

#include <gtest/gtest.h>

#include "io/minimal_scene.hpp"

#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

const char* const kMinimal = testing::kMinimalScene;

std::string fingerprint_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  return scene_fingerprint(load_scene_text(text, "scene.toml", sets).scene);
}

// What a resumed run checks: the resolved values. Comments, layout, the file's name and the scene's name do
// not change it; any value does, to the last digit, whether from the file or from --set.
TEST(SceneFingerprint, FollowsEveryResolvedValueAndNoComment) {
  const std::string base = fingerprint_of(kMinimal);
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(scene_fingerprint(load_scene_text(std::string("# a comment\n\n") + kMinimal, "other.toml").scene), base);
  EXPECT_NE(fingerprint_of(kMinimal, {"particles.dx=0.0200000001"}), base);
  EXPECT_NE(fingerprint_of(kMinimal, {"viscosity.alpha=0.02"}), base);
  const std::string sps = fingerprint_of(kMinimal, {"viscosity.smagorinsky=0.12"});
  EXPECT_NE(sps, base);
  EXPECT_NE(fingerprint_of(kMinimal, {"viscosity.smagorinsky=0.12", "viscosity.yoshizawa=0.007"}), sps);
  EXPECT_NE(fingerprint_of(kMinimal, {"viscosity.laminar=1e-6"}), base);
  EXPECT_NE(fingerprint_of(kMinimal, {"time.end=2.0"}), base);
  EXPECT_EQ(fingerprint_of(kMinimal, {"name=\"other\""}), base);
}

// Resolved, not written: a default spelt out, or h given as h_over_dx instead of h, is the same scene.
TEST(SceneFingerprint, ADefaultSpeltOutOrTheSameHOtherwiseGivenIsTheSameScene) {
  const std::string base = fingerprint_of(kMinimal);
  EXPECT_EQ(fingerprint_of(kMinimal, {"viscosity.alpha=0.01"}), base);
  EXPECT_EQ(fingerprint_of(kMinimal, {"sph.kernel=\"cubic_spline\""}), base);
  const std::string by_ratio = fingerprint_of(kMinimal, {"sph.h_over_dx=1.5"});
  EXPECT_NE(by_ratio, base);
  EXPECT_EQ(fingerprint_of(kMinimal, {"sph.h=0.03"}), by_ratio);
}

// A value a program sets after loading (the transfer study's tank per period) counts like a loaded one.
TEST(SceneFingerprint, AValueChangedAfterLoadingCounts) {
  Scene s = load_scene_text(kMinimal, "scene.toml").scene;
  const std::string base = scene_fingerprint(s);
  s.tank.length = 2.0;
  EXPECT_NE(scene_fingerprint(s), base);
}

TEST(SceneFingerprint, HashIdentifiesTheText) {
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace sphflume
