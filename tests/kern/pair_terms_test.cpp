#include "sphflume/kern/pair_terms.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sphflume/kern/kernels.hpp"

namespace sphflume {
namespace {

// A fluid pair written out by hand from the papers' formulas (direct divisions, no shared reciprocals).
struct HandPair {
  double h = 0.03, m = 0.4, alpha = 0.1, alpha_wall = 0.3, delta = 0.1, c0 = 20.0;
  double dx = 0.021, dz = -0.013;
  PairOperand i{0.3, -0.1, 1003.0, 0.0, 21.0}, j{0.6, 0.2, 998.0, 0.0, 19.5};
  HandPair() {
    i.pr = 1.2e5 / (i.rho * i.rho);
    j.pr = 0.8e5 / (j.rho * j.rho);
  }
  double r2() const { return dx * dx + dz * dz; }
  double r() const { return std::sqrt(r2()); }
  double F() const { return WendlandC2::dWdr_over_r(r(), h); }
  double udotr() const { return (i.u - j.u) * dx + (i.w - j.w) * dz; }
  double mu() const { return h * udotr() / (r2() + 0.01 * h * h); }
  double pi(double a) const { return mu() < 0.0 ? -a * 0.5 * (i.c + j.c) * mu() / (0.5 * (i.rho + j.rho)) : 0.0; }
  PairConstants k() const { return pair_constants<WendlandC2>(h, m, alpha, alpha_wall, delta, c0); }
  template <DiffusionKind DD, bool Volumes, bool Lanes, bool AdamiWall = false>
  PairTerms terms(double fi, double fj, double hydro = 0.0) const {
    return wcsph_pair_terms<WendlandC2, DD, Volumes, true, Lanes, AdamiWall>(k(), i, j, fi, fj, dx, dz, r2(), hydro);
  }
};

TEST(WcsphPairTerms, FluidPairMatchesTheFormulasWrittenOut) {
  HandPair p;
  ASSERT_LT(p.mu(), 0.0);  // approaching: the artificial viscosity acts
  const PairTerms t = p.terms<DiffusionKind::none, false, false>(1.0, 1.0);
  const double tol = 1e-12;
  EXPECT_NEAR(t.W, WendlandC2::W(p.r(), p.h), tol * t.W);
  EXPECT_NEAR(t.F, p.F(), tol * std::abs(p.F()));
  EXPECT_NEAR(t.cont, p.m * p.F() * p.udotr(), tol * std::abs(t.cont));
  EXPECT_EQ(t.drhoi, t.cont);
  const double fpair = -p.m * (p.i.pr + p.j.pr + p.pi(p.alpha)) * p.F();
  EXPECT_NEAR(t.axi, fpair * p.dx, tol * std::abs(fpair * p.dx));
  EXPECT_NEAR(t.azi, fpair * p.dz, tol * std::abs(fpair * p.dz));
  // momentum is exchanged, not made: j loses what i gains (equal masses)
  EXPECT_EQ(t.axj, -t.axi);
  EXPECT_EQ(t.azj, -t.azi);
  EXPECT_NEAR(t.amu, std::abs(p.mu()), tol * std::abs(p.mu()));
  const double xsph = p.m / (0.5 * (p.i.rho + p.j.rho)) * t.W;
  EXPECT_NEAR(t.xui, xsph * (p.j.u - p.i.u), tol * std::abs(t.xui));
  EXPECT_NEAR(t.xwi, xsph * (p.j.w - p.i.w), tol * std::abs(t.xwi));
  EXPECT_EQ(t.xuj, -t.xui);
}

TEST(WcsphPairTerms, ARecedingPairHasNoArtificialViscosity) {
  HandPair p;
  p.j.u = -0.3;  // now separating
  ASSERT_GT(p.mu(), 0.0);
  const PairTerms t = p.terms<DiffusionKind::none, false, false>(1.0, 1.0);
  const double fpair = -p.m * (p.i.pr + p.j.pr) * p.F();
  EXPECT_NEAR(t.axi, fpair * p.dx, 1e-12 * std::abs(fpair * p.dx));
}

// A fluid-wall pair: the wall's artificial viscosity, no momentum for the wall, no XSPH, no diffusion.
TEST(WcsphPairTerms, AWallTakesNoMomentumXsphOrDiffusion) {
  HandPair p;
  const PairTerms t = p.terms<DiffusionKind::molteni_colagrossi_2009, true, true>(1.0, 0.0);
  const double fpair = -p.m * (p.i.pr + p.j.pr + p.pi(p.alpha_wall)) * p.F();
  EXPECT_NEAR(t.axi, fpair * p.dx, 1e-12 * std::abs(fpair * p.dx));
  EXPECT_EQ(t.axj, 0.0);
  EXPECT_EQ(t.xui, 0.0);
  EXPECT_EQ(t.ddi, 0.0);
  EXPECT_EQ(t.ddj, 0.0);
  EXPECT_EQ(t.drhoj, t.cont);  // a dynamic wall still takes the continuity term
}

// Molteni & Colagrossi (2009): delta h c0 2 (rho_j - rho_i) (r_ji . grad_i W) / (r^2 + eta^2) V_j; Fourtakas et
// al. (2019) take the hydrostatic difference off rho_j - rho_i.
TEST(WcsphPairTerms, DensityDiffusionMatchesTheFormulaWrittenOut) {
  HandPair p;
  const double base = -p.delta * p.h * p.c0 * 2.0 * p.F() * p.r2() / (p.r2() + 0.01 * p.h * p.h);
  const PairTerms mc = p.terms<DiffusionKind::molteni_colagrossi_2009, true, false>(1.0, 1.0);
  EXPECT_NEAR(mc.ddi, base * (p.j.rho - p.i.rho) * p.m / p.j.rho, 1e-12 * std::abs(mc.ddi));
  EXPECT_NEAR(mc.ddj, base * (p.i.rho - p.j.rho) * p.m / p.i.rho, 1e-12 * std::abs(mc.ddj));
  EXPECT_NEAR(mc.drhoi, mc.cont + mc.ddi, 1e-15);
  const double hydro = 3.0;  // rho^H_j - rho^H_i
  const PairTerms ft = p.terms<DiffusionKind::fourtakas_2019, true, false>(1.0, 1.0, hydro);
  EXPECT_NEAR(ft.ddi, base * (p.j.rho - p.i.rho - hydro) * p.m / p.j.rho, 1e-12 * std::abs(ft.ddi));
}

// The two ways the loop takes the terms, one pair at a time and in vector lanes, give the same numbers; the
// reciprocals with or without the volumes differ only in round-off.
TEST(WcsphPairTerms, LanesAndVolumesChangeNothingButRoundOff) {
  HandPair p;
  const PairTerms a = p.terms<DiffusionKind::none, false, false>(1.0, 1.0);
  const PairTerms b = p.terms<DiffusionKind::none, false, true>(1.0, 1.0);
  const PairTerms c = p.terms<DiffusionKind::none, true, true>(1.0, 1.0);
  EXPECT_EQ(a.axi, b.axi);
  EXPECT_EQ(a.cont, b.cont);
  EXPECT_EQ(a.xui, b.xui);
  EXPECT_NEAR(c.axi, a.axi, 1e-14 * std::abs(a.axi));
  EXPECT_NEAR(c.inv_rhoj, 1.0 / p.j.rho, 1e-18);
}

TEST(PairReciprocals, OneDivisionGivesEachReciprocal) {
  const double r2 = 4e-4, eta2 = 9e-6, rhoi = 1002.0, rhoj = 997.0;
  const PairReciprocals q = pair_reciprocals<true>(r2, eta2, rhoi, rhoj);
  EXPECT_NEAR(q.d * q.e * q.s, 1.0 / std::sqrt(r2), 1e-12);      // 1/r
  EXPECT_NEAR(q.d * q.r * q.s, 1.0 / (r2 + eta2), 1e-9);         // 1/e
  EXPECT_NEAR(2.0 * q.d * q.r * q.e, 2.0 / (rhoi + rhoj), 1e-15);  // 1/rho_mean
  EXPECT_NEAR(q.inv_rhoi, 1.0 / rhoi, 1e-18);
}

// Adami et al. (2012) eq. 27's summand: the fluid's pressure carried hydrostatically to the wall particle.
TEST(Adami2012WallPressure, HydrostaticCarry) {
  // a wall particle 0.02 m below a fluid particle at rest: g - a_b = (0, -9.81), r_b - r_f = (0, -0.02)
  EXPECT_DOUBLE_EQ(adami_2012_wall_pressure_term(500.0, 1000.0, 0.0, -9.81, 0.0, -0.02), 500.0 + 1000.0 * 9.81 * 0.02);
  // a paddle accelerating at +2 m/s^2 towards the fluid raises the pressure on its face
  EXPECT_GT(adami_2012_wall_pressure_term(500.0, 1000.0, -2.0, -9.81, -0.02, 0.0), 500.0);
}

// Adami et al. (2012) eq. 23: the wall's velocity in the viscous term is the fluid's mirrored through it.
TEST(Adami2012WallPressure, MirroredVelocityReversesTheFluidsRelativeToTheWall) {
  EXPECT_DOUBLE_EQ(adami_2012_mirrored_wall_velocity(0.0, 0.4), -0.4);  // a fixed wall
  EXPECT_DOUBLE_EQ(adami_2012_mirrored_wall_velocity(0.5, 0.4), 0.6);   // the paddle: 0.1 behind it, 0.1 ahead
}

// i fluid in tension next to j, a wall at zero pressure (an extrapolated wall clamps its pressure at zero). With
// the plain terms the pair pulls i towards the wall; the Adami wall pairs only push.
TEST(WcsphPairTerms, AnExtrapolatedWallDoesNotPullFluidInTension) {
  HandPair p;
  p.i.pr = -2000.0 / (p.i.rho * p.i.rho);
  p.j.pr = 0.0;
  p.i.u = p.j.u = 0.0;  // no relative motion: the pressure term alone
  p.i.w = p.j.w = 0.0;
  const PairTerms plain = p.terms<DiffusionKind::none, false, false>(1.0, 0.0);
  const PairTerms adami = p.terms<DiffusionKind::none, false, false, true>(1.0, 0.0);
  const double towards_j_plain = -(plain.axi * p.dx + plain.azi * p.dz);  // along r_ji
  EXPECT_GT(towards_j_plain, 0.0);
  EXPECT_EQ(adami.axi, 0.0);
  EXPECT_EQ(adami.azi, 0.0);
  // a fluid pair in tension keeps its attraction: the clamp is for walls only
  const PairTerms fluid = p.terms<DiffusionKind::none, false, false, true>(1.0, 1.0);
  EXPECT_EQ(fluid.axi, plain.axi);
  // and the lanes form gives the same
  EXPECT_EQ((p.terms<DiffusionKind::none, false, true, true>(1.0, 0.0).axi), 0.0);
}

// The viscous term of an Adami wall pair takes the operands' uv, wv: a fluid particle running into a wall
// (the wall's mirrored velocity the opposite of its own) meets twice the approach speed of a plain pair.
TEST(WcsphPairTerms, AdamiWallPairsTakeTheMirroredVelocityInTheViscousTerm) {
  HandPair p;
  p.i.pr = p.j.pr = 0.0;
  p.i.u = -0.5;  // towards j (dx > 0)
  p.i.w = 0.0;
  p.j.u = p.j.w = 0.0;
  p.i.uv = p.i.u;
  p.i.wv = p.i.w;
  p.j.uv = adami_2012_mirrored_wall_velocity(0.0, p.i.u);
  p.j.wv = 0.0;
  const PairTerms plain = p.terms<DiffusionKind::none, false, false>(1.0, 0.0);
  const PairTerms adami = p.terms<DiffusionKind::none, false, false, true>(1.0, 0.0);
  EXPECT_NEAR(adami.amu, 2.0 * plain.amu, 1e-12 * plain.amu);
  EXPECT_NEAR(adami.axi, 2.0 * plain.axi, 1e-12 * std::abs(plain.axi));  // Pi is linear in mu
  EXPECT_EQ(adami.cont, plain.cont);  // continuity keeps the wall's own velocity
}

}  // namespace
}  // namespace sphflume
