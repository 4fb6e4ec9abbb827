// The SPH rates: the equation of state per particle, the wall pressure from the fluid where the wall model
// takes it, one sweep over the pairs (solver/pair_loop.hpp), then gravity and the XSPH velocity per particle.
#include "sphflume/solver/rates.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/kern/mirrored_wall_density.hpp"
#include "sphflume/kern/pair_terms.hpp"
#include "sphflume/kern/xsph.hpp"
#include "sphflume/solver/boundary_models.hpp"
#include "sphflume/solver/pair_loop.hpp"
#include "sphflume/sweep/gather.hpp"
#include "sphflume/sweep/pair_sweep.hpp"

namespace sphflume {
namespace {

// The particles of the cell columns [first, last) (clipped to the grid): one index range, the particles being
// sorted column-major.
struct IndexRange {
  std::size_t begin, end;
};
IndexRange particles_of_columns(const NeighbourGrid& g, int first, int last) {
  const auto at = [&](int cx) { return g.cell_start[static_cast<std::size_t>(std::clamp(cx, 0, g.ncx)) * g.ncz]; };
  return {at(first), std::max(at(first), at(last))};
}

// g - a_b, the body force a wall particle's pressure is carried along (Adami, Hu & Adams 2012, eq. 27): a_b
// the paddle's acceleration for paddle particles, zero for fixed walls.
struct WallBodyForce {
  double gx, gz;
};
WallBodyForce wall_body_force(const RateParams& prm, Kind k) {
  const bool paddle = k == Kind::paddle;
  return {paddle ? -prm.paddle_ax : 0.0, -prm.gravity - (paddle ? prm.paddle_az : 0.0)};
}

// Wall particles of the extrapolated model, and the kernel-completion particles of the repulsive wall (those
// without a force-row normal): pressure extrapolated from their fluid neighbours,
// P_b = sum_f (P_f + rho_f (g - a_b).(r_b - r_f)) W_bf / sum_f W_bf (Adami, Hu & Adams 2012, eq. 27), none
// below zero, and the density of that pressure (g - a_b: wall_body_force). A particle with no fluid neighbour
// rests at rho0. With BM::adami_wall_pairs the same sums give the wall's mirrored velocity for the viscous
// term (eq. 23); a fluid particle's is its own.
template <class K, class BM>
void extrapolate_wall_pressure(Particles& P, const NeighbourGrid& g, const RateParams& prm, IndexRange r) {
  const std::size_t n = P.size();
  const double h = prm.h, support2 = K::support * K::support * h * h;
  const TaitEos eos = prm.eos;
  if constexpr (BM::adami_wall_pairs) {
    P.uv.resize(n);
    P.wv.resize(n);
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t b = r.begin; b < r.end; ++b) {
    if (P.kind[b] == Kind::fluid) {
      if constexpr (BM::adami_wall_pairs) { P.uv[b] = P.u[b]; P.wv[b] = P.w[b]; }
      continue;
    }
    if (prm.normal_x && (prm.normal_x[b] != 0.0 || prm.normal_z[b] != 0.0)) continue;
    const auto [gx, gz] = wall_body_force(prm, P.kind[b]);
    double sw = 0.0, spw = 0.0, suw = 0.0, sww = 0.0, snx = 0.0, snz = 0.0;
    for_each_fluid_neighbour_of(P, g, b, support2, [&](std::uint32_t f, double dx, double dz, double r2) {
      const double W = K::W(std::sqrt(r2), h);
      sw += W;
      spw += adami_2012_wall_pressure_term(P.p[f], P.rho[f], gx, gz, dx, dz) * W;
      if constexpr (BM::adami_wall_pairs) { suw += P.u[f] * W; sww += P.w[f] * W; snx -= dx * W; snz -= dz * W; }
    });
    const double p = sw > 0.0 ? std::max(spw / sw, 0.0) : 0.0;
    const double rho = tait_density(eos, p);
    P.rho[b] = rho;
    P.p[b] = p;
    P.pr[b] = p / (rho * rho);
    P.c[b] = tait_sound_speed(eos, rho);
    if constexpr (BM::adami_wall_pairs) {
      P.uv[b] = P.u[b];
      P.wv[b] = P.w[b];
      const double nl = std::hypot(snx, snz);
      if (sw > 0.0 && nl > 0.0)
        mirror_normal_velocity(P.u[b], P.w[b], suw / sw, sww / sw, snx / nl, snz / nl, P.uv[b], P.wv[b]);
    }
  }
}

// mDBC wall particles (English et al. 2022, kern/mirrored_wall_density.hpp): each one's pressure from the
// fluid's density at its ghost node r_g = r_b + (normal_x, normal_z), the wall particle mirrored through the
// wall surface, carried back to the particle with the wall's normal pressure gradient,
// p_b = p(rho_g) + rho_g (g - a_b).(r_b - r_g), as Adami, Hu & Adams (2012, eq. 27) carry each fluid
// neighbour's: at a wall the fluid's normal acceleration is the wall's, so that gradient is the momentum
// equation's, where the full mDBC's fitted density gradient is a noisy estimate of it, multiplied by up to
// 2 (layers - 1/2) dx (without density diffusion it drove the still tank unstable at alpha = 0.01), and
// zero where the node's support is too thin to fit one (a deep row's node above the water of a shallow
// wedge: its wall then pulled the water into the bed); g - a_b is wall_body_force's. A node with no fluid
// neighbour leaves its wall at rho0. No suction: the pressure is kept at or above zero, and unless
// boundary.no_suction = "pressure" the density with it at or above rho0. Neither has a memory: the next
// evaluation starts again from the fluid.
template <class K>
void mirror_wall_density(Particles& P, const NeighbourGrid& g, const RateParams& prm, IndexRange r) {
  const double h = prm.h, support2 = K::support * K::support * h * h, m = P.mass;
  const TaitEos eos = prm.eos;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t b = r.begin; b < r.end; ++b) {
    if (P.kind[b] == Kind::fluid) continue;
    const double ox = prm.normal_x[b], oz = prm.normal_z[b];
    const double xg = P.x[b] + ox, zg = P.z[b] + oz;
    GhostNodeSums sums;
    for_each_fluid_neighbour(P, g, g.cell_x(xg), g.cell_z(zg), xg, zg, support2,
                             [&](std::uint32_t f, double dx, double dz, double r2) {
                               const double q = std::sqrt(r2);
                               sums.add(m, P.rho[f], K::W(q, h), K::dWdr_over_r(q, h), dx, dz);
                             });
    double p = 0.0;
    if (!sums.empty()) {
      const auto [gx, gz] = wall_body_force(prm, P.kind[b]);
      const double rho_g = english_2022_ghost_density(sums, eos.rho0);
      p = adami_2012_wall_pressure_term(tait_pressure(eos, rho_g), rho_g, gx, gz, -ox, -oz);
    }
    const double rho = prm.wall_pressure_floor ? tait_density(eos, p) : tait_density(eos, std::max(p, 0.0));
    p = std::max(p, 0.0);
    P.rho[b] = rho;
    P.p[b] = p;
    P.pr[b] = p / (rho * rho);
    P.c[b] = tait_sound_speed(eos, rho);
  }
}

// The walls' pressure where the model takes it from the fluid: mirrored (mDBC) or extrapolated (Adami).
template <class K, class BM>
void wall_pressure_from_fluid(Particles& P, const NeighbourGrid& g, const RateParams& prm, IndexRange r) {
  if constexpr (BM::density_from_ghost) mirror_wall_density<K>(P, g, prm, r);
  else if constexpr (BM::pressure_from_fluid) extrapolate_wall_pressure<K, BM>(P, g, prm, r);
}

// Pressure, p / rho^2 and sound speed of every particle from its density (Tait), and its sums cleared.
template <bool SH>
void start_evaluation(Particles& P, const RateParams& prm, IndexRange r) {
  const TaitEos eos = prm.eos;
#pragma omp parallel for schedule(static)
  for (std::size_t i = r.begin; i < r.end; ++i) {
    const double p_eos = tait_pressure(eos, P.rho[i]);
    const double p = prm.wall_pressure_floor && P.kind[i] == Kind::boundary ? std::max(0.0, p_eos) : p_eos;
    P.p[i] = p;
    P.pr[i] = p / (P.rho[i] * P.rho[i]);
    P.c[i] = tait_sound_speed(eos, P.rho[i]);
    P.ax[i] = P.az[i] = P.drho[i] = P.xu[i] = P.xw[i] = 0.0;
    P.max_mu[i] = 0.0f;
    if constexpr (SH) prm.shift.clear(i);
  }
}

// Gravity and the XSPH velocity for the fluid; a wall particle neither accelerates nor advects, and with a
// wall pressure taken from the fluid its density does not follow the continuity equation either.
template <class BM>
void finish_evaluation(Particles& P, const RateParams& prm) {
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::fluid) {
      P.az[i] -= prm.gravity;
      P.xu[i] = monaghan_1989_xsph_velocity(P.u[i], prm.xsph_epsilon, P.xu[i]);
      P.xw[i] = monaghan_1989_xsph_velocity(P.w[i], prm.xsph_epsilon, P.xw[i]);
    } else {
      P.ax[i] = P.az[i] = 0.0;
      P.xu[i] = P.u[i];
      P.xw[i] = P.w[i];
      if constexpr (!BM::wall_density_evolves) P.drho[i] = 0.0;
    }
  }
}

// The interior part prepares (equation of state, sums cleared, wall pressure) only what its pairs read, and
// the rest prepares everything else before its pairs: each particle once, as in the whole evaluation.
template <class K, class BM, DiffusionKind DD, bool SH, bool XS>
void rates_impl(Particles& P, const NeighbourGrid& g, const RateParams& prm, const EvaluationPart& part) {
  const double support2 = K::support * K::support * prm.h * prm.h;
  const std::size_t n = P.size();
  // the loop takes the arrays' addresses: after the wall pressure, which sizes the mirrored velocities
  const auto sweep = [&](int first, int last) {
    // the block path has no gradient correction: pair by pair with one
    sweep_pairs(P, g, support2, PairLoop<K, BM, DD, SH, XS>(P, prm), prm.pair_blocks && !prm.correction, first, last);
  };
  if (part.which == EvaluationPart::whole) {
    start_evaluation<SH>(P, prm, {0, n});
    wall_pressure_from_fluid<K, BM>(P, g, prm, {0, n});
    sweep(0, g.ncx);
    finish_evaluation<BM>(P, prm);
    return;
  }
  const IndexRange read = particles_of_columns(g, part.first - 1, part.last + 2);
  const IndexRange walls = particles_of_columns(g, part.first, part.last + 1);
  if (part.which == EvaluationPart::interior) {
    start_evaluation<SH>(P, prm, read);
    wall_pressure_from_fluid<K, BM>(P, g, prm, walls);
    sweep(part.first, part.last);
    return;
  }
  start_evaluation<SH>(P, prm, {0, read.begin});
  start_evaluation<SH>(P, prm, {read.end, n});
  wall_pressure_from_fluid<K, BM>(P, g, prm, {0, walls.begin});
  wall_pressure_from_fluid<K, BM>(P, g, prm, {walls.end, n});
  sweep(0, part.first);
  sweep(part.last, g.ncx);
  finish_evaluation<BM>(P, prm);
}

template <class K, class BM, bool SH, bool XS>
RatesFn pick_diffusion(DiffusionKind d) {
  switch (d) {
    case DiffusionKind::molteni_colagrossi_2009: return &rates_impl<K, BM, DiffusionKind::molteni_colagrossi_2009, SH, XS>;
    case DiffusionKind::fourtakas_2019: return &rates_impl<K, BM, DiffusionKind::fourtakas_2019, SH, XS>;
    default: return &rates_impl<K, BM, DiffusionKind::none, SH, XS>;
  }
}

// Shifting needs the walls in the concentration: wall-particle models only (the loader refuses the repulsive one).
template <class K, class BM, bool XS>
RatesFn pick_shifting(DiffusionKind d, bool shifting) {
  if constexpr (BM::force_row) {
    return shifting ? nullptr : pick_diffusion<K, BM, false, XS>(d);
  } else {
    return shifting ? pick_diffusion<K, BM, true, XS>(d) : pick_diffusion<K, BM, false, XS>(d);
  }
}

}  // namespace

EvaluationPart interior_columns(const NeighbourGrid& g, const std::vector<char>& current) {
  // the run [c0, c1) of columns whose particles are all current that holds the most particles (not the most
  // columns: a shared run's grid spans the whole flume, and the columns beyond its halo are empty)
  int best0 = 0, best1 = 0, c0 = 0;
  const auto held = [&](int a, int b) { const IndexRange r = particles_of_columns(g, a, b); return r.end - r.begin; };
  for (int cx = 0; cx <= g.ncx; ++cx) {
    bool all = cx < g.ncx;
    if (all) {
      const IndexRange r = particles_of_columns(g, cx, cx + 1);
      for (std::size_t i = r.begin; i < r.end && all; ++i) all = current[i] != 0;
    }
    if (all) continue;
    if (held(c0, cx) > held(best0, best1)) { best0 = c0; best1 = cx; }
    c0 = cx + 1;
  }
  // the interior reads one column before its first and two after its last; none beyond the grid's ends
  const int first = best0 == 0 ? 0 : best0 + 1, last = best1 == g.ncx ? g.ncx : best1 - 2;
  if (last <= first) return {};
  return {EvaluationPart::interior, first, last};
}

RatesFn select_rates(KernelKind k, BoundaryModelKind b, DiffusionKind d, bool shifting, bool xsph) {
  return with_kernel(k, [&](auto kernel) {
    using K = decltype(kernel);
    return with_boundary_model(b, [&](auto model) {
      using BM = decltype(model);
      return xsph ? pick_shifting<K, BM, true>(d, shifting) : pick_shifting<K, BM, false>(d, shifting);
    });
  });
}

}  // namespace sphflume
