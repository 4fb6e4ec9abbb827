#include "sphflume/solver/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

// Taking particles out (stability.leaked = "remove"): the arrays shrink, the grid indexes the new arrays at
// once (gauges read it before the next step), and the step-start copies stay with their particles.
TEST(Integrator, RemovedParticlesLeaveTheArraysTheGridAndTheStepStart) {
  const Scene s = load_scene_text(R"(
[tank]
length = 0.6
height = 0.4
[fluid]
level = 0.2
[particles]
dx = 0.02
[time]
end = 0.1
)", "i.toml").scene;
  Integrator it(s, build_flume(s));
  for (int k = 0; k < 3; ++k) it.step();
  const Particles& P = it.particles();
  const std::size_t n = P.size();
  std::map<int, double> x0_of_id;
  for (std::size_t i = 0; i < n; ++i) x0_of_id[P.id[i]] = P.x0[i];
  std::vector<std::size_t> out;
  std::set<int> gone;
  for (std::size_t i = 0; i < n && out.size() < 3; i += 37)
    if (P.kind[i] == Kind::fluid) { out.push_back(i); gone.insert(P.id[i]); }
  ASSERT_EQ(out.size(), 3u);
  it.remove_particles(out);

  ASSERT_EQ(P.size(), n - 3);
  for (const auto* v : {&P.z, &P.u, &P.w, &P.rho, &P.x0, &P.rho0, &P.ax, &P.c}) EXPECT_EQ(v->size(), n - 3);
  EXPECT_EQ(P.kind.size(), n - 3);
  const NeighbourGrid& g = it.grid();
  EXPECT_EQ(g.cell_start.back(), n - 3);
  for (std::size_t i = 0; i < P.size(); ++i) {
    EXPECT_EQ(gone.count(P.id[i]), 0u);
    EXPECT_EQ(g.cell_of[i], g.cell_index(P.x[i], P.z[i]));
    if (i > 0) {
      EXPECT_LE(g.cell_of[i - 1], g.cell_of[i]);
    }
  }
  it.restore_step_start();
  for (std::size_t i = 0; i < P.size(); ++i) EXPECT_DOUBLE_EQ(P.x[i], x0_of_id.at(P.id[i])) << P.id[i];
  it.step();  // and the run goes on
  EXPECT_EQ(P.size(), n - 3);
}

// A saved state whose grid does not index its particles (a damaged checkpoint) is refused before the pair
// sweep could read through it; the state as saved resumes.
TEST(Integrator, AStateWhoseGridDoesNotIndexItsParticlesIsRefused) {
  const Scene s = load_scene_text("[tank]\nlength = 0.6\nheight = 0.4\n[fluid]\nlevel = 0.2\n[particles]\ndx = 0.02\n"
                                  "[time]\nend = 0.1\n", "i.toml").scene;
  Integrator it(s, build_flume(s));
  it.step();
  const IntegratorState good = it.state();
  auto refusal = [&](IntegratorState bad) -> std::string {
    Integrator other(s, build_flume(s));
    try {
      other.resume(std::move(bad));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "resumed";
  };
  EXPECT_EQ(refusal(good), "resumed");
  IntegratorState past_end = good;
  past_end.cell_start[past_end.cell_start.size() / 2] = 1000000;
  EXPECT_NE(refusal(past_end).find("the neighbour grid's cell ranges"), std::string::npos) << refusal(past_end);
  IntegratorState wrong_cell = good;
  std::swap(wrong_cell.cell_of.front(), wrong_cell.cell_of.back());
  EXPECT_NE(refusal(wrong_cell).find("the neighbour grid's cell of particle"), std::string::npos) << refusal(wrong_cell);
}

// A square tank of side `tank` with one block of water [x0, x1] x [z0, z1], spacing dx, run to `end` with the
// fixed step dt by `integrator`.
Scene one_block_scene(const char* integrator, double tank, double x0, double x1, double z0, double z1, double dx,
                      double end, double dt) {
  char text[512];
  std::snprintf(text, sizeof text,
                "[tank]\nlength = %.17g\nheight = %.17g\n[[fluid.block]]\nx_min = %.17g\nx_max = %.17g\n"
                "z_min = %.17g\nz_max = %.17g\n[particles]\ndx = %.17g\n[time]\nend = %.17g\ndt = %.17g\n"
                "integrator = \"%s\"\n",
                tank, tank, x0, x1, z0, z1, dx, end, dt, integrator);
  return load_scene_text(text, "block.toml").scene;
}

// A lone fluid particle falling far from every wall: each integrator is second order, so under a constant
// acceleration it must give z0 - g t^2 / 2 and w = -g t to round-off after 100 fixed steps (a first-order
// update, such as the position advanced with the old velocity, is off by g t dt / 2 = 5e-4 m here).
TEST(Integrator, ALoneParticleFallsFreelyAsTheExactSolution) {
  for (const char* integrator : {"predictor_corrector", "symplectic"}) {
    const Scene s = one_block_scene(integrator, 1.0, 0.48, 0.50, 0.58, 0.60, 0.02, 0.1, 0.001);
    Integrator it(s, build_flume(s));
    std::size_t k = 0;
    while (it.particles().kind[k] != Kind::fluid) ++k;
    const int id = it.particles().id[k];
    const double z0 = it.particles().z[k], x0 = it.particles().x[k];
    for (int n = 0; n < 100; ++n) it.step(0.001);
    const Particles& P = it.particles();
    std::size_t j = 0;
    while (P.id[j] != id) ++j;
    const double t = it.time(), g = s.fluid.gravity;
    EXPECT_NEAR(t, 0.1, 1e-12) << integrator;
    EXPECT_NEAR(P.z[j], z0 - 0.5 * g * t * t, 1e-10) << integrator;
    EXPECT_NEAR(P.w[j], -g * t, 1e-10) << integrator;
    EXPECT_NEAR(P.x[j], x0, 1e-12) << integrator;
  }
}

// Order of accuracy where the acceleration depends on the state: a 0.1 m square of water collapsing in a box
// (pressure, artificial viscosity, XSPH, a dynamic wall), 0.02 s with fixed steps dt, dt/2, dt/4. For a
// scheme of order p the differences between successive halvings fall by 2^p: both integrators must show
// second order (a first-order update, such as the position advanced with the old velocity only, or the XSPH
// correction taken half at the step start, gives 2).
std::vector<double> collapse_positions(const char* integrator, double dt) {
  const Scene s = one_block_scene(integrator, 0.3, 0.0, 0.1, 0.0, 0.1, 0.01, 0.02, dt);
  Integrator it(s, build_flume(s));
  const int steps = static_cast<int>(std::lround(0.02 / dt));
  for (int n = 0; n < steps; ++n) it.step(dt);
  const Particles& P = it.particles();
  std::vector<double> by_id(2 * P.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    by_id[2 * P.id[i]] = P.x[i];
    by_id[2 * P.id[i] + 1] = P.z[i];
  }
  return by_id;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

TEST(Integrator, BothIntegratorsAreSecondOrderOnACollapsingColumn) {
  for (const char* integrator : {"predictor_corrector", "symplectic"}) {
    const double dt = 1e-4;
    const auto x1 = collapse_positions(integrator, dt), x2 = collapse_positions(integrator, dt / 2),
               x4 = collapse_positions(integrator, dt / 4);
    const double e1 = largest_difference(x1, x2), e2 = largest_difference(x2, x4);
    const double order = std::log2(e1 / e2);
    std::printf("%s: position differences %.3g, %.3g m: observed order %.2f\n", integrator, e1, e2, order);
    EXPECT_GT(e2, 0.0) << integrator;
    EXPECT_GT(order, 1.7) << integrator;
    EXPECT_LT(order, 2.5) << integrator;
  }
}

// A dynamic wall particle a does not move, so its continuity equation d rho_a / dt = sum_b m u_b . grad_b W_ab
// is the time derivative of its fluid kernel sum where the fluid moves with u (no XSPH): rho_a(t) - rho_a(0) = sum_b m [W_ab(t) - W_ab(0)], which
// comes back to zero when the water that left the wall returns. The collapsing column leaves the side wall
// above its falling surface. Under boundary.no_suction = "pressure" every wall keeps that identity (to the
// integration error); under the density floor the walls the water left are clamped at rho0 instead, and
// their densities keep what the floor added: the ratchet the pressure floor takes away.
double largest_kernel_sum_identity_error(const char* no_suction, double* largest_change) {
  char text[640];
  std::snprintf(text, sizeof text,
                "[tank]\nlength = 0.3\nheight = 0.3\n[[fluid.block]]\nx_min = 0.0\nx_max = 0.1\nz_min = 0.0\n"
                "z_max = 0.1\n[particles]\ndx = 0.01\n[time]\nend = 0.05\ndt = 1e-4\n"
                "[sph]\nxsph_epsilon = 0.0\n[boundary]\nno_suction = \"%s\"\n",
                no_suction);
  const Scene s = load_scene_text(text, "block.toml").scene;
  Integrator it(s, build_flume(s));
  auto by_id = [](const Particles& P) {
    std::map<int, std::size_t> m;
    for (std::size_t i = 0; i < P.size(); ++i) m[P.id[i]] = i;
    return m;
  };
  const Particles start = it.particles();
  for (int n = 0; n < 500; ++n) it.step(1e-4);
  const Particles& P = it.particles();
  const auto now = by_id(P), then = by_id(start);
  const double h = s.numerics.h;
  return with_kernel(s.numerics.kernel, [&](auto K) {
    double worst = 0.0, change = 0.0;
    for (const auto& [id, a] : now) {
      if (P.kind[a] == Kind::fluid) continue;
      const std::size_t a0 = then.at(id);
      double sum = 0.0;
      for (const auto& [jd, b] : now) {
        if (P.kind[b] != Kind::fluid) continue;
        const std::size_t b0 = then.at(jd);
        sum += P.mass * (K.W(std::hypot(P.x[a] - P.x[b], P.z[a] - P.z[b]), h) -
                         K.W(std::hypot(start.x[a0] - start.x[b0], start.z[a0] - start.z[b0]), h));
      }
      worst = std::max(worst, std::abs(P.rho[a] - start.rho[a0] - sum));
      change = std::max(change, std::abs(sum));
    }
    *largest_change = change;
    return worst;
  });
}

TEST(Integrator, UnderThePressureFloorAWallsDensityIsItsFluidKernelSumsChange) {
  double change_p = 0.0, change_d = 0.0;
  const double free = largest_kernel_sum_identity_error("pressure", &change_p);
  const double floored = largest_kernel_sum_identity_error("density", &change_d);
  std::printf("largest kernel-sum change %.3g / %.3g kg/m^3; identity error: pressure floor %.3g, density floor %.3g\n",
              change_p, change_d, free, floored);
  EXPECT_GT(change_p, 50.0);  // the water did leave walls (and reach others)
  EXPECT_LT(free, 0.01 * change_p);
  EXPECT_GT(floored, 0.1 * change_d);  // the floor's ratchet: walls keep what the clamp added
}

// mDBC walls (boundary.model = "mdbc") take their density from the fluid at every evaluation and keep nothing
// of their own: a collapsing column's run resumed with every wall density wiped to rho0 steps on bit for bit
// with the run that kept them. The integrated dynamic wall carries its history in its density, so the same
// wipe changes its next step (the check that the comparison can fail).
double largest_step_change_after_wiping_wall_densities(const char* model) {
  char text[512];
  std::snprintf(text, sizeof text,
                "[tank]\nlength = 0.3\nheight = 0.3\n[[fluid.block]]\nx_min = 0.0\nx_max = 0.1\nz_min = 0.0\n"
                "z_max = 0.1\n[particles]\ndx = 0.01\n[time]\nend = 0.05\ndt = 1e-4\n[boundary]\nmodel = \"%s\"\n",
                model);
  const Scene s = load_scene_text(text, "block.toml").scene;
  Integrator a(s, build_flume(s));
  for (int n = 0; n < 300; ++n) a.step(1e-4);
  IntegratorState wiped = a.state();
  for (std::size_t i = 0; i < wiped.rho.size(); ++i)
    if (wiped.kind[i] != Kind::fluid) wiped.rho[i] = s.fluid.rho0;
  Integrator b(s, build_flume(s));
  b.resume(std::move(wiped));
  a.step(1e-4);
  b.step(1e-4);
  double d = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i)
    if (a.particles().kind[i] == Kind::fluid) d = std::max(d, std::abs(a.particles().w[i] - b.particles().w[i]));
  return d;
}

TEST(Integrator, AMirroredWallsDensityIsTheFluidsAloneAndHoldsNoMemory) {
  EXPECT_EQ(largest_step_change_after_wiping_wall_densities("mdbc"), 0.0);
  EXPECT_GT(largest_step_change_after_wiping_wall_densities("dynamic"), 1e-6);
}

// A run of scene s resumed from a's state(), stepped beside a `steps` times: the two runs to compare.
std::unique_ptr<Integrator> resumed_beside(const Scene& s, Integrator& a, int steps) {
  auto b = std::make_unique<Integrator>(s, build_flume(s));
  b->resume(a.state());
  for (int i = 0; i < steps; ++i) {
    a.step();
    b->step();
  }
  return b;
}

// With the k-epsilon closure on a collapsing column (shear at its foot makes turbulence): k and epsilon
// follow their particles through the cell sorts and the removal of particles, and a run resumed from
// state() goes on bit for bit with the one that was not stopped.
TEST(Integrator, TurbulenceFollowsItsParticlesAndResumesBitForBit) {
  const Scene s = load_scene_text("[tank]\nlength = 0.8\nheight = 0.5\n[[fluid.block]]\nx_min = 0.0\nx_max = 0.3\n"
                                  "z_min = 0.0\nz_max = 0.3\n[particles]\ndx = 0.02\n[turbulence]\nproduction = \"strain\"\n"
                                  "[time]\nend = 1.0\n", "t.toml").scene;
  Integrator a(s, build_flume(s));
  ASSERT_NE(a.turbulence(), nullptr);
  for (int i = 0; i < 300; ++i) a.step();
  const KEpsilonTurbulence& ka = *a.turbulence();
  double largest_k = 0.0;
  for (double k : ka.k()) largest_k = std::max(largest_k, k);
  EXPECT_GT(largest_k, 10.0 * s.numerics.turbulence_k_min);  // the collapse has made turbulence
  // k of each id before and after removing two fluid particles
  std::map<std::int32_t, double> k_of_id;
  for (std::size_t i = 0; i < a.particles().size(); ++i) k_of_id[a.particles().id[i]] = ka.k()[i];
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < a.particles().size() && out.size() < 2; ++i)
    if (a.particles().kind[i] == Kind::fluid) out.push_back(i);
  a.remove_particles(out);
  ASSERT_EQ(ka.k().size(), a.particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) EXPECT_EQ(ka.k()[i], k_of_id.at(a.particles().id[i]));

  const auto b = resumed_beside(s, a, 50);
  ASSERT_EQ(a.particles().size(), b->particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(ka.k()[i], b->turbulence()->k()[i]) << i;
    EXPECT_EQ(ka.epsilon()[i], b->turbulence()->epsilon()[i]) << i;
  }
}

// With the breaking model on a collapsing column: the surge's front rises fast enough to break, the time
// step keeps within the breaking viscosity's diffusion limit, and a run resumed from state() goes on bit for
// bit, its breaking events with it.
TEST(Integrator, BreakingEventsResumeBitForBit) {
  const Scene s = load_scene_text("[tank]\nlength = 0.8\nheight = 0.5\n[[fluid.block]]\nx_min = 0.0\nx_max = 0.3\n"
                                  "z_min = 0.0\nz_max = 0.3\n[particles]\ndx = 0.02\n[breaking]\n[time]\nend = 1.0\n",
                                  "t.toml").scene;
  Integrator a(s, build_flume(s));
  ASSERT_NE(a.breaking(), nullptr);
  double largest = 0.0;
  for (int i = 0; i < 300; ++i) {
    a.step();
    largest = std::max(largest, a.breaking()->largest_viscosity());
    EXPECT_LE(a.time_step_limit(), 0.125 * s.numerics.h * s.numerics.h / std::max(a.breaking()->largest_viscosity(), 1e-300) + 1e-15);
  }
  EXPECT_GT(largest, 0.0);  // the front has broken
  const auto b = resumed_beside(s, a, 50);
  ASSERT_EQ(a.particles().size(), b->particles().size());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().x[i], b->particles().x[i]) << i;
    EXPECT_EQ(a.particles().u[i], b->particles().u[i]) << i;
  }
  EXPECT_EQ(a.breaking()->event_start(), b->breaking()->event_start());
}

}  // namespace
}  // namespace sphflume
