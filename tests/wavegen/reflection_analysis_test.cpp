// Mansard & Funke's (1980) incident and reflected waves, on rows of synthetic gauges whose two waves are
// known: the reflection coefficient, the incident height, the direction (an incident wave alone reads no
// reflection, a reflected one alone no incident wave), and a spacing of half a wavelength left unresolved.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "wavegen/dispersion.hpp"
#include "wavegen/reflection_analysis.hpp"

namespace sphflume::wavegen {
namespace {

struct Component {
  double f, a_incident, a_reflected, phase_incident, phase_reflected;
};

// eta(x, t) = sum a_I cos(w t - k x + phi_I) + a_R cos(w t + k x + phi_R) over depth d, n samples dt apart.
std::vector<std::vector<double>> gauges(const std::vector<Component>& cs, const std::vector<double>& xs, double d,
                                        int n, double dt) {
  std::vector<std::vector<double>> out;
  for (double x : xs) {
    std::vector<double> r(static_cast<std::size_t>(n), 0.0);
    for (int j = 0; j < n; ++j)
      for (const auto& c : cs) {
        const double w = 2.0 * pi * c.f, k = wavenumber(w, d), t = j * dt;
        r[static_cast<std::size_t>(j)] += c.a_incident * std::cos(w * t - k * x + c.phase_incident) +
                                          c.a_reflected * std::cos(w * t + k * x + c.phase_reflected);
      }
    out.push_back(r);
  }
  return out;
}

TEST(ReflectionAnalysis, ARegularWaveOnABinGivesItsReflectionCoefficientAndHeight) {
  const double dt = 0.02, T = 1.6;
  const int n = 2000;  // 40 s: 25 periods, the wave on bin 25
  const auto recs = gauges({{1.0 / T, 0.05, 0.015, 0.3, 1.1}}, {2.0, 2.3, 2.75}, 0.5, n, dt);
  const auto r = mansard_funke_1980(recs, {2.0, 2.3, 2.75}, 0.5, dt, 0.3, 2.0);
  EXPECT_NEAR(r.Kr, 0.3, 1e-9);
  EXPECT_NEAR(r.Hm0_incident, 4.0 * std::sqrt(0.05 * 0.05 / 2.0), 1e-9);
  EXPECT_NEAR(r.Hm0_reflected, 4.0 * std::sqrt(0.015 * 0.015 / 2.0), 1e-9);
}

TEST(ReflectionAnalysis, TheDirectionIsRight) {
  const double dt = 0.02;
  const int n = 2000;
  const std::vector<double> xs{1.0, 1.4};
  const auto in = mansard_funke_1980(gauges({{0.625, 0.05, 0.0, 0.0, 0.0}}, xs, 0.5, n, dt), xs, 0.5, dt, 0.3, 2.0);
  EXPECT_LT(in.Kr, 1e-9);
  EXPECT_GT(in.Hm0_incident, 0.1);
  const auto back = mansard_funke_1980(gauges({{0.625, 0.0, 0.05, 0.0, 0.0}}, xs, 0.5, n, dt), xs, 0.5, dt, 0.3, 2.0);
  EXPECT_LT(back.Hm0_incident, 1e-9);
  EXPECT_NEAR(back.Hm0_reflected, 4.0 * std::sqrt(0.05 * 0.05 / 2.0), 1e-9);
}

// Goda & Suzuki (1976), two gauges: a sea of components on bins, each reflected by 0.4, read as 0.4 over the
// band, wherever the spacing resolves the bin.
TEST(ReflectionAnalysis, TwoGaugesReadASeasReflection) {
  const double dt = 0.05;
  const int n = 4096;
  const double df = 1.0 / (n * dt);
  std::vector<Component> sea;
  for (int k = 60; k <= 180; k += 6) sea.push_back({k * df, 0.01, 0.004, 0.37 * k, 1.9 * k});
  const std::vector<double> xs{3.0, 3.35};
  const auto r = mansard_funke_1980(gauges(sea, xs, 0.6, n, dt), xs, 0.6, dt, 0.25, 1.0);
  EXPECT_NEAR(r.Kr, 0.4, 1e-6);
  EXPECT_GT(r.bins_resolved, 100);
}

TEST(ReflectionAnalysis, GaugesHalfAWavelengthApartLeaveThatBinUnresolved) {
  const double dt = 0.02, d = 0.5, f = 0.625;
  const int n = 2000;
  const double L = 2.0 * pi / wavenumber(2.0 * pi * f, d);
  const std::vector<double> xs{1.0, 1.0 + 0.5 * L};
  const auto r = mansard_funke_1980(gauges({{f, 0.05, 0.01, 0.0, 0.0}}, xs, d, n, dt), xs, d, dt, 0.6, 0.65);
  ASSERT_EQ(r.f.size(), 3u);  // 0.60, 0.625, 0.65 Hz
  EXPECT_FALSE(r.resolved[1]);
  EXPECT_EQ(r.m0_incident, 0.0);
}

TEST(ReflectionAnalysis, RefusesWhatItCannotSolve) {
  const std::vector<double> one(100, 0.0);
  EXPECT_THROW(mansard_funke_1980({one}, {1.0}, 0.5, 0.02, 0.3, 2.0), std::invalid_argument);
  EXPECT_THROW(mansard_funke_1980({one, one}, {1.0, 1.0}, 0.5, 0.02, 0.3, 2.0), std::invalid_argument);
  EXPECT_THROW(mansard_funke_1980({one, std::vector<double>(99, 0.0)}, {1.0, 2.0}, 0.5, 0.02, 0.3, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace sphflume::wavegen
