#pragma once
// The visitor of the pair sweep (sweep/pair_sweep.hpp) for the rates pass: for each pair it takes the WCSPH
// terms from the kern/ functions and adds them to i and j, either a block of i's pairs at once (`pair_block`,
// vectorised, through kern/pair_terms.hpp wcsph_pair_terms, which selects what a wall takes by arithmetic
// masks) or one pair at a time (`pair`: the same functions, with branches where a wall takes less; measured
// 5% faster than the masked form on the benchmark), and with SH it also gathers the particle-shifting sums
// (kern/shifting.hpp) from the same kernel values. With RateParams::correction the pressure term takes each
// particle's kernel gradient correction (kern/gradient_correction.hpp), pair by pair only.
// Compiled for a kernel K, a wall model BM (solver/boundary_models.hpp), a density diffusion DD, with or without
// the shifting sums (SH) and the XSPH sums (XS, Monaghan 1989; a scene with xsph_epsilon = 0 goes without).
// It holds raw array pointers and its constants by value: sweep_pairs gives each thread a copy, so the
// constants stay in registers. Particle i's operands and sums live in an Acc for the whole run of its pairs.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sphflume/kern/density_diffusion.hpp"
#include "sphflume/kern/eos.hpp"
#include "sphflume/kern/gradient_correction.hpp"
#include "sphflume/kern/pair_terms.hpp"
#include "sphflume/kern/shifting.hpp"
#include "sphflume/solver/boundary_models.hpp"
#include "sphflume/solver/rates.hpp"
#include "sphflume/sweep/particles.hpp"

namespace sphflume {

template <class K, class BM, DiffusionKind DD, bool SH, bool XS>
struct PairLoop {
  const double *u, *w, *z, *rho, *pr, *c;
  const double *uv, *wv;  // the viscous term's velocities, with BM::adami_wall_pairs only
  const Kind* kind;
  double *ax, *az, *drho, *xu, *xw;
  float* max_mu;
  const Symmetric2* correction;  // each particle's kernel gradient correction, or nullptr (RateParams::correction)
  ShiftSumArrays shift;
  PairConstants k;
  Fourtakas2019Hydrostatic hydrostatic;
  RepulsiveBoundary::Row wall;  // with the repulsive model only

  PairLoop(Particles& P, const RateParams& r)
      : u(P.u.data()), w(P.w.data()), z(P.z.data()), rho(P.rho.data()), pr(P.pr.data()), c(P.c.data()),
        uv(P.uv.data()), wv(P.wv.data()),
        kind(P.kind.data()), ax(P.ax.data()), az(P.az.data()), drho(P.drho.data()), xu(P.xu.data()),
        xw(P.xw.data()), max_mu(P.max_mu.data()), correction(r.correction), shift(r.shift),
        k(pair_constants<K>(r.h, P.mass, r.alpha, r.alpha_wall, r.delta, r.eos.c0)),
        hydrostatic(r.eos.rho0, r.gravity, tait_B(r.eos), r.eos.gamma),
        wall{r.normal_x, r.normal_z, r.wall_spacing, r.wall_viscosity, r.still_water_level, r.still_water_depth,
             r.eos.c0, r.eos.rho0} {}

  // Particle i's operands and its sums over the run of its pairs.
  struct Acc {
    PairOperand op;
    double z;
    bool fluid;
    double ax = 0.0, az = 0.0, drho = 0.0, xu = 0.0, xw = 0.0;
    ShiftSum shift{};
    float mu = 0.0f;
  };

  [[gnu::always_inline]] PairOperand operand(std::size_t j) const {
    if constexpr (BM::adami_wall_pairs) return {u[j], w[j], rho[j], pr[j], c[j], uv[j], wv[j]};
    else return {u[j], w[j], rho[j], pr[j], c[j]};
  }
  [[gnu::always_inline]] Acc open(std::size_t i) const { return Acc{operand(i), z[i], kind[i] == Kind::fluid}; }

  [[gnu::always_inline]] void close(const Acc& a, std::size_t i) {
    ax[i] += a.ax; az[i] += a.az; drho[i] += a.drho; xu[i] += a.xu; xw[i] += a.xw;
    max_mu[i] = std::max(max_mu[i], a.mu);
    if constexpr (SH) shift.add(i, a.shift);
  }

  // A force-row pair of the repulsive wall (one particle of the pair in the force row): its force on the
  // fluid particle, and true; false for any other pair, which takes the WCSPH terms (the completion rows too,
  // with the pressure extrapolate_wall_pressure gave them).
  [[gnu::always_inline]] bool force_row_pair(Acc& a, std::size_t i, std::size_t j, bool fi, bool fj, double dx, double dz, double r2) {
    if constexpr (BM::force_row) {
      double fx, fz;
      if (!fj && wall.is_force_row(j)) {
        RepulsiveBoundary::force<K>(wall, k.m, k.h, k.eta2, a.op.u, a.op.w, a.z, a.op.rho, a.op.c, j, u[j], w[j], dx,
                                    dz, r2, fx, fz);
        a.ax += fx; a.az += fz;
        return true;
      }
      if (!fi && wall.is_force_row(i)) {
        RepulsiveBoundary::force<K>(wall, k.m, k.h, k.eta2, u[j], w[j], z[j], rho[j], c[j], i, a.op.u, a.op.w, -dx,
                                    -dz, r2, fx, fz);
        ax[j] += fx; az[j] += fz;
        return true;
      }
    }
    return false;
  }

  // One pair, r_ij = r_i - r_j, both within the support, taken alone: the terms of wcsph_pair_terms from the
  // same kern functions, with the branches that pay off one pair at a time (a wall takes no momentum, XSPH or
  // diffusion; Rates.PairBlocksMatchPairByPair keeps the two equal). No two walls: sweep/support_list.hpp
  // leaves those pairs out.
  [[gnu::always_inline]] void pair(Acc& a, std::size_t i, std::size_t j, double dx, double dz, double r2) {
    const bool fi = a.fluid, fj = kind[j] == Kind::fluid;
    if (force_row_pair(a, i, j, fi, fj, dx, dz, r2)) return;
    const double rhoj = rho[j];
    const PairReciprocals q = pair_reciprocals<DD != DiffusionKind::none>(r2, k.eta2, a.op.rho, rhoj);
    double W, F;
    K::W_and_F(q.r * k.inv_h, k.h * (q.d * q.e * q.s), k.kernel_a, k.kernel_b, W, F);
    const double duij = a.op.u - u[j], dwij = a.op.w - w[j];
    const double udotr = duij * dx + dwij * dz;
    const double inv_rho_mean = 2.0 * q.d * q.r * q.e;
    double vdotr = udotr;
    if constexpr (BM::adami_wall_pairs) vdotr = (a.op.uv - uv[j]) * dx + (a.op.wv - wv[j]) * dz;
    const double mu = monaghan_1992_mu(k.h, vdotr, q.d * q.r * q.s);
    const float amu = static_cast<float>(std::abs(mu));
    a.mu = std::max(a.mu, amu);
    max_mu[j] = std::max(max_mu[j], amu);
    const double pi_ij = monaghan_1992_pi(fi && fj ? k.alpha : k.alpha_wall, 0.5 * (a.op.c + c[j]),
                                          branchless_min(mu, 0.0), inv_rho_mean);
    if constexpr (SH) shifting_pair(a, j, fj, W, F, duij, dwij, dx, dz, r2);
    double pri = a.op.pr, prj = pr[j];
    if constexpr (BM::clips_fluid_tension) {
      if (!fi) prj = wall_pair_pressure_term(prj);
      if (!fj) pri = wall_pair_pressure_term(pri);
    }
    const double dcont = sph_continuity_pair(k.m, F, udotr);
    a.drho += dcont;
    drho[j] += dcont;
    double fx, fz;
    if (correction) {
      // the pressure gradient through each particle's own correction: i's L_i^-1 r_ij, j's L_j^-1 r_ij
      double gix, giz, gjx, gjz;
      apply_symmetric(correction[i], dx, dz, gix, giz);
      apply_symmetric(correction[j], dx, dz, gjx, gjz);
      bonet_lok_1999_momentum_pair(k.m, pri, prj, pi_ij, F, dx, dz, gix, giz, gjx, gjz, fx, fz);
    } else {
      const double fpair = sph_momentum_pair(k.m, pri, prj, pi_ij, F);
      fx = fpair * dx;
      fz = fpair * dz;
    }
    if (fi) { a.ax += fx; a.az += fz; }
    if (fj) { ax[j] -= fx; az[j] -= fz; }
    if (fi && fj) {
      if constexpr (XS) {
        const double mw = k.m * inv_rho_mean * W;
        a.xu += monaghan_1989_xsph_pair(mw, -duij);
        a.xw += monaghan_1989_xsph_pair(mw, -dwij);
        xu[j] += monaghan_1989_xsph_pair(mw, duij);
        xw[j] += monaghan_1989_xsph_pair(mw, dwij);
      }
      if constexpr (DD != DiffusionKind::none) {
        double drho_ji = rhoj - a.op.rho;
        if constexpr (DD == DiffusionKind::fourtakas_2019) drho_ji -= hydrostatic(dz);  // exact: pow past the series
        // the term is antisymmetric in the density difference; the volume is the other particle's
        const double r2_guarded = r2 * q.d * q.r * q.s;  // r^2 / e
        a.drho += molteni_colagrossi_2009_pair(k.delta_h_c0, drho_ji, F, r2_guarded, k.m * q.inv_rhoj);
        drho[j] += molteni_colagrossi_2009_pair(k.delta_h_c0, -drho_ji, F, r2_guarded, k.m * q.inv_rhoi);
      }
    }
  }

  // The shifting sums of one pair taken alone: i's when i is fluid, j's when j is.
  [[gnu::always_inline]] void shifting_pair(Acc& a, std::size_t j, bool fj, double W, double F, double duij,
                                            double dwij, double dx, double dz, double r2) {
    const ShiftSum s = shift_pair_term(W, shift.W_dx, F, dx, dz, r2, duij, dwij);
    if (a.fluid) a.shift.add_scaled(s, k.m / rho[j]);
    if (fj) shift.add(j, s.seen_from_j().scaled(k.m / a.op.rho));
  }

  // j's part of a block's pairs, kept between the block's loops.
  struct ShiftBlock {
    static constexpr std::uint32_t kMax = 64;
    double gx[kMax], gz[kMax], div[kMax], udx[kMax], udz[kMax], wdx[kMax], wdz[kMax], lxx[kMax], lxz[kMax];
    [[gnu::always_inline]] void set(std::uint32_t n, const ShiftSum& s) {
      gx[n] = s.gx; gz[n] = s.gz; div[n] = s.div; udx[n] = s.udx; udz[n] = s.udz;
      wdx[n] = s.wdx; wdz[n] = s.wdz; lxx[n] = s.lxx; lxz[n] = s.lxz;
    }
    ShiftSum at(std::uint32_t n) const { return {gx[n], gz[n], div[n], udx[n], udz[n], wdx[n], wdz[n], lxx[n], lxz[n]}; }
  };

  // A run of n pairs of i (sweep/pair_sweep.hpp lists them, none of two walls): the terms of all n in one
  // loop the compiler vectorises (gathers of j's operands), the shifting sums in a second, then added to j
  // one by one. Not with the repulsive wall's force row.
  static constexpr bool kBlocks = !BM::force_row;  // and no gradient correction: rates_impl then goes pair by pair
  void pair_block(Acc& a, const std::uint32_t* js, const double* fjs, const double* dxs, const double* dzs,
                  const double* r2s, std::uint32_t n) requires kBlocks {
    constexpr std::uint32_t kMax = ShiftBlock::kMax;
    double taxj[kMax], tazj[kMax], tdrj[kMax], txuj[kMax], txwj[kMax], tmu[kMax];
    // with SH: what the first loop passes to the second
    double tW[SH ? kMax : 1], tF[SH ? kMax : 1], tvj[SH ? kMax : 1], tdu[SH ? kMax : 1], tdw[SH ? kMax : 1];
    const double fi = a.fluid ? 1.0 : 0.0;
    const PairOperand oi = a.op;
    // i's sums over the block in vector lanes (a different summation order from pair-by-pair)
    double sax = 0.0, saz = 0.0, sdrho = 0.0, sxu = 0.0, sxw = 0.0, smu = 0.0;
#pragma omp simd reduction(+ : sax, saz, sdrho, sxu, sxw) reduction(max : smu)
    for (std::uint32_t q = 0; q < n; ++q) {
      const PairTerms t = terms(oi, fi, js[q], fjs[q], dxs[q], dzs[q], r2s[q]);
      sax += t.axi; saz += t.azi; sdrho += t.drhoi; sxu += t.xui; sxw += t.xwi;
      smu = smu > t.amu ? smu : t.amu;
      taxj[q] = t.axj; tazj[q] = t.azj; tdrj[q] = t.drhoj; txuj[q] = t.xuj; txwj[q] = t.xwj; tmu[q] = t.amu;
      if constexpr (SH) { tW[q] = t.W; tF[q] = t.F; tvj[q] = k.m * t.inv_rhoj; tdu[q] = t.duij; tdw[q] = t.dwij; }
    }
    a.ax += sax; a.az += saz; a.drho += sdrho; a.xu += sxu; a.xw += sxw;
    a.mu = std::max(a.mu, static_cast<float>(smu));
    ShiftBlock sj;
    if constexpr (SH) shifting_block(a, sj, fjs, dxs, dzs, r2s, tW, tF, tvj, tdu, tdw, n);
    for (std::uint32_t q = 0; q < n; ++q) {
      const std::uint32_t j = js[q];
      if constexpr (DD == DiffusionKind::fourtakas_2019)
        if (!hydrostatic.in_series_range(dzs[q]))
          hydrostatic_series_correction(a, fi, j, fjs[q], dxs[q], dzs[q], r2s[q], tdrj[q]);
      max_mu[j] = std::max(max_mu[j], static_cast<float>(tmu[q]));
      drho[j] += tdrj[q];
      ax[j] += taxj[q]; az[j] += tazj[q];
      if constexpr (XS) { xu[j] += txuj[q]; xw[j] += txwj[q]; }
      if constexpr (SH) shift.add(j, sj.at(q));
    }
  }

  // The pair terms as the block takes them: fj as a mask, the volumes whenever diffusion or the shifting sums
  // need them, the Fourtakas difference from its series (hydrostatic_series_correction adds the rest).
  [[gnu::always_inline]] PairTerms terms(const PairOperand& oi, double fi, std::uint32_t j, double fj, double dx,
                                         double dz, double r2) const {
    const double hydro = DD == DiffusionKind::fourtakas_2019 ? hydrostatic.series(dz) : 0.0;
    return wcsph_pair_terms<K, DD, DD != DiffusionKind::none || SH, XS, true, BM::adami_wall_pairs,
                            BM::clips_fluid_tension>(
        k, oi, operand(j), fi, fj, dx, dz, r2, hydro);
  }

  // The shifting sums of a block, from what its first loop kept: i's summed in vector lanes (taken only when i
  // is fluid), j's kept in sj (zero where j is a wall).
  void shifting_block(Acc& a, ShiftBlock& sj, const double* fjs, const double* dxs, const double* dzs,
                      const double* r2s, const double* tW, const double* tF, const double* tvj, const double* tdu,
                      const double* tdw, std::uint32_t n) const {
    const double vi = k.m / a.op.rho, W_dx = shift.W_dx;
    // one scalar per field: the vectoriser reduces scalars, not a struct's members
    double sgx = 0.0, sgz = 0.0, sdiv = 0.0, sudx = 0.0, sudz = 0.0, swdx = 0.0, swdz = 0.0, slxx = 0.0, slxz = 0.0;
#pragma omp simd reduction(+ : sgx, sgz, sdiv, sudx, sudz, swdx, swdz, slxx, slxz)
    for (std::uint32_t q = 0; q < n; ++q) {
      const double vj = tvj[q];
      const ShiftSum s = shift_pair_term(tW[q], W_dx, tF[q], dxs[q], dzs[q], r2s[q], tdu[q], tdw[q]);
      sgx += vj * s.gx; sgz += vj * s.gz; sdiv += vj * s.div;
      sudx += vj * s.udx; sudz += vj * s.udz; swdx += vj * s.wdx; swdz += vj * s.wdz;
      slxx += vj * s.lxx; slxz += vj * s.lxz;
      sj.set(q, s.seen_from_j().scaled(fjs[q] * vi));
    }
    if (a.fluid) a.shift.add_scaled({sgx, sgz, sdiv, sudx, sudz, swdx, swdz, slxx, slxz}, 1.0);
  }

  // Where the Fourtakas series is out of range (a pair far apart in height at a low c0): what the exact
  // hydrostatic difference (pow) adds to i's and j's diffusion terms over the series' (`terms` took the series;
  // the term is linear in the density difference).
  void hydrostatic_series_correction(Acc& a, double fi, std::uint32_t j, double fj, double dx, double dz, double r2,
                                     double& to_j) const {
    const PairTerms t = terms(a.op, fi, j, fj, dx, dz, r2);
    const double series_error = hydrostatic(dz) - hydrostatic.series(dz);  // drho_ji shifts by -series_error
    const double r2_guarded = r2 / (r2 + k.eta2);
    const double both = fi * fj;
    a.drho += both * molteni_colagrossi_2009_pair(k.delta_h_c0, -series_error, t.F, r2_guarded, k.m / rho[j]);
    to_j += both * molteni_colagrossi_2009_pair(k.delta_h_c0, series_error, t.F, r2_guarded, k.m / a.op.rho);
  }
};

}  // namespace sphflume
