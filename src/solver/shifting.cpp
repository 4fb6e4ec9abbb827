// The shift of each fluid particle from the sums of the rates pass; the fluid particles next to the free
// surface take the outward normal -grad C / |grad C| of their surface neighbours (a serial walk over the
// surface particles, a small fraction of all) and shift only along it.
#include "sphflume/solver/shifting.hpp"

#include <algorithm>
#include <cmath>

#include "sphflume/kern/shifting.hpp"
#include "sphflume/sweep/gather.hpp"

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
    for_each_fluid_neighbour_of(P, g, i, support2, [&](std::uint32_t j, double, double, double r2) {
      if (div[j] < prm.surface_threshold) return;
      const double W = K::W(std::sqrt(r2), prm.h);
      nx[j] += static_cast<float>(W * ox);
      nz[j] += static_cast<float>(W * oz);
    });
  }
}

}  // namespace

ShiftSumArrays ParticleShifter::sums(std::size_t n) {
  for (auto* v : {&gx_, &gz_, &div_, &nx_, &nz_, &udx_, &udz_, &wdx_, &wdz_, &lxx_, &lxz_}) v->resize(n);
  const double W_dx = with_kernel(prm_.kernel, [&](auto k) { return decltype(k)::W(prm_.dx, prm_.h); });
  return ShiftSumArrays{gx_.data(),  gz_.data(),  div_.data(), udx_.data(), udz_.data(),
                        wdx_.data(), wdz_.data(), lxx_.data(), lxz_.data(), W_dx};
}

void ParticleShifter::apply(Particles& P, const NeighbourGrid& g, double dt) {
  const std::size_t n = P.size();
  std::fill(nx_.begin(), nx_.end(), 0.0f);
  std::fill(nz_.begin(), nz_.end(), 0.0f);
  with_kernel(prm_.kernel, [&](auto k) {
    spread_surface_normals<decltype(k)>(P, g, prm_, gx_, gz_, div_, nx_, nz_);
  });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const double D = skillen_2013_shifting_diffusivity(prm_.coefficient, prm_.h, std::hypot(P.u[i], P.w[i]), dt);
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
      bonet_lok_1999_taylor_step(sx, sz, udx_[i], udz_[i], wdx_[i], wdz_[i], lxx_[i], lxz_[i], div_[i] - lxx_[i], du, dw);
      P.u[i] += du;
      P.w[i] += dw;
    }
  }
}

}  // namespace sphflume
