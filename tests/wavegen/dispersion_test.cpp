#include <wavegen/dispersion.hpp>

#include <cmath>

#include <gtest/gtest.h>

using namespace sphflume::wavegen;

TEST(Dispersion, ResidualBelow1e12OverKd1e3To50) {
  const double d = 2.0, g = 9.81;
  for (double kd = 1e-3; kd <= 50.0; kd *= 1.05) {
    const double k = kd / d;
    const double omega = std::sqrt(g * k * std::tanh(kd));
    const double ks = wavenumber(omega, d, g);
    EXPECT_LT(dispersion_residual(omega, ks, d, g), 1e-12) << "kd = " << kd;
    EXPECT_NEAR(ks / k, 1.0, 1e-11) << "kd = " << kd;
  }
}

TEST(Dispersion, DeepWaterWavelengthIsGT2Over2Pi) {
  const double T = 1.0, d = 100.0, g = 9.81;  // kd ~ 400
  EXPECT_NEAR(wavelength(T, d, g), g * T * T / (2.0 * pi), 1e-12);
  EXPECT_NEAR(phase_speed(T, d, g), g * T / (2.0 * pi), 1e-12);
  EXPECT_NEAR(group_speed(T, d, g), 0.5 * g * T / (2.0 * pi), 1e-12);
}

TEST(Dispersion, ShallowWaterSpeedIsSqrtGd) {
  const double d = 0.1, T = 200.0, g = 9.81;  // kd ~ 3e-3
  const double c0 = std::sqrt(g * d);
  EXPECT_NEAR(phase_speed(T, d, g) / c0, 1.0, 1e-5);
  EXPECT_NEAR(group_speed(T, d, g) / c0, 1.0, 1e-5);
}

TEST(Dispersion, TabulatedIntermediateValue) {
  // kd = 1: omega^2 d / g = tanh(1) = 0.7615941559557649; L = 2 pi d.
  const double d = 1.0, g = 9.81;
  const double omega = std::sqrt(g / d * std::tanh(1.0));
  EXPECT_NEAR(wavenumber(omega, d, g), 1.0, 1e-13);
  EXPECT_NEAR(wavelength(2.0 * pi / omega, d, g), 2.0 * pi, 1e-12);
  // n = (1 + 2/sinh 2)/2 = 0.77572056
  EXPECT_NEAR(group_velocity_ratio(1.0), 0.5 * (1.0 + 2.0 / std::sinh(2.0)), 1e-15);
  EXPECT_NEAR(group_velocity_ratio(1.0), 0.77572056, 1e-8);
}

TEST(Dispersion, RejectsNonPositiveInput) {
  EXPECT_THROW(wavenumber(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(wavenumber(1.0, -1.0), std::invalid_argument);
}
