// Validation (ctest -L validation): the dam-break surge front against the digitised experiments in
// ../shared/data (Martin & Moyce 1952, Koshizuka & Oka 1996, Lobovsky et al. 2014). Reported in
// docs/validation/dam_break.md.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "../integration/dam_break_front.hpp"

namespace sphflume {
namespace {

void compare(const testing::FrontHistory& f, const std::string& file, double tolerance) {
  const auto data = testing::read_front_data(file);
  if (data.empty()) GTEST_SKIP() << "skipped: data not found (" << SPHFLUME_DATA_DIR << "/" << file << ")";
  int compared = 0;
  for (const auto& [T, Z] : data) {
    if (T < 1.0 || T > 3.0) continue;
    const double zs = f.at(T);
    std::printf("%s T = %.3f experiment %.3f sph %.3f (%+.1f%%)\n", file.c_str(), T, Z, zs, 100.0 * (zs - Z) / Z);
    EXPECT_NEAR(zs, Z, tolerance * Z) << file << " at T = " << T;
    ++compared;
  }
  EXPECT_GT(compared, 2);
}

class DamBreakValidation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { front_ = new testing::FrontHistory(testing::run_dam_break()); }
  static void TearDownTestSuite() { delete front_; }
  static testing::FrontHistory* front_;
};
testing::FrontHistory* DamBreakValidation::front_ = nullptr;

TEST_F(DamBreakValidation, MartinMoyceLargeColumnWithin8Percent) {
  compare(*front_, "dambreak_martin_moyce_1952/pysph_martin_moyce_n2_2_a2.25in.csv", 0.08);
}
TEST_F(DamBreakValidation, MartinMoyceSmallColumnWithin8Percent) {
  compare(*front_, "dambreak_martin_moyce_1952/pysph_martin_moyce_n2_2_a1.125in.csv", 0.08);
}
TEST_F(DamBreakValidation, KoshizukaOkaWithin8Percent) {
  compare(*front_, "dambreak_koshizuka_oka_1996/pysph_koshizuka_oka_exp.csv", 0.08);
}

// Lobovsky et al. (2014), H = 300 mm: the surge's arrival at the far wall, where their sensor P1 (3 mm above
// the bed) jumps from its baseline (under 0.025 rho g H) to the impact. The experiment's arrival is the first
// digitised sample above 0.1 rho g H; the SPH arrival the first time the front comes within dx of the wall.
// Bar: 5% of the arrival time. Near the wall the front moves at about 0.8 of its mean speed from x = 0, so
// 5% in time is about 4% in position, inside the 8% for the front position.
TEST(DamBreakLobovskyValidation, SurgeReachesTheFarWallWithinFivePercentOfTheExperimentsTime) {
  const auto p1 = testing::read_front_data("dambreak_lobovsky_2014_pressure/pysph_lobovsky_p1.csv");
  if (p1.empty()) GTEST_SKIP() << "skipped: data not found (" << SPHFLUME_DATA_DIR << ")";
  double arrival_exp = std::nan("");
  for (const auto& [tnd, p] : p1)
    if (p > 0.1) {
      arrival_exp = tnd;
      break;
    }
  ASSERT_TRUE(std::isfinite(arrival_exp));
  const auto f = testing::run_dam_break("dam_break_lobovsky");
  const double arrival_sph = f.first_time_at(f.tank_length, f.dx) * std::sqrt(f.gravity / f.column_height);
  std::printf("Lobovsky P1 arrival t sqrt(g/H): experiment %.3f sph %.3f (%+.1f%%), %ld steps, %.1f s wall, %.3g "
              "particle-steps/s\n",
              arrival_exp, arrival_sph, 100.0 * (arrival_sph - arrival_exp) / arrival_exp, f.run.steps,
              f.run.wall_seconds, f.run.particle_steps_per_second);
  ASSERT_EQ(f.run.stability, "ok");
  EXPECT_NEAR(arrival_sph, arrival_exp, 0.05 * arrival_exp);
}

}  // namespace
}  // namespace sphflume
