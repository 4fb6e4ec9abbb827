// The laminar viscosity against an exact viscous decay: a row of Taylor-Green cells, u = U sin(kx) cos(kz),
// w = -U cos(kx) sin(kz), in a tank whose walls and free surface lie on the cells' edges (no normal flow there,
// no shear along them: slip walls and a flat surface). Without gravity (and c0 = 2 m/s, Mach 0.025), so that
// the cells' pressure field needs no free-surface displacement: with gravity the surface's adjustment to it
// sets off a slow oscillation that the projection picks up. Viscosity nu damps the cells as exp(-2 nu k^2 t)
// (nu laplacian u = -2 nu k^2 u; the nonlinear terms are balanced by the pressure). The cells' amplitude is the
// projection of the SPH velocity on their shape; the solver's own loss (the same run without any viscosity)
// is taken off.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/integrator.hpp"

namespace sphflume {
namespace {

constexpr double kLength = 1.0, kSpeed = 0.05, kStart = 0.2, kEnd = 2.0;

// The log-amplitude's least-squares decay rate over [kStart, kEnd] of the cells in a run with laminar
// viscosity nu (0: none, and no artificial viscosity either).
double taylor_green_decay_rate(double nu, double dx) {
  const Scene s = load_scene_text(R"(
[tank]
length = 1.0
height = 0.8
[fluid]
level = 0.5
gravity = 0.0
[particles]
dx = )" + std::to_string(dx) + R"(
[sph]
kernel = "wendland_c2"
h_over_dx = 1.75
xsph_epsilon = 0.0
[viscosity]
alpha = 0.0
laminar = )" + std::to_string(nu) + R"(
[boundary]
alpha = 0.0
layers = 4
[time]
end = 2.0
[eos]
c0 = 2.0
)", "taylor_green.toml").scene;
  Integrator it(s, build_flume(s));
  const double k = 2.0 * std::numbers::pi / kLength;  // two cells across the tank, one over its depth
  auto U = [k](double x, double z) { return std::sin(k * x) * std::cos(k * z); };
  auto W = [k](double x, double z) { return -std::cos(k * x) * std::sin(k * z); };
  Particles& P = it.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid) P.u[i] = kSpeed * U(P.x[i], P.z[i]), P.w[i] = kSpeed * W(P.x[i], P.z[i]);
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0, n = 0.0;
  while (it.time() < kEnd) {
    it.step();
    if (it.time() < kStart) continue;
    const Particles& Q = it.particles();
    double uv = 0.0, vv = 0.0;
    for (std::size_t i = 0; i < Q.size(); ++i) {
      if (Q.kind[i] != Kind::fluid) continue;
      const double Ui = U(Q.x[i], Q.z[i]), Wi = W(Q.x[i], Q.z[i]);
      uv += Q.u[i] * Ui + Q.w[i] * Wi;
      vv += Ui * Ui + Wi * Wi;
    }
    const double t = it.time(), y = std::log(uv / vv);
    st += t; sy += y; stt += t * t; sty += t * y; n += 1.0;
  }
  return -(n * sty - st * sy) / (n * stt - st * st);
}

// Within 10% at dx = 0.01 and closer at each halving of dx: the operator reads 0.981 of nu laplacian(u) on the
// lattice (tests/solver/viscous_stress_test.cpp), and half of it within 2h of the walls and the surface, which
// the fluid-pair term leaves out (measured: -18%, -9.0%, -6.7% at dx = 0.04, 0.02, 0.01).
TEST(LaminarViscosity, TaylorGreenCellsDecayAtTheExactRate) {
  const double nu = 5e-3, k = 2.0 * std::numbers::pi / kLength, exact = 2.0 * nu * k * k;
  double last_error = INFINITY;
  for (double dx : {0.04, 0.02, 0.01}) {
    const double r0 = taylor_green_decay_rate(0.0, dx), r = taylor_green_decay_rate(nu, dx);
    std::printf("dx = %g: amplitude decay rate %.4f 1/s without viscosity, %.4f with nu = %g: added %.4f, exact %.4f\n",
                dx, r0, r, nu, r - r0, exact);
    const double error = std::abs(r - r0 - exact);
    EXPECT_LT(error, last_error) << dx;
    last_error = error;
  }
  EXPECT_LT(last_error, 0.1 * exact);
}

}  // namespace
}  // namespace sphflume
