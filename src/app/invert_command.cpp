// `sphflume invert`: an elevation record at a gauge, inverted to the piston motion that makes it there (linear
// wavemaker theory), without a scene: paddle.csv (as `sphflume paddle` writes it) and predicted.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <wavegen/measured_motion.hpp>

#include "app/atomic_write.hpp"
#include "app/commands.hpp"
#include "sphflume/coupling/file_wave.hpp"

namespace sphflume::app {
namespace {

struct Peak {
  double value = 0.0, t = 0.0;
};
void track(Peak& p, double v, double t) {
  if (std::abs(v) > p.value) p = {std::abs(v), t};
}

// A limit the motion needs more of: exit 2 before anything is written.
void refuse_past_limit(const char* option, const char* what, const Peak& needed, double allowed) {
  if (needed.value > allowed)
    throw SceneError(std::string("sphflume invert: ") + option + " = " + std::to_string(allowed) + ": the record needs " +
                     what + " = " + std::to_string(needed.value) + " at t = " + std::to_string(needed.t) +
                     " s; allowed a limit at least that (or a lower band, a smaller record)");
}

}  // namespace

int invert_command(const InvertRequest& q) {
  FileWaveRequest r;
  r.file = q.record;
  r.time_column = q.time_column;
  r.column = q.column;
  r.scale = q.scale;
  r.gauge_x = q.distance;
  r.f_lo = q.band.size() == 2 ? q.band[0] : 0.0;
  r.f_hi = q.band.size() == 2 ? q.band[1] : 0.0;
  r.taper = q.taper;
  r.order = q.order;
  r.subharmonic_cut = q.subharmonic_cut;
  r.record_period = q.period;
  r.harmonics = q.harmonics;
  r.period_search = q.period_search;
  r.duration = q.duration > 0.0 ? q.duration : 30.0 * q.period;
  wavegen::WaveInput in;
  in.depth = q.depth;
  in.gravity = q.gravity;
  in.ramp_duration = q.ramp;
  PaddleFileWave fw;
  wavegen::MeasuredMotion m;
  try {
    m = read_record_file(r, in, fw);
  } catch (const FileWaveError& e) {
    throw SceneError(std::string("sphflume invert: ") + e.what());
  }
  for (const auto& i : fw.issues) std::cerr << "warning: " << q.record << ": " << i.allowed << "\n";

  const wavegen::MotionSpline paddle(m, 0.0);
  Peak X, U, A;
  std::string motion = "t,X,U,A,X_cmd\n", predicted = "t,eta_record,eta_predicted\n";
  char line[160];
  for (std::size_t j = 0; j < m.t.size(); ++j) {
    const double t = m.t[j];
    const wavegen::Kinematics k = paddle(t);
    track(X, k.X, t), track(U, k.U, t), track(A, k.A, t);
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.9g\n", t, k.X, k.U, k.A, k.X);
    motion += line;
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g\n", t, fw.target[j], fw.predicted[j]);
    predicted += line;
  }
  refuse_past_limit("--stroke-limit", "|X|", X, q.stroke_limit);
  refuse_past_limit("--velocity-limit", "|U|", U, q.velocity_limit);
  // The band's error: what linear theory's paddle makes at the gauge against the record as inverted.
  double e2 = 0.0, v2 = 0.0;
  for (std::size_t j = 0; j < fw.target.size(); ++j)
    e2 += std::pow(fw.predicted[j] - fw.target[j], 2), v2 += fw.target[j] * fw.target[j];
  std::filesystem::create_directories(q.out_dir);
  write_atomically(std::filesystem::path(q.out_dir) / "paddle.csv", motion);
  write_atomically(std::filesystem::path(q.out_dir) / "predicted.csv", predicted);
  std::printf("%s: %zu rows, record Hm0 %.4g m, Tp %.4g s; %s inversion to a piston %g m behind the gauge in %g m "
              "of water\nband %.4g-%.4g Hz (taper %g): %.3g%% of the record's variance outside; RMS(predicted - "
              "record) / RMS(record) = %.3g%%\nthe gauge sees the record's first sample at t = %.4g s\n"
              "max |X| %.4g m at t = %.4g s, max |U| %.4g m/s at t = %.4g s, max |A| %.4g m/s^2 at t = %.4g s\n"
              "outputs in %s (paddle.csv, predicted.csv)\n",
              q.record.c_str(), fw.rows, m.height, m.peak_period, q.order >= 2 ? "second-order" : "linear", q.distance, q.depth, fw.f_lo, fw.f_hi, q.taper,
              100.0 * fw.variance_outside, v2 > 0.0 ? 100.0 * std::sqrt(e2 / v2) : 0.0, fw.lead, X.value, X.t,
              U.value, U.t, A.value, A.t, std::filesystem::absolute(q.out_dir).string().c_str());
  if (fw.record_period > 0.0)
    std::printf("the record as %d harmonics of T = %.4g s repeated over %d periods (they leave %.3g%% of the samples' "
                "std; the samples' own period %.4g s)\n",
                fw.harmonics, fw.record_period, fw.repeated_periods, 100.0 * fw.harmonic_residual, fw.samples_period);
  return 0;
}

}  // namespace sphflume::app
