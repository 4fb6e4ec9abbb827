// The breaking model's columns and sweep on a layer of fluid against analytic flows: each column's still
// depth from the water at rest over it; the depth and the rate of rise of a converging stream (eta_t = -dq/dx), no breaking under the threshold, the eddy viscosity of a
// breaking column, an event that keeps breaking at a lower rate of rise as it ages and that follows its
// front from column to column, the viscous term of a quadratic velocity profile, momentum kept and energy
// taken; the depth-integrated term of a quadratic flux, the same for a whole column, with momentum kept and
// energy taken.
#include "sphflume/solver/breaking_viscosity.hpp"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "solver/lattice_block.hpp"

namespace sphflume {
namespace {

constexpr double kDx = testing::kLatticeDx, kH = testing::kLatticeH, kRho0 = testing::kLatticeRho0, kG = 9.81;

// A layer of fluid `depth` deep over a flat bed from x = 0 to `length`, on the lattice, velocity u(x, z).
struct Layer {
  Particles p;
  NeighbourGrid g;
  Tank tank;
  double depth;
  Layer(double length, double depth_, const std::function<double(double, double)>& u) : depth(depth_) {
    for (int i = 0; (i + 0.5) * kDx < length; ++i)
      for (int k = 0; (k + 0.5) * kDx < depth; ++k) p.add((i + 0.5) * kDx, (k + 0.5) * kDx, kRho0, Kind::fluid);
    p.mass = kRho0 * kDx * kDx;
    p.finalise();
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] = u(p.x[i], p.z[i]);
    g = NeighbourGrid(-0.1, length + 0.1, -0.1, depth + 0.1, 2.0 * kH);
    g.sort(p);
    tank.length = length;
    tank.height = 2.0 * depth;
    tank.bed = {{0.0, 0.0}, {length, 0.0}};
  }
  BreakingViscosity model(BreakingStress stress = BreakingStress::particle_viscosity) const {
    Fluid still;
    still.level = depth;
    return BreakingViscosity(BreakingParams{KernelKind::wendland_c2, kH, kG, 2.0 * kH, {}, stress}, tank, still, kDx);
  }
};

// The columns whose neighbours lie two columns inside the layer's ends.
bool inner(const BreakingViscosity& b, std::size_t c) { return c >= 3 && c + 3 < b.columns(); }

TEST(BreakingColumns, TheDepthAndTheRateOfRiseOfAConvergingStream) {
  const double a = 2.0;  // u = 0.5 - a x: q = d (0.5 - a x), eta_t = a d
  Layer L(1.2, 0.1, [&](double x, double) { return 0.5 - a * x; });
  BreakingViscosity b = L.model();
  b.update(L.p, 0.0);
  int n = 0;
  for (std::size_t c = 0; c < b.columns(); ++c) {
    if (!inner(b, c)) continue;
    EXPECT_NEAR(b.depth()[c], 0.1, 1e-3) << c;
    EXPECT_NEAR(b.rate_of_rise()[c], a * 0.1, 0.01 * a * 0.1) << c;
    ++n;
  }
  EXPECT_GT(n, 8);
  // 0.2 m/s against the onset's 0.65 sqrt(g 0.1) = 0.64 m/s: nothing breaks, nothing acts
  EXPECT_EQ(b.largest_viscosity(), 0.0);
  for (double s : b.event_start()) EXPECT_EQ(s, BreakingViscosity::kNotBreaking);
}

// Kennedy et al.'s h is the still-water depth the front runs into: for a dam break over a wet bed, the
// water in front of the gate, not the column behind it; the swash's floor where no water stands.
TEST(BreakingColumns, EachColumnsStillDepthIsTheWaterAtRestOverIt) {
  Tank tank;
  tank.length = 10.0;
  tank.height = 1.0;
  tank.bed = {{0.0, 0.0}, {6.0, 0.0}, {10.0, 0.2}};
  Fluid wet;  // 0.4 m behind a gate at x = 3 m, 0.1 m in front of it, up a slope from x = 6 m
  wet.level = 0.1;
  wet.blocks.push_back({0.0, 3.0, -1.0, 0.4});
  const BreakingViscosity b(BreakingParams{KernelKind::wendland_c2, kH, kG, 0.5, {}}, tank, wet, kDx);
  EXPECT_DOUBLE_EQ(b.still_depth(2), 0.4);   // x = 1.25 m, behind the gate
  EXPECT_DOUBLE_EQ(b.still_depth(8), 0.1);   // x = 4.25 m, in front of it
  EXPECT_NEAR(b.still_depth(14), 0.1 - 0.05 * 1.25, 1e-12);  // x = 7.25 m on the slope
  EXPECT_DOUBLE_EQ(b.still_depth(18), kDx);  // x = 9.25 m, above the still shoreline at 8 m
  EXPECT_FALSE(b.offshore_of_shoreline(18));
  Fluid dry;  // the same column on a dry bed
  dry.blocks.push_back({0.0, 3.0, -1.0, 0.4});
  const BreakingViscosity d(BreakingParams{KernelKind::wendland_c2, kH, kG, 0.5, {}}, tank, dry, kDx);
  EXPECT_DOUBLE_EQ(d.still_depth(2), 0.4);
  EXPECT_DOUBLE_EQ(d.still_depth(8), kDx);
}

TEST(BreakingColumns, AUniformStreamDoesNotRise) {
  Layer L(1.2, 0.1, [](double, double) { return 0.7; });
  BreakingViscosity b = L.model();
  b.update(L.p, 0.0);
  for (std::size_t c = 0; c < b.columns(); ++c) {
    if (!inner(b, c)) continue;
    EXPECT_NEAR(b.rate_of_rise()[c], 0.0, 1e-9) << c;
  }
}

TEST(BreakingColumns, ABreakingColumnTakesTheEddyViscosityOfItsRise) {
  const double a = 15.0, d = 0.1;  // eta_t = 1.5 m/s, over twice the onset's 0.64 m/s: B = 1
  Layer L(1.2, d, [&](double x, double) { return 3.0 - a * x; });
  BreakingViscosity b = L.model();
  b.update(L.p, 2.0);
  for (std::size_t c = 0; c < b.columns(); ++c) {
    if (!inner(b, c)) continue;
    EXPECT_EQ(b.event_start()[c], 2.0) << c;
    EXPECT_NEAR(b.viscosity()[c], 1.2 * 1.2 * d * a * d, 0.02 * 1.2 * 1.2 * d * a * d) << c;
  }
}

// The rate of rise a d = 0.5 m/s: under the onset's 0.644 m/s, over an event's threshold half-way through
// T* (0.40 sqrt(g h) = 0.396 m/s): it starts nothing, but keeps breaking a column whose event began before.
TEST(BreakingColumns, AnEventKeepsBreakingAtALowerRiseAsItAges) {
  const double d = 0.1, t_star = 5.0 * std::sqrt(d / kG);
  Layer steep(1.2, d, [](double x, double) { return 3.0 - 15.0 * x; });
  Layer gentle(1.2, d, [](double x, double) { return 3.0 - 5.0 * x; });
  BreakingViscosity going_on = steep.model(), fresh = gentle.model();
  going_on.update(steep.p, 0.0);
  going_on.update(gentle.p, 0.5 * t_star);
  fresh.update(gentle.p, 0.5 * t_star);
  EXPECT_EQ(fresh.largest_viscosity(), 0.0);
  const double threshold = 0.40 * std::sqrt(kG * d), share = 0.5 / threshold - 1.0;
  for (std::size_t c = 0; c < going_on.columns(); ++c) {
    if (!inner(going_on, c)) continue;
    EXPECT_EQ(going_on.event_start()[c], 0.0) << c;
    EXPECT_NEAR(going_on.viscosity()[c], share * 1.44 * d * 0.5, 0.05 * share * 1.44 * d * 0.5) << c;
  }
}

// A front converging over x0 +- 0.1 m, moved by one column between two updates: the columns it reaches
// carry its event (its start), not a new one.
TEST(BreakingColumns, AnEventFollowsItsFront) {
  const double w = 2.0 * kH;
  const auto front = [](double x0) {
    return [x0](double x, double) { return -15.0 * std::clamp(x - x0, -0.1, 0.1); };
  };
  Layer first(1.2, 0.1, front(0.6)), moved(1.2, 0.1, front(0.6 + w));
  BreakingViscosity b = first.model();
  b.update(first.p, 1.0);
  std::size_t before = 0;
  for (double s : b.event_start()) before += s == 1.0;
  ASSERT_GT(before, 1u);
  b.update(moved.p, 1.001);
  std::size_t after = 0;
  for (std::size_t c = 0; c < b.columns(); ++c) {
    if (b.event_start()[c] == BreakingViscosity::kNotBreaking) continue;
    EXPECT_EQ(b.event_start()[c], 1.0) << c;
    ++after;
  }
  EXPECT_EQ(after, before);
}

// u = 3 - b x + a z^2 in a layer 0.6 m deep: a uniform rise b d, so a uniform eddy viscosity nu in the
// inner columns, and the viscous term nu laplacian(u) = 2 nu a (0.981 of it: the lattice's second moment
// and the eta^2 guard, as the laminar term's test measures) inside the layer.
TEST(BreakingSweep, TheViscousTermOfAQuadraticProfile) {
  const double slope = 10.0, a = 2.0, d = 0.6;
  Layer L(1.6, d, [&](double x, double z) { return 3.0 - slope * x + a * z * z; });
  BreakingViscosity b = L.model();
  b.update(L.p, 0.0);
  const double nu = 1.44 * d * slope * d;
  int n = 0;
  for (std::size_t c = 0; c < b.columns(); ++c) {
    if (!inner(b, c)) continue;
    EXPECT_NEAR(b.viscosity()[c], nu, 0.01 * nu) << c;
  }
  L.p.ax.assign(L.p.size(), 0.0);
  L.p.az.assign(L.p.size(), 0.0);
  b.add_to_rates(L.p, L.g);
  for (std::size_t i = 0; i < L.p.size(); ++i) {
    const double x = L.p.x[i], z = L.p.z[i], margin = 4.0 * kH;
    if (x < 0.5 || x > 1.1 || z < margin || z > d - margin) continue;
    EXPECT_NEAR(L.p.ax[i], 0.981 * 2.0 * nu * a, 0.025 * 2.0 * nu * a) << i;
    EXPECT_NEAR(L.p.az[i], 0.0, 1e-9 * nu) << i;
    ++n;
  }
  EXPECT_GT(n, 100);
}

// Random velocities on a converging stream u0(x) that breaks: the model's term keeps the fluid's momentum and
// takes kinetic energy.
void expect_momentum_kept_and_energy_taken(BreakingStress stress, const std::function<double(double)>& u0) {
  Layer L(1.2, 0.2, [&](double x, double) { return u0(x); });
  testing::LatticeBlock noise;
  noise.randomise(7);
  for (std::size_t i = 0; i < L.p.size(); ++i) {
    L.p.u[i] += noise.p.u[i % noise.p.size()];
    L.p.w[i] = noise.p.w[i % noise.p.size()];
  }
  BreakingViscosity b = L.model(stress);
  b.update(L.p, 0.0);
  ASSERT_GT(b.largest_viscosity(), 0.0);
  L.p.ax.assign(L.p.size(), 0.0);
  L.p.az.assign(L.p.size(), 0.0);
  b.add_to_rates(L.p, L.g);
  testing::expect_momentum_kept(L.p);
  double power = 0.0;
  for (std::size_t i = 0; i < L.p.size(); ++i) power += L.p.mass * (L.p.u[i] * L.p.ax[i] + L.p.w[i] * L.p.az[i]);
  EXPECT_LT(power, 0.0);
}

// The pair terms are equal and opposite.
TEST(BreakingSweep, KeepsMomentumAndTakesEnergy) {
  expect_momentum_kept_and_energy_taken(BreakingStress::particle_viscosity, [](double x) { return 3.0 - 15.0 * x; });
}

// u = 1 - 20 x + 2 x^2 in a layer 0.1 m deep breaking all along (eta_t = d (20 - 4 x) over twice the
// onset's 0.65 sqrt(g d), so B = 1): nu = 1.44 d (-q_x) and R_b = (1/d) (nu q_x)_x = -2.88 q_x q_xx, the same
// at every height in a column, and nothing vertical.
TEST(BreakingDepthIntegrated, TheTermOfAQuadraticFluxActsAlikeOverTheDepth) {
  const double d = 0.1, b = 20.0, a = 2.0;
  Layer L(1.2, d, [&](double x, double) { return 1.0 - b * x + a * x * x; });
  BreakingViscosity bv = L.model(BreakingStress::depth_integrated);
  bv.update(L.p, 0.0);
  const auto expected = [&](double x) { return -2.88 * (d * (-b + 2.0 * a * x)) * (2.0 * a * d); };
  for (std::size_t c = 0; c < bv.columns(); ++c) {
    if (c < 4 || c + 4 >= bv.columns()) continue;
    const double x = bv.column_centre(c);
    EXPECT_NEAR(bv.breaking_term()[c], expected(x), 0.02 * expected(x)) << c;
  }
  L.p.ax.assign(L.p.size(), 0.0);
  L.p.az.assign(L.p.size(), 0.0);
  bv.add_to_rates(L.p, L.g);
  int n = 0;
  for (std::size_t i = 0; i < L.p.size(); ++i) {
    const double x = L.p.x[i];  // between the centres of the columns checked above
    if (x < bv.column_centre(4) || x > bv.column_centre(bv.columns() - 5)) continue;
    EXPECT_NEAR(L.p.ax[i], expected(x), 0.02 * expected(x)) << "x = " << x;
    EXPECT_EQ(L.p.az[i], 0.0) << i;
    ++n;
  }
  EXPECT_GT(n, 120);
}

// Over the flume the depth-integrated term's stresses cancel.
TEST(BreakingDepthIntegrated, KeepsMomentumAndTakesEnergy) {
  expect_momentum_kept_and_energy_taken(BreakingStress::depth_integrated,
                                        [](double x) { return 3.0 - 15.0 * x + 4.0 * x * x; });
}

// Where no column breaks there is no term, whatever the flux does.
TEST(BreakingDepthIntegrated, AStreamUnderTheThresholdTakesNoTerm) {
  Layer L(1.2, 0.1, [](double x, double) { return 0.5 - 0.5 * x + 0.3 * x * x; });
  BreakingViscosity b = L.model(BreakingStress::depth_integrated);
  b.update(L.p, 0.0);
  EXPECT_EQ(b.largest_viscosity(), 0.0);
  for (double t : b.breaking_term()) EXPECT_EQ(t, 0.0);
}

TEST(BreakingColumns, ASavedStateOfOtherColumnsIsRefused) {
  Layer L(1.2, 0.1, [](double, double) { return 0.0; });
  BreakingViscosity b = L.model();
  EXPECT_THROW(b.restore(std::vector<double>(b.columns() + 1, 0.0)), std::runtime_error);
  b.restore(std::vector<double>(b.columns(), 0.5));
  EXPECT_EQ(b.event_start().front(), 0.5);
}

}  // namespace
}  // namespace sphflume
