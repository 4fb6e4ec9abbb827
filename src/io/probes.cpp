#include "sphflume/io/probes.hpp"

#include <cmath>

#include "sphflume/kern/kernels.hpp"
#include "sphflume/sweep/gather.hpp"

namespace sphflume {
namespace {

template <class K>
ProbeSample sample_impl(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z) {
  const double h = c.h, support2 = K::support * K::support * h * h;
  double phi = 0.0, su = 0.0, sw = 0.0, sp = 0.0;
  for_each_fluid_neighbour(p, g, g.cell_x(x), g.cell_z(z), x, z, support2, [&](std::uint32_t j, double, double, double r2) {
    const double vw = p.mass / p.rho[j] * K::W(std::sqrt(r2), h);
    phi += vw;
    su += vw * p.u[j];
    sw += vw * p.w[j];
    sp += vw * tait_pressure(c.eos, p.rho[j]);
  });
  ProbeSample s;
  s.phi = phi;
  if (phi > 0.0) s.p = sp / phi;
  if (phi >= 0.5) { s.u = su / phi; s.w = sw / phi; }
  return s;
}

}  // namespace

double sensor_pressure(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z) {
  return sample_point(c, p, g, x, z).p;
}

ProbeSample sample_point(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z) {
  return with_kernel(c.kernel, [&](auto k) { return sample_impl<decltype(k)>(c, p, g, x, z); });
}

double free_surface_z(const ProbeContext& c, const Particles& p, const NeighbourGrid& g, double x, double z_bed,
                      double z_top) {
  const double step = 0.25 * c.dx;
  // Wet if the fraction reaches 0.5 within two spacings of the bed (the first fluid row may sit up to a
  // spacing above a sloping bed, and the kernel there reaches into the bed, where there is no fluid).
  double z_prev = z_bed, phi_prev = 0.0;
  for (; z_prev <= z_bed + 2.0 * c.dx; z_prev += step) {
    phi_prev = sample_point(c, p, g, x, z_prev).phi;
    if (phi_prev >= 0.5) break;
  }
  if (phi_prev < 0.5) return std::numeric_limits<double>::quiet_NaN();
  for (double zq = z_prev + step; zq <= z_top + step; zq += step) {
    const double phi = sample_point(c, p, g, x, zq).phi;
    if (phi < 0.5) return z_prev + (phi_prev - 0.5) / (phi_prev - phi) * (zq - z_prev);
    z_prev = zq;
    phi_prev = phi;
  }
  return z_top;
}

}  // namespace sphflume
