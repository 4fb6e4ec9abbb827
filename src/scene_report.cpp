#include "sphflume/scene_report.hpp"

#include <cmath>
#include <sstream>

#include "sphflume/kernels.hpp"

namespace sphflume {

double estimated_first_dt(const Scene& s) {
  if (s.time.fixed_dt) return *s.time.fixed_dt;
  const double h = s.numerics.h;
  const double g = std::max(s.fluid.gravity, 1e-12);
  return s.time.cfl * std::min(h / s.numerics.c0, std::sqrt(h / g));
}

namespace {
const char* name(KernelKind k) { return k == KernelKind::wendland_c2 ? WendlandC2::name : CubicSpline::name; }
const char* name(BoundaryModelKind b) {
  return b == BoundaryModelKind::dynamic ? "dynamic boundary particles (Dalrymple & Knio 2000)"
                                         : "repulsive boundary force (Monaghan & Kos 1999)";
}
const char* name(DiffusionKind d) {
  switch (d) {
    case DiffusionKind::molteni_colagrossi_2009: return "Molteni & Colagrossi (2009)";
    case DiffusionKind::fourtakas_2019: return "Fourtakas et al. (2019)";
    default: return "off";
  }
}
const char* name(IntegratorKind i) {
  return i == IntegratorKind::predictor_corrector ? "predictor-corrector (Monaghan 1989)" : "symplectic position Verlet";
}
}  // namespace

std::string scene_report(const Scene& s, const Flume& f) {
  const Particles& p = f.particles;
  const std::size_t nf = p.count(Kind::fluid), nb = p.count(Kind::boundary), np = p.count(Kind::paddle);
  const double dt = estimated_first_dt(s);
  const double steps = s.time.end / dt;
  std::ostringstream o;
  o << "scene            " << s.name << "  (" << s.file << ")\n"
    << "tank             length " << s.tank.length << " m, height " << s.tank.height << " m, bed "
    << s.tank.bed.size() << " points\n"
    << "particles        fluid " << nf << ", boundary " << nb << ", paddle " << np << ", total " << p.size() << "\n"
    << "dx               " << s.numerics.dx << " m\n"
    << "kernel           " << name(s.numerics.kernel) << ", h = " << s.numerics.h << " m (h/dx = "
    << s.numerics.h / s.numerics.dx << ")\n"
    << "eos              Tait, gamma = " << s.numerics.gamma << ", c0 = " << s.numerics.c0 << " m/s (c0 / sqrt(g d_max) = "
    << s.numerics.c0 / std::sqrt(s.fluid.gravity * s.max_depth()) << ")\n"
    << "viscosity        Monaghan (1992) artificial, alpha = " << s.numerics.alpha << "\n"
    << "xsph             epsilon = " << s.numerics.xsph_epsilon << "\n"
    << "density diff.    " << name(s.numerics.diffusion);
  if (s.numerics.diffusion != DiffusionKind::none) o << ", delta = " << s.numerics.delta;
  o << "\nboundary         " << name(s.numerics.boundary);
  if (s.numerics.boundary == BoundaryModelKind::dynamic) o << ", " << s.numerics.boundary_layers << " layers";
  else o << ", wall viscosity " << s.numerics.wall_viscosity << " m^2/s";
  o << "\nintegrator       " << name(s.time.integrator) << ", "
    << (s.time.fixed_dt ? "fixed dt" : "variable dt (Monaghan & Kos 1999), CFL " + std::to_string(s.time.cfl)) << "\n"
    << "first dt         " << dt << " s (estimate)\n"
    << "end time         " << s.time.end << " s, about " << static_cast<long>(std::ceil(steps)) << " steps, "
    << static_cast<double>(p.size()) * steps << " particle-steps\n"
    << "memory           " << p.size() * p.bytes_per_particle() / 1048576.0 << " MiB ("
    << p.bytes_per_particle() << " bytes/particle, particle arrays)\n"
    << "output           every " << s.output.interval << " s" << (s.output.particles ? ", particles.h5 + xdmf" : "")
    << ", run.json\n"
    << "modules          kernel, eos, artificial viscosity, xsph, " << (s.numerics.diffusion != DiffusionKind::none ? "density diffusion, " : "")
    << "boundary, integrator, stability watch\n";
  return o.str();
}

}  // namespace sphflume
