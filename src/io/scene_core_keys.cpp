// The core's part of the scene key table (scene_keys.hpp), one group per section reader.
#include "sphflume/io/scene_keys.hpp"

namespace sphflume {
namespace {

using T = KeyType;

std::vector<SceneKey> tank_and_fluid_keys() {
  return {
      {.path = "name", .type = T::string, .derived = "the file's stem", .meaning = "scene name, the output folder `out/<name>`"},
      {.path = "tank", .type = T::table, .meaning = "the tank: end walls at x = 0 and x = tank.length over a bed"},
      {.path = "tank.length", .unit = "m", .range = positive(), .meaning = "tank length; end walls at x = 0 and x = length"},
      {.path = "tank.height", .unit = "m", .range = positive(), .meaning = "height of the end walls above z = 0"},
      {.path = "tank.bed", .type = T::array, .absent = "flat at z = 0", .unit = "m",
       .rule = "`[[x, z], ...]`, x strictly increasing, covering [0, tank.length]; z > -tank.height, below tank.height at "
               "x = 0; not with tank.bed_file",
       .meaning = "piecewise-linear bed; it may rise above tank.height further along (a beach)"},
      {.path = "tank.bed_file", .type = T::string, .absent = "none", .rule = "the same rules as tank.bed",
       .meaning = "the bed from a file relative to the scene: x, z per line (`,` `;` tab or space separated, `#` comments)"},
      {.path = "fluid", .type = T::table, .meaning = "the water at rest: a still-water level, blocks of fluid, or both"},
      {.path = "fluid.level", .absent = "none: blocks only", .unit = "m", .range = open_closed("-tank.height", "tank.height"),
       .rule = "above the lowest bed point; give fluid.level, [[fluid.block]] or both",
       .meaning = "still-water level: fill the whole tank below it, above the bed"},
      {.path = "fluid.block", .type = T::tables, .absent = "none",
       .meaning = "a box of fluid above the bed (a dam-break column)"},
      {.path = "fluid.block[].x_min", .value = 0.0, .unit = "m", .range = closed(0.0, "tank.length"),
       .meaning = "left edge of the box"},
      {.path = "fluid.block[].x_max", .derived = "tank.length", .unit = "m", .range = closed(0.0, "tank.length"),
       .rule = "> x_min", .meaning = "right edge of the box"},
      {.path = "fluid.block[].z_min", .derived = "-tank.height", .unit = "m",
       .range = closed("-tank.height", "tank.height"), .meaning = "bottom of the box (the bed cuts it)"},
      {.path = "fluid.block[].z_max", .unit = "m", .range = closed("-tank.height", "tank.height"), .rule = "> z_min",
       .meaning = "top of the box, its still-water surface"},
      {.path = "fluid.rho0", .value = 1000.0, .unit = "kg/m^3", .range = positive(), .meaning = "reference density"},
      {.path = "fluid.gravity", .value = 9.81, .unit = "m/s^2", .range = non_negative(), .meaning = "gravity g"},
  };
}

std::vector<SceneKey> particle_and_kernel_keys() {
  return {
      {.path = "particles", .type = T::table, .meaning = "the particle lattice"},
      {.path = "particles.dx", .unit = "m", .range = open_closed(0.0, "min(tank.length, tank.height)/4"),
       .rule = "at most 5e7 particles in the tank",
       .meaning = "particle spacing; the fill is a square lattice, particle centres at (i + 1/2) dx"},
      {.path = "particles.jitter", .value = 0.0, .unit = "dx", .range = closed(0.0, 0.5),
       .meaning = "random displacement of each particle of the level fill, up to +-jitter/2 dx in x and z (fixed "
                  "seed): a disordered start"},
      {.path = "particles.rows", .type = T::choice, .options = {"lattice", "hydrostatic"}, .value = "lattice",
       .meaning = "rows of the level fill: dz apart at every depth, or each as thick as its particle's volume at the "
                  "hydrostatic density (closer with depth, by p / (rho0 c0^2)): the pressure term's discrete balance"},
      {.path = "sph", .type = T::table, .absent = "every key at its default", .meaning = "the SPH interpolation"},
      {.path = "sph.kernel", .type = T::choice, .options = {"cubic_spline", "wendland_c2"}, .value = "cubic_spline",
       .rule = "wendland_c2 warned about under h/dx = 1.4", .meaning = "smoothing kernel",
       .reference = "Monaghan & Lattanzio 1985; Wendland 1995"},
      {.path = "sph.h", .absent = "sph.h_over_dx times particles.dx", .unit = "m", .range = closed("0.5 dx", "4 dx"),
       .rule = "not with sph.h_over_dx; h/dx outside [1, 2] warned about", .meaning = "smoothing length (support 2h)"},
      {.path = "sph.h_over_dx", .value = 1.3, .range = closed(0.5, 4.0), .rule = "not with sph.h",
       .meaning = "or h as a multiple of dx"},
      {.path = "sph.xsph_epsilon", .value = 0.5, .range = closed(0.0, 1.0),
       .meaning = "XSPH coefficient; 0 builds no XSPH sums", .reference = "Monaghan 1989"},
      {.path = "sph.gradient_correction", .type = T::boolean, .value = false,
       .rule = "not in a run shared among processes",
       .meaning = "correct each fluid particle's kernel gradient in the pressure term by the inverse of its moment "
                  "matrix, which takes the particle sums' first-moment error away (blended to the plain gradient "
                  "where the matrix's determinant falls from 1/2 to 1/4, as at the free surface): one more sweep "
                  "over the pairs each evaluation",
       .reference = "Bonet & Lok 1999"},
      {.path = "eos", .type = T::table, .absent = "every key at its default", .meaning = "the Tait equation of state"},
      {.path = "eos.gamma", .value = 7.0, .range = closed(1.0, 10.0), .meaning = "Tait exponent",
       .reference = "Batchelor 1967; Monaghan 1994"},
      {.path = "eos.c0", .absent = "eos.c0_coefficient sqrt(g d_max)", .unit = "m/s", .range = positive(),
       .rule = "not with eos.c0_coefficient; under 10 sqrt(g d_max) warned about", .meaning = "reference sound speed"},
      {.path = "eos.c0_coefficient", .value = 10.0, .range = positive(), .rule = "not with eos.c0",
       .meaning = "or c0 = coefficient sqrt(g d_max), d_max the deepest still water"},
      {.path = "viscosity", .type = T::table, .absent = "every key at its default", .meaning = "artificial viscosity and the physical viscous stresses"},
      {.path = "viscosity.alpha", .value = 0.01, .range = closed(0.0, 1.0), .meaning = "artificial viscosity coefficient",
       .reference = "Monaghan 1992"},
      {.path = "viscosity.laminar", .value = 0.0, .unit = "m^2/s", .range = closed(0.0, 1.0),
       .meaning = "laminar kinematic viscosity between fluid particles (water: 1e-6; 0: none)",
       .reference = "Lo & Shao 2002"},
      {.path = "viscosity.smagorinsky", .value = 0.0, .range = closed(0.0, 0.5),
       .meaning = "Smagorinsky constant C_s of the sub-particle-scale turbulence stress between fluid particles, "
                  "eddy viscosity (C_s dx)^2 |S| (0.12 in the reference; 0: no SPS stress)",
       .reference = "Dalrymple & Rogers 2006"},
      {.path = "viscosity.yoshizawa", .value = 0.0066, .range = closed(0.0, 0.1),
       .meaning = "C_I of the SPS stress's isotropic part, (2/3) C_I dx^2 |S|^2",
       .reference = "Dalrymple & Rogers 2006"},
      {.path = "turbulence", .type = T::table, .absent = "off",
       .meaning = "the k-epsilon turbulence closure between fluid particles, on when present: each particle carries "
                  "k and epsilon, and the eddy viscosity C_mu k^2 / epsilon acts in the momentum equation",
       .reference = "Launder & Spalding 1974; Violeau & Issa 2007; Shao 2006"},
      {.path = "turbulence.production", .type = T::choice, .options = {"vorticity", "strain"}, .value = "vorticity",
       .meaning = "production of k: nu_t |omega|^2, none in irrotational motion (a wave that has not broken), or "
                  "the standard nu_t |S|^2, which also makes turbulence under an unbroken wave",
       .reference = "Mayer & Madsen 2000; Launder & Spalding 1974"},
      {.path = "turbulence.k_min", .value = 1e-6, .unit = "m^2/s^2", .range = open_closed(0.0, 1.0),
       .meaning = "the initial and smallest turbulent kinetic energy"},
      {.path = "turbulence.viscosity_min", .value = 1e-6, .unit = "m^2/s", .range = open_closed(0.0, 1e-2),
       .meaning = "the eddy viscosity at the floor: the initial and smallest epsilon is C_mu k_min^2 / this"},
      {.path = "breaking", .type = T::table, .absent = "off", .rule = "not in a run shared among processes",
       .meaning = "the breaking model, on when present: the flume in columns 2h wide, each column's surface rate of "
                  "rise eta_t = -dq/dx from its particles' volume flux q; where eta_t passes the threshold the fluid "
                  "takes the eddy viscosity B mixing^2 (h + eta) eta_t, B rising from 0 at the threshold to 1 at "
                  "twice it; an event's threshold falls from the onset's to the continuation's as its front ages",
       .reference = "Kennedy, Chen, Kirby & Dalrymple 2000"},
      {.path = "breaking.mixing", .value = 1.2, .range = open_closed(0.0, 5.0),
       .meaning = "delta_b: the mixing length as a fraction of the total depth h + eta",
       .reference = "Kennedy et al. 2000"},
      {.path = "breaking.onset", .value = 0.65, .range = open_closed(0.0, 5.0),
       .meaning = "eta_t / sqrt(g h) that starts a breaking event (h the still-water depth of the column)",
       .reference = "Kennedy et al. 2000"},
      {.path = "breaking.continuation", .value = 0.15, .range = open_closed(0.0, 5.0), .rule = "at most breaking.onset",
       .meaning = "eta_t / sqrt(g h) that keeps an event breaking once it is breaking.duration old",
       .reference = "Kennedy et al. 2000"},
      {.path = "breaking.duration", .value = 5.0, .range = open_closed(0.0, 100.0),
       .meaning = "T* / sqrt(h / g): the time over which an event's threshold falls from the onset's to the "
                  "continuation's", .reference = "Kennedy et al. 2000"},
      {.path = "breaking.stress", .type = T::choice, .options = {"particle_viscosity", "depth_integrated"},
       .value = "particle_viscosity",
       .meaning = "where the eddy viscosity acts: as each fluid particle's viscosity in the SPH viscous term, "
                  "div(nu grad u), whose Laplacian part irrotational flow does not have, or as the paper's "
                  "depth-integrated term (1 / d) d/dx (nu dq/dx) on the columns' volume flux q, the same horizontal "
                  "acceleration for all of a column's particles",
       .reference = "Kennedy et al. 2000, eq. 26; Morris et al. 1997"},
  };
}

std::vector<SceneKey> diffusion_shifting_and_boundary_keys() {
  return {
      {.path = "density_diffusion", .type = T::table, .absent = "off", .meaning = "density diffusion, on when present"},
      {.path = "density_diffusion.model", .type = T::choice,
       .options = {"none", "molteni_colagrossi_2009", "fourtakas_2019"}, .value = "fourtakas_2019",
       .meaning = "delta-SPH term; fourtakas_2019 with the hydrostatic correction",
       .reference = "Molteni & Colagrossi 2009; Fourtakas et al. 2019"},
      {.path = "density_diffusion.delta", .value = 0.1, .range = closed(0.0, 1.0), .meaning = "diffusion coefficient"},
      {.path = "shifting", .type = T::table, .absent = "off", .rule = "a boundary of wall particles (not repulsive)",
       .meaning = "particle shifting, on when present", .reference = "Lind et al. 2012; Skillen et al. 2013"},
      {.path = "shifting.coefficient", .value = 2.0, .range = open_closed(0.0, 10.0),
       .meaning = "A in the shifting diffusivity D = A h |u| dt"},
      {.path = "shifting.surface_threshold", .value = 1.5, .range = open_closed(0.0, 2.0),
       .meaning = "divergence of position below which a fluid particle is on the free surface",
       .reference = "Lee et al. 2008"},
      {.path = "shifting.every", .type = T::integer, .value = std::int64_t{1}, .integers = {1, 100},
       .meaning = "steps between two shifts; each shift uses the time since the previous one"},
      {.path = "shifting.correct_velocity", .type = T::boolean, .value = false,
       .meaning = "carry each particle's velocity to its shifted position by a Taylor step",
       .reference = "Lind et al. 2012; Bonet & Lok 1999"},
      {.path = "shifting.update_density", .type = T::boolean, .value = false,
       .meaning = "the shift changes the density of each fluid particle inside the water (not at or next to the "
                  "surface or a wall) as the continuity equation takes a motion, sum_j m (dr_i - dr_j) . grad W: a "
                  "shift that spreads the particles lowers their density, so the pressure sees it"},
      {.path = "shifting.along_walls", .type = T::boolean, .value = false,
       .meaning = "a particle with wall neighbours shifts only along the wall (normal: its wall neighbours' part of "
                  "grad C), so that the shift does not fill the gap before a wall"},
      {.path = "boundary", .type = T::table, .absent = "every key at its default", .meaning = "the walls and the bed"},
      {.path = "boundary.model", .type = T::choice, .options = {"dynamic", "mdbc", "extrapolated", "repulsive"},
       .value = "dynamic",
       .meaning = "dynamic particles, their density integrated; the same rows with their density taken each step "
                  "from the fluid at a ghost node mirrored through the wall (modified dynamic boundary); their rows "
                  "with the pressure extrapolated from the fluid; or a repulsive force row",
       .reference = "Dalrymple & Knio 2000; English et al. 2022; Adami, Hu & Adams 2012; Monaghan & Kos 1999"},
      {.path = "boundary.arrangement", .type = T::choice, .options = {"lattice", "staggered"}, .value = "lattice",
       .meaning = "wall rows: (k + 1/2) dx behind the wall, or SPHysics' (k + 1) dx/2, shifted dx/2 along it"},
      {.path = "boundary.no_suction", .type = T::choice, .options = {"density", "pressure"}, .value = "density",
       .meaning = "how a fixed dynamic wall is kept from pulling fluid towards it: its density kept at or above rho0, or "
                  "its density left to the continuity equation and its pressure kept at or above 0 (a wall the "
                  "water left regains its density as the water returns, where the density floor ratchets it up "
                  "wave by wave); the paddle keeps the density floor. With model = \"mdbc\" the same two guards on "
                  "the mirrored density, the paddle's too, with no memory either way",
       .reference = "Crespo, Gomez-Gesteira & Dalrymple 2007"},
      {.path = "boundary.layers", .type = T::integer,
       .derived = "dynamic 2; else ceil(2h/dx - 1), the first fluid row's support (2 at h = 1.3-1.5 dx)",
       .integers = {1, 6, true}, .rule = "[0, 6] for the repulsive model (0: its force-only wall)",
       .meaning = "rows of wall particles (repulsive: kernel-completion rows behind the force row)"},
      {.path = "boundary.wall_viscosity", .value = 2e-4, .unit = "m^2/s", .range = non_negative(),
       .meaning = "repulsive model: kinematic viscosity of the wall friction", .reference = "Lo & Shao 2002"},
      {.path = "boundary.alpha", .derived = "viscosity.alpha", .range = closed(0.0, 1.0),
       .meaning = "artificial viscosity of fluid-wall pairs, the walls' friction"},
  };
}

std::vector<SceneKey> time_output_and_stability_keys() {
  return {
      {.path = "time", .type = T::table, .meaning = "time stepping"},
      {.path = "time.end", .unit = "s", .range = open_closed(0.0, 1e6), .meaning = "simulated duration"},
      {.path = "time.integrator", .type = T::choice, .options = {"predictor_corrector", "symplectic"},
       .value = "predictor_corrector", .meaning = "time integrator: predictor-corrector or position Verlet",
       .reference = "Monaghan 1989"},
      {.path = "time.cfl", .value = 0.2, .range = open_closed(0.0, 1.0), .meaning = "coefficient of the variable time step",
       .reference = "Monaghan & Kos 1999"},
      {.path = "time.dt", .absent = "none: the variable step", .unit = "s", .range = open_closed(0.0, "time.end"),
       .rule = ">= time.dt_min", .meaning = "fixed time step instead of the variable one"},
      {.path = "time.dt_min", .value = 1e-7, .unit = "s", .range = positive(),
       .meaning = "stability floor: a step below it stops the run"},
      {.path = "output", .type = T::table, .absent = "every key at its default", .meaning = "particle snapshots"},
      {.path = "output.interval", .derived = "time.end / 20", .unit = "s", .range = open_closed(0.0, 1e9),
       .meaning = "time between particle snapshots"},
      {.path = "output.particles", .type = T::boolean, .value = true, .meaning = "write particles.h5 and particles.xdmf"},
      {.path = "stability", .type = T::table, .absent = "every key at its default", .meaning = "the stability watch"},
      {.path = "stability.density_band", .value = 0.3, .range = open_closed(0.0, 1.0),
       .meaning = "a fluid or wall particle's density outside rho0 (1 +- band) stops the run"},
      {.path = "stability.density_warning", .value = 0.03, .range = open_closed(0.0, "stability.density_band"),
       .meaning = "the largest abs(rho - rho0) / rho0 of the fluid and of the walls is written to run.json, and "
                  "warned about past this (weak compressibility holds the fluid within about 1%)"},
      {.path = "stability.leaked", .type = T::choice, .options = {"stop", "remove"}, .value = "stop",
       .meaning = "what a fluid particle outside the tank or inside the bed does: stops the run, or is taken out of it"},
  };
}

std::vector<SceneKey> gauge_and_damping_keys() {
  return {
      {.path = "gauge", .type = T::tables, .absent = "none", .meaning = "a free-surface gauge, with velocity probes above it"},
      {.path = "gauge[].name", .type = T::string,
       .rule = "letters, digits, `_` and `-`; unique; not `paddle`", .meaning = "the gauge's name, its CSV columns' suffix (`eta_<name>`)"},
      {.path = "gauge[].x", .unit = "m", .range = closed(0.0, "tank.length"), .rule = "where the bed is below tank.height",
       .meaning = "distance from the paddle's rest position (the wall at x = 0)"},
      {.path = "gauge[].velocity_heights", .type = T::array, .absent = "none", .unit = "m",
       .rule = "each in (0, tank.height - bed z)", .meaning = "velocity probes: heights above the bed"},
      {.path = "pressure_sensor", .type = T::tables, .absent = "none", .meaning = "a pressure sensor at a point"},
      {.path = "pressure_sensor[].name", .type = T::string, .rule = "letters, digits, `_` and `-`; unique among the sensors",
       .meaning = "the sensor's name, its CSV column `p_<name>`"},
      {.path = "pressure_sensor[].x", .unit = "m", .range = closed(0.0, "tank.length"), .meaning = "the point's x"},
      {.path = "pressure_sensor[].z", .unit = "m", .range = closed("bed z at x", "tank.height"),
       .meaning = "the point's z (absolute, not above the bed)"},
      {.path = "gauges", .type = T::table, .absent = "every key at its default",
       .meaning = "sampling of the gauges and pressure sensors"},
      {.path = "gauges.interval", .derived = "min(0.02, time.end)", .unit = "s", .range = open_closed(0.0, "time.end"),
       .meaning = "sampling interval of the gauges and pressure sensors"},
      {.path = "gauges.analysis_start", .derived = "time.end / 2", .unit = "s", .range = non_negative(),
       .rule = "at or past time.end: time.end / 2, with a warning", .meaning = "start of the window of the per-gauge statistics"},
      {.path = "gauges.analysis_end", .derived = "time.end", .unit = "s", .range = non_negative(),
       .rule = "> gauges.analysis_start; past time.end: time.end, with a warning", .meaning = "end of that window"},
      {.path = "damping", .type = T::table, .absent = "none", .meaning = "a sponge layer, on when present"},
      {.path = "damping.length", .absent = "damping.x_end - damping.x_start", .unit = "m", .range = positive(),
       .rule = "up to tank.length and damping.x_end; give it or damping.x_start", .meaning = "length of the layer"},
      {.path = "damping.x_start", .absent = "damping.x_end - damping.length", .unit = "m",
       .range = closed(0.0, "tank.length"), .rule = "< damping.x_end; not with damping.length",
       .meaning = "start of the layer"},
      {.path = "damping.x_end", .derived = "tank.length", .unit = "m", .range = closed(0.0, "tank.length"),
       .meaning = "end of the layer"},
      {.path = "damping.strength", .value = 10.0, .unit = "1/s", .range = positive(),
       .meaning = "relaxation rate sigma at the layer's end, rising quadratically from 0 at its start"},
  };
}

std::vector<SceneKey> all_core_keys() {
  std::vector<SceneKey> all;
  for (auto group : {tank_and_fluid_keys, particle_and_kernel_keys, diffusion_shifting_and_boundary_keys,
                     time_output_and_stability_keys, gauge_and_damping_keys})
    for (SceneKey& k : group()) all.push_back(std::move(k));
  return all;
}

}  // namespace

std::span<const SceneKey> core_scene_keys() {
  static const std::vector<SceneKey> keys = all_core_keys();
  return keys;
}

}  // namespace sphflume
