#include "sphflume/io/scene_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sphflume/kern/kernels.hpp"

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
  switch (b) {
    case BoundaryModelKind::dynamic: return "dynamic boundary particles (Dalrymple & Knio 2000)";
    case BoundaryModelKind::mdbc: return "dynamic boundary particles, density mirrored from the fluid (mDBC, English et al. 2022)";
    case BoundaryModelKind::extrapolated: return "wall particles, pressure extrapolated from the fluid (Adami et al. 2012)";
    default: return "repulsive boundary force (Monaghan & Kos 1999)";
  }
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

std::string scene_report(const Scene& s, const Flume& f, std::span<const SceneSection> sections) {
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
    << s.numerics.h / s.numerics.dx << ")"
    << (s.numerics.gradient_correction ? ", gradients corrected (Bonet & Lok 1999)" : "") << "\n"
    << "eos              Tait, gamma = " << s.numerics.gamma << ", c0 = " << s.numerics.c0 << " m/s (c0 / sqrt(g d_max) = "
    << s.numerics.c0 / std::sqrt(s.fluid.gravity * s.max_depth()) << ")\n"
    << "viscosity        Monaghan (1992) artificial, alpha = " << s.numerics.alpha;
  if (s.numerics.laminar_viscosity > 0.0) o << "; laminar (Lo & Shao 2002), nu = " << s.numerics.laminar_viscosity << " m^2/s";
  if (s.numerics.smagorinsky > 0.0)
    o << "; SPS stress (Dalrymple & Rogers 2006), C_s = " << s.numerics.smagorinsky << ", C_I = " << s.numerics.yoshizawa;
  if (s.numerics.k_epsilon)
    o << "; k-epsilon turbulence (Launder & Spalding 1974), production from the "
      << (s.numerics.turbulence_production == TurbulenceProduction::vorticity ? "vorticity" : "strain")
      << ", k_min = " << s.numerics.turbulence_k_min << " m^2/s^2";
  if (s.numerics.breaking) {
    const BreakingConstants& b = s.numerics.breaking_constants;
    o << "; breaking (Kennedy et al. 2000), mixing " << b.mixing << ", onset " << b.onset << " / continuation "
      << b.continuation << " sqrt(g h) over " << b.duration << " sqrt(h / g), "
      << (s.numerics.breaking_stress == BreakingStress::depth_integrated ? "depth-integrated" : "as particle viscosity");
  }
  o << "\n"
    << "xsph             epsilon = " << s.numerics.xsph_epsilon << "\n"
    << "density diff.    " << name(s.numerics.diffusion);
  if (s.numerics.diffusion != DiffusionKind::none) o << ", delta = " << s.numerics.delta;
  o << "\nshifting         ";
  if (s.numerics.shifting)
    o << "Lind et al. (2012), D = A h |u| dt with A = " << s.numerics.shift_coefficient << ", free surface below div r = "
      << s.numerics.shift_surface_threshold << ", every " << s.numerics.shift_every << " steps";
  else
    o << "none";
  o << "\nboundary         " << name(s.numerics.boundary);
  if (has_wall_rows(s.numerics.boundary)) o << ", " << s.numerics.boundary_layers << " layers";
  else if (s.numerics.boundary_layers > 0)
    o << ", wall viscosity " << s.numerics.wall_viscosity << " m^2/s, " << s.numerics.boundary_layers
      << " kernel-completion rows (pressure extrapolated from the fluid, Adami et al. 2012)";
  else o << ", wall viscosity " << s.numerics.wall_viscosity << " m^2/s, force only (truncated kernel)";
  o << "\nintegrator       " << name(s.time.integrator) << ", "
    << (s.time.fixed_dt ? "fixed dt" : "variable dt (Monaghan & Kos 1999), CFL " + std::to_string(s.time.cfl)) << "\n"
    << "first dt         " << dt << " s (estimate)\n"
    << "end time         " << s.time.end << " s, about " << static_cast<long long>(std::ceil(std::min(steps, 9e18))) << " steps, "
    << static_cast<double>(p.size()) * steps << " particle-steps\n"
    << "memory           " << p.size() * p.bytes_per_particle() / 1048576.0 << " MiB ("
    << p.bytes_per_particle() << " bytes/particle, particle arrays)\n"
    << "output           every " << s.output.interval << " s" << (s.output.particles ? ", particles.h5 + xdmf" : "")
    << ", run.json\n";
  for (const SceneSection& sec : sections)
    if (sec.report) o << sec.report(s);
  if (!s.gauges.empty()) {
    o << "gauges           " << s.gauges.size() << ":";
    for (std::size_t i = 0; i < s.gauges.size(); ++i)
      o << (i ? ", " : " ") << s.gauges[i].name << " (x = " << s.gauges[i].x << " m)";
    o << "\n";
  }
  if (!s.pressure_sensors.empty()) {
    o << "pressure sensors " << s.pressure_sensors.size() << ":";
    for (std::size_t i = 0; i < s.pressure_sensors.size(); ++i)
      o << (i ? ", " : " ") << s.pressure_sensors[i].name << " (x = " << s.pressure_sensors[i].x
        << " m, z = " << s.pressure_sensors[i].z << " m)";
    o << "\n";
  }
  if (!s.gauges.empty() || !s.pressure_sensors.empty())
    o << "gauges.csv       every " << s.gauge_settings.interval << " s\n";
  o << "modules          kernel, eos, artificial viscosity, " << (s.numerics.xsph() ? "xsph, " : "")
    << (s.numerics.diffusion != DiffusionKind::none ? "density diffusion, " : "")
    << (s.numerics.shifting ? "particle shifting, " : "")
    << (s.numerics.viscous_stress() ? "viscous stress, " : "") << (s.numerics.k_epsilon ? "k-epsilon turbulence, " : "")
    << (s.numerics.breaking ? "breaking model, " : "")
    << "boundary, integrator, stability watch"
    << (s.stability.leaked == LeakAction::remove ? " (removes leaked particles)" : "")
    << (s.paddle ? ", paddle" : "") << (s.damping ? ", damping zone" : "") << (s.gauges.empty() ? "" : ", gauges")
    << (s.pressure_sensors.empty() ? "" : ", pressure sensors") << "\n";
  return o.str();
}

}  // namespace sphflume
