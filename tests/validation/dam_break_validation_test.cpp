// Validation (ctest -L validation): the dam-break surge front against the digitised experiments in
// the reference data (SPHFLUME_DATA_DIR: Martin & Moyce 1952, Koshizuka & Oka 1996), and its arrival at the far-wall sensors of
// Lobovsky et al. (2014) and Buchner (2002). Reported in
// docs/validation/dam_break.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "integration/dam_break_front.hpp"
#include "app/csv_table.hpp"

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

// The first time a pressure record (t sqrt(g/H), p / (rho g H)) exceeds `threshold`: the surge's arrival at
// its sensor. The threshold stands above the record's noise before the impact.
double arrival(const std::vector<std::pair<double, double>>& record, double threshold = 0.1) {
  for (const auto& [tnd, p] : record)
    if (p > threshold) return tnd;
  return std::nan("");
}

// The largest value of a record and its mean over t sqrt(g/H) in [3.5, 5.5] (the quasi-static stage).
struct RecordSummary {
  double peak = 0.0, quasi_static = 0.0;
};
RecordSummary summary(const std::vector<std::pair<double, double>>& record) {
  RecordSummary s;
  int n = 0;
  for (const auto& [tnd, p] : record) {
    s.peak = std::max(s.peak, p);
    if (tnd >= 3.5 && tnd <= 5.5) { s.quasi_static += p; ++n; }
  }
  s.quasi_static /= std::max(n, 1);
  return s;
}

// A sensor's record from the run's gauges.csv, in t sqrt(g/H) and p / (rho g H).
std::vector<std::pair<double, double>> sensor_record(const app::CsvTable& csv, const std::string& name,
                                                     double time_scale, double rho_g_H) {
  const auto& t = csv.values[0];
  const auto& p = csv.values[csv.column("p_" + name)];
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k < t.size(); ++k) out.push_back({t[k] * time_scale, p[k] / rho_g_H});
  return out;
}

// Lobovsky et al. (2014), H = 300 mm: the surge's arrival at the far wall, where their sensor P1 (3 mm above
// the bed) jumps from its baseline (under 0.025 rho g H) to the impact. The experiment's arrival is the first
// digitised sample above 0.1 rho g H; the SPH arrival the first time the front comes within dx of the wall,
// and the first time the case's own sensor P1 reads above 0.1 rho g H.
// Bar: 5% of the arrival time. Near the wall the front moves at about 0.8 of its mean speed from x = 0, so
// 5% in time is about 4% in position, inside the 8% for the front position.
// The sensors' pressure after the impact is printed, not asserted (docs/validation/dam_break.md: the impact
// peak of a weakly compressible fluid scales with c0, and the quasi-static level is noisy).
TEST(DamBreakLobovskyValidation, SurgeReachesTheFarWallWithinFivePercentOfTheExperimentsTime) {
  const std::string data = "dambreak_lobovsky_2014_pressure/pysph_lobovsky_";
  const auto p1 = testing::read_front_data(data + "p1.csv");
  if (p1.empty()) GTEST_SKIP() << "skipped: data not found (" << SPHFLUME_DATA_DIR << ")";
  const double arrival_exp = arrival(p1);
  ASSERT_TRUE(std::isfinite(arrival_exp));
  const auto out = (std::filesystem::temp_directory_path() / "sphflume_lobovsky_validation").string();
  const auto f = testing::run_dam_break("dam_break_lobovsky", {}, out);
  const double time_scale = std::sqrt(f.gravity / f.column_height), rho_g_H = f.rho0 * f.gravity * f.column_height;
  const double arrival_sph = f.first_time_at(f.tank_length, f.dx) * time_scale;
  std::printf("Lobovsky P1 arrival t sqrt(g/H): experiment %.3f sph front %.3f (%+.1f%%), %ld steps, %.1f s wall, %.3g "
              "particle-steps/s\n",
              arrival_exp, arrival_sph, 100.0 * (arrival_sph - arrival_exp) / arrival_exp, f.run.steps,
              f.run.wall_seconds, f.run.particle_steps_per_second);
  ASSERT_EQ(f.run.status, RunStatus::ok) << f.run.stability();
  EXPECT_NEAR(arrival_sph, arrival_exp, 0.05 * arrival_exp);

  const auto csv = app::read_csv(out + "/gauges.csv");
  double previous = 0.0;
  for (const auto& [name, file] : {std::pair{"P1", "p1.csv"}, std::pair{"P3", "p3.csv"}, std::pair{"P4", "p4.csv"}}) {
    const auto sph = sensor_record(csv, name, time_scale, rho_g_H);
    const auto exp = testing::read_front_data(data + file);
    const RecordSummary s_sph = summary(sph), s_exp = summary(exp);
    const double a_sph = arrival(sph), a_exp = arrival(exp);
    std::printf("Lobovsky %s: arrival sph %.3f experiment %.3f (%+.1f%%); peak sph %.2f experiment %.2f; mean over "
                "[3.5, 5.5] sph %.3f experiment %.3f rho g H\n",
                name, a_sph, a_exp, 100.0 * (a_sph - a_exp) / a_exp, s_sph.peak, s_exp.peak, s_sph.quasi_static,
                s_exp.quasi_static);
    if (std::string(name) == "P1") {
      EXPECT_NEAR(a_sph, arrival_exp, 0.05 * arrival_exp) << "sensor P1's arrival";
    }
    EXPECT_GE(a_sph, previous) << name << " wetted before the sensor below it";  // the surge climbs the wall
    previous = a_sph;
  }
}

// Buchner (2002), H = 0.6 m, the same shape: the surge's arrival at the wall sensor, which the two
// digitisations place at 0.2 H (pysph) and 0.267 H (TrixiParticles); the case has a sensor at each. Arrival:
// the first reading above 0.2 rho g H (pysph's record swings to +-0.16 before the impact). Bar: 5% of the
// arrival time, as for Lobovsky's P1.
TEST(DamBreakBuchnerValidation, SurgeReachesTheSensorWithinFivePercentOfTheExperimentsTime) {
  const std::string data = "dambreak_buchner_2002_pressure/";
  const auto pysph = testing::read_front_data(data + "pysph_buchner_exp_pressure.csv");
  const auto trixi = testing::read_front_data(data + "trixi_exp_pressure_sensor_P1.csv");
  if (pysph.empty() || trixi.empty()) GTEST_SKIP() << "skipped: data not found (" << SPHFLUME_DATA_DIR << ")";
  const auto out = (std::filesystem::temp_directory_path() / "sphflume_buchner_validation").string();
  const auto f = testing::run_dam_break("dam_break_buchner", {}, out);
  ASSERT_EQ(f.run.status, RunStatus::ok) << f.run.stability();
  const double time_scale = std::sqrt(f.gravity / f.column_height), rho_g_H = f.rho0 * f.gravity * f.column_height;
  const auto csv = app::read_csv(out + "/gauges.csv");
  for (const auto& [name, record] : {std::pair{"P1_020H", pysph}, std::pair{"P1_027H", trixi}}) {
    auto sorted = record;  // pysph's digitisation is not in time order
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const double a_exp = arrival(sorted, 0.2), a_sph = arrival(sensor_record(csv, name, time_scale, rho_g_H), 0.2);
    std::printf("Buchner %s: arrival sph %.3f experiment %.3f (%+.1f%%), %ld steps, %.1f s wall\n", name, a_sph, a_exp,
                100.0 * (a_sph - a_exp) / a_exp, f.run.steps, f.run.wall_seconds);
    EXPECT_NEAR(a_sph, a_exp, 0.05 * a_exp) << name;
  }
}

}  // namespace
}  // namespace sphflume
