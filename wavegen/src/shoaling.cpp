#include "wavegen/shoaling.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "wavegen/dispersion.hpp"

namespace sphflume::wavegen {

namespace {

constexpr double kTwoRootThree = 3.4641016151377544;  // 2 sqrt 3 of Shuto's third law
constexpr double kDepthStep = 1e-3;                    // each step takes this fraction off the depth

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("shoaling: ") + what + " must be positive and finite, got " + std::to_string(v));
}

// The height at depth d1 that keeps Shuto's third invariant C, by Newton's method from the height H at the
// deeper d. Past U = 50 the invariant grows with H (1.5 sqrt(U) > 2 sqrt 3) and is convex in it, and at fixed H
// it grows with the depth (1.5 sqrt(U) > 5 sqrt 3), so H lies under the root: the first step lands above
// it and the rest fall to it from above, positive throughout.
double third_law_height(double C, double H, double period, double d1, double g) {
  const double d52 = std::pow(d1, 2.5);
  for (int it = 0; it < 50; ++it) {
    const double s = std::sqrt(g * H) * period / d1;  // sqrt(U)
    const double f = H * d52 * (s - kTwoRootThree) - C;
    const double df = d52 * (1.5 * s - kTwoRootThree);
    const double next = H - f / df;
    if (std::abs(next - H) <= 1e-14 * H) return next;
    H = next;
  }
  return H;
}

// One step of Shuto's laws from depth d to the shallower d1: the law the wave's Ursell number at d puts it in.
double shuto_step(double H, double period, double d, double d1, double g) {
  const double U = shuto_ursell_number(H, period, d, g);
  if (U < 30.0) return linear_shoaled_height(H, period, d, d1, g);
  if (U < 50.0) return H * std::pow(d / d1, 2.0 / 7.0);
  return third_law_height(shuto_1974_third_invariant(H, period, d, g), H, period, d1, g);
}

}  // namespace

double shuto_ursell_number(double height, double period, double depth, double g) {
  return g * height * period * period / (depth * depth);
}

double linear_shoaled_height(double H0, double period, double d0, double d, double g) {
  return H0 * std::sqrt(group_speed(period, d0, g) / group_speed(period, d, g));
}

double shuto_1974_third_invariant(double height, double period, double depth, double g) {
  return height * std::pow(depth, 2.5) * (std::sqrt(shuto_ursell_number(height, period, depth, g)) - kTwoRootThree);
}

double shuto_1974_shoaled_height(double H0, double period, double d0, double d, double g) {
  require_positive(H0, "the height H0");
  require_positive(period, "the period");
  require_positive(d0, "the depth d0");
  require_positive(d, "the depth d");
  if (d > d0) throw std::invalid_argument("shoaling: the depth d " + std::to_string(d) + " m is deeper than d0 " + std::to_string(d0) + " m");
  double H = H0;
  for (double depth = d0; depth > d;) {
    const double next = std::max(d, depth * (1.0 - kDepthStep));
    H = shuto_step(H, period, depth, next, g);
    depth = next;
  }
  return H;
}

double weggel_1972_breaker_index(double breaker_height, double period, double slope, double g) {
  const double a = 43.8 * (1.0 - std::exp(-19.0 * slope));
  const double b = 1.56 / (1.0 + std::exp(-19.5 * slope));
  return b - a * breaker_height / (g * period * period);
}

BreakerPoint shuto_weggel_breaker_point(double H0, double period, double d0, double slope, double g) {
  require_positive(H0, "the height H0");
  require_positive(period, "the period");
  require_positive(d0, "the depth d0");
  require_positive(slope, "the slope");
  // How far the height is past the breaker index: H / d - gamma_b(H), negative before the break.
  const auto excess = [&](double H, double depth) { return H / depth - weggel_1972_breaker_index(H, period, slope, g); };
  if (excess(H0, d0) >= 0.0)
    throw std::invalid_argument("shoaling: the wave H0 = " + std::to_string(H0) + " m is past the breaker index already at d0 = " + std::to_string(d0) + " m");
  double H = H0, depth = d0, e = excess(H0, d0);
  while (depth > 1e-6 * d0) {
    const double next = depth * (1.0 - kDepthStep);
    const double Hn = shuto_step(H, period, depth, next, g);
    const double en = excess(Hn, next);
    if (en >= 0.0) {  // crossed within the step: linear between its ends
      const double f = e / (e - en);
      return {depth + f * (next - depth), H + f * (Hn - H)};
    }
    H = Hn, depth = next, e = en;
  }
  throw std::invalid_argument("shoaling: the wave does not reach the breaker index");
}

}  // namespace sphflume::wavegen
