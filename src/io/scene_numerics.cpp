// The numerics: [particles], [sph], [eos], [viscosity], [turbulence], [density_diffusion], [shifting],
// [boundary].
#include <algorithm>
#include <cmath>

#include "scene_core_sections.hpp"

namespace sphflume {
namespace {

void read_particles(SceneReader& r, Scene& s) {
  Numerics& n = s.numerics;
  const toml::table& part = r.table(r.root(), "", "particles");
  const double min_extent = std::min(s.tank.length, s.tank.height);
  n.dx = r.number(part, "particles", "dx", {.hi = min_extent / 4.0});
  n.jitter = r.number(part, "particles", "jitter");
  n.fill_rows = r.choice(part, "particles", "rows", {FillRows::lattice, FillRows::hydrostatic});
}

// The kernel and h (given, or h/dx), with the warnings of a kernel sum far from 1 or heavy smoothing.
void read_sph(SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  Numerics& n = s.numerics;
  const toml::table& sph = r.table(r.root(), "", "sph");
  n.kernel = r.choice(sph, "sph", "kernel", {KernelKind::cubic_spline, KernelKind::wendland_c2});
  const auto h = r.optional_number(sph, "sph", "h", {.lo = 0.5 * n.dx, .hi = 4.0 * n.dx});
  const double h_over_dx = r.number(sph, "sph", "h_over_dx");
  if (h && r.has(sph, "h_over_dx")) r.fail(sph.get("h_over_dx"), "sph.h_over_dx", "conflicts with sph.h: give one of them");
  n.h = h ? *h : h_over_dx * n.dx;
  if (n.h / n.dx < 1.0 || n.h / n.dx > 2.0)
    warnings.push_back(r.file() + ": h/dx = " + fmt_num(n.h / n.dx) + " is outside [1, 2]: expect poor kernel sums (h/dx < 1) or heavy smoothing (h/dx > 2)");
  if (n.kernel == KernelKind::wendland_c2 && n.h / n.dx < 1.4 && n.h / n.dx >= 1.0)
    warnings.push_back(r.file() + ": the Wendland C2 kernel at h/dx = " + fmt_num(n.h / n.dx) +
                       " overestimates its particle sums by more than 1% (1.05% at 1.3): use h/dx >= 1.4");
  n.xsph_epsilon = r.number(sph, "sph", "xsph_epsilon");
  n.gradient_correction = r.boolean(sph, "sph", "gradient_correction");
}

// The Tait law's exponent and sound speed (given, or a multiple of the fastest long wave).
void read_eos(SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  Numerics& n = s.numerics;
  const toml::table& eos = r.table(r.root(), "", "eos");
  n.gamma = r.number(eos, "eos", "gamma");
  const auto c0 = r.optional_number(eos, "eos", "c0");
  const double coefficient = r.number(eos, "eos", "c0_coefficient");
  if (c0 && r.has(eos, "c0_coefficient"))
    r.fail(eos.get("c0_coefficient"), "eos.c0_coefficient", "conflicts with eos.c0: give one of them");
  const double c_long = std::sqrt(s.fluid.gravity * s.max_depth());
  n.c0 = c0 ? *c0 : coefficient * c_long;
  if (!(n.c0 > 0.0)) r.fail(&eos, "eos.c0", "resolves to " + fmt_num(n.c0) + ": give eos.c0 explicitly (no gravity or depth to scale from)");
  if (n.c0 < 10.0 * c_long)
    warnings.push_back(r.file() + ": c0 = " + fmt_num(n.c0) + " m/s is under 10 max sqrt(g d) = " + fmt_num(10.0 * c_long) +
                       " m/s: density errors above 1% are likely");
}

// [density_diffusion] and [shifting]: on when their table is present.
void read_diffusion_and_shifting(SceneReader& r, Scene& s) {
  Numerics& n = s.numerics;
  const toml::table& root = r.root();
  const toml::table& dd = r.table(root, "", "density_diffusion");
  if (r.has(root, "density_diffusion")) {
    n.diffusion = r.choice(dd, "density_diffusion", "model",
                           {DiffusionKind::none, DiffusionKind::molteni_colagrossi_2009, DiffusionKind::fourtakas_2019});
    n.delta = r.number(dd, "density_diffusion", "delta");
  }
  const toml::table& sh = r.table(root, "", "shifting");
  if (r.has(root, "shifting")) {
    n.shifting = true;
    n.shift_coefficient = r.number(sh, "shifting", "coefficient");
    n.shift_surface_threshold = r.number(sh, "shifting", "surface_threshold");
    n.shift_every = static_cast<int>(r.integer(sh, "shifting", "every"));
    n.shift_correct_velocity = r.boolean(sh, "shifting", "correct_velocity");
    n.shift_updates_density = r.boolean(sh, "shifting", "update_density");
    n.shift_along_walls = r.boolean(sh, "shifting", "along_walls");
  }
}

void read_boundary(SceneReader& r, Scene& s) {
  Numerics& n = s.numerics;
  const toml::table& bnd = r.table(r.root(), "", "boundary");
  n.boundary = r.choice(bnd, "boundary", "model",
                        {BoundaryModelKind::dynamic, BoundaryModelKind::mdbc, BoundaryModelKind::extrapolated,
                         BoundaryModelKind::repulsive});
  n.arrangement = r.choice(bnd, "boundary", "arrangement", {BoundaryArrangement::lattice, BoundaryArrangement::staggered});
  n.wall_guard = r.choice(bnd, "boundary", "no_suction", {WallSuctionGuard::density, WallSuctionGuard::pressure});
  // repulsive, mdbc and extrapolated: enough rows behind the wall to fill the first fluid row's support (2h - dx/2
  // deep); 0 keeps the force-only wall of Monaghan & Kos (1999)
  const bool repulsive = n.boundary == BoundaryModelKind::repulsive;
  const int completion_rows = std::max(1, static_cast<int>(std::ceil(2.0 * n.h / n.dx - 1.0 - 1e-9)));
  n.boundary_layers = static_cast<int>(r.integer(
      bnd, "boundary", "layers",
      {.lo = repulsive ? 0 : 1, .def = n.boundary == BoundaryModelKind::dynamic ? 2 : completion_rows}));
  n.wall_viscosity = r.number(bnd, "boundary", "wall_viscosity");
  n.alpha_wall = r.number(bnd, "boundary", "alpha", {.def = n.alpha});
  if (n.shifting && !has_wall_rows(n.boundary))
    r.fail(bnd.get("model") ? bnd.get("model") : &bnd, "boundary.model",
           "= \"repulsive\": [shifting] needs a boundary of wall particles (dynamic, mdbc or extrapolated), which count in the concentration that it levels");
}

}  // namespace

void read_numerics(SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  read_particles(r, s);
  read_sph(r, s, warnings);
  read_eos(r, s, warnings);
  const toml::table& visc = r.table(r.root(), "", "viscosity");
  s.numerics.alpha = r.number(visc, "viscosity", "alpha");
  s.numerics.laminar_viscosity = r.number(visc, "viscosity", "laminar");
  s.numerics.smagorinsky = r.number(visc, "viscosity", "smagorinsky");
  s.numerics.yoshizawa = r.number(visc, "viscosity", "yoshizawa");
  const toml::table& turb = r.table(r.root(), "", "turbulence");
  if (r.has(r.root(), "turbulence")) {
    s.numerics.k_epsilon = true;
    s.numerics.turbulence_production =
        r.choice(turb, "turbulence", "production", {TurbulenceProduction::vorticity, TurbulenceProduction::strain});
    s.numerics.turbulence_k_min = r.number(turb, "turbulence", "k_min");
    s.numerics.turbulence_viscosity_min = r.number(turb, "turbulence", "viscosity_min");
  }
  const toml::table& brk = r.table(r.root(), "", "breaking");
  if (r.has(r.root(), "breaking")) {
    s.numerics.breaking = true;
    BreakingConstants& c = s.numerics.breaking_constants;
    c.mixing = r.number(brk, "breaking", "mixing");
    c.onset = r.number(brk, "breaking", "onset");
    c.continuation = r.number(brk, "breaking", "continuation");
    c.duration = r.number(brk, "breaking", "duration");
    s.numerics.breaking_stress =
        r.choice(brk, "breaking", "stress", {BreakingStress::particle_viscosity, BreakingStress::depth_integrated});
    if (c.continuation > c.onset)
      r.fail(brk.get("continuation"), "breaking.continuation",
             "= " + fmt_num(c.continuation) + ": allowed at most breaking.onset = " + fmt_num(c.onset));
  }
  read_diffusion_and_shifting(r, s);
  read_boundary(r, s);
}

}  // namespace sphflume
