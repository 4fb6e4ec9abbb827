// The paddle section's checks across keys, after the unknown-key pass (a misspelt key must not surface as a
// range error of its default): errors with the key's line, or warnings.
#include <algorithm>
#include <cmath>
#include <variant>

#include <wavegen/dispersion.hpp>
#include <wavegen/validate.hpp>
#include <wavegen/wavemaker.hpp>

#include "paddle_section_parts.hpp"
#include "sphflume/coupling/file_wave.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

// wavegen::validate's findings as the loader words them: errors stop the load (all of them listed, one a
// line), warnings are handed back. wavegen knows the keys, the loader knows where they are in the file.
void report_paddle_issues(const SceneReader& r, const PaddleScene& ps, const std::vector<wavegen::Issue>& issues,
                          std::vector<std::string>& warnings) {
  std::string errors;
  for (const auto& i : issues) {
    bool exact = false;
    const toml::node* n = node_at(r.root(), i.key, exact);
    std::string value = fmt_num(i.value);
    if (exact) value = node_text(*n);
    else if (i.key == "paddle.wave.depth" && ps.depth_from_tank) value += " (from fluid.level - bed z at x = 0)";
    else if (i.key == "paddle.wave.gravity" && ps.gravity_from_fluid) value += " (from fluid.gravity)";
    else value += " (default)";
    const std::string text = r.where(n) + ": key '" + i.key + "' = " + value + ": " +
                             (i.is_error ? "allowed " : "advised ") + i.allowed;
    if (i.is_error) errors += (errors.empty() ? "" : "\n") + text;
    else warnings.push_back(text);
  }
  if (!errors.empty()) throw SceneError(errors);
}

// The paddle's wave height (regular: H, spectra: Hs) in particle spacings. Under 5 the SPH wave loses a
// visible share of its height to the numerics: the mean along the transfer study's gauge row is 7-15% under
// Biesel at 3.2 per height, 4.6-6.8% at 8 (docs/validation/transfer.md).
void warn_few_particles_per_height(const SceneReader& r, const wavegen::WaveInput& in, double dx,
                                   std::vector<std::string>& warnings) {
  const double H = wavegen::characteristic_height(in);
  if (!few_particles_per_height(H, dx)) return;
  const std::string key = std::holds_alternative<wavegen::RegularWave>(in.wave)      ? "paddle.wave.height"
                          : std::holds_alternative<wavegen::MeasuredMotion>(in.wave) ? "paddle.wave.file"
                                                                                     : "paddle.wave.Hs";
  bool exact = false;
  const toml::node* n = node_at(r.root(), key, exact);
  warnings.push_back(r.where(n) + ": key '" + key + "' = " + fmt_num(H) + (exact ? "" : " (default)") + " is " +
                     fmt_num(H / dx) + " spacings of particles.dx = " + fmt_num(dx) + ": " +
                     few_particles_per_height_text + ", the wave loses height to the numerics along the tank");
}

// Highest frequency in the paddle signal [Hz]: the band top (or 1/T), doubled at second order.
double highest_frequency(const wavegen::WaveInput& in) {
  if (const auto* rw = std::get_if<wavegen::RegularWave>(&in.wave)) return rw->order / rw->period;
  if (const auto* m = std::get_if<wavegen::MeasuredMotion>(&in.wave)) return m->f_top;
  const wavegen::SpectralBand& b = *wavegen::spectral_band(in);
  return b.order * wavegen::resolve_band(b, wavegen::characteristic_period(in)).f_max;
}

// A wave made for another tank (depth or gravity given, and unlike the scene's), and an absorption gauge the
// SPH surface cannot serve.
void warn_unlike_the_tank(const SceneReader& r, const Scene& s, const PaddleScene& ps, std::vector<std::string>& warnings) {
  const toml::table& root = r.root();
  if (!ps.depth_from_tank && s.fluid.level) {
    const double tank_depth = *s.fluid.level - s.tank.bed_z(0.0);
    if (std::abs(ps.wave.depth - tank_depth) > 1e-9 * tank_depth)
      warnings.push_back(r.where(node_at(root, "paddle.wave.depth")) + ": key 'paddle.wave.depth' = " +
                         fmt_num(ps.wave.depth) + " differs from the tank's depth at the paddle, fluid.level - bed z(0) = " +
                         fmt_num(tank_depth) + ": the paddle makes the wave of another tank");
  }
  if (!ps.gravity_from_fluid && ps.wave.gravity != s.fluid.gravity)
    warnings.push_back(r.where(node_at(root, "paddle.wave.gravity")) + ": key 'paddle.wave.gravity' = " +
                       fmt_num(ps.wave.gravity) + " differs from fluid.gravity = " + fmt_num(s.fluid.gravity) +
                       ": the paddle makes the wave of another gravity");
  // Within a kernel support of the paddle face the fluid fraction counts the wall's half of the kernel as dry,
  // so the surface reads low there and the absorber answers with a growing correction (measured: the example
  // paddle_regular_order1 with AWAS at dx = 0.04 passed 0.5 m/s at 1.1 s with offset 0, ran 4 s at h and at 2h).
  if (ps.spec.awas.enabled && ps.spec.awas.gauge_offset < 2.0 * s.numerics.h)
    warnings.push_back(r.where(node_at(root, "paddle.awas.gauge_offset")) + ": key 'paddle.awas.gauge_offset' = " +
                       fmt_num(ps.spec.awas.gauge_offset) + " is under the kernel support 2h = " +
                       fmt_num(2.0 * s.numerics.h) +
                       " m: the SPH surface next to the paddle reads low and the absorption can run away");
}

// The paddle must not run into the beach or the far wall: its largest forward excursion stays short of the
// first x where the bed reaches the still-water level (or the far wall), less a kernel support.
void check_reach(const SceneReader& r, const Scene& s, const PaddleScene& ps) {
  const double level = s.fluid.level.value_or(s.surface_level());
  double reach = s.tank.length;
  for (double x = 0.0; x <= s.tank.length; x += 0.25 * s.numerics.dx)
    if (s.tank.bed_z(x) >= level) { reach = x; break; }
  reach -= 2.0 * s.numerics.h;
  const wavegen::WavemakerCommand cmd(ps.wave);
  double max_x = 0.0;
  const double step = 1.0 / (10.0 * cmd.highest_frequency());  // 10 samples per shortest period find |X| within 5%
  for (double t = 0.0; t <= s.time.end; t += step) max_x = std::max(max_x, cmd.displacement(t));
  if (std::isfinite(ps.spec.stroke_limit) && ps.spec.stroke_limit >= reach)
    throw SceneError(r.where(node_at(r.root(), "paddle.stroke_limit")) + ": key 'paddle.stroke_limit' = " +
                     fmt_num(ps.spec.stroke_limit) + ": the paddle would hit the beach or the far wall; allowed below " +
                     fmt_num(reach) + " m");
  if (max_x >= reach)
    throw SceneError(r.where(node_at(r.root(), "paddle.wave")) + ": key 'paddle.wave' commands the paddle to x = " +
                     fmt_num(max_x) + " m: it would hit the beach or the far wall (allowed below " + fmt_num(reach) + " m)");
}

// A wave from a file carries what its file holds: its shortest component must still be resolved, ten particles
// a wavelength at the least (the same bar as the spectra's band top in docs/scene_paddle.md).
void warn_unresolved_band(const SceneReader& r, const Scene& s, const PaddleScene& ps, std::vector<std::string>& warnings) {
  if (!ps.from_file) return;
  const double f = highest_frequency(ps.wave);
  if (!(f > 0.0)) return;
  const double L = 2.0 * wavegen::pi / wavegen::wavenumber(2.0 * wavegen::pi * f, ps.wave.depth, ps.wave.gravity);
  if (L < 10.0 * s.numerics.dx)
    warnings.push_back(r.where(node_at(r.root(), "paddle.wave.file")) + ": key 'paddle.wave.file' carries " + fmt_num(f) +
                       " Hz, a wavelength of " + fmt_num(L) + " m = " + fmt_num(L / s.numerics.dx) +
                       " particles.dx: advised at least 10 (lower paddle.wave.f_max or particles.dx)");
}

// A run driven from a record compares the gauge standing where the record was measured with it.
void warn_no_driving_gauge(const SceneReader& r, const Scene& s, const PaddleScene& ps, std::vector<std::string>& warnings) {
  if (!ps.from_file || !ps.from_file->is_record || driving_gauge(s)) return;
  warnings.push_back(r.where(node_at(r.root(), "paddle.wave.gauge_x")) + ": key 'paddle.wave.gauge_x' = " +
                     fmt_num(ps.from_file->gauge_x) +
                     ": no [[gauge]] stands there; advised one, so that the run compares the SPH elevation with the record");
}

// The first seiche frequency of the closed tank, 1 / (2 integral dx / sqrt(g h)) over the wet length from the
// paddle (Merian's formula for a basin of varying depth, in the shallow-water limit).
double first_seiche_frequency(const Scene& s) {
  const double level = s.fluid.level.value_or(s.surface_level());
  const double step = 0.25 * s.numerics.dx;
  double travel = 0.0;
  for (double x = 0.0; x + step <= s.tank.length; x += step) {
    const double h0 = level - s.tank.bed_z(x), h1 = level - s.tank.bed_z(x + step);
    if (!(h0 > 0.0 && h1 > 0.0)) break;
    travel += 0.5 * step * (1.0 / std::sqrt(s.fluid.gravity * h0) + 1.0 / std::sqrt(s.fluid.gravity * h1));
  }
  return travel > 0.0 ? 0.5 / travel : 0.0;
}

// An uncut second-order irregular paddle drifts back while the groups pass and lowers a closed tank's level
// (docs/coupling.md, "The paddle's slow drift").
void warn_uncut_subharmonic(const SceneReader& r, const Scene& s, const PaddleScene& ps, std::vector<std::string>& warnings) {
  double cut = -1.0;
  // A record of whole periods holds harmonics only: their differences are multiples of 1 / period, no slow pairs.
  if (ps.from_file && ps.from_file->is_record && ps.from_file->order >= 2 && !(ps.from_file->record_period > 0.0))
    cut = ps.from_file->subharmonic_cut;
  if (const wavegen::SpectralBand* b = wavegen::spectral_band(ps.wave); b && b->order >= 2) cut = b->subharmonic_cut;
  if (cut != 0.0) return;
  warnings.push_back(r.where(node_at(r.root(), "paddle.wave.order")) + ": key 'paddle.wave.subharmonic_cut' = 0 " +
                     "(default): advised the tank's first seiche frequency, " + fmt_num(first_seiche_frequency(s)) +
                     " Hz: uncut, the second-order paddle drifts back while the groups pass and lowers the tank's level");
}

}  // namespace

void check_paddle(const SceneReader& r, Scene& s, std::vector<std::string>& warnings) {
  if (!s.paddle) return;
  PaddleScene& ps = *s.paddle;
  warn_unlike_the_tank(r, s, ps, warnings);
  std::vector<wavegen::Issue> issues = ps.from_file ? ps.from_file->issues : std::vector<wavegen::Issue>{};
  for (wavegen::Issue& i : wavegen::validate(ps.wave, ps.spec, s.time.end)) issues.push_back(std::move(i));
  report_paddle_issues(r, ps, issues, warnings);
  warn_unresolved_band(r, s, ps, warnings);
  warn_no_driving_gauge(r, s, ps, warnings);
  warn_uncut_subharmonic(r, s, ps, warnings);
  warn_few_particles_per_height(r, ps.wave, s.numerics.dx, warnings);
  // 20 samples per period of the highest frequency in the signal, and at least 100 a second.
  if (ps.output_interval == 0.0) ps.output_interval = std::min(0.01, 1.0 / (20.0 * highest_frequency(ps.wave)));
  check_reach(r, s, ps);
}

}  // namespace sphflume
