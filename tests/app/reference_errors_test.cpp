// The reference errors of a run, on a run folder whose gauges.csv and run.json the test writes with known
// answers: a record shifted by a known lag, a pressure a known fraction above hydrostatic, measured points
// between gauges; a shoaled height against linear theory and Shuto's laws.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <wavegen/dispersion.hpp>
#include <wavegen/shoaling.hpp>

#include "app/reference_errors.hpp"
#include "app/run_json.hpp"
#include "sphflume/coupling/flume_scene.hpp"

namespace sphflume::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

class ReferenceErrors : public ::testing::Test {
 protected:
  // one folder per test: ctest runs the tests of this fixture side by side
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("sphflume_reference_errors_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  // A 0.5 m deep flat tank with a regular paddle wave (H 0.05 m, T 1.5 s), gauges at x = 2 and 4 m and a
  // sensor on the bed, and the test's references.
  // `bed`: the tank's bed key ("bed = [...]\n"), flat without.
  Scene scene(const std::string& references, const std::string& bed = "") {
    const std::string text = "name = \"r\"\n[tank]\nlength = 10.0\nheight = 0.8\n" + bed + "[fluid]\nlevel = 0.5\n"
                             "[particles]\ndx = 0.02\n[time]\nend = 20.0\n[gauges]\ninterval = 0.01\n"
                             "analysis_start = 10.0\nanalysis_end = 20.0\n[paddle]\n[paddle.wave]\nkind = \"regular\"\n"
                             "height = 0.05\nperiod = 1.5\n[[gauge]]\nname = \"g1\"\nx = 2.0\n[[gauge]]\nname = \"g2\"\n"
                             "x = 4.0\n[[pressure_sensor]]\nname = \"bed\"\nx = 2.0\nz = 0.0\n" + references;
    return load_flume_scene_text(text, (dir / "scene.toml").string()).scene;
  }
  // gauges.csv over 0-20 s: g1 a cosine of period 1.5 s lagging the record's by `lag`, g2 still, the bed
  // sensor at `p_factor` times rho0 g d; run.json with the gauges' statistics.
  void write_run(double lag, double p_factor) {
    std::ofstream csv(dir / "gauges.csv");
    csv << "t,eta_g1,eta_g2,p_bed\n";
    csv.precision(12);
    const double w = 2.0 * kPi / 1.5;
    for (int i = 0; i <= 2000; ++i) {
      const double t = 0.01 * i;
      csv << t << "," << 0.025 * std::cos(w * (t - lag)) << ",0," << p_factor * 1000.0 * 9.81 * 0.5 << "\n";
    }
    nlohmann::ordered_json j;
    j["wall_seconds"] = 12.5;
    j["particle_steps_per_second"] = 3e6;
    j["particles"] = {{"total", 1000}};
    j["steps"] = 400;
    j["gauges"]["g1"] = {{"x", 2.0}, {"mean", 0.002}, {"wave_height", 0.049}, {"period_height", 0.05}};
    j["gauges"]["g2"] = {{"x", 4.0}, {"mean", -0.002}, {"wave_height", 0.07}, {"period_height", 0.0}};
    std::ofstream(dir / "run.json") << j.dump(2);
  }
  nlohmann::json errors() {
    std::ifstream in(dir / "run.json");
    return nlohmann::json::parse(in)["errors"];
  }
};

TEST_F(ReferenceErrors, ARecordLaggedByATenthOfASecondReadsThatLag) {
  std::string rec = "t,eta\n";
  for (int i = 0; i <= 400; ++i) rec += std::to_string(0.05 * i) + "," + std::to_string(0.025 * std::cos(2.0 * kPi / 1.5 * 0.05 * i)) + "\n";
  const Scene s = scene("[[reference]]\nkind = \"record\"\ngauge = \"g1\"\nfile = \"" + file("rec.csv", rec) + "\"\n");
  write_run(0.1, 1.0);
  const auto out = evaluate_references(s, dir.string());
  ASSERT_EQ(out.size(), 1u);
  const auto e = errors();
  EXPECT_DOUBLE_EQ(e["wall_seconds"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(e["particle_steps_per_second"].get<double>(), 3e6);
  const auto& r = e["references"]["g1_record"];
  ASSERT_TRUE(r["compared"].get<bool>()) << r.dump();
  EXPECT_NEAR(r["lag"].get<double>(), 0.1, 0.005);
  EXPECT_NEAR(r["correlation"].get<double>(), std::cos(2.0 * kPi / 1.5 * 0.1), 0.005);
  // two cosines of amplitude a, phi apart: their difference has amplitude 2 a sin(phi / 2), RMS sqrt(2) a sin(phi / 2)
  EXPECT_NEAR(r["rms_error"].get<double>(), 0.025 * std::sqrt(2.0) * std::sin(kPi / 1.5 * 0.1), 2e-4);
  EXPECT_NEAR(r["wave_height_error"].get<double>(), 0.0, 0.01);
  EXPECT_NEAR(r["mean_error"].get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(r["window"][0].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(r["window"][1].get<double>(), 20.0, 1e-9);
}

TEST_F(ReferenceErrors, APressureOnePercentHighIsOnePercentHigh) {
  const Scene s = scene("[[reference]]\nkind = \"hydrostatic\"\nsensor = \"bed\"\n");
  write_run(0.0, 1.01);
  evaluate_references(s, dir.string());
  const auto r = errors()["references"]["bed_hydrostatic"];
  EXPECT_NEAR(r["mean_reference"].get<double>(), 1000.0 * 9.81 * 0.5, 1e-9);
  EXPECT_NEAR(r["mean_error"].get<double>(), 0.01, 1e-9);
  EXPECT_NEAR(r["rms_error_over_reference"].get<double>(), 0.01, 1e-9);
}

TEST_F(ReferenceErrors, PointsBetweenGaugesAreInterpolatedAndThoseOutsideLeftOut) {
  // g1 at x = 2 m: period height 0.05; g2 at 4 m: no period height, so its zero-crossing height 0.07
  const std::string pts = file("pts.txt", "# x H\n1.0 0.04\n2.0 0.06\n2.5 0.066\n3.5 0.1\n");
  const Scene s = scene("[[reference]]\nkind = \"points\"\nquantity = \"height\"\nfile = \"" + pts + "\"\nx_offset = 0.5\n"
                        "[[reference]]\nkind = \"points\"\nquantity = \"mean_level\"\nfile = \"" + pts + "\"\nnormalise = 0.04\n");
  write_run(0.0, 1.0);
  evaluate_references(s, dir.string());
  const auto e = errors()["references"];
  const auto& h = e["height_points"];
  // tank x 1.5 (outside), 2.5 (0.055 against 0.06), 3.0 (0.06 against 0.066), 4.0 (0.07 against 0.1)
  EXPECT_EQ(h["points"].get<int>(), 3);
  const double rms = std::sqrt((0.005 * 0.005 + 0.006 * 0.006 + 0.03 * 0.03) / 3.0);
  EXPECT_NEAR(h["rms_error"].get<double>(), rms, 1e-12);
  EXPECT_NEAR(h["rms_error_over_normal"].get<double>(), rms / 0.04, 1e-12);  // the offshore-most point's height
  EXPECT_NEAR(h["largest_error"]["x"].get<double>(), 4.0, 1e-12);
  EXPECT_NEAR(h["largest_reference"]["height"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(h["largest_sph"]["x"].get<double>(), 4.0, 1e-12);
  // the mean levels, +2 mm at x = 2 to -2 mm at x = 4, against the file's second column read as levels at
  // x = 2.0, 2.5 and 3.5 (no offset here; x = 1 lies outside)
  const auto& m = e["mean_level_points"];
  EXPECT_EQ(m["points"].get<int>(), 3);
  EXPECT_NEAR(m["x_range"][0].get<double>(), 2.0, 1e-12);
  const double rms_m = std::sqrt((0.058 * 0.058 + 0.065 * 0.065 + 0.101 * 0.101) / 3.0);
  EXPECT_NEAR(m["rms_error"].get<double>(), rms_m, 1e-12);
  EXPECT_NEAR(m["rms_error_over_normal"].get<double>(), rms_m / 0.04, 1e-12);
}

// g1 and g2 (2 m apart; L = 2.83 m at T = 1.5 s, d = 0.5 m) hold an incident wave and one a quarter its
// height travelling back, and the window holds whole periods of it: the row reads 0.25.
TEST_F(ReferenceErrors, ARowOfGaugesReadsTheReflectedWave) {
  const Scene s = scene("[[reference]]\nkind = \"reflection\"\ngauges = [\"g1\", \"g2\"]\nstart = 2.0\nend = 19.0\n");
  std::ofstream csv(dir / "gauges.csv");
  csv << "t,eta_g1,eta_g2,p_bed\n";
  csv.precision(12);
  const double w = 2.0 * kPi / 1.5, k = wavegen::wavenumber(w, 0.5);
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.01 * i;
    auto eta = [&](double x) { return 0.02 * std::cos(w * t - k * x) + 0.005 * std::cos(w * t + k * x + 0.7); };
    csv << t << "," << eta(2.0) << "," << eta(4.0) << ",0\n";
  }
  csv.close();
  std::ofstream(dir / "run.json") << "{}";
  const auto out = evaluate_references(s, dir.string());
  const auto r = errors()["references"]["reflection_g1"];
  ASSERT_TRUE(r["compared"].get<bool>()) << r.dump();
  EXPECT_NEAR(r["window"][1].get<double>(), 2.0 + 11 * 1.5 - 0.01, 1e-9);  // 11 whole periods from 2 s
  EXPECT_NEAR(r["reflection_coefficient"].get<double>(), 0.25, 2e-3);
  EXPECT_NEAR(r["height_incident"].get<double>(), 0.04, 2e-4);
  EXPECT_TRUE(std::filesystem::exists(dir / "reflection_reflection_g1.csv"));
}

// Gauge g2 at x = 4 m, at the top of a 1:5 slope, stands in 0.1 m of water, where the paddle's wave (0.05 m, 1.5 s from
// 0.5 m) is past Ursell number 50: Shuto's height is well above linear theory's, and a gauge 10% over it
// reads +10%.
TEST_F(ReferenceErrors, AShoaledHeightIsJudgedByLinearTheoryOrShutosLaws) {
  const Scene s = scene("[[reference]]\nkind = \"nonlinear_shoaling\"\ngauge = \"g2\"\n"
                        "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g2\"\n",
                        "bed = [[0.0, 0.0], [2.0, 0.0], [4.0, 0.4], [10.0, 0.4]]\n");
  write_run(0.0, 1.0);
  const double shuto = wavegen::shuto_1974_shoaled_height(0.05, 1.5, 0.5, 0.1);
  const double linear = wavegen::linear_shoaled_height(0.05, 1.5, 0.5, 0.1);
  nlohmann::ordered_json j;
  std::ifstream(dir / "run.json") >> j;
  j["gauges"]["g2"]["period_height"] = 1.1 * shuto;
  std::ofstream(dir / "run.json") << j.dump(2);
  evaluate_references(s, dir.string());
  const auto e = errors()["references"];
  const auto& n = e["g2_nonlinear_shoaling"];
  ASSERT_TRUE(n["compared"].get<bool>()) << n.dump();
  EXPECT_NEAR(n["depth"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(n["height_reference"].get<double>(), shuto, 1e-12);
  EXPECT_NEAR(n["height_error"].get<double>(), 0.1, 1e-12);
  EXPECT_GT(n["ursell_number"].get<double>(), 50.0);
  EXPECT_NEAR(e["g2_linear_shoaling"]["height_reference"].get<double>(), linear, 1e-12);
  EXPECT_GT(shuto / linear, 1.1);
}

TEST_F(ReferenceErrors, AShortWindowIsSaidNotToBeCompared) {
  const Scene s = scene("[[reference]]\nkind = \"linear_elevation\"\ngauge = \"g2\"\nstart = 5.0\nend = 5.05\n");
  write_run(0.0, 1.0);
  const auto out = evaluate_references(s, dir.string());
  EXPECT_NE(out[0].line.find("not compared: 6 samples"), std::string::npos) << out[0].line;
  EXPECT_FALSE(errors()["references"]["g2_linear_elevation"]["compared"].get<bool>());
}

// A run.json cut short (a killed run, a full disk) is named as such, not parsed into a JSON library's message.
TEST_F(ReferenceErrors, ARunJsonCutShortIsNamed) {
  std::ofstream(dir / "run.json") << "{\"status\": \"ok\", \"gaug";
  try {
    read_run_json(dir.string());
    FAIL() << "a run.json cut short parsed";
  } catch (const RunJsonError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "run.json").string() + ": not a whole run.json"), std::string::npos) << e.what();
  }
}

// g1's cosine (amplitude 0.025 m, period 1.5 s, at its crest at t = 0) first rises through half its amplitude
// at 5/6 of a period, t = 1.25 s; the bed sensor's constant pressure never rises through anything.
TEST_F(ReferenceErrors, AnArrivalIsTheFirstCrossingFromBelow) {
  const Scene s = scene("[[reference]]\nkind = \"arrival\"\ngauge = \"g1\"\nthreshold = 0.0125\narrival_time = 1.2\n"
                        "[[reference]]\nkind = \"arrival\"\nsensor = \"bed\"\nthreshold = 1e5\narrival_time = 1.0\n");
  write_run(0.0, 1.0);
  const auto out = evaluate_references(s, dir.string());
  const auto r = errors()["references"]["g1_arrival"];
  ASSERT_TRUE(r["compared"].get<bool>()) << r.dump();
  EXPECT_NEAR(r["arrival_sph"].get<double>(), 1.25, 1e-4);  // linear between samples 0.01 s apart
  EXPECT_NEAR(r["arrival_error"].get<double>(), 0.05, 1e-4);
  EXPECT_NEAR(r["arrival_relative_error"].get<double>(), 0.05 / 1.2, 1e-4);
  EXPECT_FALSE(errors()["references"]["bed_arrival"]["compared"].get<bool>());
  EXPECT_NE(out[1].line.find("p_bed never passes 1e+05 Pa from below"), std::string::npos) << out[1].line;
}

}  // namespace
}  // namespace sphflume::app
