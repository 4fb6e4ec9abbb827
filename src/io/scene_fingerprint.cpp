#include "sphflume/io/scene_fingerprint.hpp"

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <type_traits>
#include <variant>

namespace sphflume {
namespace {

// Appends "path = value" lines; doubles exact (%.17g), enums as their number.
class ValueLines {
 public:
  template <class T>
  void add(const std::string& path, const T& v) {
    out_ << path << " = ";
    if constexpr (std::is_floating_point_v<T>) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
      out_ << buf;
    } else if constexpr (std::is_enum_v<T>) {
      out_ << static_cast<long long>(v);
    } else {
      out_ << v;
    }
    out_ << "\n";
  }
  template <class T>
  void add(const std::string& path, const std::optional<T>& v) {
    if (v) add(path, *v);
    else out_ << path << " = (none)\n";
  }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

void add_solver_parameters(ValueLines& o, const FlumeParameters& s) {
  o.add("tank.length", s.tank.length);
  o.add("tank.height", s.tank.height);
  for (std::size_t i = 0; i < s.tank.bed.size(); ++i) {
    o.add("tank.bed[" + std::to_string(i) + "].x", s.tank.bed[i].x);
    o.add("tank.bed[" + std::to_string(i) + "].z", s.tank.bed[i].z);
  }
  o.add("fluid.level", s.fluid.level);
  for (std::size_t i = 0; i < s.fluid.blocks.size(); ++i) {
    const FluidBlock& b = s.fluid.blocks[i];
    const std::string at = "fluid.block[" + std::to_string(i) + "].";
    o.add(at + "x_min", b.x_min); o.add(at + "x_max", b.x_max);
    o.add(at + "z_min", b.z_min); o.add(at + "z_max", b.z_max);
  }
  o.add("fluid.rho0", s.fluid.rho0);
  o.add("fluid.gravity", s.fluid.gravity);
  const Numerics& n = s.numerics;
  o.add("particles.dx", n.dx); o.add("particles.jitter", n.jitter);
  o.add("particles.rows", n.fill_rows);
  o.add("sph.kernel", n.kernel); o.add("sph.h", n.h); o.add("sph.xsph_epsilon", n.xsph_epsilon);
  if (n.gradient_correction) o.add("sph.gradient_correction", n.gradient_correction);  // only when on, as below
  o.add("eos.gamma", n.gamma); o.add("eos.c0", n.c0);
  o.add("viscosity.alpha", n.alpha); o.add("boundary.alpha", n.alpha_wall);
  if (n.viscous_stress()) {  // only when on: the fingerprints of scenes without them stay as they were
    o.add("viscosity.laminar", n.laminar_viscosity); o.add("viscosity.smagorinsky", n.smagorinsky);
    o.add("viscosity.yoshizawa", n.yoshizawa);
  }
  if (n.k_epsilon) {
    o.add("turbulence.production", n.turbulence_production); o.add("turbulence.k_min", n.turbulence_k_min);
    o.add("turbulence.viscosity_min", n.turbulence_viscosity_min);
  }
  if (n.breaking) {
    const BreakingConstants& b = n.breaking_constants;
    o.add("breaking.mixing", b.mixing); o.add("breaking.onset", b.onset);
    o.add("breaking.continuation", b.continuation); o.add("breaking.duration", b.duration);
    // only where set, as the wall guard below
    if (n.breaking_stress != BreakingStress::particle_viscosity) o.add("breaking.stress", n.breaking_stress);
  }
  o.add("density_diffusion.model", n.diffusion); o.add("density_diffusion.delta", n.delta);
  o.add("boundary.model", n.boundary); o.add("boundary.layers", n.boundary_layers);
  o.add("boundary.arrangement", n.arrangement); o.add("boundary.wall_viscosity", n.wall_viscosity);
  // only where set: a checkpoint written before the key existed still matches its scene
  if (n.wall_guard != WallSuctionGuard::density) o.add("boundary.no_suction", n.wall_guard);
  o.add("shifting", n.shifting); o.add("shifting.coefficient", n.shift_coefficient);
  o.add("shifting.surface_threshold", n.shift_surface_threshold); o.add("shifting.every", n.shift_every);
  o.add("shifting.correct_velocity", n.shift_correct_velocity);
  o.add("shifting.update_density", n.shift_updates_density);
  o.add("shifting.along_walls", n.shift_along_walls);
  o.add("time.end", s.time.end); o.add("time.integrator", s.time.integrator); o.add("time.cfl", s.time.cfl);
  o.add("time.dt", s.time.fixed_dt); o.add("time.dt_min", s.time.dt_min);
  o.add("stability.density_band", s.stability.density_band);
  o.add("stability.density_warning", s.stability.density_warning); o.add("stability.leaked", s.stability.leaked);
  if (s.damping) {
    o.add("damping.x_start", s.damping->x_start); o.add("damping.x_end", s.damping->x_end);
    o.add("damping.strength", s.damping->strength);
  }
}

void add_band(ValueLines& o, const wavegen::SpectralBand& b) {
  o.add("paddle.wave.n_components", b.n_components); o.add("paddle.wave.f_min", b.f_min);
  o.add("paddle.wave.f_max", b.f_max); o.add("paddle.wave.spacing", b.spacing);
  o.add("paddle.wave.amplitudes", b.amplitudes); o.add("paddle.wave.seed", b.seed);
  o.add("paddle.wave.order", b.order);
}

void add_paddle(ValueLines& o, const PaddleScene& p) {
  const wavegen::PaddleSpec& sp = p.spec;
  o.add("paddle.model", sp.model); o.add("paddle.servo.omega_n", sp.omega_n); o.add("paddle.servo.zeta", sp.zeta);
  o.add("paddle.stroke_limit", sp.stroke_limit); o.add("paddle.velocity_limit", sp.velocity_limit);
  o.add("paddle.ode_method", sp.method); o.add("paddle.rtol", sp.rtol); o.add("paddle.atol", sp.atol);
  o.add("paddle.max_steps", sp.max_steps);
  o.add("paddle.awas.enabled", sp.awas.enabled); o.add("paddle.awas.gauge_offset", sp.awas.gauge_offset);
  o.add("paddle.awas.gain", sp.awas.gain); o.add("paddle.awas.drift_time_constant", sp.awas.drift_time_constant);
  o.add("paddle.awas.stroke_limit", sp.awas.stroke_limit);
  const wavegen::WaveInput& in = p.wave;
  o.add("paddle.wave.depth", in.depth); o.add("paddle.wave.gravity", in.gravity);
  o.add("paddle.wave.ramp", in.ramp_duration); o.add("paddle.wave.drift_removal", in.drift_removal);
  o.add("paddle.wave.kind", in.wave.index());
  std::visit([&o](const auto& w) {
    using W = std::decay_t<decltype(w)>;
    if constexpr (std::is_same_v<W, wavegen::RegularWave>) {
      o.add("paddle.wave.height", w.height); o.add("paddle.wave.period", w.period);
      o.add("paddle.wave.order", w.order); o.add("paddle.wave.phase", w.phase);
      if (w.height_is != wavegen::HeightDefinition::first_harmonic)  // only when set: earlier fingerprints hold
        o.add("paddle.wave.height_is", w.height_is);
    } else if constexpr (std::is_same_v<W, wavegen::JonswapWave>) {
      o.add("paddle.wave.Hs", w.Hs); o.add("paddle.wave.Tp", w.Tp); o.add("paddle.wave.gamma", w.gamma);
      o.add("paddle.wave.sigma_a", w.sigma_a); o.add("paddle.wave.sigma_b", w.sigma_b);
      add_band(o, w.band);
    } else if constexpr (std::is_same_v<W, wavegen::PiersonMoskowitzWave>) {
      o.add("paddle.wave.Hs", w.Hs); o.add("paddle.wave.Tp", w.Tp);
      add_band(o, w.band);
    } else {
      // The samples themselves, not the file's name: an edited file is another run.
      for (std::size_t i = 0; i < w.t.size(); ++i) {
        o.add("paddle.wave.motion.t", w.t[i]); o.add("paddle.wave.motion.X", w.X[i]);
        if (!w.U.empty()) o.add("paddle.wave.motion.U", w.U[i]);
      }
    }
  }, in.wave);
  o.add("paddle.output_interval", p.output_interval);
}

void add_recording(ValueLines& o, const Scene& s) {
  o.add("output.interval", s.output.interval); o.add("output.particles", s.output.particles);
  for (std::size_t i = 0; i < s.gauges.size(); ++i) {
    const std::string at = "gauge[" + std::to_string(i) + "].";
    o.add(at + "name", s.gauges[i].name);
    o.add(at + "x", s.gauges[i].x);
    for (std::size_t k = 0; k < s.gauges[i].velocity_heights.size(); ++k)
      o.add(at + "velocity_heights[" + std::to_string(k) + "]", s.gauges[i].velocity_heights[k]);
  }
  for (std::size_t i = 0; i < s.pressure_sensors.size(); ++i) {
    const std::string at = "pressure_sensor[" + std::to_string(i) + "].";
    o.add(at + "name", s.pressure_sensors[i].name);
    o.add(at + "x", s.pressure_sensors[i].x);
    o.add(at + "z", s.pressure_sensors[i].z);
  }
  o.add("gauges.interval", s.gauge_settings.interval);
  o.add("gauges.analysis_start", s.gauge_settings.analysis_start);
  o.add("gauges.analysis_end", s.gauge_settings.analysis_end);
}

}  // namespace

std::string resolved_scene_text(const Scene& s) {
  ValueLines o;
  o.add("name", s.name);
  add_solver_parameters(o, s);
  if (s.paddle) add_paddle(o, *s.paddle);
  add_recording(o, s);
  return o.text();
}

std::string scene_fingerprint(const Scene& s) {
  Scene unnamed = s;
  unnamed.name.clear();  // the same scene under another name resumes
  return fnv1a64_hex(resolved_scene_text(unnamed));
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char c : bytes) { h ^= c; h *= 1099511628211ull; }
  return h;
}

std::string fnv1a64_hex(const std::string& bytes) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return buf;
}

}  // namespace sphflume
