// Validation (ctest -L validation): the dam-break surge front against the digitised experiments in
// ../shared/data. Reported in docs/validation/dam_break.md.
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

}  // namespace
}  // namespace sphflume
