// What `sphflume synthesise` writes: the record a gauge would show of a scene's wave input, against Stokes'
// second-order wave, and what it refuses.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/commands.hpp"
#include "app/csv_table.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kRegular = std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_regular_order1.toml";
const std::string kRecordScene = std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_record.toml";

std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / ("sphflume_synthesise_" + std::string(info->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The complex amplitude of eta at frequency f over a whole number of its periods.
double amplitude_at(const std::vector<double>& t, const std::vector<double>& eta, double f) {
  double c = 0.0, s = 0.0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    c += eta[j] * std::cos(2.0 * kPi * f * t[j]);
    s += eta[j] * std::sin(2.0 * kPi * f * t[j]);
  }
  return 2.0 * std::hypot(c, s) / static_cast<double>(t.size());
}

double mean(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}

SynthesiseRequest regular_request(const std::filesystem::path& out, int order) {
  SynthesiseRequest q;
  q.scene = kRegular;
  q.x = 2.0;
  q.duration = 15.0;  // 10 periods of 1.5 s
  q.dt = 0.01;
  q.order = order;
  q.out_file = out.string();
  return q;
}

// The refusal's message, or "accepted" when the command wrote its record; a refusal must leave no file.
std::string refusal_of(const SynthesiseRequest& q) {
  try {
    synthesise_command(q);
  } catch (const SceneError& e) {
    EXPECT_FALSE(std::filesystem::exists(q.out_file)) << "a refused record was written: " << q.out_file;
    return e.what();
  }
  return "accepted";
}

TEST(Synthesise, ALinearRegularWaveIsOneHarmonicOfHalfTheHeight) {
  const auto path = scratch() / "rec.csv";
  ASSERT_EQ(synthesise_command(regular_request(path, 1)), 0);
  const auto r = read_csv(path.string());
  ASSERT_EQ(r.columns, (std::vector<std::string>{"t", "eta"}));
  ASSERT_EQ(r.rows(), 1500u);
  EXPECT_NEAR(uniform_step(r), 0.01, 1e-9);
  const auto& t = r.values[0];
  const auto& eta = r.values[1];
  EXPECT_NEAR(amplitude_at(t, eta, 1.0 / 1.5), 0.025, 1e-9);
  EXPECT_NEAR(amplitude_at(t, eta, 2.0 / 1.5), 0.0, 1e-9);
  EXPECT_NEAR(mean(eta), 0.0, 1e-9);
}

TEST(Synthesise, ASecondOrderRegularWaveCarriesStokesBoundHarmonicAndSetDown) {
  const auto path = scratch() / "rec.csv";
  ASSERT_EQ(synthesise_command(regular_request(path, 2)), 0);
  const auto r = read_csv(path.string());
  const auto& t = r.values[0];
  const auto& eta = r.values[1];
  // H 0.05 m, T 1.5 s in 0.5 m of water: Stokes (1847) second harmonic k a^2 cosh kd (2 + cosh 2kd) / (4 sinh^3
  // kd) and the set-down under a uniform train -k a^2 / (2 sinh 2kd) (Longuet-Higgins & Stewart 1962).
  const double omega = 2.0 * kPi / 1.5, d = 0.5, g = 9.81, a = 0.025;
  double k = omega * omega / g;
  for (int i = 0; i < 100; ++i) k = omega * omega / (g * std::tanh(k * d));
  const double kd = k * d;
  const double a2 = k * a * a * std::cosh(kd) * (2.0 + std::cosh(2.0 * kd)) / (4.0 * std::pow(std::sinh(kd), 3));
  EXPECT_NEAR(amplitude_at(t, eta, 1.0 / 1.5), a, 1e-9);
  EXPECT_NEAR(amplitude_at(t, eta, 2.0 / 1.5), a2, 1e-3 * a2);
  EXPECT_NEAR(mean(eta), -k * a * a / (2.0 * std::sinh(2.0 * kd)), 1e-7);
  EXPECT_GT(a2, 0.05 * a);  // a bound harmonic the linear record has not
}

TEST(Synthesise, RefusesARecordShorterThanThreePeriodsAndWritesNothing) {
  const auto path = scratch() / "rec.csv";
  auto q = regular_request(path, 2);
  q.duration = 4.0;
  const std::string refusal = refusal_of(q);
  EXPECT_NE(refusal.find("--duration"), std::string::npos) << refusal;
}

TEST(Synthesise, RefusesASceneDrivenFromAFile) {
  const auto path = scratch() / "rec.csv";
  auto q = regular_request(path, 1);
  q.scene = kRecordScene;
  const std::string refusal = refusal_of(q);
  EXPECT_NE(refusal.find("paddle.wave.kind"), std::string::npos) << refusal;
}

TEST(Synthesise, RefusesASamplingThatAliasesTheSumFrequencies) {
  // JONSWAP Tp 1.5 s up to 3 fp = 2 Hz: the sum frequencies reach 4 Hz, past the 3.6 Hz Nyquist frequency of
  // dt = 0.14 s (which holds a tenth of the peak period).
  const auto path = scratch() / "rec.csv";
  SynthesiseRequest q;
  q.scene = std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_jonswap.toml";
  q.x = 2.0;
  q.sets = {"paddle.wave.n_components=20"};
  q.duration = 60.0;
  q.dt = 0.14;
  q.order = 2;
  q.out_file = path.string();
  const std::string refusal = refusal_of(q);
  EXPECT_NE(refusal.find("Nyquist"), std::string::npos) << refusal;
  q.order = 1;  // the linear record has no sum frequencies
  EXPECT_EQ(synthesise_command(q), 0);
}

}  // namespace
}  // namespace sphflume::app
