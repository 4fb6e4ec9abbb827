// What `sphflume paddle` and `sphflume spectrum` do behind their options: CSV records, record analysis,
// the paddle run and its files.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/csv_table.hpp"
#include "sphflume/coupling/paddle_run.hpp"
#include "app/record_analysis.hpp"
#include "sphflume/coupling/flume_scene.hpp"

namespace sphflume::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A fresh directory per test under the system temp dir.
std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("sphflume_app_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    const auto t = read_csv(path);
    uniform_step(t);
  } catch (const CsvError& e) {
    return e.what();
  }
  return "no error";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CsvTable, ReadsColumnsAndTheirLines) {
  const auto path = write(scratch() / "r.csv", "# a comment\nt, \"eta\" ,u\n\n0,1.5,-2\n0.5,2.5e-1,3\n");
  const auto t = read_csv(path);
  ASSERT_EQ(t.columns, (std::vector<std::string>{"t", "eta", "u"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.lines, (std::vector<int>{4, 5}));
  EXPECT_DOUBLE_EQ(t.values[t.column("eta")][1], 0.25);
  EXPECT_DOUBLE_EQ(uniform_step(t), 0.5);
}

TEST(CsvTable, MissingColumnListsTheColumns) {
  const auto path = write(scratch() / "r.csv", "t,eta_paddle,eta_g1\n0,0,0\n");
  try {
    read_csv(path).column("eta_g2");
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_TRUE(has(e.what(), "r.csv: no column 'eta_g2'; the header has: t, eta_paddle, eta_g1")) << e.what();
  }
}

TEST(CsvTable, BadLinesNameFileLineAndColumn) {
  const auto dir = scratch();
  std::string e = error_of(write(dir / "a.csv", "t,eta\n0,1\n0.1\n"));
  EXPECT_TRUE(has(e, "a.csv:3: 1 fields, the header has 2 (t, eta)")) << e;
  e = error_of(write(dir / "b.csv", "t,eta\n0,1\n0.1,abc\n"));
  EXPECT_TRUE(has(e, "b.csv:3: column 'eta' = 'abc': expected a finite number")) << e;
  e = error_of(write(dir / "c.csv", "t,eta\n0,1\n0.1,nan\n"));
  EXPECT_TRUE(has(e, "c.csv:3: column 'eta' = 'nan'")) << e;
  e = error_of(write(dir / "d.csv", "t,eta,eta\n0,1,1\n"));
  EXPECT_TRUE(has(e, "d.csv:1: column 'eta' appears twice")) << e;
  e = error_of(write(dir / "e.csv", "t,eta\n"));
  EXPECT_TRUE(has(e, "e.csv: no data rows")) << e;
  e = error_of((dir / "missing.csv").string());
  EXPECT_TRUE(has(e, "missing.csv: cannot open")) << e;
}

TEST(CsvTable, UnevenSamplingNamesTheLine) {
  const auto dir = scratch();
  std::string e = error_of(write(dir / "gap.csv", "t,eta\n0,0\n0.1,0\n0.2,0\n0.4,0\n"));
  EXPECT_TRUE(has(e, "gap.csv:5: t = 0.4 follows t = 0.2 (line 4) by 0.2 s: the record must be uniformly sampled")) << e;
  e = error_of(write(dir / "back.csv", "time,eta\n0,0\n0.1,0\n0.1,0\n"));
  EXPECT_TRUE(has(e, "back.csv:4: time = 0.1 does not increase")) << e;
  // Rounding in a written time column is not a gap: 9 significant digits of t = i dt.
  EXPECT_EQ(error_of(write(dir / "ok.csv", "t,eta\n1000,0\n1000.01,0\n1000.02,0\n1000.03001,0\n")), "no error");
}

TEST(RecordAnalysis, SineGivesItsHeightAndPeriod) {
  // a = 0.05 m, T = 2 s, 20 whole periods: Hm0 = 4 sqrt(a^2 / 2), H = 2a, kurtosis of a sine 1.5.
  const double a = 0.05, T = 2.0, dt = 0.01;
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) x.push_back(a * std::cos(2.0 * kPi * i * dt / T));
  const RecordAnalysis r = analyse_record(x, dt);
  EXPECT_EQ(r.spectrum.segments, 1);
  EXPECT_NEAR(r.spectral.Hm0, 4.0 * a / std::sqrt(2.0), 1e-3 * a);
  EXPECT_NEAR(r.spectral.Tp, T, 1e-3 * T);
  EXPECT_NEAR(r.crossing.H13, 2.0 * a, 1e-3 * a);
  EXPECT_NEAR(r.crossing.Tz, T, 1e-3 * T);
  EXPECT_NEAR(r.moments.std, a / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(r.moments.kurtosis, 1.5, 1e-3);
  const RecordAnalysis w = analyse_record(x, dt, 10.0);  // Welch, 10 s segments, half overlap
  EXPECT_EQ(w.spectrum.segments, 7);
  EXPECT_NEAR(w.spectrum.df, 0.1, 1e-12);
  EXPECT_NEAR(w.spectral.Hm0, r.spectral.Hm0, 1e-2 * r.spectral.Hm0);
}

TEST(RecordAnalysis, SegmentMustFitTheRecord) {
  const std::vector<double> x(100, 0.0);
  try {
    analyse_record(x, 0.1, 20.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(has(e.what(), "--segment 20 s is 200 samples: allowed [1.6, 10] s")) << e.what();
  }
  EXPECT_THROW(analyse_record(std::vector<double>(10, 0.0), 0.1), std::invalid_argument);
}

TEST(RecordAnalysis, JsonHasTheParameterKeys) {
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(0.02 * std::sin(2.0 * kPi * i * 0.01));
  const auto j = nlohmann::json::parse(analysis_json(analyse_record(x, 0.01), "r.csv", "eta", 0.0));
  for (const char* k : {"Hm0", "Tp", "Tm01", "Tm02", "std", "skewness", "kurtosis", "H13", "Hmax", "Tz"})
    EXPECT_TRUE(j.contains(k) && j[k].is_number()) << k;
  EXPECT_EQ(j["column"], "eta");
  // A flat record has no period: null, not a made-up number.
  const auto flat = nlohmann::json::parse(analysis_json(analyse_record(std::vector<double>(64, 1.0), 0.1), "f", "c", 0));
  EXPECT_EQ(flat["Hm0"], 0.0);
  EXPECT_TRUE(flat["Tp"].is_null());
  EXPECT_TRUE(flat["Tz"].is_null());
}

const std::string kExample = std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_regular_order1.toml";

TEST(PaddleRun, WritesMotionAndTargetOnTheSameUniformClock) {
  const auto dir = scratch();
  const Scene s = load_flume_scene(kExample).scene;
  const PaddleRunSummary r = run_paddle(s, dir.string());
  EXPECT_EQ(r.samples, 2001u);  // [0, 20] s every 0.01 s
  // H = 0.05 m, kd = 1.11: Biesel H/S = 1.082, so |X| reaches S/2 = 0.0231 m after the ramp.
  EXPECT_NEAR(r.max_X, 0.05 / 1.0817 / 2.0, 2e-4);
  EXPECT_GT(r.stats.steps, 0);
  const auto motion = read_csv((dir / "paddle.csv").string());
  EXPECT_EQ(motion.columns, (std::vector<std::string>{"t", "X", "U", "A", "X_cmd"}));
  EXPECT_EQ(motion.rows(), 2001u);
  EXPECT_NEAR(uniform_step(motion), 0.01, 1e-12);
  EXPECT_EQ(motion.values[1][0], 0.0);  // the paddle starts at rest
  const auto target = read_csv((dir / "target.csv").string());
  EXPECT_EQ(target.columns, (std::vector<std::string>{"t", "eta_paddle", "eta_g1", "eta_g2", "eta_g3"}));
  EXPECT_EQ(target.rows(), 2001u);
  // The far gauge is still calm while the ramp's front (group speed ~1.4 m/s) has not reached x = 8 m.
  EXPECT_EQ(target.values[target.column("eta_g3")][200], 0.0);
  // Spectrum of the target at the paddle after the ramp: Hm0 = 4 sqrt(H^2 / 8) = sqrt(2) H for a regular wave.
  const auto& eta = target.values[target.column("eta_paddle")];
  const std::vector<double> tail(eta.begin() + 500, eta.end());
  EXPECT_NEAR(analyse_record(tail, 0.01).spectral.Hm0, std::sqrt(2.0) * 0.05, 1e-4);
}

TEST(PaddleRun, LimitReachedDuringTheRunNamesTheKey) {
  // A soft, barely damped servo overshoots the command (|X| 0.023 m) past a 0.03 m limit that the command
  // itself respects: only the integration can find it.
  const auto dir = scratch();
  const Scene s = load_flume_scene(kExample, {"paddle.model=servo", "paddle.servo.omega_n=5", "paddle.servo.zeta=0.05",
                                              "paddle.stroke_limit=0.03"})
                      .scene;
  try {
    run_paddle(s, dir.string());
    FAIL();
  } catch (const wavegen::PaddleLimitError& e) {
    EXPECT_EQ(e.key(), "paddle.stroke_limit");
    EXPECT_GT(e.value(), 0.03);
  }
  EXPECT_GT(read_csv((dir / "paddle.csv").string()).rows(), 10u);  // the motion up to the violation
}

}  // namespace
}  // namespace sphflume::app
