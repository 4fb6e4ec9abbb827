// [paddle.wave] kind = "motion" and kind = "record": the file read row by row, its faults named by line, and
// the motion the paddle then follows.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include <gtest/gtest.h>
#include <wavegen/dispersion.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/wavemaker.hpp>

#include "coupling/paddle_tank_scene.hpp"
#include "io/scene_error_of.hpp"
#include "sphflume/coupling/flume_scene.hpp"

namespace sphflume {
namespace {

// The paddle tests' tank with an empty [paddle] and a [paddle.wave] a test appends its keys to; the run is made
// 30 s long (kRun) so that the records fit it.
const std::string kTank = std::string(testing::kPaddleTank) + "[paddle]\n[paddle.wave]\n";
const std::vector<std::string> kRun = {"time.end=30"};

LoadedScene load(const std::string& text) { return load_flume_scene_text(text, "scene.toml", kRun); }

constexpr double kPi = 3.14159265358979323846;

// A file in the test's temporary folder.
std::string write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sphflume_file_wave_test";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// A laboratory paddle log in centimetres, starting at 5 s: X = 2 (1 - cos w (t - 5)) cm, at rest at both ends.
std::string paddle_log(double T = 1.5, int periods = 12, double dt = 0.05) {
  std::string s = "time_s,stroke_cm\n";
  for (double t = 0.0; t <= periods * T + 1e-9; t += dt)
    s += std::to_string(5.0 + t) + "," + std::to_string(2.0 * (1.0 - std::cos(2.0 * kPi * t / T))) + "\n";
  return s;
}

std::string motion_scene(const std::string& file, const std::string& extra = "") {
  return kTank + "kind = \"motion\"\nfile = \"" + file + "\"\ntime_column = \"time_s\"\ncolumn = \"stroke_cm\"\n" + extra;
}

std::string error_of(const std::string& text) {
  return testing::scene_error_of(text, "scene.toml", kRun, flume_sections());
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(FileWave, AMotionLogInCentimetresWithATimeOffsetIsFollowedInMetresFromRest) {
  const std::string f = write_file("log.csv", paddle_log());
  const auto ls = load(motion_scene(f, "scale = 0.01\ntime_offset = 5.0\n"));
  const auto& m = std::get<wavegen::MeasuredMotion>(ls.scene.paddle->wave.wave);
  EXPECT_NEAR(m.t.front(), 0.0, 1e-9);
  EXPECT_NEAR(m.peak_period, 1.5, 0.02);
  const wavegen::WavemakerCommand cmd(ls.scene.paddle->wave);
  for (double t : {0.4, 3.3, 10.1})
    EXPECT_NEAR(cmd.displacement(t), 0.02 * (1.0 - std::cos(2.0 * kPi * t / 1.5)), 2e-5) << t;
  EXPECT_EQ(cmd.displacement(40.0), cmd.displacement(18.0 + 1e-6));  // stands still after the last sample
  for (const auto& w : ls.warnings) EXPECT_FALSE(has(w, "centimetres")) << w;
}

TEST(FileWave, CentimetresReadAsMetresAreWarnedAbout) {
  const std::string f = write_file("log_cm.csv", paddle_log());
  const auto ls = load(motion_scene(f));
  bool warned = false;
  for (const auto& w : ls.warnings) warned |= has(w, "paddle.wave.scale") && has(w, "centimetres");
  EXPECT_TRUE(warned);
}

TEST(FileWave, ARowThatIsNotANumberIsNamedByItsLine) {
  std::string log = paddle_log();
  // Line 7 of the file (header = line 1) gets an empty cell.
  std::size_t at = 0;
  for (int i = 0; i < 6; ++i) at = log.find('\n', at) + 1;
  log.replace(log.find(',', at) + 1, log.find('\n', at) - log.find(',', at) - 1, "nan");
  const std::string f = write_file("nan.csv", log);
  const std::string e = error_of(motion_scene(f, "scale = 0.01\n"));
  EXPECT_TRUE(has(e, "key 'paddle.wave.file'")) << e;
  EXPECT_TRUE(has(e, "nan.csv:7: a value is not a number")) << e;
}

TEST(FileWave, ARepeatedTimeAndAGapAreNamedByTheirLine) {
  const std::string rep = write_file("rep.csv", "time_s,stroke_cm\n0,0\n0.1,0.1\n0.2,0.2\n0.2,0.3\n0.3,0.1\n");
  const std::string e = error_of(motion_scene(rep, "scale = 0.01\n"));
  EXPECT_TRUE(has(e, "rep.csv:5: time 0.2 s is not after the previous row's 0.2 s")) << e;
  const std::string gap = write_file("gap.csv", "time_s,stroke_cm\n0,0\n0.1,0.1\n0.2,0.2\n0.9,0.3\n1.0,0.1\n");
  const std::string g = error_of(motion_scene(gap, "scale = 0.01\n"));
  EXPECT_TRUE(has(g, "key 'paddle.wave.max_gap'")) << g;
  EXPECT_TRUE(has(g, "gap.csv:5: a gap of 0.7 s after line 4")) << g;
}

TEST(FileWave, AMissingColumnListsTheColumnsThereAre) {
  const std::string f = write_file("cols.csv", paddle_log());
  const std::string e = error_of(kTank + "kind = \"motion\"\nfile = \"" + f + "\"\n");
  EXPECT_TRUE(has(e, "key 'paddle.wave.time_column' = \"t\": no such column")) << e;
  EXPECT_TRUE(has(e, "1 'time_s', 2 'stroke_cm'")) << e;
}

TEST(FileWave, AWhitespaceTableWithoutHeaderIsReadByColumnNumbers) {
  std::string log;
  for (double t = 0.0; t <= 18.0 + 1e-9; t += 0.05)
    log += std::to_string(t) + "  " + std::to_string(0.02 * (1.0 - std::cos(2.0 * kPi * t / 1.5))) + "\n";
  const std::string f = write_file("log.dat", "# paddle log, metres\n" + log);
  const auto ls = load(
      kTank + "kind = \"motion\"\nfile = \"" + f + "\"\ntime_column = \"1\"\ncolumn = \"2\"\n");
  EXPECT_NEAR(std::get<wavegen::MeasuredMotion>(ls.scene.paddle->wave.wave).peak_period, 1.5, 0.02);
}

TEST(FileWave, AVelocityThatIsNotTheDisplacementsSlopeIsWarnedAbout) {
  std::string log = "t,X,U\n";
  for (double t = 0.0; t <= 18.0 + 1e-9; t += 0.05) {
    const double w = 2.0 * kPi / 1.5;
    // U given in cm/s while X is in m: a hundred times too large.
    log += std::to_string(t) + "," + std::to_string(0.02 * (1.0 - std::cos(w * t))) + "," +
           std::to_string(2.0 * w * std::sin(w * t)) + "\n";
  }
  const std::string f = write_file("xu.csv", log);
  const auto ls = load(
      kTank + "kind = \"motion\"\nfile = \"" + f + "\"\nvelocity_column = \"U\"\n");
  bool warned = false;
  for (const auto& w : ls.warnings) warned |= has(w, "paddle.wave.velocity_column");
  EXPECT_TRUE(warned);
}

// A regular record H = 0.06 m, T = 1.6 s at x = 2 m, as the paddle would make it: eta = a cos(w t - k x).
std::string regular_record(double duration) {
  const double a = 0.03, w = 2.0 * kPi / 1.6, k = wavegen::wavenumber(w, 0.5);
  std::string s = "t,eta\n";
  for (double t = 0.0; t < duration; t += 0.02) s += std::to_string(t) + "," + std::to_string(a * std::cos(w * t - k * 2.0)) + "\n";
  return s;
}

TEST(FileWave, ARecordIsInvertedToThePaddleThatMakesItsHeight) {
  const std::string f = write_file("rec.csv", regular_record(60.0));
  const auto ls = load(kTank + "kind = \"record\"\nfile = \"" + f + "\"\ngauge_x = 2.0\nramp = 3.0\n");
  const PaddleScene& ps = *ls.scene.paddle;
  ASSERT_TRUE(ps.from_file.has_value());
  EXPECT_TRUE(ps.from_file->is_record);
  EXPECT_GT(ps.from_file->lead, 2.0 / 1.5);  // at least the travel time at the group speed (cg < 1.5 m/s here)
  const auto& m = std::get<wavegen::MeasuredMotion>(ps.wave.wave);
  EXPECT_NEAR(m.peak_period, 1.6, 0.03);
  // The stroke between the ramps: S = H / (H/S)(kd).
  const double kd = wavegen::wavenumber(2.0 * kPi / 1.6, 0.5) * 0.5;
  const double S = 0.06 / wavegen::piston_height_to_stroke(kd);
  const wavegen::WavemakerCommand cmd(ps.wave);
  double lo = 1e9, hi = -1e9;
  for (double t = ps.from_file->lead + 20.0; t < ps.from_file->lead + 30.0; t += 0.01)
    lo = std::min(lo, cmd.displacement(t)), hi = std::max(hi, cmd.displacement(t));
  EXPECT_NEAR(hi - lo, S, 0.02 * S);
}

TEST(FileWave, ARecordShorterThanThreePeakPeriodsIsRefused) {
  const std::string f = write_file("short.csv", regular_record(4.0));
  const std::string e = error_of(kTank + "kind = \"record\"\nfile = \"" + f + "\"\ngauge_x = 2.0\n");
  EXPECT_TRUE(has(e, "a record of at least 3 peak periods")) << e;
}

// Two periods of the 1.6 s wave above, at uneven times as if digitised, on a time axis 1.5% short.
std::string digitised_periods(double squeeze = 0.985) {
  const double w = 2.0 * kPi / 1.6, k = wavegen::wavenumber(w, 0.5), a = 0.03;
  std::string s = "t,eta\n";
  for (int i = 0; i < 40; ++i) {
    const double t = 0.08 * i + 0.02 * std::sin(1.7 * i);
    s += std::to_string(squeeze * t) + "," + std::to_string(a * std::cos(w * t - k * 2.0)) + "\n";
  }
  return s;
}

TEST(FileWave, AFewDigitisedPeriodsAreRepeatedOverTheRunAtTheirOwnPeriodStretched) {
  const std::string f = write_file("periods.csv", digitised_periods());
  const auto ls = load(kTank + "kind = \"record\"\nfile = \"" + f + "\"\ngauge_x = 2.0\nrecord_period = 1.6\nramp = 3.0\n");
  const PaddleFileWave& fw = *ls.scene.paddle->from_file;
  EXPECT_NEAR(fw.samples_period, 0.985 * 1.6, 1e-4);
  EXPECT_LT(fw.harmonic_residual, 1e-3);
  EXPECT_GE(fw.record_duration, 30.0);  // the whole run (time.end = 30 s)
  bool stretch_said = false;
  for (const auto& i : fw.issues) stretch_said |= i.key == "paddle.wave.period_search";
  EXPECT_TRUE(stretch_said);
  // The paddle makes the full wave long after the two periods the file holds.
  const double kd = wavegen::wavenumber(2.0 * kPi / 1.6, 0.5) * 0.5;
  const double S = 0.06 / wavegen::piston_height_to_stroke(kd);
  const wavegen::WavemakerCommand cmd(ls.scene.paddle->wave);
  double lo = 1e9, hi = -1e9;
  for (double t = fw.lead + 15.0; t < fw.lead + 25.0; t += 0.01)
    lo = std::min(lo, cmd.displacement(t)), hi = std::max(hi, cmd.displacement(t));
  EXPECT_NEAR(hi - lo, S, 0.02 * S);
}

TEST(FileWave, ARepeatedRecordNeedsAPeriodOfSamplesAndSamplesForItsHarmonics) {
  const std::string f = write_file("periods2.csv", digitised_periods(1.0));
  const std::string base = kTank + "kind = \"record\"\nfile = \"" + f + "\"\ngauge_x = 2.0\n";
  const std::string longer = error_of(base + "record_period = 4.0\n");
  EXPECT_TRUE(has(longer, "paddle.wave.record_period") && has(longer, "span 3.1")) << longer;
  const std::string many = error_of(base + "record_period = 1.6\nharmonics = 25\n");
  EXPECT_TRUE(has(many, "paddle.wave.harmonics") && has(many, "40 samples fit at most 19 harmonics")) << many;
}

TEST(FileWave, ARecordKeyUnderKindMotionIsAnUnknownKey) {
  const std::string f = write_file("log2.csv", paddle_log());
  const std::string e = error_of(motion_scene(f, "scale = 0.01\ngauge_x = 2.0\n"));
  EXPECT_TRUE(has(e, "gauge_x")) << e;
}

}  // namespace
}  // namespace sphflume
