#pragma once
// The WCSPH terms of one pair of particles i, j within the kernel support: continuity, momentum with the
// artificial viscosity, XSPH and density diffusion, as the one formula that both the vectorised block path and
// the pair-by-pair path of the rates pass call (solver/pair_loop.hpp). Pure inline functions.
//   continuity   d rho_i / dt += m F u_ij . r_ij                                  (Monaghan 1992)
//   momentum     d u_i / dt   += -m (P_i / rho_i^2 + P_j / rho_j^2 + Pi_ij) F r_ij   (Monaghan 1992)
// with grad_i W_ij = F r_ij, F = dW/dr / r, r_ij = r_i - r_j and u_ij = u_i - u_j.
#include <cmath>

#include "sphflume/kern/artificial_viscosity.hpp"
#include "sphflume/kern/branchless.hpp"
#include "sphflume/kern/density_diffusion.hpp"
#include "sphflume/kern/xsph.hpp"

namespace sphflume {

// The run's constants of the pair terms, hoisted out of the loop.
struct PairConstants {
  double h, inv_h, eta2;        // eta^2 = 0.01 h^2, the guard of Monaghan (1992)
  double kernel_a, kernel_b;    // the kernel's norm(h) and norm(h) / h^2
  double m;                     // particle mass
  double alpha, alpha_wall;     // artificial viscosity of fluid-fluid and fluid-wall pairs
  double delta_h_c0;            // density diffusion's delta h c0
};

template <class K>
PairConstants pair_constants(double h, double m, double alpha, double alpha_wall, double delta, double c0) {
  return {h, 1.0 / h, 0.01 * h * h, K::norm(h), K::norm(h) / (h * h), m, alpha, alpha_wall, delta * h * c0};
}

// One particle's operands: velocity, density, P / rho^2, sound speed, and with AdamiWall pairs the velocity
// the viscous term takes (a fluid particle's own; a wall's the fluid's mirrored through it,
// adami_2012_mirrored_wall_velocity).
struct PairOperand {
  double u, w, rho, pr, c;
  double uv = 0.0, wv = 0.0;
};

// A fluid particle's P / rho^2 in a pair with a wall when the wall may only push: max(P / rho^2, 0). A fluid
// particle in tension (P < 0) next to an extrapolated wall, whose pressure is kept at or above zero, would
// otherwise be pulled into it (Adami et al. 2012 take a background pressure against this; the flume's free
// surface leaves no room for one).
inline double wall_pair_pressure_term(double pr) { return pr > 0.0 ? pr : 0.0; }

// The reciprocals of a pair from one sqrt and one division, 1 / (r e s) with e = r^2 + eta^2 and
// s = rho_i + rho_j: the divider, not the adders, bounds the pair rate. With Volumes the same division also
// gives 1 / rho_i and 1 / rho_j (density diffusion and the shifting sums need the volumes).
struct PairReciprocals {
  double r, e, s, d;            // d = 1 / (r e s)
  double inv_rhoi, inv_rhoj;    // with Volumes, else 0
};

template <bool Volumes>
[[gnu::always_inline]] inline PairReciprocals pair_reciprocals(double r2, double eta2, double rhoi, double rhoj) {
  PairReciprocals q;
  q.r = std::sqrt(r2);
  q.e = r2 + eta2;
  q.s = rhoi + rhoj;
  const double res = q.r * q.e * q.s;
  if constexpr (Volumes) {
    const double v = 1.0 / (res * rhoi * rhoj);
    q.d = v * rhoi * rhoj;
    q.inv_rhoi = v * res * rhoj;
    q.inv_rhoj = v * res * rhoi;
  } else {
    q.d = 1.0 / res;
    q.inv_rhoi = q.inv_rhoj = 0.0;
  }
  return q;
}

// The continuity term m F u_ij . r_ij, the same for i and j (a dynamic wall particle takes it from fluid only).
inline double sph_continuity_pair(double m, double F, double uij_dot_rij) { return m * F * uij_dot_rij; }

// The momentum factor -m (P_i / rho_i^2 + P_j / rho_j^2 + Pi_ij) F: i gains it times r_ij, j loses it.
inline double sph_momentum_pair(double m, double pri, double prj, double pi_ij, double F) {
  return -m * (pri + prj + pi_ij) * F;
}

// The momentum term with each particle's corrected kernel gradient (kern/gradient_correction.hpp):
// -m (P_i / rho_i^2 L_i^-1 + P_j / rho_j^2 L_j^-1 + Pi_ij) F r_ij, with (gix, giz) = L_i^-1 r_ij and
// (gjx, gjz) = L_j^-1 r_ij: i gains (fx, fz), j loses it, so momentum is kept (Bonet & Lok 1999).
inline void bonet_lok_1999_momentum_pair(double m, double pri, double prj, double pi_ij, double F, double dx,
                                         double dz, double gix, double giz, double gjx, double gjz, double& fx,
                                         double& fz) {
  fx = -m * F * (pri * gix + prj * gjx + pi_ij * dx);
  fz = -m * F * (pri * giz + prj * gjz + pi_ij * dz);
}

// What a pair adds to i and to j, and what the shifting sums and the time step take from it.
struct PairTerms {
  double axi, azi, drhoi, xui, xwi;
  double axj, azj, drhoj, xuj, xwj;
  double cont, ddi, ddj;  // drho of i and j, as continuity (both) + diffusion: i's and j's parts
  double amu;          // |mu_ij|, for the viscous time-step limit
  double W, F;         // the kernel and dW/dr / r
  double inv_rhoj;     // 1 / rho_j with Volumes, else 0
  double duij, dwij;
};

// The pair terms. fi, fj: 1 for fluid, 0 for a wall particle (not both 0); they select what a wall takes
// without a branch, so that a block of pairs vectorises (Lanes: the kernel's arithmetic form of max(x, 0)).
// drho_hydrostatic: rho^H_j - rho^H_i of Fourtakas et al. (2019), taken off the density difference of the
// diffusion (DD = fourtakas_2019 only). AdamiWall: the viscous term of a fluid-wall pair takes the operands'
// uv, wv; ClipWallTension (with AdamiWall unless told): a fluid-wall pair takes the fluid's pressure no lower
// than zero (wall_pair_pressure_term).
template <class K, DiffusionKind DD, bool Volumes, bool XS, bool Lanes, bool AdamiWall = false,
          bool ClipWallTension = AdamiWall>
[[gnu::always_inline]] inline PairTerms wcsph_pair_terms(const PairConstants& k, const PairOperand& i,
                                                         const PairOperand& j, double fi, double fj, double dx,
                                                         double dz, double r2, double drho_hydrostatic) {
  static_assert(DD == DiffusionKind::none || Volumes, "density diffusion needs the volumes");
  PairTerms t;
  const PairReciprocals q = pair_reciprocals<Volumes>(r2, k.eta2, i.rho, j.rho);
  const double inv_r = q.d * q.e * q.s;
  double W, F;
  K::template W_and_F<Lanes>(q.r * k.inv_h, k.h * inv_r, k.kernel_a, k.kernel_b, W, F);
  t.W = W;
  t.F = F;
  t.inv_rhoj = q.inv_rhoj;
  const double duij = i.u - j.u, dwij = i.w - j.w;
  t.duij = duij;
  t.dwij = dwij;
  const double udotr = duij * dx + dwij * dz;
  const double inv_rho_mean = 2.0 * q.d * q.r * q.e;
  const double vdotr = AdamiWall ? (i.uv - j.uv) * dx + (i.wv - j.wv) * dz : udotr;
  const double mu = monaghan_1992_mu(k.h, vdotr, q.d * q.r * q.s);
  t.amu = std::abs(mu);
  const double dcont = sph_continuity_pair(k.m, F, udotr);
  const double both = fi * fj;
  const double pi_ij =
      monaghan_1992_pi_approaching(both * k.alpha + (1.0 - both) * k.alpha_wall, 0.5 * (i.c + j.c), mu, inv_rho_mean);
  double pri = i.pr, prj = j.pr;
  if constexpr (ClipWallTension) {
    pri = both * pri + (1.0 - both) * wall_pair_pressure_term(pri);
    prj = both * prj + (1.0 - both) * wall_pair_pressure_term(prj);
  }
  const double fpair = sph_momentum_pair(k.m, pri, prj, pi_ij, F);
  t.axi = fi * fpair * dx;
  t.azi = fi * fpair * dz;
  t.axj = -fj * fpair * dx;
  t.azj = -fj * fpair * dz;
  if constexpr (XS) {
    const double mw = both * k.m * inv_rho_mean * W;
    t.xui = monaghan_1989_xsph_pair(mw, -duij);
    t.xwi = monaghan_1989_xsph_pair(mw, -dwij);
    t.xuj = -t.xui;
    t.xwj = -t.xwi;
  } else {
    t.xui = t.xwi = t.xuj = t.xwj = 0.0;
  }
  t.cont = t.drhoi = t.drhoj = dcont;
  t.ddi = t.ddj = 0.0;
  if constexpr (DD != DiffusionKind::none) {
    double drho_ji = j.rho - i.rho;
    if constexpr (DD == DiffusionKind::fourtakas_2019) drho_ji -= drho_hydrostatic;
    // antisymmetric in the density difference; the volume is the other particle's
    const double r2_guarded = r2 * q.d * q.r * q.s;  // r^2 / e
    t.ddi = both * molteni_colagrossi_2009_pair(k.delta_h_c0, drho_ji, F, r2_guarded, k.m * q.inv_rhoj);
    t.ddj = both * molteni_colagrossi_2009_pair(k.delta_h_c0, -drho_ji, F, r2_guarded, k.m * q.inv_rhoi);
    t.drhoi += t.ddi;
    t.drhoj += t.ddj;
  }
  return t;
}

// A wall particle's pressure extrapolated from one fluid neighbour f, P_f + rho_f (g - a_b).(r_b - r_f), the
// summand of Adami, Hu & Adams (2012), J. Comput. Phys. 231, 7057, eq. 27 (weighted by W_bf and normalised by
// the caller). (gx, gz) = g - a_b, (dx, dz) = r_b - r_f.
inline double adami_2012_wall_pressure_term(double p_f, double rho_f, double gx, double gz, double dx, double dz) {
  return p_f + rho_f * (gx * dx + gz * dz);
}

// The velocity a wall particle takes in the viscous term, 2 u_w - u~_f, with u_w the wall's own velocity and
// u~_f = sum_f u_f W_bf / sum_f W_bf the fluid's velocity extrapolated to it (Adami, Hu & Adams 2012, eq. 23):
// the fluid sees its velocity mirrored through the wall, the no-slip, no-penetration condition.
inline double adami_2012_mirrored_wall_velocity(double u_wall, double u_fluid_extrapolated) {
  return 2.0 * u_wall - u_fluid_extrapolated;
}

// The same mirror for the component along the wall's normal (nx, nz) only, the wall's own velocity along it:
// the fluid running into the wall meets its approach reversed (no penetration) and slides along it freely.
// The full mirror of eq. 23 is a no-slip wall, right for the physical viscosity of Adami et al.; with the
// artificial viscosity's alpha h c0 / 8 (1e-3 m^2/s, a thousand times water's) it drags a dam-break tip 6%
// late onto the far wall (docs/validation/dam_break.md).
inline void mirror_normal_velocity(double u_wall, double w_wall, double u_fluid, double w_fluid, double nx, double nz,
                                   double& uv, double& wv) {
  const double un = (adami_2012_mirrored_wall_velocity(u_wall, u_fluid) - u_wall) * nx +
                    (adami_2012_mirrored_wall_velocity(w_wall, w_fluid) - w_wall) * nz;
  uv = u_wall + un * nx;
  wv = w_wall + un * nz;
}

}  // namespace sphflume
