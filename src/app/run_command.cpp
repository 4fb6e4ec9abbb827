// `sphflume run`: one SPH run of a scene, its summary on stdout, and the plot of its gauges.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/python_tool.hpp"
#include "app/record_agreement.hpp"
#include "app/reference_errors.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/coupling/wavegen_paddle.hpp"
#include "sphflume/parallel/process_group.hpp"

namespace sphflume::app {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

std::unique_ptr<BoundaryMotion> make_wavegen_paddle(const Scene& sc) { return std::make_unique<WavegenPaddle>(*sc.paddle); }

void print_run_summary(const Scene& s, const RunResult& r, const std::string& out_dir, const std::string& scene_path) {
  std::printf("%s: %ld steps, %.4f s simulated, %.2f s wall, %.3g particle-steps/s, %zu fluid + %zu boundary "
              "particles, %d threads%s%s\nstability: %s\noutputs in %s (run.json, particles.h5, particles.xdmf%s)\n",
              s.name.c_str(), r.steps, r.simulated_time, r.wall_seconds, r.particle_steps_per_second, r.fluid,
              r.boundary, r.threads, r.processes > 1 ? (" x " + std::to_string(r.processes) + " processes").c_str() : "",
              r.segments > 1 ? (", " + std::to_string(r.segments) + " segments (resumed)").c_str() : "",
              r.stability().c_str(), std::filesystem::absolute(out_dir).string().c_str(),
              !s.gauges.empty()             ? ", gauges.csv, stats.csv"
              : !s.pressure_sensors.empty() ? ", gauges.csv"
                                            : "");
  const DensityExtreme &df = r.density.fluid, &dw = r.density.walls;
  std::printf("density: largest abs(rho - rho0) / rho0 %.2f%% in the fluid (id %d at t = %.3f s, x = %.3f m, z = %.3f m), "
              "%.2f%% in the walls (id %d at t = %.3f s, x = %.3f m, z = %.3f m)\n",
              100.0 * df.deviation, df.id, df.t, df.x, df.z, 100.0 * dw.deviation, dw.id, dw.t, dw.x, dw.z);
  const double band = s.stability.density_warning;
  if (r.density.past(band)) {
    const bool f = df.deviation > band, w = dw.deviation > band;
    std::fprintf(stderr, "warning: the density left rho0 (1 +- %g) (stability.density_warning): %s; weak "
                 "compressibility holds it within about 1%% (a sound speed too low, a wall pocket?)\n",
                 band, f && w ? "fluid and walls" : f ? "fluid" : "walls");
  }
  if (!r.removed.empty())
    std::printf("removed: %zu fluid particles (stability.leaked = \"remove\"), the first id %d %s at t = %.4f s\n",
                r.removed.size(), r.removed.front().id, r.removed.front().where.c_str(), r.removed.front().t);
  for (const auto& g : r.gauges)
    std::printf("gauge %-10s x = %7.3f m: H = %.4f m, T = %.3f s, mean %+.4f m, std %.4f m, skewness %+.3f (%d waves)\n",
                g.name.c_str(), g.x, g.wave_height, g.wave_period, g.mean, g.std, g.skewness, g.waves);
  if (r.breaking) std::printf("%s (breaking.csv)\n", breaking_summary_line(*r.breaking).c_str());
  if (r.status == RunStatus::stopped_by_user)
    std::printf("checkpoint: %s/checkpoint.h5 (`sphflume run %s --out %s --resume`, with the same --set options, goes on from it)\n",
                out_dir.c_str(), scene_path.c_str(), out_dir.c_str());
}

}  // namespace

LoadedScene load_or_exit(const std::string& path, const std::vector<std::string>& sets) {
  LoadedScene ls = load_flume_scene(path, sets);
  if (ProcessGroup::rank() == 0)  // one process of a shared run speaks for all
    for (const auto& w : ls.warnings) std::cerr << "warning: " << w << "\n";
  return ls;
}

RunOptions run_options(const std::string& out_dir, const RunFlags& f) {
  RunOptions ro;
  ro.out_dir = out_dir;
  ro.threads = f.threads;
  ro.stop = &g_stop;
  ro.make_paddle = make_wavegen_paddle;
  ro.resume = f.resume;
  ro.checkpoint_every = f.checkpoint_every;
  return ro;
}

// SIGTERM too (what a batch system sends before it kills a job), and SIGUSR1: the signal OpenMPI's mpiexec
// forwards to its processes (it kills them on SIGINT), so `kill -USR1` to mpiexec stops a shared run cleanly.
void stop_on_sigint() {
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) std::signal(sig, on_sigint);
}
bool stop_requested() { return g_stop.load(); }

int run_command(const std::string& scene_path, const std::vector<std::string>& sets, std::string out_dir,
                const RunFlags& flags, bool plot) {
  const auto ls = load_or_exit(scene_path, sets);
  if (out_dir.empty()) out_dir = "out/" + ls.scene.name;
  stop_on_sigint();
  const RunResult r = run_scene(ls.scene, run_options(out_dir, flags));
  if (ProcessGroup::rank() > 0) return exit_code(r.status);  // the first process reports and post-processes
  print_run_summary(ls.scene, r, out_dir, scene_path);
  if (r.status == RunStatus::ok)
    if (const auto a = compare_with_record(ls.scene, out_dir))
      std::printf("record at gauge %s, x = %.3f m, t in [%.2f, %.2f] s: correlation %.3f, RMS error / std %.3f, lag %+.3f s, "
                  "Hm0 %.4f m (record %.4f, %+.1f%%), Tp %.3f s (record %.3f s) (record.csv, run.json \"record\")\n",
                  a->gauge.c_str(), a->x, a->t0, a->t1, a->c.correlation, a->c.relative_rms, a->c.lag, a->c.Hm0_model,
                  a->c.Hm0_reference, 100.0 * a->c.Hm0_error(), a->c.Tp_model,
                  a->c.Tp_reference);
  if (r.status == RunStatus::ok)
    for (const auto& e : evaluate_references(ls.scene, out_dir)) std::printf("%s\n", e.line.c_str());
  if (plot && !r.gauges.empty()) {
    std::fflush(stdout);
    run_python_tool("gauge_plot.py", {out_dir}, "gauges.csv and run.json are complete");
  }
  return exit_code(r.status);
}

}  // namespace sphflume::app
