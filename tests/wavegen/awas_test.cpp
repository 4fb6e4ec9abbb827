#include <wavegen/awas.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <wavegen/dispersion.hpp>
#include <wavegen/paddle_ode.hpp>
#include <wavegen/ramp.hpp>
#include <wavegen/target_elevation.hpp>

using namespace sphflume::wavegen;

TEST(Awas, CorrectionVelocityFormula) {
  // -G sqrt(g/d) (eta_m - eta_t): d = 0.4, g = 9.81 -> sqrt(24.525) = 4.952272
  EXPECT_NEAR(shallow_water_absorption_velocity(0.03, 0.01, 0.4, 9.81), -0.02 * std::sqrt(9.81 / 0.4), 1e-15);
  EXPECT_NEAR(shallow_water_absorption_velocity(0.03, 0.01, 0.4, 9.81, 0.5), -0.01 * 4.9522722, 1e-8);
}

TEST(Awas, ShallowWaterReflectionGrowsWithKd) {
  EXPECT_LT(awas_shallow_water_reflection(0.01), 1e-4);
  EXPECT_LT(awas_shallow_water_reflection(0.3), awas_shallow_water_reflection(0.6));
  const double kd5 = awas_kd_limit(0.05);
  EXPECT_NEAR(awas_shallow_water_reflection(kd5), 0.05, 1e-9);
  EXPECT_GT(kd5, 0.5);
  EXPECT_LT(kd5, 1.5);
}

namespace {
// Linear shallow-water tank with the gauge at the paddle: the outgoing wave is the target plus
// what the paddle's deviation from the ideal command radiates, (d/c)(U - U_target), plus the
// incoming wave re-reflected by the paddle face; the gauge sees outgoing + incoming.
struct SyntheticTank {
  double d, c, a_r, omega;
  const PaddleIntegrator* paddle = nullptr;
  TargetElevation target;
  double incoming(double t) const { return ramp_factor(t, 20.0) * a_r * std::cos(omega * t + 0.3); }
  double outgoing_error(double t, double U) const {  // outgoing - target
    return d / c * (U - paddle->command().velocity(t)) + incoming(t);
  }
  double measured(double t, double U) const { return target(0.0, t) + outgoing_error(t, U) + incoming(t); }
};

double residual_reflection(bool awas_on) {
  WaveInput in;
  in.wave = RegularWave{0.01, 10.0, 1, 0.0};
  in.depth = 0.5;  // kd = 0.14
  in.ramp_duration = 20.0;
  PaddleSpec s;
  s.model = PaddleModel::servo;
  s.omega_n = 2000.0;
  s.zeta = 0.7;
  s.rtol = 1e-9;
  s.atol = 1e-12;
  s.awas.enabled = awas_on;
  s.awas.drift_time_constant = 1000.0;
  PaddleIntegrator p(in, s);
  SyntheticTank tank{in.depth, std::sqrt(9.81 * in.depth), 0.005, 2 * pi / 9.0, &p, TargetElevation(in)};
  p.set_measured_eta([&](double t, double, double U) { return tank.measured(t, U); });
  double worst = 0;
  for (int i = 1; i <= 2000; ++i) {
    const double t = 0.05 * i;
    const auto st = p.advance_to(t);
    if (t > 60.0) worst = std::max(worst, std::abs(tank.outgoing_error(t, st.U)));
  }
  return worst / tank.a_r;
}
}  // namespace

TEST(Awas, CancelsSyntheticReflectedWave) {
  // Incoming wave of amplitude 5 mm (period 9 s) on a 10 s target wave in 0.5 m of water:
  // without absorption the paddle re-reflects it fully; with AWAS less than 1% is left.
  const double off = residual_reflection(false), on = residual_reflection(true);
  EXPECT_GT(off, 0.99);
  EXPECT_LT(on, 0.01);
  RecordProperty("residual_without_awas", std::to_string(off));
  RecordProperty("residual_with_awas", std::to_string(on));
}
