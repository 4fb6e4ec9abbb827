// The SPH rates: one sweep over the pairs (sphflume/pair_sweep.hpp) with the physics of a pair below.
#include "sphflume/solver/rates.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/kern/boundary_force.hpp"
#include "sphflume/kern/branchless.hpp"
#include "sphflume/kern/density_diffusion.hpp"
#include "sphflume/kern/kernels.hpp"
#include "sphflume/sweep/pair_sweep.hpp"
#include "sphflume/solver/shifting.hpp"
#include "sphflume/kern/artificial_viscosity.hpp"
#include "sphflume/kern/xsph.hpp"

namespace sphflume {
namespace {

// SH: also accumulate the particle-shifting sums (concentration gradient, divergence of position) for the
// fluid, in the same pass, from the same kernel values.
// The loop holds raw array pointers and its constants by value: sweep_pairs gives each thread a copy, so the
// constants stay in registers. Particle i's operands and sums live in an Acc for the whole run of its pairs.
// XS: the XSPH sums (Monaghan 1989); a scene with xsph_epsilon = 0 takes the loop without them.
template <class K, BoundaryModelKind BM, DiffusionKind DD, bool SH, bool XS>
struct PairLoop {
  const double *u, *w, *z, *rho, *pr, *c;
  const Kind* kind;
  double *ax, *az, *drho, *xu, *xw;
  float* max_mu;
  ShiftSums shift;
  const double *normal_x, *normal_z;
  double h, inv_h, eta2, kernel_a, kernel_b, m, delta_h_c0, alpha, alpha_wall, gravity;
  double wall_spacing, wall_viscosity, still_water_level, still_water_depth;
  TaitEos eos;
  FourtakasHydrostatic hydrostatic;

  PairLoop(Particles& P, const RateParams& r)
      : u(P.u.data()), w(P.w.data()), z(P.z.data()), rho(P.rho.data()), pr(P.pr.data()), c(P.c.data()), kind(P.kind.data()),
        ax(P.ax.data()), az(P.az.data()), drho(P.drho.data()), xu(P.xu.data()), xw(P.xw.data()),
        max_mu(P.max_mu.data()), shift(r.shift), normal_x(r.normal_x), normal_z(r.normal_z), h(r.h),
        inv_h(1.0 / r.h), eta2(0.01 * r.h * r.h), kernel_a(K::norm(r.h)),
        kernel_b(K::norm(r.h) / (r.h * r.h)), m(P.mass),
        delta_h_c0(r.delta * r.h * r.eos.c0), alpha(r.alpha), alpha_wall(r.alpha_wall), gravity(r.gravity),
        wall_spacing(r.wall_spacing), wall_viscosity(r.wall_viscosity), still_water_level(r.still_water_level),
        still_water_depth(r.still_water_depth), eos(r.eos),
        hydrostatic(r.eos.rho0, r.gravity, tait_B(r.eos), r.eos.gamma) {}

  // Particle i's operands and its sums over the run of its pairs.
  struct Acc {
    double u, w, z, rho, pr, c;
    bool fluid;
    double ax = 0.0, az = 0.0, drho = 0.0, xu = 0.0, xw = 0.0, gx = 0.0, gz = 0.0, div = 0.0;
    double udx = 0.0, udz = 0.0, wdx = 0.0, wdz = 0.0, lxx = 0.0, lxz = 0.0;
    float mu = 0.0f;
  };

  Acc open(std::size_t i) const { return Acc{u[i], w[i], z[i], rho[i], pr[i], c[i], kind[i] == Kind::fluid}; }

  void close(const Acc& a, std::size_t i) {
    ax[i] += a.ax; az[i] += a.az; drho[i] += a.drho; xu[i] += a.xu; xw[i] += a.xw;
    max_mu[i] = std::max(max_mu[i], a.mu);
    if constexpr (SH) {
      shift.grad_x[i] += static_cast<float>(a.gx);
      shift.grad_z[i] += static_cast<float>(a.gz);
      shift.div[i] += static_cast<float>(a.div);
      shift.dudx[i] += static_cast<float>(a.udx);
      shift.dudz[i] += static_cast<float>(a.udz);
      shift.dwdx[i] += static_cast<float>(a.wdx);
      shift.dwdz[i] += static_cast<float>(a.wdz);
      shift.lxx[i] += static_cast<float>(a.lxx);
      shift.lxz[i] += static_cast<float>(a.lxz);
    }
  }

  // The force on fluid particle f (velocity uf, wf, height zf, density rhof, sound speed cf) from wall
  // particle b of the repulsive model (Monaghan & Kos 1999), r = r_f - r_b.
  void repulsive_force(double uf, double wf, double zf, double rhof, double cf, std::size_t b, double dx, double dz,
                       double r2, double& fx, double& fz) const {
    const double nx = normal_x[b], nz = normal_z[b];
    const double psi = dx * nx + dz * nz;  // distance from the wall line
    const double tang = dx * nz - dz * nx;  // position along the wall
    const double Rv = monaghan_kos_R(std::abs(psi), h, cf);
    const double Pv = monaghan_kos_P(tang, wall_spacing);
    fx = fz = 0.0;
    if (Rv == 0.0 || Pv == 0.0) return;
    const double du = uf - u[b], dw = wf - w[b];
    const double uperp = du * nx + dw * nz;
    const double force = Rv * Pv * monaghan_kos_eps(zf - still_water_level, still_water_depth, uperp, eos.c0);
    // laminar wall friction, Lo & Shao (2002) form with the wall's kinematic viscosity
    const double F = K::dWdr_over_r(std::sqrt(r2), h);
    const double visc = m * 4.0 * wall_viscosity / (rhof + eos.rho0) * F * r2 / (r2 + eta2);
    fx = force * nx + visc * du;
    fz = force * nz + visc * dw;
  }

  // What one pair puts into the shifting sums before the other particle's volume and the sign: t dx, t dz
  // (t = tensile weight F), F r^2, -(u_ij) F r_ij and -(w_ij) F r_ij (the velocity gradient), F dx^2, F dx dz.
  struct ShiftTerms {
    double tx, tz, fr2, fux, fuz, fwx, fwz, fxx, fxz;
  };
  [[gnu::always_inline]] static ShiftTerms shifting_terms(double W, double W_dx, double F, double dx, double dz,
                                                         double r2, double duij, double dwij) {
    const double t = shifting_tensile_weight(W, W_dx) * F;
    return {t * dx, t * dz, F * r2, -duij * F * dx, -duij * F * dz, -dwij * F * dx, -dwij * F * dz,
            F * dx * dx, F * dx * dz};
  }

  // grad_i W_ij = F r_ij; grad C_i = sum_j V_j w_ij grad_i W_ij, div r_i = -sum_j V_j r_ij . grad_i W_ij,
  // grad u_i = sum_j V_j (u_j - u_i) grad_i W_ij (the same for j, with u_i - u_j and grad_j W_ji = -F r_ij)
  void shifting_pair(Acc& a, std::size_t j, bool fj, double rhoj, double dx, double dz, double r2, double W,
                     double F, double duij, double dwij) {
    const ShiftTerms q = shifting_terms(W, shift.W_dx, F, dx, dz, r2, duij, dwij);
    if (a.fluid) {
      const double vj = m / rhoj;
      a.gx += vj * q.tx; a.gz += vj * q.tz; a.div -= vj * q.fr2;
      a.udx += vj * q.fux; a.udz += vj * q.fuz; a.wdx += vj * q.fwx; a.wdz += vj * q.fwz;
      a.lxx -= vj * q.fxx; a.lxz -= vj * q.fxz;
    }
    if (fj) {
      const double vi = m / a.rho;
      shift.grad_x[j] -= static_cast<float>(vi * q.tx);
      shift.grad_z[j] -= static_cast<float>(vi * q.tz);
      shift.div[j] -= static_cast<float>(vi * q.fr2);
      shift.dudx[j] += static_cast<float>(vi * q.fux);
      shift.dudz[j] += static_cast<float>(vi * q.fuz);
      shift.dwdx[j] += static_cast<float>(vi * q.fwx);
      shift.dwdz[j] += static_cast<float>(vi * q.fwz);
      shift.lxx[j] -= static_cast<float>(vi * q.fxx);
      shift.lxz[j] -= static_cast<float>(vi * q.fxz);
    }
  }

  // What one pair adds to i and to j, for pair_block.
  struct Terms {
    double axi, azi, drhoi, xui, xwi, axj, azj, drhoj, xuj, xwj, amu, F;
    double W, inv_rhoj, duij, dwij;  // for the shifting sums
  };

  // r_ij = r_i - r_j within the support; fi, fj: 1 for fluid, 0 for wall (not both 0). Branch-free, so
  // that pair_block's loop over a run of pairs vectorises; the fi / fj masks select what a wall takes.
  [[gnu::always_inline]] Terms terms(const Acc& a, double fi, double fj, double uj, double wj, double rhoj, double prj,
                                     double cj, double dx, double dz, double r2) const {
    Terms t;
    const double rhoi = a.rho, ui = a.u, wi = a.w, ci = a.c, pri = a.pr;
    // shared per-pair quantities: one sqrt and one division, 1/(r e s) for the three reciprocals 1/r,
    // 1/e = 1/(r^2 + 0.01 h^2) and 1/s = 1/(rho_i + rho_j): the divider, not the adders, bounds the pair rate.
    // Density diffusion also needs 1/rho_i and 1/rho_j (the volumes): the same division then takes them too.
    // The shifting sums need 1/rho_j (j's volume) as well.
    const double r = std::sqrt(r2);
    const double e = r2 + eta2, s = rhoi + rhoj, res = r * e * s;
    double d, inv_rhoi = 0.0, inv_rhoj = 0.0;
    if constexpr (DD == DiffusionKind::none && !SH) {
      d = 1.0 / res;
    } else {
      const double q = 1.0 / (res * rhoi * rhoj);
      d = q * rhoi * rhoj;
      inv_rhoi = q * res * rhoj;
      inv_rhoj = q * res * rhoi;
    }
    const double inv_r = d * e * s;
    double W, F;
    K::template W_and_F<true>(r * inv_h, h * inv_r, kernel_a, kernel_b, W, F);
    t.F = F;
    t.W = W;
    t.inv_rhoj = inv_rhoj;
    const double duij = ui - uj, dwij = wi - wj;
    t.duij = duij;
    t.dwij = dwij;
    const double udotr = duij * dx + dwij * dz;
    const double inv_rho_mean = 2.0 * d * r * e;
    const double mu = h * udotr * (d * r * s);  // monaghan_mu
    t.amu = std::abs(mu);
    // continuity: m F u_ij.r_ij for both (symmetric); a dynamic boundary particle takes it from fluid only
    const double dcont = m * F * udotr;
    // approaching pairs only (mu < 0), taken without a branch: its sign is a coin toss in moving water
    const double both = fi * fj;
    const double pi_ij = monaghan_pi(both * alpha + (1.0 - both) * alpha_wall, 0.5 * (ci + cj),
                                     negative_part(mu), inv_rho_mean);
    const double fpair = -m * (pri + prj + pi_ij) * F;
    t.axi = fi * fpair * dx; t.azi = fi * fpair * dz;
    t.axj = -fj * fpair * dx; t.azj = -fj * fpair * dz;
    if constexpr (XS) {
      const double mw = both * m * inv_rho_mean * W;
      t.xui = xsph_pair(mw, -duij, 1.0); t.xwi = xsph_pair(mw, -dwij, 1.0);
      t.xuj = -t.xui; t.xwj = -t.xwi;
    } else {
      t.xui = t.xwi = t.xuj = t.xwj = 0.0;
    }
    t.drhoi = t.drhoj = dcont;
    if constexpr (DD != DiffusionKind::none) {
      double drho_ji = rhoj - rhoi;
      if constexpr (DD == DiffusionKind::fourtakas_2019) drho_ji -= hydrostatic.series(dz);
      // the term is antisymmetric in the density difference; the volume is the other particle's
      const double r2_guarded = r2 * d * r * s;  // r^2 / e
      t.drhoi += both * molteni_colagrossi_pair(delta_h_c0, drho_ji, F, r2_guarded, m * inv_rhoj);
      t.drhoj += both * molteni_colagrossi_pair(delta_h_c0, -drho_ji, F, r2_guarded, m * inv_rhoi);
    }
    return t;
  }

  // Where the Fourtakas series is out of range (a pair far apart in height at a low c0): what the exact
  // hydrostatic difference (pow) adds to i's and j's diffusion terms over the series' (`terms` took the
  // series; the term is linear in the density difference).
  void hydrostatic_series_correction(double fi, double fj, double rhoi, double rhoj, double F, double dz,
                                     double r2, double& to_i, double& to_j) const {
    const double correction = hydrostatic(dz) - hydrostatic.series(dz);  // drho_ji shifts by -correction
    const double r2_guarded = r2 / (r2 + eta2);
    const double both = fi * fj;
    to_i = both * molteni_colagrossi_pair(delta_h_c0, -correction, F, r2_guarded, m / rhoj);
    to_j = both * molteni_colagrossi_pair(delta_h_c0, correction, F, r2_guarded, m / rhoi);
  }

  // One pair, r_ij = r_i - r_j, both within the support, taken alone: the formula of `terms` with the
  // branches that pay off one pair at a time (Rates.PairBlocksMatchPairByPair keeps the two equal).
  // No two walls: sphflume/support_list.hpp leaves those pairs out.
  void pair(Acc& a, std::size_t i, std::size_t j, double dx, double dz, double r2) {
    const bool fi = a.fluid, fj = kind[j] == Kind::fluid;
    if constexpr (BM == BoundaryModelKind::repulsive) {
      // wall particles: the force row has a normal; the kernel-completion rows have none and take the
      // general pair below with the pressure extrapolate_wall_pressure gave them
      double fx, fz;
      if (!fj && (normal_x[j] != 0.0 || normal_z[j] != 0.0)) {
        repulsive_force(a.u, a.w, a.z, a.rho, a.c, j, dx, dz, r2, fx, fz);
        a.ax += fx; a.az += fz;
        return;
      }
      if (!fi && (normal_x[i] != 0.0 || normal_z[i] != 0.0)) {
        repulsive_force(u[j], w[j], z[j], rho[j], c[j], i, -dx, -dz, r2, fx, fz);
        ax[j] += fx; az[j] += fz;
        return;
      }
    }
    // shared per-pair quantities: one sqrt and one division, 1/(r e s) for the three reciprocals 1/r,
    // 1/e = 1/(r^2 + 0.01 h^2) and 1/s = 1/(rho_i + rho_j): the divider, not the adders, bounds the pair rate.
    // Density diffusion also needs 1/rho_i and 1/rho_j (the volumes): the same division then takes them too.
    const double r = std::sqrt(r2);
    const double rhoj = rho[j];
    const double e = r2 + eta2, s = a.rho + rhoj, res = r * e * s;
    double d, inv_rhoi = 0.0, inv_rhoj = 0.0;
    if constexpr (DD == DiffusionKind::none) {
      d = 1.0 / res;
    } else {
      const double q = 1.0 / (res * a.rho * rhoj);
      d = q * a.rho * rhoj;
      inv_rhoi = q * res * rhoj;
      inv_rhoj = q * res * a.rho;
    }
    const double inv_r = d * e * s;
    double W, F;
    K::W_and_F(r * inv_h, h * inv_r, kernel_a, kernel_b, W, F);
    const double duij = a.u - u[j], dwij = a.w - w[j];
    const double udotr = duij * dx + dwij * dz;
    const double inv_rho_mean = 2.0 * d * r * e;
    const double mu = h * udotr * (d * r * s);  // monaghan_mu
    const float amu = static_cast<float>(std::abs(mu));
    a.mu = std::max(a.mu, amu);
    max_mu[j] = std::max(max_mu[j], amu);
    // continuity: m F u_ij.r_ij for both (symmetric); a dynamic boundary particle takes it from fluid only
    const double dcont = m * F * udotr;
    a.drho += dcont;
    drho[j] += dcont;
    // approaching pairs only (mu < 0), taken without a branch: its sign is a coin toss in moving water
    const double pi_ij = monaghan_pi(fi && fj ? alpha : alpha_wall, 0.5 * (a.c + c[j]),
                                     branchless_min(mu, 0.0), inv_rho_mean);
    if constexpr (SH) shifting_pair(a, j, fj, rhoj, dx, dz, r2, W, F, duij, dwij);
    const double fpair = -m * (a.pr + pr[j] + pi_ij) * F;
    if (fi) { a.ax += fpair * dx; a.az += fpair * dz; }
    if (fj) { ax[j] -= fpair * dx; az[j] -= fpair * dz; }
    if (fi && fj) {
      if constexpr (XS) {
        const double mw = m * inv_rho_mean * W;
        a.xu += xsph_pair(mw, -duij, 1.0);
        a.xw += xsph_pair(mw, -dwij, 1.0);
        xu[j] += xsph_pair(mw, duij, 1.0);
        xw[j] += xsph_pair(mw, dwij, 1.0);
      }
      if constexpr (DD != DiffusionKind::none) {
        double drho_ji = rhoj - a.rho;
        if constexpr (DD == DiffusionKind::fourtakas_2019) drho_ji -= hydrostatic(a.z - z[j]);
        // the term is antisymmetric in the density difference; the volume is the other particle's
        const double r2_guarded = r2 * d * r * s;  // r^2 / e
        a.drho += molteni_colagrossi_pair(delta_h_c0, drho_ji, F, r2_guarded, m * inv_rhoj);
        drho[j] += molteni_colagrossi_pair(delta_h_c0, -drho_ji, F, r2_guarded, m * inv_rhoi);
      }
    }
  }

  // A run of n pairs of i (sphflume/pair_sweep.hpp lists them, none of two walls): the terms of all n in
  // one loop the compiler vectorises (gathers of j's operands), the shifting sums in a second, then added to
  // i and j one by one. Only where every pair takes the general formula: not with the repulsive wall's force
  // row.
  static constexpr bool kBlocks = BM != BoundaryModelKind::repulsive;
  void pair_block(Acc& a, const std::uint32_t* js, const double* fjs, const double* dxs, const double* dzs,
                  const double* r2s, std::uint32_t n) requires kBlocks {
    constexpr std::uint32_t kMax = 64;
    double taxj[kMax], tazj[kMax], tdrj[kMax], txuj[kMax], txwj[kMax], tmu[kMax];
    // with SH: what the first loop passes to the second, and j's shifting sums
    double tW[SH ? kMax : 1], tF[SH ? kMax : 1], tvj[SH ? kMax : 1], tdu[SH ? kMax : 1], tdw[SH ? kMax : 1];
    double tgx[SH ? kMax : 1], tgz[SH ? kMax : 1], tdiv[SH ? kMax : 1], tudx[SH ? kMax : 1], tudz[SH ? kMax : 1],
        twdx[SH ? kMax : 1], twdz[SH ? kMax : 1], tlxx[SH ? kMax : 1], tlxz[SH ? kMax : 1];
    const double fi = a.fluid ? 1.0 : 0.0;
    const Acc ai{a.u, a.w, a.z, a.rho, a.pr, a.c, a.fluid};
    // i's sums over the block in vector lanes (a different summation order from pair-by-pair)
    double sax = 0.0, saz = 0.0, sdrho = 0.0, sxu = 0.0, sxw = 0.0, smu = 0.0;
#pragma omp simd reduction(+ : sax, saz, sdrho, sxu, sxw) reduction(max : smu)
    for (std::uint32_t k = 0; k < n; ++k) {
      const int j = static_cast<int>(js[k]);
      const Terms t = terms(ai, fi, fjs[k], u[j], w[j], rho[j], pr[j], c[j], dxs[k], dzs[k], r2s[k]);
      sax += t.axi; saz += t.azi; sdrho += t.drhoi; sxu += t.xui; sxw += t.xwi;
      smu = smu > t.amu ? smu : t.amu;
      taxj[k] = t.axj; tazj[k] = t.azj; tdrj[k] = t.drhoj; txuj[k] = t.xuj; txwj[k] = t.xwj; tmu[k] = t.amu;
      if constexpr (SH) { tW[k] = t.W; tF[k] = t.F; tvj[k] = m * t.inv_rhoj; tdu[k] = t.duij; tdw[k] = t.dwij; }
    }
    a.ax += sax; a.az += saz; a.drho += sdrho; a.xu += sxu; a.xw += sxw;
    a.mu = std::max(a.mu, static_cast<float>(smu));
    if constexpr (SH) {
      // shifting_pair's sums, i's taken only when i is fluid, j's (in the arrays) only when j is
      const double vi = m / a.rho, W_dx = shift.W_dx;
      double sgx = 0.0, sgz = 0.0, sdiv = 0.0, sudx = 0.0, sudz = 0.0, swdx = 0.0, swdz = 0.0, slxx = 0.0, slxz = 0.0;
#pragma omp simd reduction(+ : sgx, sgz, sdiv, sudx, sudz, swdx, swdz, slxx, slxz)
      for (std::uint32_t k = 0; k < n; ++k) {
        const double vj = tvj[k], vij = fjs[k] * vi;
        const ShiftTerms q = shifting_terms(tW[k], W_dx, tF[k], dxs[k], dzs[k], r2s[k], tdu[k], tdw[k]);
        sgx += vj * q.tx; sgz += vj * q.tz; sdiv -= vj * q.fr2;
        sudx += vj * q.fux; sudz += vj * q.fuz; swdx += vj * q.fwx; swdz += vj * q.fwz;
        slxx -= vj * q.fxx; slxz -= vj * q.fxz;
        tgx[k] = -vij * q.tx; tgz[k] = -vij * q.tz; tdiv[k] = -vij * q.fr2;
        tudx[k] = vij * q.fux; tudz[k] = vij * q.fuz; twdx[k] = vij * q.fwx; twdz[k] = vij * q.fwz;
        tlxx[k] = -vij * q.fxx; tlxz[k] = -vij * q.fxz;
      }
      if (a.fluid) {
        a.gx += sgx; a.gz += sgz; a.div += sdiv;
        a.udx += sudx; a.udz += sudz; a.wdx += swdx; a.wdz += swdz;
        a.lxx += slxx; a.lxz += slxz;
      }
    }
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t j = js[k];
      if constexpr (DD == DiffusionKind::fourtakas_2019) {
        if (!hydrostatic.in_series_range(dzs[k])) {
          const Terms t = terms(ai, fi, fjs[k], u[j], w[j], rho[j], pr[j], c[j], dxs[k], dzs[k], r2s[k]);
          double to_i, to_j;
          hydrostatic_series_correction(fi, fjs[k], ai.rho, rho[j], t.F, dzs[k], r2s[k], to_i, to_j);
          a.drho += to_i;
          tdrj[k] += to_j;
        }
      }
      const float amu = static_cast<float>(tmu[k]);
      max_mu[j] = std::max(max_mu[j], amu);
      drho[j] += tdrj[k];
      ax[j] += taxj[k]; az[j] += tazj[k];
      if constexpr (XS) { xu[j] += txuj[k]; xw[j] += txwj[k]; }
      if constexpr (SH) {
        shift.grad_x[j] += static_cast<float>(tgx[k]);
        shift.grad_z[j] += static_cast<float>(tgz[k]);
        shift.div[j] += static_cast<float>(tdiv[k]);
        shift.dudx[j] += static_cast<float>(tudx[k]);
        shift.dudz[j] += static_cast<float>(tudz[k]);
        shift.dwdx[j] += static_cast<float>(twdx[k]);
        shift.dwdz[j] += static_cast<float>(twdz[k]);
        shift.lxx[j] += static_cast<float>(tlxx[k]);
        shift.lxz[j] += static_cast<float>(tlxz[k]);
      }
    }
  }
};

// Wall particles of the extrapolated model, and the kernel-completion particles of the repulsive wall (those
// without a force-row normal): pressure extrapolated from their fluid neighbours,
// P_b = sum_f (P_f + rho_f (g - a_b).(r_b - r_f)) W_bf / sum_f W_bf (Adami, Hu & Adams 2012, eq. 27), none
// below zero, and the density of that pressure. a_b is the paddle's acceleration for paddle particles, zero
// for fixed walls. A particle with no fluid neighbour rests at rho0.
template <class K>
void extrapolate_wall_pressure(Particles& P, const NeighbourGrid& g, const RateParams& prm) {
  const std::size_t n = P.size();
  const double h = prm.h, support2 = K::support * K::support * h * h;
  const TaitEos eos = prm.eos;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t b = 0; b < n; ++b) {
    if (P.kind[b] == Kind::fluid || (prm.normal_x && (prm.normal_x[b] != 0.0 || prm.normal_z[b] != 0.0))) continue;
    const bool paddle = P.kind[b] == Kind::paddle;
    const double gx = paddle ? -prm.paddle_ax : 0.0, gz = -prm.gravity - (paddle ? prm.paddle_az : 0.0);
    NeighbourGrid::Range r[3];
    g.stencil(static_cast<int>(g.cell_of[b] / g.ncz), static_cast<int>(g.cell_of[b] % g.ncz), r);
    double sw = 0.0, spw = 0.0;
    for (const auto& rg : r)
      for (std::uint32_t f = rg.begin; f < rg.end; ++f) {
        if (P.kind[f] != Kind::fluid) continue;
        const double dx = P.x[b] - P.x[f], dz = P.z[b] - P.z[f], r2 = dx * dx + dz * dz;
        if (r2 >= support2) continue;
        const double W = K::W(std::sqrt(r2), h);
        sw += W;
        spw += (P.p[f] + P.rho[f] * (gx * dx + gz * dz)) * W;
      }
    const double p = sw > 0.0 ? std::max(spw / sw, 0.0) : 0.0;
    const double rho = tait_density(eos, p);
    P.rho[b] = rho;
    P.p[b] = p;
    P.pr[b] = p / (rho * rho);
    P.c[b] = tait_sound_speed(eos, rho);
  }
}

template <class K, BoundaryModelKind BM, DiffusionKind DD, bool SH, bool XS>
void rates_impl(Particles& P, const NeighbourGrid& g, const RateParams& prm) {
  const std::size_t n = P.size();
  const TaitEos eos = prm.eos;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double p = tait_pressure(eos, P.rho[i]);
    P.p[i] = p;
    P.pr[i] = p / (P.rho[i] * P.rho[i]);
    P.c[i] = tait_sound_speed(eos, P.rho[i]);
    P.ax[i] = P.az[i] = P.drho[i] = P.xu[i] = P.xw[i] = 0.0;
    P.max_mu[i] = 0.0f;
    if constexpr (SH) {
      prm.shift.grad_x[i] = prm.shift.grad_z[i] = prm.shift.div[i] = 0.0f;
      prm.shift.dudx[i] = prm.shift.dudz[i] = prm.shift.dwdx[i] = prm.shift.dwdz[i] = 0.0f;
      prm.shift.lxx[i] = prm.shift.lxz[i] = 0.0f;
    }
  }
  if constexpr (extrapolates_wall_pressure(BM)) extrapolate_wall_pressure<K>(P, g, prm);
  PairLoop<K, BM, DD, SH, XS> loop(P, prm);
  sweep_pairs(P, g, K::support * K::support * prm.h * prm.h, loop, prm.pair_blocks);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid) {
      P.az[i] -= prm.gravity;
      P.xu[i] = P.u[i] + prm.xsph_epsilon * P.xu[i];
      P.xw[i] = P.w[i] + prm.xsph_epsilon * P.xw[i];
    } else {
      P.ax[i] = P.az[i] = 0.0;
      P.xu[i] = P.u[i];
      P.xw[i] = P.w[i];
      if (extrapolates_wall_pressure(BM)) P.drho[i] = 0.0;
    }
  }
}

template <class K, BoundaryModelKind BM, bool SH, bool XS>
RatesFn pick_diffusion(DiffusionKind d) {
  switch (d) {
    case DiffusionKind::molteni_colagrossi_2009: return &rates_impl<K, BM, DiffusionKind::molteni_colagrossi_2009, SH, XS>;
    case DiffusionKind::fourtakas_2019: return &rates_impl<K, BM, DiffusionKind::fourtakas_2019, SH, XS>;
    default: return &rates_impl<K, BM, DiffusionKind::none, SH, XS>;
  }
}

// Shifting needs the walls in the concentration: wall-particle models only (the loader refuses the repulsive one).
template <class K, bool XS>
RatesFn pick_boundary(BoundaryModelKind b, DiffusionKind d, bool shifting) {
  if (b == BoundaryModelKind::repulsive)
    return shifting ? nullptr : pick_diffusion<K, BoundaryModelKind::repulsive, false, XS>(d);
  if (b == BoundaryModelKind::extrapolated)
    return shifting ? pick_diffusion<K, BoundaryModelKind::extrapolated, true, XS>(d)
                    : pick_diffusion<K, BoundaryModelKind::extrapolated, false, XS>(d);
  return shifting ? pick_diffusion<K, BoundaryModelKind::dynamic, true, XS>(d)
                  : pick_diffusion<K, BoundaryModelKind::dynamic, false, XS>(d);
}

template <class K>
RatesFn pick_xsph(BoundaryModelKind b, DiffusionKind d, bool shifting, bool xsph) {
  return xsph ? pick_boundary<K, true>(b, d, shifting) : pick_boundary<K, false>(b, d, shifting);
}

}  // namespace

RatesFn select_rates(KernelKind k, BoundaryModelKind b, DiffusionKind d, bool shifting, bool xsph) {
  return k == KernelKind::wendland_c2 ? pick_xsph<WendlandC2>(b, d, shifting, xsph)
                                      : pick_xsph<CubicSpline>(b, d, shifting, xsph);
}

}  // namespace sphflume
