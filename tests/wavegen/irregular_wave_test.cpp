#include <wavegen/irregular_wave.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/regular_wave.hpp>
#include <wavegen/transfer_function.hpp>

using namespace sphflume::wavegen;

namespace {
WaveComponent component(double f, double a, double phase, double d, double g = 9.81) {
  WaveComponent c;
  c.f = f;
  c.omega = 2 * pi * f;
  c.k = wavenumber(c.omega, d, g);
  c.amplitude = a;
  c.phase = phase;
  return c;
}
}  // namespace

TEST(IrregularWave, FirstOrderIsSumOfBieselStrokes) {
  const double d = 0.7;
  std::vector<WaveComponent> c{component(0.5, 0.02, 0.3, d), component(0.8, 0.01, 2.0, d)};
  const IrregularPaddleMotion m(c, d, 9.81, 1);
  const double t = 1.234;
  double x = 0;
  for (const auto& w : c) x += w.amplitude / piston_height_to_stroke(w.k * d) * std::sin(w.omega * t + w.phase);
  EXPECT_NEAR(m.evaluate(t).X, x, 1e-15);
}

TEST(IrregularWave, BoundPotentialIsStokesSecondOrderForOneComponent) {
  // Stokes: phi2 = 3/8 a^2 omega cosh 2k(z+d)/sinh^4 kd sin 2(kx - wt); B = 3 i omega a^2 cosh 2kd /(4 sinh^4 kd)
  const double d = 0.6;
  const auto c = component(0.7, 1.0, 0.0, d);
  const double kd = c.k * d;
  const auto B = bound_superharmonic_potential(c, c, d, 9.81);
  EXPECT_NEAR(B.real(), 0.0, 1e-12);
  EXPECT_NEAR(B.imag(), 3 * c.omega * std::cosh(2 * kd) / (4 * std::pow(std::sinh(kd), 4)), 1e-10 * std::abs(B));
}

TEST(IrregularWave, DepthFluxSuperharmonicOfOneComponentIsMadsen1971) {
  for (double kd_target : {0.3, 0.8, 1.5}) {
    const double d = 0.5, g = 9.81;
    const double omega = std::sqrt(g * kd_target / d * std::tanh(kd_target));
    const auto c = component(omega / (2 * pi), 0.02, 0.0, d, g);
    const auto xp = schaffer_superharmonic(c, c, d, g, SecondOrderProjection::depth_flux);
    // pair term Re(X+ a^2 e^{2iwt})/2 = e2 sin(2wt) => X+ a^2 / 2 = -i e2
    const double e2 = madsen_second_order_amplitude(2 * c.amplitude, c.k * d, d);
    const auto z = 0.5 * xp * c.amplitude * c.amplitude;
    EXPECT_NEAR(z.real(), 0.0, 1e-12 * std::abs(e2)) << kd_target;
    EXPECT_NEAR(-z.imag() / e2, 1.0, 1e-12) << kd_target;
  }
}

TEST(IrregularWave, ProgressiveProjectionTendsToMadsenInShallowWater) {
  const double d = 0.5, g = 9.81;
  double prev_err = 1.0;
  for (double kd_target : {0.8, 0.4, 0.2, 0.1}) {
    const double omega = std::sqrt(g * kd_target / d * std::tanh(kd_target));
    const auto c = component(omega / (2 * pi), 0.01, 0.0, d, g);
    const double e2 = madsen_second_order_amplitude(2 * c.amplitude, c.k * d, d);
    const auto z = 0.5 * schaffer_superharmonic(c, c, d, g) * c.amplitude * c.amplitude;
    const double err = std::abs(-z.imag() / e2 - 1.0);
    EXPECT_LT(err, prev_err) << kd_target;
    prev_err = err;
  }
  EXPECT_LT(prev_err, 0.01);  // within 1% at kd = 0.1
}

TEST(IrregularWave, SubharmonicIsHermitianAndSuperSymmetric) {
  const double d = 0.8, g = 9.81;
  const auto n = component(0.62, 1.0, 0.0, d), m = component(0.55, 1.0, 0.0, d);
  const auto pnm = schaffer_superharmonic(n, m, d, g), pmn = schaffer_superharmonic(m, n, d, g);
  EXPECT_NEAR(std::abs(pnm - pmn), 0.0, 1e-12 * std::abs(pnm));
  const auto snm = schaffer_subharmonic(n, m, d, g), smn = schaffer_subharmonic(m, n, d, g);
  EXPECT_NEAR(std::abs(snm - std::conj(smn)), 0.0, 1e-12 * std::abs(snm));
  EXPECT_GT(std::abs(snm), 0.0);
  EXPECT_EQ(schaffer_subharmonic(n, n, d, g), std::complex<double>(0.0));
}

TEST(IrregularWave, SecondOrderMotionOfOneComponentAddsPairTerm) {
  const double d = 0.5, g = 9.81;
  std::vector<WaveComponent> c{component(0.6, 0.02, 0.4, d)};
  const IrregularPaddleMotion m1(c, d, g, 1), m2(c, d, g, 2);
  const auto xp = schaffer_superharmonic(c[0], c[0], d, g);
  const std::complex<double> A = std::polar(0.02, 0.4);
  const double t = 0.9;
  const double expect = 0.5 * (xp * A * A * std::polar(1.0, 2 * c[0].omega * t)).real();
  EXPECT_NEAR(m2.evaluate(t).X - m1.evaluate(t).X, expect, 1e-15);
  // U and A are the time derivatives
  const double h = 1e-5;
  EXPECT_NEAR((m2.evaluate(t + h).X - m2.evaluate(t - h).X) / (2 * h), m2.evaluate(t).U, 1e-8);
  EXPECT_NEAR((m2.evaluate(t + h).U - m2.evaluate(t - h).U) / (2 * h), m2.evaluate(t).A, 1e-7);
  EXPECT_DOUBLE_EQ(m2.highest_frequency(), 1.2);
}

TEST(IrregularWave, TwoComponentDerivativesIncludeSubharmonic) {
  const double d = 0.5, g = 9.81;
  std::vector<WaveComponent> c{component(0.6, 0.02, 0.4, d), component(0.66, 0.015, 1.4, d)};
  const IrregularPaddleMotion m(c, d, g, 2);
  const double t = 3.3, h = 1e-5;
  EXPECT_NEAR((m.evaluate(t + h).X - m.evaluate(t - h).X) / (2 * h), m.evaluate(t).U, 1e-8);
  EXPECT_NEAR((m.evaluate(t + h).U - m.evaluate(t - h).U) / (2 * h), m.evaluate(t).A, 1e-7);
}

TEST(IrregularWave, TheSubharmonicWeightRisesFromHalfTheCutToTheCut) {
  EXPECT_EQ(subharmonic_weight(0.01, 0.0), 1.0);
  EXPECT_EQ(subharmonic_weight(0.0, 0.06), 0.0);
  EXPECT_EQ(subharmonic_weight(0.03, 0.06), 0.0);
  EXPECT_NEAR(subharmonic_weight(0.045, 0.06), 0.5, 1e-12);
  EXPECT_EQ(subharmonic_weight(0.06, 0.06), 1.0);
  EXPECT_EQ(subharmonic_weight(0.5, 0.06), 1.0);
  EXPECT_LT(subharmonic_weight(0.04, 0.06), subharmonic_weight(0.05, 0.06));
}
