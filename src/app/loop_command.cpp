// `sphflume invert --iterate N SCENE`: the closed-loop correction a laboratory makes to reproduce a target series
// at a gauge. The scene's record-driven tank is run, its gauge at gauge_x compared with the record, the paddle's
// spectrum corrected by the ratio of the record to what the tank made (wavegen/closed_loop.hpp), and run again.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <wavegen/closed_loop.hpp>
#include <wavegen/measured_motion.hpp>

#include "app/commands.hpp"
#include "app/record_agreement.hpp"
#include "sphflume/coupling/file_wave.hpp"

namespace sphflume::app {
namespace {

// The corrected motion as a table `kind = "motion"` reads (t, X, U), for a run after the loop.
void write_motion(const std::filesystem::path& p, const wavegen::MeasuredMotion& m) {
  std::ofstream o(p);
  o << "# the paddle motion after the closed-loop correction: [paddle.wave] kind = \"motion\", velocity_column = \"U\"\n";
  o << "t,X,U\n";
  o.precision(9);
  for (std::size_t i = 0; i < m.t.size(); ++i) o << m.t[i] << "," << m.X[i] << "," << m.U[i] << "\n";
}

// The motion of the next iteration: this one's corrected by what the run made against the record.
wavegen::MeasuredMotion next_motion(const Scene& s, const RecordAgreement& a, double gain_limit, double relaxation,
                                    int& clipped) {
  const PaddleFileWave& fw = *s.paddle->from_file;
  wavegen::LoopCorrection lc;
  lc.f_lo = fw.f_lo;
  lc.f_hi = fw.f_hi;
  lc.gain_limit = gain_limit;
  lc.relaxation = relaxation;
  wavegen::CorrectionReport report;
  const wavegen::MeasuredMotion& now = std::get<wavegen::MeasuredMotion>(s.paddle->wave.wave);
  const wavegen::MeasuredMotion next =
      wavegen::corrected_motion(now, a.sph, a.record, s.gauge_settings.interval, lc, &report);
  clipped = report.clipped;
  const wavegen::WaveInput& in = s.paddle->wave;
  return wavegen::describe_motion(next, in.ramp_duration, in.depth, in.gravity);
}

}  // namespace

int loop_command(const LoopRequest& q) {
  const auto ls = load_or_exit(q.scene, q.sets);
  Scene s = ls.scene;
  if (!driving_gauge(s))
    throw SceneError(s.file + ": `sphflume invert --iterate` needs [paddle.wave] kind = \"record\" and a [[gauge]] at "
                              "paddle.wave.gauge_x to compare the tank with the record");
  const std::string out = q.out_dir.empty() ? "out/" + s.name + "_loop" : q.out_dir;
  std::filesystem::create_directories(out);
  stop_on_sigint();
  const auto table = std::filesystem::path(out) / "iterations.csv";
  std::ofstream csv(table);
  csv << "iteration,correlation,rms_error_over_std,Hm0_error,Tp_error,lag,clipped_bands,wall_seconds\n";
  int clipped = 0;
  for (int i = 0; i <= q.iterations; ++i) {
    const std::string dir = out + "/iteration_" + std::to_string(i);
    const RunResult r = run_scene(s, run_options(dir, q.flags));
    if (r.status != RunStatus::ok) {
      std::cerr << "error: iteration " << i << ": " << r.stability() << " (outputs in " << dir << ")\n";
      return exit_code(r.status);
    }
    const auto a = compare_with_record(s, dir);
    if (!a) throw SceneError(s.file + ": iteration " + std::to_string(i) + ": the run overlaps the record by under 3 peak periods");
    const wavegen::RecordComparison& c = a->c;
    std::printf("iteration %d: correlation %.4f, RMS error / std %.4f, Hm0 %+.2f%%, Tp %+.2f%%, lag %+.3f s, "
                "%.1f s wall, %.3g particle-steps/s%s\n",
                i, c.correlation, c.relative_rms, 100.0 * c.Hm0_error(),
                100.0 * c.Tp_error(), c.lag, r.wall_seconds, r.particle_steps_per_second,
                i > 0 && clipped > 0 ? (", bands at the gain limit: " + std::to_string(clipped)).c_str() : "");
    std::fflush(stdout);
    csv << i << "," << c.correlation << "," << c.relative_rms << "," << c.Hm0_error() << "," << c.Tp_error() << "," << c.lag << "," << (i > 0 ? clipped : 0) << "," << r.wall_seconds
        << std::endl;
    if (i == q.iterations) break;
    s.paddle->wave.wave = next_motion(s, *a, q.gain_limit, q.relaxation, clipped);
    write_motion(std::filesystem::path(out) / ("paddle_after_" + std::to_string(i + 1) + ".csv"),
                 std::get<wavegen::MeasuredMotion>(s.paddle->wave.wave));
  }
  std::printf("outputs in %s (iterations.csv, iteration_<i>/, paddle_after_<i>.csv: the corrected motions)\n",
              std::filesystem::absolute(out).string().c_str());
  return 0;
}

}  // namespace sphflume::app
