#include <wavegen/fourier.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>

using namespace sphflume::wavegen;

TEST(Fourier, ACosineIsOneBinOfHalfTheLength) {
  const int n = 60;
  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) x[j] = 0.3 * std::cos(2.0 * pi * 7 * j / n + 0.4);
  const auto c = real_fft(x);
  ASSERT_EQ(c.size(), 31u);
  EXPECT_NEAR(std::abs(c[7]), 0.3 * n / 2, 1e-12);
  EXPECT_NEAR(std::arg(c[7]), 0.4, 1e-12);
  EXPECT_NEAR(std::abs(c[6]), 0.0, 1e-12);
}

TEST(Fourier, InverseUndoesTheForwardTransformForOddAndEvenLengths) {
  for (int n : {16, 17}) {
    std::vector<double> x(n);
    for (int j = 0; j < n; ++j) x[j] = std::sin(0.7 * j * j) + 0.1 * j;
    const auto y = inverse_real_fft(real_fft(x), n);
    for (int j = 0; j < n; ++j) EXPECT_NEAR(y[j], x[j], 1e-13);
  }
}

TEST(Fourier, FriendlySizesHaveOnlyTwoThreeAndFive) {
  EXPECT_EQ(fft_friendly_size(7), 8);
  EXPECT_EQ(fft_friendly_size(31), 32);
  EXPECT_EQ(fft_friendly_size(61), 64);
  EXPECT_EQ(fft_friendly_size(1001), 1024);
  EXPECT_EQ(fft_friendly_size(121), 125);
  EXPECT_THROW(inverse_real_fft(std::vector<std::complex<double>>(3), 8), std::invalid_argument);
}
