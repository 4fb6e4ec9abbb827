// The shift of each fluid particle from the sums of the rates pass; the fluid particles next to the free
// surface take the outward normal -grad C / |grad C| of their surface neighbours (a serial walk over the
// surface particles, a small fraction of all) and shift only along it.
#include "sphflume/solver/shifting.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/kern/kernels.hpp"

namespace sphflume {
namespace {

template <class K>
void spread_surface_normals(const Particles& P, const NeighbourGrid& g, const ShiftParams& prm,
                            const std::vector<float>& gx, const std::vector<float>& gz, const std::vector<float>& div,
                            std::vector<float>& nx, std::vector<float>& nz) {
  const double support2 = K::support * K::support * prm.h * prm.h;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid || div[i] >= prm.surface_threshold) continue;
    const float gl = std::hypot(gx[i], gz[i]);
    if (gl == 0.0f) continue;
    const double ox = -gx[i] / gl, oz = -gz[i] / gl;
    NeighbourGrid::Range r[3];
    g.stencil(static_cast<int>(g.cell_of[i]) / g.ncz, static_cast<int>(g.cell_of[i]) % g.ncz, r);
    for (const auto& rg : r)
      for (std::uint32_t j = rg.begin; j < rg.end; ++j) {
        if (P.kind[j] != Kind::fluid || div[j] < prm.surface_threshold) continue;
        const double r2 = (P.x[i] - P.x[j]) * (P.x[i] - P.x[j]) + (P.z[i] - P.z[j]) * (P.z[i] - P.z[j]);
        if (r2 >= support2) continue;
        const double W = K::W(std::sqrt(r2), prm.h);
        nx[j] += static_cast<float>(W * ox);
        nz[j] += static_cast<float>(W * oz);
      }
  }
}

}  // namespace

ShiftSums ParticleShifter::sums(std::size_t n) {
  for (auto* v : {&gx_, &gz_, &div_, &nx_, &nz_, &udx_, &udz_, &wdx_, &wdz_, &lxx_, &lxz_}) v->resize(n);
  const double W_dx = prm_.kernel == KernelKind::wendland_c2 ? WendlandC2::W(prm_.dx, prm_.h) : CubicSpline::W(prm_.dx, prm_.h);
  return ShiftSums{gx_.data(),  gz_.data(),  div_.data(), udx_.data(), udz_.data(),
                   wdx_.data(), wdz_.data(), lxx_.data(), lxz_.data(), W_dx};
}

void ParticleShifter::apply(Particles& P, const NeighbourGrid& g, double dt) {
  const std::size_t n = P.size();
  std::fill(nx_.begin(), nx_.end(), 0.0f);
  std::fill(nz_.begin(), nz_.end(), 0.0f);
  if (prm_.kernel == KernelKind::wendland_c2)
    spread_surface_normals<WendlandC2>(P, g, prm_, gx_, gz_, div_, nx_, nz_);
  else
    spread_surface_normals<CubicSpline>(P, g, prm_, gx_, gz_, div_, nx_, nz_);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const double D = shifting_diffusivity(prm_.coefficient, prm_.h, std::hypot(P.u[i], P.w[i]), dt);
    double sx = -D * gx_[i], sz = -D * gz_[i];
    double mx = nx_[i], mz = nz_[i];
    // a surface particle takes its own normal, along which its whole shift lies: it does not move
    if (div_[i] < prm_.surface_threshold) { mx = -gx_[i]; mz = -gz_[i]; }
    const double ml = std::hypot(mx, mz);
    if (ml > 0.0) remove_normal_part(sx, sz, mx / ml, mz / ml);
    P.x[i] += sx;
    P.z[i] += sz;
    // Lind et al. (2012): a Taylor step carries the velocity to the shifted position
    if (prm_.correct_velocity) {
      double du, dw;
      renormalised_taylor_step(sx, sz, udx_[i], udz_[i], wdx_[i], wdz_[i], lxx_[i], lxz_[i], div_[i] - lxx_[i], du, dw);
      P.u[i] += du;
      P.w[i] += dw;
    }
  }
}

}  // namespace sphflume
