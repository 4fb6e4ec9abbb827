#include <wavegen/paddle_ode.hpp>

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <wavegen/regular_wave.hpp>

using namespace sphflume::wavegen;

namespace {
WaveInput regular(double ramp, double T = 2.0) {
  WaveInput in;
  in.wave = RegularWave{0.05, T, 1, 0.0};
  in.depth = 0.5;
  in.ramp_duration = ramp;
  return in;
}
}  // namespace

TEST(PaddleOde, IdealFollowsTheCommandAndStartsAtRest) {
  PaddleSpec s;
  s.rtol = 1e-10;
  s.atol = 1e-12;
  const auto in = regular(4.0);
  PaddleIntegrator p(in, s);
  const auto s0 = p.advance_to(0.0);
  EXPECT_EQ(s0.X, 0.0);
  EXPECT_EQ(s0.U, 0.0);
  EXPECT_EQ(s0.A, 0.0);
  for (double t = 0.1; t <= 10.0; t += 0.1) {
    const auto st = p.advance_to(t);
    EXPECT_NEAR(st.X, p.command().displacement(t), 1e-9) << t;
  }
  EXPECT_EQ(p.method(), OdeMethod::adams);
}

TEST(PaddleOde, MeanPositionOverLongRunIsZero) {
  PaddleSpec s;
  const auto states = integrate(regular(5.0), s, 60.0, 0.02);
  ASSERT_EQ(states.size(), 3001u);
  double mean = 0;
  int n = 0;
  for (const auto& st : states)
    if (st.t >= 20.0 && st.t < 60.0) mean += st.X, ++n;
  mean /= n;
  EXPECT_NEAR(mean, 0.0, 1e-6);
}

TEST(PaddleOde, ServoMatchesAnalyticAmplitudeRatioAndPhaseLag) {
  const double wn = 20.0, zeta = 0.4, T = 2.0, w = 2 * pi / T;
  PaddleSpec s;
  s.model = PaddleModel::servo;
  s.omega_n = wn;
  s.zeta = zeta;
  s.rtol = 1e-11;
  s.atol = 1e-13;
  const auto in = regular(0.0, T);  // X_cmd = S/2 sin(w t)
  PaddleIntegrator p(in, s);
  const double half = regular_paddle_motion(0.05, T, 1, 0.0, 0.5, 9.81).half_stroke;
  // least-squares fit X = a sin wt + b cos wt over 5 periods after 15 s (transient e^-120)
  const int n = 5000;
  double ps = 0, pc = 0;
  for (int i = 0; i < n; ++i) {
    const double t = 15.0 + 5 * T * i / n;
    const auto st = p.advance_to(t);
    ps += st.X * std::sin(w * t);
    pc += st.X * std::cos(w * t);
  }
  const double a = 2 * ps / n, b = 2 * pc / n;
  const double ratio = std::hypot(a, b) / half, lag = std::atan2(-b, a);
  const double exact_ratio = wn * wn / std::hypot(wn * wn - w * w, 2 * zeta * wn * w);
  const double exact_lag = std::atan2(2 * zeta * wn * w, wn * wn - w * w);
  EXPECT_NEAR(ratio, exact_ratio, 1e-6);
  EXPECT_NEAR(lag, exact_lag, 1e-6);
  EXPECT_GT(exact_lag, 0.05);  // a real lag is being measured
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2e / %.2e", ratio - exact_ratio, lag - exact_lag);
  RecordProperty("ratio_and_lag_error", buf);
}

TEST(PaddleOde, StiffServoBdfTakesFarFewerStepsThanAdams) {
  PaddleSpec s;
  s.model = PaddleModel::servo;
  s.omega_n = 1e4;
  s.zeta = 0.7;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  EXPECT_EQ(resolve_method(s), OdeMethod::bdf);
  auto run = [&](OdeMethod m) {
    s.method = m;
    PaddleIntegrator p(regular(1.0), s);
    for (int i = 1; i <= 20; ++i) p.advance_to(0.1 * i);
    return p.stats();
  };
  const auto bdf = run(OdeMethod::bdf), adams = run(OdeMethod::adams);
  EXPECT_EQ(bdf.method, OdeMethod::bdf);
  EXPECT_EQ(adams.method, OdeMethod::adams);
  EXPECT_GT(bdf.steps, 0);
  EXPECT_GT(bdf.rhs_evals, bdf.steps);
  EXPECT_LT(10 * bdf.steps, adams.steps) << "bdf " << bdf.steps << " adams " << adams.steps;
  RecordProperty("bdf_steps", std::to_string(bdf.steps));
  RecordProperty("adams_steps", std::to_string(adams.steps));
}

TEST(PaddleOde, StrokeLimitIsEnforcedWithTheKey) {
  PaddleSpec s;
  s.stroke_limit = 0.02;  // the command reaches ~0.045 m
  PaddleIntegrator p(regular(2.0), s);
  try {
    for (int i = 1; i <= 100; ++i) p.advance_to(0.05 * i);
    FAIL() << "no PaddleLimitError";
  } catch (const PaddleLimitError& e) {
    EXPECT_EQ(e.key(), "paddle.stroke_limit");
    EXPECT_GT(e.value(), 0.02);
    EXPECT_NE(std::string(e.what()).find("paddle.stroke_limit"), std::string::npos);
  }
}

TEST(PaddleOde, VelocityLimitIsEnforcedWithTheKey) {
  PaddleSpec s;
  s.model = PaddleModel::servo;
  s.velocity_limit = 0.05;
  PaddleIntegrator p(regular(2.0), s);
  try {
    for (int i = 1; i <= 100; ++i) p.advance_to(0.05 * i);
    FAIL() << "no PaddleLimitError";
  } catch (const PaddleLimitError& e) {
    EXPECT_EQ(e.key(), "paddle.velocity_limit");
  }
}

TEST(PaddleOde, BadSpecIsRefusedAtConstruction) {
  PaddleSpec s;
  s.model = PaddleModel::servo;
  s.zeta = -0.1;
  EXPECT_THROW(PaddleIntegrator(regular(1.0), s), ValidationError);
  try {
    PaddleIntegrator p(regular(1.0), s);
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("paddle.servo.zeta"), std::string::npos);
  }
}

TEST(PaddleOde, AdvanceBackwardsThrows) {
  PaddleIntegrator p(regular(1.0), PaddleSpec{});
  p.advance_to(1.0);
  EXPECT_THROW(p.advance_to(0.5), std::invalid_argument);
}
