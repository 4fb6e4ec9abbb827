// The linear record inversion against theory, without SPH: the numbers of docs/validation/coupling.md.
//   ./build/bench/inversion_accuracy
// 1. Bichromatic record at the gauge: the inverted paddle's amplitude and phase at each frequency against linear
//    wavemaker theory (Biesel & Suquet 1951).
// 2. A JONSWAP paddle (wavegen, 200 components): its elevation at the gauge by linear theory, inverted; the
//    motion against the paddle's own, RMS over std.
// 3. The round trip at the gauge: the record, inverted and made again by linear theory from the motion.
// 4. A second-order record (free JONSWAP components plus their Sharma & Dean bound elevation) inverted with
//    order 2 and with order 1: each one's prediction at the gauge against the record.
// Each with its wall time.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <wavegen/bound_waves.hpp>
#include <wavegen/dispersion.hpp>
#include <wavegen/harmonic_analysis.hpp>
#include <wavegen/measured_motion.hpp>
#include <wavegen/record_inversion.hpp>
#include <wavegen/target_elevation.hpp>
#include <wavegen/transfer_function.hpp>
#include <wavegen/wavemaker.hpp>

using namespace sphflume::wavegen;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void bichromatic(double depth, double D) {
  const auto t0 = std::chrono::steady_clock::now();
  struct C {
    double a, T, phase;
  };
  const C cs[] = {{0.02, 1.6, 0.3}, {0.012, 1.1, -1.0}};
  UniformRecord rec;
  rec.dt = 0.02;
  for (double t = 0.0; t < 80.0; t += rec.dt) {
    double eta = 0.0;
    for (const C& c : cs) eta += c.a * std::cos(2 * pi / c.T * t - wavenumber(2 * pi / c.T, depth) * D + c.phase);
    rec.eta.push_back(eta);
  }
  InversionSpec spec;
  spec.depth = depth;
  spec.distance = D;
  spec.f_lo = 0.4;
  spec.f_hi = 1.2;
  const InvertedMotion inv = invert_record(rec, spec);
  std::printf("bichromatic record, d = %g m, gauge %g m from the paddle, 80 s at 0.02 s:\n", depth, D);
  for (const C& c : cs) {
    const double w = 2 * pi / c.T, kd = wavenumber(w, depth) * depth;
    std::vector<double> t, x;
    for (std::size_t j = 0; j < inv.motion.t.size(); ++j)
      if (inv.motion.t[j] > inv.lead + 10 && inv.motion.t[j] < inv.lead + 60) t.push_back(inv.motion.t[j]), x.push_back(inv.motion.X[j]);
    const auto X = fit_harmonics(t, x, w, 1).amplitude[0];
    const auto expected = std::polar(c.a / piston_height_to_stroke(kd), c.phase - w * inv.lead - pi / 2);
    std::printf("  T = %.2f s, kd = %.3f: stroke amplitude %.5f m, theory %.5f m (%+.3f%%), phase error %+.3f deg\n", c.T, kd,
                std::abs(X), std::abs(expected), 100 * (std::abs(X) / std::abs(expected) - 1),
                std::remainder(std::arg(X) - std::arg(expected), 2 * pi) * 180 / pi);
  }
  std::printf("  wall %.3f s\n", seconds_since(t0));
}

void jonswap(double depth, double D, int seed) {
  const auto t0 = std::chrono::steady_clock::now();
  WaveInput in;
  JonswapWave j;
  j.Hs = 0.05;
  j.Tp = 1.5;
  j.band.seed = static_cast<std::uint64_t>(seed);
  in.wave = j;
  in.depth = depth;
  in.ramp_duration = 3.0;
  const TargetElevation eta(in);
  UniformRecord rec;
  rec.dt = 0.02;
  for (double t = 0.0; t < 120.0; t += rec.dt) rec.eta.push_back(eta(D, t));
  InversionSpec spec;
  spec.depth = depth;
  spec.distance = D;
  spec.f_lo = 0.5 / j.Tp;
  spec.f_hi = 3.0 / j.Tp;
  spec.taper = 0.05;
  spec.ramp = 3.0;
  const InvertedMotion inv = invert_record(rec, spec);
  const WavemakerCommand paddle(in);
  const MotionSpline inverted(inv.motion, 0.0);
  double e2 = 0, v2 = 0;
  for (double t = 15; t < 105; t += 0.02) {
    const double X = paddle.displacement(t);
    e2 += std::pow(inverted(t + inv.lead).X - X, 2), v2 += X * X;
  }
  // Round trip at the gauge: linear theory from the inverted motion against the record.
  WaveInput back;
  back.depth = depth;
  back.wave = describe_motion(inv.motion, 0.0, depth, back.gravity);
  const TargetElevation made(back);
  double r2 = 0, s2 = 0;
  for (std::size_t i = 0; i < rec.eta.size(); i += 2) {
    const double t = i * rec.dt;
    if (t < 15 || t > 105) continue;
    r2 += std::pow(made(D, t + inv.lead) - rec.eta[i], 2), s2 += rec.eta[i] * rec.eta[i];
  }
  std::printf("JONSWAP Hs 0.05 m, Tp 1.5 s, seed %d, d = %g m, gauge %g m, 120 s: motion vs the paddle's own %.3f%% "
              "RMS/std; round trip at the gauge %.3f%% RMS/std; lead %.2f s; wall %.3f s\n",
              seed, depth, D, 100 * std::sqrt(e2 / v2), 100 * std::sqrt(r2 / s2), inv.lead, seconds_since(t0));
}
void second_order(double depth, double Hs) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 6000;
  const double dt = 0.02;
  WaveInput in;
  JonswapWave j;
  j.Hs = Hs;
  j.Tp = 1.5;
  j.band.seed = 3;
  in.wave = j;
  in.depth = depth;
  UniformRecord rec;
  rec.dt = dt;
  rec.eta = synthesise_record(in, 0.0, n, dt, 2);
  InversionSpec spec;
  spec.depth = depth;
  spec.distance = 2.0;
  spec.f_lo = 0.5 / 1.5;
  spec.f_hi = 3.0 / 1.5;
  spec.taper = 0.05;
  spec.ramp = 3.0;
  double err[2];
  double wall[2];
  for (int order : {1, 2}) {
    const auto t1 = std::chrono::steady_clock::now();
    spec.order = order;
    const InvertedMotion inv = invert_record(rec, spec);
    wall[order - 1] = seconds_since(t1);
    const auto lead = static_cast<std::size_t>(std::lround(inv.lead / dt));
    double e2 = 0, v2 = 0;
    for (std::size_t i = 500; i + 500 < rec.eta.size(); ++i)
      e2 += std::pow(inv.predicted[lead + i] - rec.eta[i], 2), v2 += rec.eta[i] * rec.eta[i];
    err[order - 1] = std::sqrt(e2 / v2);
  }
  std::printf("second-order JONSWAP record Hs %g m, Tp 1.5 s, d = %g m (Hs/d %.2f), 120 s: round trip order 2 %.3f%% "
              "(%.2f s), order 1 %.3f%% (%.2f s) RMS/std; wall %.2f s\n",
              Hs, depth, Hs / depth, 100 * err[1], wall[1], 100 * err[0], wall[0], seconds_since(t0));
}
}  // namespace

int main() {
  bichromatic(0.5, 2.0);
  bichromatic(0.3, 0.9);
  for (int seed : {7, 42}) jonswap(0.5, 2.0, seed);
  jonswap(0.3, 0.9, 42);
  second_order(0.5, 0.05);
  second_order(0.5, 0.1);
  return 0;
}
