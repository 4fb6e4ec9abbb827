// `sphflume synthesise SCENE --x X --duration T`: the elevation record a laboratory gauge at X would show of
// the scene's far-field wave input, to first or second order: a record for `[paddle.wave] kind = "record"`
// (and `sphflume invert`) made from wave parameters where no measured record exists.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <variant>

#include <wavegen/bound_waves.hpp>
#include <wavegen/spectrum.hpp>

#include "app/atomic_write.hpp"
#include "app/commands.hpp"

namespace sphflume::app {
namespace {

// Components moved to the same FFT bin add up there (amplitudes and phases), which changes the sea: the
// duration should hold a whole number of the components' own repeat periods.
std::size_t shared_bins(const std::vector<wavegen::WaveComponent>& cs, double df) {
  std::set<long> bins;
  for (const auto& c : cs) bins.insert(std::lround(c.f / df));
  return cs.size() - bins.size();
}

const char* kind_name(const wavegen::WaveKind& w) {
  if (std::holds_alternative<wavegen::RegularWave>(w)) return "regular";
  if (std::holds_alternative<wavegen::JonswapWave>(w)) return "jonswap";
  return "pierson_moskowitz";
}

}  // namespace

int synthesise_command(const SynthesiseRequest& q) {
  const auto ls = load_or_exit(q.scene, q.sets);
  const Scene& s = ls.scene;
  if (!s.paddle) throw SceneError(s.file + ": no [paddle] table: `sphflume synthesise` needs its [paddle.wave]");
  const wavegen::WaveInput& in = s.paddle->wave;
  if (s.paddle->from_file || std::holds_alternative<wavegen::MeasuredMotion>(in.wave))
    throw SceneError(s.file + ": paddle.wave.kind is a file (\"record\" or \"motion\"): allowed for `sphflume "
                     "synthesise` \"regular\", \"jonswap\" or \"pierson_moskowitz\"");
  const double period = wavegen::characteristic_period(in);
  if (q.duration < 3.0 * period)
    throw SceneError("sphflume synthesise: --duration " + std::to_string(q.duration) +
                     " s: allowed at least 3 peak periods (" + std::to_string(3.0 * period) + " s)");
  if (q.dt > period / 10.0)
    throw SceneError("sphflume synthesise: --dt " + std::to_string(q.dt) + " s: allowed at most a tenth of the peak "
                     "period (" + std::to_string(period / 10.0) + " s)");
  const int order = q.order > 0 ? q.order : wavegen::wave_order(in);
  const int n = static_cast<int>(std::lround(q.duration / q.dt));
  const double df = 1.0 / (n * q.dt);
  const std::vector<wavegen::WaveComponent> cs = wavegen::wave_components(in);
  double f_top = 0.0;
  for (const auto& c : cs) f_top = std::max(f_top, c.f);
  if (order >= 2 && 2.0 * f_top > 0.5 / q.dt)
    throw SceneError("sphflume synthesise: --dt " + std::to_string(q.dt) + " s: the sum frequencies reach " +
                     std::to_string(2.0 * f_top) + " Hz, past the Nyquist frequency; allowed dt <= " +
                     std::to_string(0.25 / f_top) + " s at order 2");
  if (const std::size_t shared = shared_bins(cs, df))
    std::cerr << "warning: sphflume synthesise: " << shared << " of " << cs.size() << " components share an FFT bin "
              << "of 1/" << n * q.dt << " s with another and add up there; a duration of a whole number of the "
              << "components' repeat periods keeps each on its own bin\n";
  const std::vector<double> eta = wavegen::synthesise_record(in, q.x, n, q.dt, order);

  const std::filesystem::path out(q.out_file);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  std::ostringstream header;  // default formatting: %g
  header << "# The elevation record at x = " << q.x << " m from the paddle of " << s.file << " (" << kind_name(in.wave)
         << ", Hs or H " << wavegen::characteristic_height(in) << " m, peak period " << period << " s, in " << in.depth
         << " m of water), order " << order
         << (order >= 2 ? " (the free linear components and their bound sum and difference waves, Sharma & Dean 1981)"
                        : " (linear theory)")
         << ": " << n << " samples at " << q.dt << " s, periodic over " << n * q.dt
         << " s (each component moved to the nearest bin of that period). Made with `sphflume synthesise`.\nt,"
         << q.column << "\n";
  std::string text = header.str();
  char row[64];
  for (int j = 0; j < n; ++j) {
    std::snprintf(row, sizeof row, "%.6f,%.9g\n", j * q.dt, eta[j]);
    text += row;
  }
  write_atomically(out, text);
  std::printf("%s: %d samples at %g s, order %d, at x = %g m\n", out.string().c_str(), n, q.dt, order, q.x);
  return 0;
}

}  // namespace sphflume::app
