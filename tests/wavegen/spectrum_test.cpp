#include <wavegen/spectrum.hpp>

#include <cmath>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

namespace {
WaveInput jonswap_input(AmplitudeMode mode, std::uint64_t seed, Spacing spacing = Spacing::equal) {
  JonswapWave j;
  j.Hs = 0.12;
  j.Tp = 2.0;
  j.band.n_components = 300;
  j.band.f_min = 0.25;
  j.band.f_max = 2.0;
  j.band.amplitudes = mode;
  j.band.seed = seed;
  j.band.spacing = spacing;
  WaveInput in;
  in.wave = j;
  in.depth = 1.0;
  return in;
}
}  // namespace

TEST(Spectrum, PiersonMoskowitzIntegratesToHs2Over16) {
  const double Hs = 2.0, Tp = 8.0;
  // closed-form cumulative of 5/16 Hs^2 fp^4 f^-5 exp(-1.25 (fp/f)^4): Hs^2/16 exp(-1.25 (fp/f)^4)
  const double fp = 1 / Tp, f1 = 0.7 * fp, f2 = 1.9 * fp;
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += pierson_moskowitz_density(f1 + (i + 0.5) * (f2 - f1) / n, Hs, Tp) * (f2 - f1) / n;
  const double exact = Hs * Hs / 16 * (std::exp(-1.25 * std::pow(fp / f2, 4)) - std::exp(-1.25 * std::pow(fp / f1, 4)));
  EXPECT_NEAR(sum / exact, 1.0, 1e-8);
}

TEST(Spectrum, JonswapPeakAndNormalisation) {
  const double Hs = 0.1, Tp = 2.0;
  // enhancement at the peak is gamma, and the peak is at fp
  EXPECT_NEAR(jonswap_peak_enhancement(0.5, Tp, 3.3, 0.07, 0.09), 3.3, 1e-15);
  EXPECT_GT(jonswap_density(0.5, Hs, Tp), jonswap_density(0.49, Hs, Tp));
  EXPECT_GT(jonswap_density(0.5, Hs, Tp), jonswap_density(0.51, Hs, Tp));
  // gamma = 1 is Pierson-Moskowitz
  EXPECT_NEAR(jonswap_density(0.7, Hs, Tp, 1.0) / pierson_moskowitz_density(0.7, Hs, Tp), 1.0, 1e-9);
  // Goda's approximation of the normalisation, 1 - 0.287 ln gamma, within 1%
  const double ratio = jonswap_density(0.8, Hs, Tp) /
                       (pierson_moskowitz_density(0.8, Hs, Tp) * jonswap_peak_enhancement(0.8, Tp, 3.3, 0.07, 0.09));
  EXPECT_NEAR(ratio, 1 - 0.287 * std::log(3.3), 0.01);
}

TEST(Spectrum, ComponentVarianceEqualsDiscretisedM0) {
  const auto in = jonswap_input(AmplitudeMode::deterministic, 7);
  const auto c = wave_components(in);
  ASSERT_EQ(c.size(), 300u);
  const auto& j = std::get<JonswapWave>(in.wave);
  double m0_band = 0;  // midpoint rule of the same band
  const double norm = j.Hs * j.Hs / 16 / jonswap_unit_variance(j.Tp, j.gamma, j.sigma_a, j.sigma_b);
  for (const auto& w : c) {
    m0_band += norm * pierson_moskowitz_density(w.f, 1.0, j.Tp) *
               jonswap_peak_enhancement(w.f, j.Tp, j.gamma, j.sigma_a, j.sigma_b) * w.df;
  }
  EXPECT_NEAR(norm * pierson_moskowitz_density(0.6, 1.0, j.Tp) * jonswap_peak_enhancement(0.6, j.Tp, 3.3, 0.07, 0.09),
              jonswap_density(0.6, j.Hs, j.Tp), 1e-15);
  EXPECT_NEAR(component_variance(c) / m0_band, 1.0, 1e-12);
  // the band [fp/2, 4 fp] carries Hs^2/16 within 1%
  EXPECT_NEAR(component_variance(c) / (j.Hs * j.Hs / 16), 1.0, 0.01);
  // dispersion holds for each component
  for (const auto& w : c) EXPECT_NEAR(w.omega * w.omega, 9.81 * w.k * std::tanh(w.k * in.depth), 1e-12 * w.omega * w.omega);
}

TEST(Spectrum, StretchedSpacingCoversTheBand) {
  const auto c = wave_components(jonswap_input(AmplitudeMode::deterministic, 7, Spacing::stretched));
  double width = 0;
  for (const auto& w : c) width += w.df;
  EXPECT_NEAR(width, 1.75, 1e-12);
  EXPECT_LT(c.front().df, c.back().df);  // geometric: narrower bins at low f
  EXPECT_NEAR(c[10].df / c[10].f, c[200].df / c[200].f, 1e-12);
}

TEST(Spectrum, SeedReproducesAndChangesPhases) {
  const auto a = wave_components(jonswap_input(AmplitudeMode::deterministic, 42));
  const auto b = wave_components(jonswap_input(AmplitudeMode::deterministic, 42));
  const auto c = wave_components(jonswap_input(AmplitudeMode::deterministic, 43));
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].phase, b[i].phase);
    EXPECT_EQ(a[i].amplitude, b[i].amplitude);
    EXPECT_GE(a[i].phase, 0.0);
    EXPECT_LT(a[i].phase, 2 * pi);
    differ += a[i].phase != c[i].phase;
  }
  EXPECT_EQ(differ, 300);
}

TEST(Spectrum, RayleighAmplitudesDifferButKeepVarianceOnAverage) {
  const auto det = wave_components(jonswap_input(AmplitudeMode::deterministic, 5));
  const auto ray = wave_components(jonswap_input(AmplitudeMode::rayleigh, 5));
  int differ = 0;
  for (std::size_t i = 0; i < det.size(); ++i) {
    EXPECT_EQ(det[i].phase, ray[i].phase);  // same phases for one seed
    differ += std::abs(det[i].amplitude - ray[i].amplitude) > 1e-12 * det[i].amplitude;
  }
  EXPECT_EQ(differ, 300);
  // E[a^2] = 2 S df: the mean over 300 components is within 4 sigma of the target
  // (a^2/(2 S df) is exponential with unit mean; its sample mean over n = 300 has sigma 1/sqrt(300)).
  double mean_ratio = 0;
  for (std::size_t i = 0; i < det.size(); ++i) mean_ratio += std::pow(ray[i].amplitude / det[i].amplitude, 2);
  mean_ratio /= 300;
  EXPECT_NEAR(mean_ratio, 1.0, 4.0 / std::sqrt(300.0));
}

TEST(Spectrum, RegularInputIsOneComponent) {
  WaveInput in;
  in.wave = RegularWave{0.2, 2.0, 1, 0.5};
  const auto c = wave_components(in);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].amplitude, 0.1);
  EXPECT_DOUBLE_EQ(c[0].phase, 0.5);
}
