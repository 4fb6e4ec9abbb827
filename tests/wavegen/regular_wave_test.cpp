#include <wavegen/regular_wave.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/transfer_function.hpp>

using namespace sphflume::wavegen;

TEST(RegularWave, FirstOrderStroke) {
  const double H = 0.1, T = 2.0, d = 0.8, g = 9.81;
  const double kd = wavenumber(2 * pi / T, d, g) * d;
  const auto m = regular_paddle_motion(H, T, 1, 0.0, d, g);
  EXPECT_NEAR(2.0 * m.half_stroke, H / piston_height_to_stroke(kd), 1e-15);
  EXPECT_EQ(m.e2, 0.0);
  EXPECT_NEAR(m.displacement(0.25 * T), m.half_stroke, 1e-15);
  EXPECT_NEAR(m.velocity(0.0), m.omega * m.half_stroke, 1e-15);
}

TEST(RegularWave, MadsenSecondOrderAmplitudeMatchesFormula) {
  // kd = 0.5, d = 1, H = 0.05: e2 = H^2/(32 d) (3 cosh kd / sinh^3 kd - 2/m1)
  const double kd = 0.5, d = 1.0, H = 0.05;
  const double s = std::sinh(0.5), c = std::cosh(0.5);
  const double m1 = 4 * s * s / (std::sinh(1.0) + 1.0);  // 0.49931...
  EXPECT_NEAR(m1, 0.49933830, 1e-8);
  const double hand = H * H / 32.0 * (3 * c / (s * s * s) - 2 / m1);  // = 7.8125e-5 * (23.07... - 4.005...)
  EXPECT_NEAR(madsen_second_order_amplitude(H, kd, d), hand, 1e-15);
  EXPECT_NEAR(hand, 0.00155486223, 1e-11);  // evaluated by hand (calculator)
}

TEST(RegularWave, SecondOrderMotionHasSecondHarmonic) {
  const double H = 0.06, T = 3.0, d = 0.5, g = 9.81;
  const auto m = regular_paddle_motion(H, T, 2, 0.3, d, g);
  const double kd = wavenumber(2 * pi / T, d, g) * d;
  EXPECT_NEAR(m.e2, madsen_second_order_amplitude(H, kd, d), 1e-15);
  EXPECT_GT(m.e2, 0.0);
  // Fourier coefficient of sin(2 w t + 2 p) over one period recovers e2.
  const int n = 4000;
  double b2 = 0;
  for (int i = 0; i < n; ++i) {
    const double t = T * i / n;
    b2 += m.displacement(t) * std::sin(2 * (m.omega * t + m.phase));
  }
  EXPECT_NEAR(2.0 * b2 / n, m.e2, 1e-12);
  // velocity and acceleration are the derivatives
  const double t = 0.7, h = 1e-5;
  EXPECT_NEAR((m.displacement(t + h) - m.displacement(t - h)) / (2 * h), m.velocity(t), 1e-8);
  EXPECT_NEAR((m.velocity(t + h) - m.velocity(t - h)) / (2 * h), m.acceleration(t), 1e-7);
}

TEST(RegularWave, MicheAndUrsell) {
  EXPECT_NEAR(miche_breaking_height(10.0, 100.0), 1.42, 1e-12);  // deep water H/L = 1/7
  EXPECT_NEAR(ursell_number(0.1, 5.0, 0.5), 0.1 * 25 / 0.125, 1e-12);
  EXPECT_NEAR(second_order_ursell_limit(), 26.318945, 1e-6);
}
