#pragma once
// Smoothing kernels in 2D. Each kernel is a stateless type with inline W and dW/dr so the pair loop can be
// specialised on it at compile time. q = r/h, support radius 2h for both.
#include <cmath>
#include <numbers>

#include "sphflume/kern/branchless.hpp"

namespace sphflume {

enum class KernelKind { cubic_spline, wendland_c2 };

// Cubic spline, Monaghan & Lattanzio (1985), 2D normalisation 15/(7 pi h^2):
// W = a (2/3 - q^2 + q^3/2) on [0,1), a (2-q)^3/6 on [1,2).
struct CubicSpline {
  static constexpr const char* name = "cubic_spline";
  static constexpr double support = 2.0;  // in units of h
  static double norm(double h) { return 15.0 / (7.0 * std::numbers::pi * h * h); }
  static double W(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return norm(h) * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    if (q < 2.0) { const double t = 2.0 - q; return norm(h) * t * t * t / 6.0; }
    return 0.0;
  }
  // dW/dr divided by r (so that grad_i W_ij = dWdr_over_r * r_ij); finite at r -> 0.
  static double dWdr_over_r(double r, double h) {
    const double q = r / h;
    const double a = norm(h) / (h * h);
    if (q < 1.0) return a * (-2.0 + 1.5 * q);
    if (q < 2.0) { const double t = 2.0 - q; return -a * 0.5 * t * t / q; }
    return 0.0;
  }
  // W and dW/dr / r together for the pair loop, from q = r/h, 1/q, a = norm(h) and b = norm(h)/h^2 (both
  // hoisted by the caller). Written as W = a/6 ((2-q)^3 - 4 (1-q)_+^3), without a branch on q < 1: in a
  // disordered particle cloud that branch is a coin toss per pair, and its mispredictions cost more than the
  // extra multiplications.
  template <bool Lanes = false>
  static void W_and_F(double q, double inv_q, double a, double b, double& W, double& F) {
    const double t = clamp_below_at_zero<Lanes>(2.0 - q), s = clamp_below_at_zero<Lanes>(1.0 - q);
    const double t2 = t * t, s2 = s * s;
    W = a * (1.0 / 6.0) * (t2 * t - 4.0 * s2 * s);
    F = 0.5 * b * (4.0 * s2 - t2) * inv_q;
  }
};

// Wendland C2, Wendland (1995), 2D normalisation 7/(4 pi h^2): W = a (1 - q/2)^4 (2q + 1) on [0,2).
struct WendlandC2 {
  static constexpr const char* name = "wendland_c2";
  static constexpr double support = 2.0;
  static double norm(double h) { return 7.0 / (4.0 * std::numbers::pi * h * h); }
  static double W(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return norm(h) * t * t * t * t * (2.0 * q + 1.0);
  }
  // dW/dr = a * (-5 q) (1 - q/2)^3 / h, divided by r = q h.
  static double dWdr_over_r(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * norm(h) * t * t * t / (h * h);
  }
  // As CubicSpline::W_and_F (a = norm(h), b = norm(h)/h^2).
  template <bool Lanes = false>
  static void W_and_F(double q, double /*inv_q*/, double a, double b, double& W, double& F) {
    const double t = clamp_below_at_zero<Lanes>(1.0 - 0.5 * q), t3 = t * t * t;
    W = a * t3 * t * (2.0 * q + 1.0);
    F = -5.0 * b * t3;
  }
};

// The one place where a scene's kernel choice becomes a kernel type: f(CubicSpline{}) or f(WendlandC2{}),
// called once outside any particle loop, so that the loop inside f is compiled for that kernel.
template <class F>
decltype(auto) with_kernel(KernelKind k, F&& f) {
  if (k == KernelKind::wendland_c2) return f(WendlandC2{});
  return f(CubicSpline{});
}

}  // namespace sphflume
