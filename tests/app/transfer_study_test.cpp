// The transfer study's plan (tank, row, window) and its analysis of a gauge record, on synthetic records.
#include "app/transfer_study.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <wavegen/dispersion.hpp>
#include <wavegen/transfer_function.hpp>

#include "sphflume/coupling/flume_scene.hpp"

namespace sphflume::app {
namespace {

constexpr double pi = std::numbers::pi;

const char* kFlat = R"(
name = "flat"
[tank]
length = 10.0
height = 0.8
bed = [[0.0, 0.0], [10.0, 0.0]]
[fluid]
level = 0.5
[particles]
dx = 0.05
[time]
end = 1.0
[paddle]
[paddle.wave]
kind = "regular"
height = 0.04
period = 1.5
)";

Scene flat_scene() { return load_flume_scene_text(kFlat, "flat.toml").scene; }

std::string plan_error(const Scene& s) {
  try {
    plan_transfer_case(s, 1.5, 1, {});
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PlanTransferCase, PlacesTheRowBeyondTheNearFieldAndTheSpongeBeyondTheRow) {
  const Scene s = flat_scene();
  TransferOptions opt;
  opt.row_wavelengths = 0.5;
  const TransferCase c = plan_transfer_case(s, 1.5, 1, opt);
  const double k = wavegen::wavenumber(2 * pi / 1.5, 0.5, s.fluid.gravity);
  EXPECT_NEAR(c.k, k, 1e-12);
  EXPECT_NEAR(c.kd, k * 0.5, 1e-12);
  EXPECT_NEAR(c.stroke, 0.04 / wavegen::piston_height_to_stroke(k * 0.5), 1e-12);
  ASSERT_EQ(c.gauge_x.size(), 8u);
  EXPECT_NEAR(c.gauge_x.front(), 1.0, 1e-12);                           // 2 d
  EXPECT_NEAR(c.gauge_x[1] - c.gauge_x[0], c.wavelength / 16.0, 1e-12);  // half a wavelength in 8 steps
  ASSERT_TRUE(c.scene.damping);
  EXPECT_GT(c.scene.damping->x_start, c.gauge_x.back());
  // the sponge covers two wavelengths, lengthened by under a spacing to end the tank on the lattice
  const double dx = c.scene.numerics.dx;
  EXPECT_GE(c.scene.damping->x_end - c.scene.damping->x_start, 2.0 * c.wavelength - 1e-12);
  EXPECT_LT(c.scene.damping->x_end - c.scene.damping->x_start, 2.0 * c.wavelength + dx);
  EXPECT_NEAR(c.scene.tank.length / dx, std::round(c.scene.tank.length / dx), 1e-9);
  EXPECT_NEAR(c.scene.tank.length, c.scene.damping->x_end, 1e-12);
  EXPECT_EQ(c.scene.tank.bed.back().x, c.scene.tank.length);
  // The window opens after the ramp and the front have crossed the row.
  const double cg = wavegen::group_speed(1.5, 0.5, s.fluid.gravity);
  EXPECT_GT(c.t0, c.scene.paddle->wave.ramp_duration + c.gauge_x.back() / cg);
  EXPECT_NEAR(c.t1 - c.t0, 6 * 1.5, 1e-12);
  EXPECT_EQ(c.scene.time.end, c.t1);
  EXPECT_FALSE(c.scene.output.particles);
}

TEST(PlanTransferCase, TheDefaultRowSpansOneAndAHalfWavelengthsWithAGaugeEverySixteenth) {
  TransferOptions opt;
  const TransferCase c = plan_transfer_case(flat_scene(), 1.5, 1, opt);
  ASSERT_EQ(c.gauge_x.size(), 24u);
  EXPECT_NEAR(c.gauge_x.front(), 1.0, 1e-12);
  EXPECT_NEAR(c.gauge_x[1] - c.gauge_x[0], c.wavelength / 16.0, 1e-12);
  EXPECT_NEAR(c.gauge_x.back() - c.gauge_x.front(), 23.0 * c.wavelength / 16.0, 1e-12);
  EXPECT_GT(c.scene.damping->x_start, c.gauge_x.back());
  const double cg = wavegen::group_speed(1.5, 0.5, 9.81);
  EXPECT_GT(c.t0, c.scene.paddle->wave.ramp_duration + c.gauge_x.back() / cg);
}

TEST(PlanTransferCase, SteepnessSetsTheHeightAndTheSecondHarmonicRowSpansHalfABeat) {
  TransferOptions opt;
  opt.steepness = 0.01;
  opt.second_harmonic = true;
  const TransferCase c = plan_transfer_case(flat_scene(), 2.0, 2, opt);
  EXPECT_NEAR(c.height, 0.01 * c.wavelength, 1e-12);
  const double k2 = wavegen::wavenumber(2 * c.omega, 0.5, 9.81);
  ASSERT_EQ(c.gauge_x.size(), 16u);
  EXPECT_NEAR(c.gauge_x.back() - c.gauge_x.front(), std::max(c.wavelength / 2, pi / std::abs(k2 - 2 * c.k)), 1e-9);
  EXPECT_EQ(std::get<wavegen::RegularWave>(c.scene.paddle->wave.wave).order, 2);
}

// A small-steepness sweep: the short waves get a lower height, and the spacing follows it at the same
// h / dx (the acceptance asks for 8 particles per height).
TEST(PlanTransferCase, MaxSteepnessCapsTheHeightAndPerHeightSetsTheSpacing) {
  const Scene s = flat_scene();
  const double h_over_dx = s.numerics.h / s.numerics.dx;
  TransferOptions opt;
  opt.max_steepness = 0.02;
  opt.per_height = 8.0;
  const double given = std::get<wavegen::RegularWave>(s.paddle->wave.wave).height;
  for (double kd : {0.5, 2.5}) {
    const double T = periods_for_kd(s, kd, kd, 1).front();
    const TransferCase c = plan_transfer_case(s, T, 1, opt);
    EXPECT_NEAR(c.height, std::min(given, 0.02 * c.wavelength), 1e-12) << kd;
    EXPECT_NEAR(c.scene.numerics.dx, c.height / 8.0, 1e-12);
    EXPECT_NEAR(c.scene.numerics.h / c.scene.numerics.dx, h_over_dx, 1e-12);
    EXPECT_NEAR(c.stroke, c.height / wavegen::piston_height_to_stroke(c.kd), 1e-12);
  }
  EXPECT_LT(plan_transfer_case(s, periods_for_kd(s, 2.5, 2.5, 1).front(), 1, opt).height, given);
  opt.per_height = 400.0;  // dx = 0.1 mm: refused before anything is built
  try {
    plan_transfer_case(s, 2.0, 1, opt);
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("option --per-height = 400"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed at most 5e7"), std::string::npos) << e.what();
  }
}

// The scene as written has 0.8 spacings per height (H = 0.04 m, dx = 0.05 m); the study checks each planned
// period, whose height and spacing --per-height and --max-steepness may have replaced.
TEST(PlanTransferCase, WarnsOfFewParticlesPerHeightForThePeriodAsPlanned) {
  const Scene s = flat_scene();
  const std::string coarse = few_particles_per_height_warning(plan_transfer_case(s, 1.5, 1, {}));
  EXPECT_NE(coarse.find("transfer: T = 1.5 s: H = 0.04 m is 0.8 spacings of dx = 0.05 m: "
                        "fewer than 5 particles per wave height"), std::string::npos) << coarse;
  TransferOptions opt;
  opt.per_height = 8.0;
  EXPECT_EQ(few_particles_per_height_warning(plan_transfer_case(s, 1.5, 1, opt)), "");
  opt.per_height = 4.9;
  EXPECT_NE(few_particles_per_height_warning(plan_transfer_case(s, 1.5, 1, opt)).find("is 4.9 spacings"),
            std::string::npos);
}

TEST(PlanTransferCase, RefusesASlopingBedOrNoPaddle) {
  Scene s = flat_scene();
  s.tank.bed = {{0.0, 0.0}, {10.0, 0.2}};
  EXPECT_NE(plan_error(s).find("tank.bed"), std::string::npos) << plan_error(s);
  s = flat_scene();
  s.paddle.reset();
  EXPECT_NE(plan_error(s).find("[paddle]"), std::string::npos) << plan_error(s);
}

TEST(PeriodsForKd, InvertsTheDispersionRelation) {
  const auto t = periods_for_kd(flat_scene(), 0.5, 2.5, 3);
  ASSERT_EQ(t.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(wavegen::wavenumber(2 * pi / t[i], 0.5, 9.81) * 0.5, 0.5 + i, 1e-9);
}

// A gauge record of a decaying wave with a bound and a free second harmonic, as gauges.csv would hold it.
CsvTable synthetic_record(const TransferCase& c, double h0, double decay, double bound, double free,
                          std::complex<double> reflection = 0.0) {
  CsvTable t;
  t.file = "gauges.csv";
  t.columns.push_back("t");
  t.values.emplace_back();
  const double k2 = wavegen::wavenumber(2 * c.omega, c.depth, 9.81);
  for (const auto& g : c.scene.gauges) {
    t.columns.push_back("eta_" + g.name);
    t.values.emplace_back();
  }
  using C = std::complex<double>;
  for (int i = 0; i * 0.01 <= c.t1 + 1e-9; ++i) {
    const double tt = i * 0.01;
    t.values[0].push_back(tt);
    t.lines.push_back(i + 2);
    for (std::size_t j = 0; j < c.gauge_x.size(); ++j) {
      const double x = c.gauge_x[j];
      const C e1 = 0.5 * h0 * (std::exp(-decay * x) * std::exp(C(0, c.omega * tt - c.k * x)) +
                               reflection * std::exp(decay * x) * std::exp(C(0, c.omega * tt + c.k * x)));
      const C e2 = bound * std::exp(C(0, 2 * c.omega * tt - 2 * c.k * x)) + free * std::exp(C(0, 2 * c.omega * tt - k2 * x));
      t.values[j + 1].push_back(std::real(e1 + e2));
    }
  }
  return t;
}

TEST(AnalyseTransferRun, MeasuresHeightDecayAndTheTwoSecondHarmonics) {
  TransferOptions opt;
  opt.second_harmonic = true;
  const TransferCase c = plan_transfer_case(flat_scene(), 2.0, 1, opt);
  const double h0 = 0.05, decay = 0.02;
  const TransferPoint p = analyse_transfer_run(c, synthetic_record(c, h0, decay, 0.002, 0.0008));
  double mean = 0;
  for (double x : c.gauge_x) mean += h0 * std::exp(-decay * x) / c.gauge_x.size();
  EXPECT_NEAR(p.h_sph, mean, 1e-6);
  EXPECT_NEAR(p.decay_per_m, decay, 1e-6);
  EXPECT_NEAR(p.h_at_paddle, h0, 1e-6);
  EXPECT_NEAR(p.bound_sph, 0.002, 1e-6);
  EXPECT_NEAR(p.free_sph, 0.0008, 1e-6);
  EXPECT_NEAR(p.ratio, p.h_sph / c.height, 1e-12);
}

// row.csv: each gauge's height and the incident-plus-reflected fit, which for a record made of exactly
// those two waves must agree with it and with |A1(x)| at every gauge (the partial standing wave's envelope).
TEST(AnalyseTransferRun, RowCsvHoldsEachGaugesHeightAndTheSplitsFit) {
  TransferOptions opt;
  opt.row_wavelengths = 1.0;
  const TransferCase c = plan_transfer_case(flat_scene(), 1.5, 1, opt);
  const double h0 = 0.04, decay = 0.03;
  const std::complex<double> refl = std::polar(0.1, 0.7);
  const TransferPoint p = analyse_transfer_run(c, synthetic_record(c, h0, decay, 0.0, 0.0, refl));
  EXPECT_NEAR(p.reflection, 0.1, 1e-6);
  const std::string path = ::testing::TempDir() + "/row.csv";
  write_row_csv(c, p, path);
  const CsvTable row = read_csv(path);
  ASSERT_EQ(row.rows(), c.gauge_x.size());
  for (std::size_t j = 0; j < c.gauge_x.size(); ++j) {
    const double x = c.gauge_x[j];
    // the wave as written in synthetic_record, at t = 0
    const std::complex<double> a = 0.5 * h0 * (std::exp(std::complex<double>(-decay, -c.k) * x) +
                                               refl * std::exp(std::complex<double>(decay, c.k) * x));
    EXPECT_NEAR(row.values[row.column("x")][j], x, 1e-5);
    EXPECT_NEAR(row.values[row.column("H")][j], 2.0 * std::abs(a), 1e-6) << j;
    EXPECT_NEAR(row.values[row.column("H_fit")][j], 2.0 * std::abs(a), 1e-6) << j;
  }
}

// A run that stopped inside the window (an instability) is analysed over what its record holds, if that
// is at least 3 periods; less is refused with the times.
CsvTable truncated(CsvTable t, double t_end) {
  std::size_t n = 0;
  while (n < t.rows() && t.values[0][n] <= t_end) ++n;
  for (auto& col : t.values) col.resize(n);
  t.lines.resize(n);
  return t;
}

TEST(AnalyseTransferRun, ARecordEndingInsideTheWindowIsAnalysedIfItHoldsThreePeriods) {
  const TransferCase c = plan_transfer_case(flat_scene(), 1.5, 1, {});
  const CsvTable full = synthetic_record(c, 0.04, 0.01, 0.0, 0.0);
  const TransferPoint p = analyse_transfer_run(c, truncated(full, c.t0 + 3.2 * c.period));
  EXPECT_NEAR(p.h_at_paddle, 0.04, 1e-5);
  EXPECT_NEAR(p.decay_per_m, 0.01, 1e-4);
  try {
    analyse_transfer_run(c, truncated(full, c.t0 + 2.5 * c.period));
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than 3 periods"), std::string::npos) << e.what();
  }
  TransferOptions two;
  two.analysis_periods = 2.0;  // the shortest window the option allows is complete at 2 periods
  const TransferCase c2 = plan_transfer_case(flat_scene(), 1.5, 1, two);
  EXPECT_NEAR(analyse_transfer_run(c2, synthetic_record(c2, 0.04, 0.0, 0.0, 0.0)).h_sph, 0.04, 1e-5);
}

TEST(AnalyseTransferRun, ADryGaugeInTheWindowNamesItsColumnAndLine) {
  const TransferCase c = plan_transfer_case(flat_scene(), 1.5, 1, {});
  CsvTable t = synthetic_record(c, 0.04, 0.0, 0.0, 0.0);
  const std::size_t i = t.rows() - 3;
  t.values[3][i] = NAN;
  try {
    analyse_transfer_run(c, t);
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("eta_r02"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(":" + std::to_string(t.lines[i])), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sphflume::app
