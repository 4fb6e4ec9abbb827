#include <wavegen/measured_motion.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/wavemaker.hpp>

using namespace sphflume::wavegen;

namespace {
// X = a (1 - cos w t) over whole periods: at rest at both ends, so the clamped spline's end slopes are exact.
MeasuredMotion rest_to_rest(double a, double T, int periods, int per_period, bool with_velocity) {
  MeasuredMotion m;
  const double w = 2.0 * pi / T;
  for (int j = 0; j <= periods * per_period; ++j) {
    const double t = j * T / per_period;
    m.t.push_back(t);
    m.X.push_back(a * (1.0 - std::cos(w * t)));
    if (with_velocity) m.U.push_back(a * w * std::sin(w * t));
  }
  return m;
}
}  // namespace

TEST(ClampedSpline, SlopesOfARestToRestQuarticToThirdOrder) {
  // x = t^2 (1 - t)^2 has zero slopes at both ends, as the clamped spline assumes.
  std::vector<double> t, x;
  for (int j = 0; j <= 50; ++j) t.push_back(j / 50.0), x.push_back(t.back() * t.back() * std::pow(1 - t.back(), 2));
  const auto d = clamped_spline_slopes(t, x);
  for (std::size_t j = 0; j < t.size(); ++j) {
    const double s = t[j];
    EXPECT_NEAR(d[j], 2 * s * (1 - s) * (1 - 2 * s), 2e-4) << s;
  }
}

TEST(MotionSpline, FollowsARestToRestMotionToFourthOrderInX) {
  const double a = 0.05, T = 1.5, w = 2.0 * pi / T;
  const MotionSpline s(rest_to_rest(a, T, 4, 40, false), 0.0);
  for (double t = 0.01; t < 6.0; t += 0.0731) {
    const Kinematics k = s(t);
    EXPECT_NEAR(k.X, a * (1 - std::cos(w * t)), 1e-5 * a) << t;
    EXPECT_NEAR(k.U, a * w * std::sin(w * t), 1e-3 * a * w) << t;
    EXPECT_NEAR(k.A, a * w * w * std::cos(w * t), 1e-2 * a * w * w) << t;
  }
}

TEST(MotionSpline, WithMeasuredVelocitiesItIsAHermiteSpline) {
  const double a = 0.05, T = 1.5, w = 2.0 * pi / T;
  const MotionSpline s(rest_to_rest(a, T, 4, 20, true), 0.0);
  for (double t = 0.01; t < 6.0; t += 0.0731) {
    EXPECT_NEAR(s(t).X, a * (1 - std::cos(w * t)), 1e-4 * a) << t;
    EXPECT_NEAR(s(t).U, a * w * std::sin(w * t), 5e-3 * a * w) << t;
  }
}

TEST(MotionSpline, StandsStillBeforeTheFirstSampleAndAfterTheLast) {
  MeasuredMotion m = rest_to_rest(0.05, 1.5, 2, 20, false);
  for (double& t : m.t) t += 1.0;
  m.X.back() = 0.02;  // ends away from where it started
  const MotionSpline s(m, 0.0);
  for (double t : {0.0, 0.5, 1.0}) {
    EXPECT_EQ(s(t).X, 0.0);
    EXPECT_EQ(s(t).U, 0.0);
  }
  for (double t : {4.0, 9.0}) {
    EXPECT_EQ(s(t).X, 0.02);
    EXPECT_EQ(s(t).U, 0.0);
    EXPECT_EQ(s(t).A, 0.0);
  }
}

TEST(MotionSpline, RampStartsAMovingRecordAtRestWithBoundedAcceleration) {
  // A record that starts at full speed: X = a sin(w t). With a ramp of one period the paddle starts and ends at
  // rest and its acceleration stays within a few times a w^2.
  const double a = 0.05, T = 1.5, w = 2.0 * pi / T;
  MeasuredMotion m;
  for (int j = 0; j <= 200; ++j) m.t.push_back(j * 0.03), m.X.push_back(a * std::sin(w * m.t.back()));
  const MotionSpline s(m, T);
  EXPECT_EQ(s(0.0).X, 0.0);
  EXPECT_NEAR(s(1e-9).U, 0.0, 1e-12);
  EXPECT_NEAR(s(6.0 - 1e-9).U, 0.0, 1e-6);
  double a_max = 0.0;
  for (double t = 0.0; t <= 6.0; t += 0.001) a_max = std::max(a_max, std::abs(s(t).A));
  EXPECT_LT(a_max, 3.0 * a * w * w);
  EXPECT_GT(a_max, 0.9 * a * w * w);
  // Between the ramps it is the record.
  EXPECT_NEAR(s(3.0).X, a * std::sin(w * 3.0), 1e-5);
}

TEST(MotionComponents, ARegularMotionMakesTheBieselHeightAtItsPeriod) {
  // X = (S/2) sin(w t) over 50 periods: linear theory makes H = (H/S) S, Hm0 = sqrt(2) H for a regular wave.
  const double S = 0.04, T = 1.5, d = 0.5, w = 2.0 * pi / T;
  MeasuredMotion m;
  for (int j = 0; j <= 50 * 30; ++j) m.t.push_back(j * T / 30), m.X.push_back(0.5 * S * std::sin(w * m.t.back()));
  const MeasuredMotion described = describe_motion(m, T, d, 9.81);
  const double H = piston_height_to_stroke(wavenumber(w, d) * d) * S;
  EXPECT_NEAR(described.peak_period, T, 0.01 * T);
  EXPECT_NEAR(described.height, std::sqrt(2.0) * H, 0.03 * std::sqrt(2.0) * H);  // the ramps take ~2 %
  EXPECT_LT(described.f_top, 3.0 / T);
}

TEST(MotionComponents, TheWavemakerCommandFollowsAMeasuredMotion) {
  WaveInput in;
  in.depth = 0.5;
  MeasuredMotion m = rest_to_rest(0.05, 1.5, 4, 40, false);
  in.wave = describe_motion(m, 0.0, in.depth, in.gravity);
  const WavemakerCommand cmd(in);
  const MotionSpline s(m, 0.0);
  for (double t : {0.3, 2.2, 5.9}) {
    EXPECT_EQ(cmd.displacement(t), s(t).X);
    EXPECT_EQ(cmd.velocity(t), s(t).U);
    EXPECT_EQ(cmd.acceleration(t), s(t).A);
  }
  EXPECT_EQ(characteristic_period(in), std::get<MeasuredMotion>(in.wave).peak_period);
  EXPECT_EQ(wave_order(in), 1);
}
