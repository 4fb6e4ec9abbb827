#pragma once
// Runs cases/still_water.toml (0.5 m deep, dx = 0.02, 2 s) and measures what the hydrostatic check asks:
// pressure against rho0 g (d - z) in 2 dx bins below the top two rows, the largest speed, the flatness of
// the surface (top particle per column) and leaks through the bed or walls.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume::testing {

struct StillWaterResult {
  double worst_pressure_error = 0.0;  // max over 2 dx bins of |mean p / (rho0 g (d - mean z)) - 1|
  std::vector<std::pair<double, double>> bins;  // each bin's (mean z, mean p / (rho0 g (d - mean z)))
  double max_speed = 0.0;
  double surface_spread = 0.0;        // max - min of the top particle per column
  bool leaked = false;
  std::size_t fluid_end = 0, fluid_start = 0;
  std::string stability;
};

inline StillWaterResult run_still_water(const std::vector<std::string>& sets) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/still_water.toml", sets);
  const Scene& s = ls.scene;
  const double d = *s.fluid.level, dx = s.numerics.dx, g = s.fluid.gravity, rho0 = s.fluid.rho0;
  StillWaterResult out;
  Particles last;
  RunOptions opt;
  opt.progress = false;
  opt.on_step = [&](const Integrator& it) {
    if (it.time() >= s.time.end - 1e-9) last = it.particles();
  };
  const RunResult r = run_scene(s, opt);
  out.stability = r.stability();
  out.fluid_start = r.fluid;
  const TaitEos eos{rho0, s.numerics.c0, s.numerics.gamma};
  std::map<int, std::pair<double, double>> psum;  // bin -> (sum p, sum z)
  std::map<int, int> pcount;
  std::map<int, double> top;
  for (std::size_t i = 0; i < last.size(); ++i) {
    if (last.kind[i] != Kind::fluid) continue;
    ++out.fluid_end;
    out.max_speed = std::max(out.max_speed, std::hypot(last.u[i], last.w[i]));
    if (last.z[i] < s.tank.bed_z(last.x[i]) || last.x[i] < 0.0 || last.x[i] > s.tank.length) out.leaked = true;
    const int col = static_cast<int>(std::floor(last.x[i] / dx));
    top[col] = std::max(top.count(col) ? top[col] : -1e9, last.z[i]);
    if (last.z[i] > d - 2.0 * dx) continue;  // below the top two particle rows
    const int bin = static_cast<int>(std::floor(last.z[i] / (2.0 * dx)));
    psum[bin].first += tait_pressure(eos, last.rho[i]);
    psum[bin].second += last.z[i];
    ++pcount[bin];
  }
  for (const auto& [bin, sums] : psum) {
    const double n = pcount[bin];
    const double ratio = (sums.first / n) / (rho0 * g * (d - sums.second / n));
    out.bins.emplace_back(sums.second / n, ratio);
    out.worst_pressure_error = std::max(out.worst_pressure_error, std::abs(ratio - 1.0));
  }
  double lo = 1e9, hi = -1e9;
  for (const auto& [c, z] : top) { lo = std::min(lo, z); hi = std::max(hi, z); }
  out.surface_spread = hi - lo;
  return out;
}


// The still-water bar: pressure within 2% in every bin, max speed under 1% of sqrt(g d), surface
// flat within dx/2, stable, nothing lost or leaked (0.5 m deep, dx = 0.02).
inline ::testing::AssertionResult meets_still_water_bar(const StillWaterResult& r) {
  const double limit_speed = 0.01 * std::sqrt(9.81 * 0.5), limit_flat = 0.5 * 0.02;
  if (r.stability != "ok") return ::testing::AssertionFailure() << "stability: " << r.stability;
  if (!(r.worst_pressure_error < 0.02))
    return ::testing::AssertionFailure() << "worst pressure bin off by " << r.worst_pressure_error << " (bar 0.02)";
  if (!(r.max_speed < limit_speed))
    return ::testing::AssertionFailure() << "max speed " << r.max_speed << " m/s (bar " << limit_speed << ")";
  if (!(r.surface_spread < limit_flat))
    return ::testing::AssertionFailure() << "surface spread " << r.surface_spread << " m (bar " << limit_flat << ")";
  if (r.leaked) return ::testing::AssertionFailure() << "a particle leaked through the bed or a wall";
  if (r.fluid_end != r.fluid_start)
    return ::testing::AssertionFailure() << r.fluid_start - r.fluid_end << " fluid particles lost";
  return ::testing::AssertionSuccess();
}

}  // namespace sphflume::testing
