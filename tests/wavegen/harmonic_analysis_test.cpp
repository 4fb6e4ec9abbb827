#include "wavegen/harmonic_analysis.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "wavegen/dispersion.hpp"

namespace sphflume::wavegen {
namespace {

using C = std::complex<double>;
constexpr double pi = std::numbers::pi;

TEST(FitHarmonics, RecoversMeanAndTwoHarmonicsOfASyntheticRecord) {
  const double w = 2.0 * pi / 2.0;
  const C a1 = std::polar(0.05, 0.3), a2 = std::polar(0.004, -1.1);
  std::vector<double> t, x;
  for (int i = 0; i < 1000; ++i) {  // 10 periods at 0.02 s
    t.push_back(20.0 + 0.02 * i);
    x.push_back(-0.003 + std::real(a1 * std::exp(C(0, w * t.back()))) + std::real(a2 * std::exp(C(0, 2 * w * t.back()))));
  }
  const HarmonicFit f = fit_harmonics(t, x, w, 3);
  EXPECT_NEAR(f.mean, -0.003, 1e-12);
  EXPECT_NEAR(std::abs(f.amplitude[0] - a1), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(f.amplitude[1] - a2), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(f.amplitude[2]), 0.0, 1e-12);
  EXPECT_LT(f.residual_rms, 1e-12);
}

TEST(FitHarmonics, NoiseStaysInTheResidual) {
  const double w = 3.0;
  std::vector<double> t, x;
  for (int i = 0; i < 2000; ++i) {
    t.push_back(0.01 * i);
    x.push_back(0.02 * std::cos(w * t.back()) + 0.001 * std::cos(17.3 * t.back()));  // off-harmonic disturbance
  }
  const HarmonicFit f = fit_harmonics(t, x, w, 2);
  EXPECT_NEAR(std::abs(f.amplitude[0]), 0.02, 2e-5);
  EXPECT_NEAR(f.residual_rms, 0.001 / std::sqrt(2.0), 5e-5);
}

TEST(FitHarmonics, RefusesTooFewOrBadSamples) {
  EXPECT_THROW(fit_harmonics({0, 1}, {0, 1}, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(fit_harmonics({0, 1, 2, 3}, {0, 1, NAN, 3}, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(fit_harmonics({0, 1, 2, 3}, {0, 1, 2, 3}, 0.0, 1), std::invalid_argument);
}

TEST(SplitSecondHarmonic, SeparatesBoundAndFreeWavesAlongARow) {
  const double d = 0.3, w = 2.0 * pi / 2.0, k1 = wavenumber(w, d), k2 = wavenumber(2 * w, d);
  const C bound = std::polar(0.003, 0.4), free = std::polar(0.0012, 2.0);
  std::vector<double> x;
  std::vector<C> a2;
  for (int j = 0; j < 12; ++j) {
    x.push_back(0.6 + 0.4 * j);
    a2.push_back(bound * std::exp(C(0, -2 * k1 * x.back())) + free * std::exp(C(0, -k2 * x.back())));
  }
  const SecondHarmonicSplit s = split_second_harmonic(x, a2, k1, k2);
  EXPECT_NEAR(std::abs(s.bound - bound), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(s.free - free), 0.0, 1e-12);
  EXPECT_LT(s.residual_rms, 1e-12);
}

TEST(SplitSecondHarmonic, RefusesARowTooShortToTellTheWavesApart) {
  const double d = 0.3, w = pi, k1 = wavenumber(w, d), k2 = wavenumber(2 * w, d);  // beat length about 9 m
  EXPECT_THROW(split_second_harmonic({1.0, 1.2, 1.4}, {C(1), C(1), C(1)}, k1, k2), std::invalid_argument);
  EXPECT_THROW(split_second_harmonic({1.0, 5.0}, {C(1), C(1)}, k1, k2), std::invalid_argument);
}

// The transfer study's row: 8 gauges over half a wavelength from x = 1 m, kd = 2.5 in 0.5 m of water.
std::vector<double> half_wavelength_row(double k) {
  std::vector<double> x;
  for (int j = 0; j < 8; ++j) x.push_back(1.0 + 0.5 * (2 * pi / k) * j / 8);
  return x;
}

std::vector<C> damped_two_waves(const std::vector<double>& x, double k, C incident, C reflected, double beta) {
  std::vector<C> a;
  for (double xi : x) a.push_back(incident * std::exp(C(-beta * xi, -k * xi)) + reflected * std::exp(C(beta * xi, k * xi)));
  return a;
}

TEST(SplitIncidentReflected, RecoversBothWavesAndTheirDecay) {
  const double k = 5.0;
  const auto x = half_wavelength_row(k);
  const C incident = std::polar(0.02, 0.3), reflected = std::polar(0.001, 1.1);
  const auto s = split_incident_reflected(x, damped_two_waves(x, k, incident, reflected, 0.04), k);
  EXPECT_NEAR(s.decay, 0.04, 1e-7);
  EXPECT_NEAR(std::abs(s.incident - incident), 0.0, 1e-8);
  EXPECT_NEAR(std::abs(s.reflected - reflected), 0.0, 1e-8);
  EXPECT_LT(s.residual_rms, 1e-9);
  const auto a = damped_two_waves(x, k, incident, reflected, 0.04);
  for (std::size_t j = 0; j < x.size(); ++j) EXPECT_NEAR(std::abs(incident_reflected_amplitude(s, k, x[j]) - a[j]), 0.0, 1e-8);
}

// Why the split: a 5% reflection makes a straight line through ln |A1| over half a wavelength (one period
// of the reflection's envelope) report a decay off by as much as the decay itself.
TEST(SplitIncidentReflected, AReflectionBiasesTheLogLinearDecayButNotTheSplit) {
  const double k = 5.0, beta = 0.04;
  const auto x = half_wavelength_row(k);
  double worst_line = 0.0, worst_split = 0.0;
  for (int p = 0; p < 8; ++p) {
    const auto a = damped_two_waves(x, k, C(0.02), std::polar(0.001, p * pi / 4), beta);
    double mx = 0, my = 0, sxy = 0, sxx = 0;
    for (std::size_t j = 0; j < x.size(); ++j) mx += x[j] / x.size(), my += std::log(std::abs(a[j])) / x.size();
    for (std::size_t j = 0; j < x.size(); ++j)
      sxy += (x[j] - mx) * (std::log(std::abs(a[j])) - my), sxx += (x[j] - mx) * (x[j] - mx);
    worst_line = std::max(worst_line, std::abs(-sxy / sxx - beta));
    worst_split = std::max(worst_split, std::abs(split_incident_reflected(x, a, k).decay - beta));
  }
  EXPECT_GT(worst_line, 0.5 * beta);
  EXPECT_LT(worst_split, 1e-6);
}

TEST(SplitIncidentReflected, RefusesTooFewGaugesOrTooShortARow) {
  EXPECT_THROW(split_incident_reflected({1.0, 1.1}, {C(1), C(1)}, 5.0), std::invalid_argument);
  EXPECT_THROW(split_incident_reflected({1.0, 1.01, 1.02}, {C(1), C(1), C(1)}, 5.0), std::invalid_argument);
}

TEST(StokesSecondHarmonic, DeepWaterLimitIsKaSquaredOverTwoAndShallowWaterGrows) {
  const double a = 0.01, k = 2.0;
  EXPECT_NEAR(stokes_second_harmonic_amplitude(a, k, 20.0), k * a * a / 2.0, 1e-12);
  // Shallow: a2 -> 3 a^2 / (4 k^2 d^3) (the kd -> 0 limit of the same formula).
  const double d = 0.01;
  EXPECT_NEAR(stokes_second_harmonic_amplitude(a, k, d) / (3 * a * a / (4 * k * k * d * d * d)), 1.0, 1e-3);
}

}  // namespace
}  // namespace sphflume::wavegen
