#include "sphflume/run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>
#include <omp.h>
#include <unistd.h>

#include "sphflume/io/break_point.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/io/particle_writer.hpp"
#include "sphflume/io/probes.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/io/scene_fingerprint.hpp"
#include "sphflume/solver/stability.hpp"

#ifndef SPHFLUME_BUILD_TYPE
#define SPHFLUME_BUILD_TYPE "unknown"
#endif
#ifndef SPHFLUME_VERSION
#define SPHFLUME_VERSION "0"
#endif

namespace sphflume {

std::string build_description() { return SPHFLUME_BUILD_TYPE; }

namespace {

// stability.leaked = "remove": fluid particles that have left the fluid region leave the run, each one
// recorded (and announced on stderr).
void take_out_leaked(const StabilityWatch& watch, Integrator& integ, RunResult& res, bool announce) {
  const auto leaks = watch.leaked(integ.particles());
  if (leaks.empty()) return;
  const Particles& P = integ.particles();
  std::vector<std::size_t> idx;
  for (const auto& l : leaks) {
    idx.push_back(l.index);
    res.removed.push_back({P.id[l.index], integ.time(), P.x[l.index], P.z[l.index], l.where});
    if (announce)
      std::fprintf(stderr, "%sremoved fluid particle id %d %s at t = %.6f s, (x, z) = (%.5f, %.5f) m\n",
                   isatty(STDERR_FILENO) ? "\n" : "", P.id[l.index], l.where, integ.time(), P.x[l.index],
                   P.z[l.index]);
  }
  integ.remove_particles(idx);
}

void write_run_json(const std::string& dir, const Scene& s, const RunResult& r) {
  nlohmann::ordered_json j;
  j["scene"] = s.name;
  j["scene_file"] = s.file;
  j["scene_file_hash"] = "fnv1a64:" + s.file_hash;
  j["version"] = SPHFLUME_VERSION;
  j["build_type"] = build_description();
  j["threads"] = r.threads;
  j["particles"] = {{"fluid", r.fluid}, {"boundary", r.boundary}, {"total", r.fluid + r.boundary}};
  j["steps"] = r.steps;
  j["simulated_time"] = r.simulated_time;
  j["wall_seconds"] = r.wall_seconds;
  j["particle_steps_per_second"] = r.particle_steps_per_second;
  j["dt_min"] = r.dt_min;
  j["dt_mean"] = r.dt_mean;
  j["dt_max"] = r.dt_max;
  j["snapshots"] = r.snapshots;
  j["segments"] = r.segments;
  j["scene_fingerprint"] = r.fingerprint;
  j["stability"] = r.stability;
  j["particles_removed"] = r.removed.size();
  if (!r.removed.empty()) {
    nlohmann::ordered_json rm = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < std::min<std::size_t>(r.removed.size(), 100); ++k) {
      const auto& q = r.removed[k];
      rm.push_back({{"id", q.id}, {"t", q.t}, {"x", q.x}, {"z", q.z}, {"where", q.where}});
    }
    j["removed"] = rm;  // the first 100
  }
  if (!r.gauges.empty()) {
    nlohmann::ordered_json g = nlohmann::ordered_json::object();
    for (const auto& st : r.gauges)
      g[st.name] = {{"x", st.x}, {"mean", st.mean}, {"std", st.std}, {"skewness", st.skewness},
                    {"wave_height", st.wave_height}, {"wave_period", st.wave_period}, {"waves", st.waves},
                    {"samples", st.samples}, {"period_height", st.period_height}};
    j["gauges"] = g;
    j["gauge_window"] = {s.gauge_settings.analysis_start, s.gauge_settings.analysis_end};
    // on a beach, the break point (sphflume/break_point.hpp); in a flat tank only where the row's height peaks
    if (const auto b = break_point(r.gauges))
      j["largest_height"] = {{"x", b->x}, {"height", b->height}, {"gauge", r.gauges[b->gauge].name},
                             {"bracketed", b->bracketed}, {"still_water_depth", s.surface_level() - s.tank.bed_z(b->x)}};
  }
  std::ofstream out(dir + "/run.json.tmp");
  out << j.dump(2) << "\n";
  out.close();
  std::filesystem::rename(dir + "/run.json.tmp", dir + "/run.json");
}

void write_stats_csv(const std::string& path, const std::vector<GaugeStatistics>& stats) {
  std::ofstream out(path);
  out << "gauge,x,mean,std,skewness,wave_height,wave_period,waves,samples,period_height\n";
  for (const auto& s : stats)
    out << s.name << ',' << s.x << ',' << s.mean << ',' << s.std << ',' << s.skewness << ',' << s.wave_height << ','
        << s.wave_period << ',' << s.waves << ',' << s.samples << ',' << s.period_height << '\n';
}

std::string eta_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  char buf[32];
  const long s = static_cast<long>(seconds);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  RunResult res;
  res.threads = omp_get_max_threads();
  std::unique_ptr<BoundaryMotion> paddle;
  if (scene.paddle) {
    if (!opt.make_paddle) throw std::runtime_error(scene.file + ": the scene has a [paddle] but the run was given no paddle motion");
    paddle = opt.make_paddle(scene);
  }
  Flume flume = build_flume(scene);
  const std::string fingerprint = scene_fingerprint(scene);
  res.fingerprint = fingerprint;
  Integrator integ(scene, std::move(flume), std::move(paddle));
  const std::string checkpoint_path = opt.out_dir.empty() ? std::string() : opt.out_dir + "/checkpoint.h5";
  const std::string build = std::string(SPHFLUME_VERSION) + " " + build_description();
  const Particles& P = integ.particles();
  const TaitEos eos = scene_eos(scene);
  const ProbeContext probe{scene.numerics.kernel, scene.numerics.h, scene.numerics.dx, eos};
  const double swl = scene.fluid.level.value_or(scene.surface_level());
  StabilityWatch watch(scene);
  std::unique_ptr<ParticleWriter> writer;
  std::unique_ptr<GaugeRecorder> gauges;
  std::vector<GaugeDefinition> defs;
  for (const auto& g : scene.gauges) defs.push_back({g.name, g.x, g.velocity_heights});
  std::vector<PressureSensorScene> sensors = scene.pressure_sensors;
  const bool recording = !defs.empty() || !sensors.empty();
  const std::string csv = opt.out_dir.empty() ? std::string() : opt.out_dir + "/gauges.csv";
  if (!opt.out_dir.empty()) std::filesystem::create_directories(opt.out_dir);
  double next_output = 0.0, next_gauge = 0.0, dt_sum = 0.0, wall_before = 0.0;
  res.dt_min = INFINITY;
  res.dt_max = 0.0;
  if (opt.resume) {
    // What cannot be resumed is bad input (exit 2 in the app), named by the file at fault.
    if (checkpoint_path.empty()) throw SceneError("resume: the run has no output directory to resume from");
    try {
      RunCheckpoint c = read_checkpoint(checkpoint_path);
      if (c.fingerprint != fingerprint)
        throw std::runtime_error(checkpoint_path + ": written by a run of another scene (fingerprint " + c.fingerprint +
                                 ", this scene " + fingerprint +
                                 "): resume with the scene file and --set options that started it");
      if (c.threads != res.threads || c.build != build)
        std::fprintf(stderr, "warning: %s was written by %s with %d threads, this is %s with %d: the run goes on, but "
                     "not bit for bit the run that was not stopped\n", checkpoint_path.c_str(), c.build.c_str(),
                     c.threads, build.c_str(), res.threads);
      integ.resume(std::move(c.state));
      if (scene.output.particles) writer = std::make_unique<ParticleWriter>(opt.out_dir, c.snapshots);
      if (recording)
        gauges = std::make_unique<GaugeRecorder>(std::move(defs), std::move(sensors), probe, scene.tank, swl, csv,
                                                 c.gauge_t, c.gauge_eta);
      res.removed = std::move(c.removed);
      res.segments = c.segments + 1;
      next_output = c.next_output;
      next_gauge = c.next_gauge;
      dt_sum = c.dt_sum;
      res.dt_min = c.dt_min;
      res.dt_max = c.dt_max;
      wall_before = c.wall_seconds;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      throw SceneError(what.find(opt.out_dir) != std::string::npos ? what : checkpoint_path + ": " + what);
    }
  } else {
    if (!checkpoint_path.empty()) {  // another run's checkpoint must not be taken for this one's
      std::error_code ec;
      std::filesystem::remove(checkpoint_path, ec);
    }
    if (!opt.out_dir.empty() && scene.output.particles) writer = std::make_unique<ParticleWriter>(opt.out_dir);
    if (writer) { writer->write(P, eos, 0.0); next_output = scene.output.interval; }
    if (recording)
      gauges = std::make_unique<GaugeRecorder>(std::move(defs), std::move(sensors), probe, scene.tank, swl, csv);
  }
  if (integ.paddle())
    integ.paddle()->attach_elevation_probe([&integ, &scene, probe, swl](double x) {
      return free_surface_z(probe, integ.particles(), integ.grid(), x, scene.tank.bed_z(x), scene.tank.height) - swl;
    });
  // As at the start of the run: the particles that leaked out before a checkpoint count.
  res.boundary = P.size() - P.count(Kind::fluid);
  res.fluid = P.size() - res.boundary + res.removed.size();

  const auto t0 = std::chrono::steady_clock::now();
  auto wall_now = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Between two steps: the state, the loop's counters and the gauge samples, all as the next step needs them.
  // A checkpoint that cannot be written (disk full) is reported and the run goes on: the previous one stays.
  auto save_checkpoint = [&] {
    RunCheckpoint c;
    c.fingerprint = fingerprint;
    c.state = integ.state();
    c.next_gauge = next_gauge;
    c.next_output = next_output;
    c.snapshots = writer ? writer->snapshots() : 0;
    c.dt_sum = dt_sum;
    c.dt_min = res.dt_min;
    c.dt_max = res.dt_max;
    c.wall_seconds = wall_before + wall_now();
    c.segments = res.segments;
    c.threads = res.threads;
    c.build = build;
    c.removed = res.removed;
    if (gauges) {
      gauges->flush();  // gauges.csv holds at least the checkpoint's rows from now on
      c.gauge_t = gauges->times();
      for (std::size_t k = 0; k < gauges->size(); ++k) c.gauge_eta.push_back(gauges->eta(k));
    }
    try {
      write_checkpoint(checkpoint_path, c);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%swarning: no checkpoint at t = %.6f s: %s\n", isatty(STDERR_FILENO) ? "\n" : "",
                   integ.time(), e.what());
    }
  };
  double last_checkpoint = 0.0;

  const bool tty = isatty(STDERR_FILENO);
  auto last_report = t0;
  const double t_begin = integ.time();
  const long steps_begin = integ.steps();
  const double eps_t = 1e-12 * scene.time.end;
  while (integ.time() < scene.time.end - eps_t) {
    if (opt.stop && opt.stop->load()) {
      res.stability = "stopped by user";
      if (!checkpoint_path.empty()) save_checkpoint();
      break;
    }
    // Steps land on the gauge sampling times; a remaining gap under a thousandth of the interval counts as
    // arrived (and is labelled with the nominal time), so no step is ever cut to a sliver.
    const double gap_tol = 1e-3 * scene.gauge_settings.interval;
    if (gauges && integ.time() >= next_gauge - gap_tol) {
      gauges->sample(next_gauge, P, integ.grid());
      next_gauge += scene.gauge_settings.interval;
    }
    double dt_cap = scene.time.end - integ.time();
    if (gauges) dt_cap = std::min(dt_cap, next_gauge - integ.time());
    StepReport rep;
    try {
      rep = integ.step(dt_cap);
    } catch (const std::exception& e) {  // e.g. the paddle passed a stroke or velocity limit
      res.stability = std::string("stopped at step ") + std::to_string(integ.steps() + 1) + ", t = " +
                      std::to_string(integ.time()) + " s: " + e.what();
      integ.restore_step_start();
      if (writer) writer->write(P, eos, integ.time());
      break;
    }
    if (integ.has_paddle()) watch.set_left_wall(std::min(0.0, integ.paddle_state().x));
    if (scene.stability.leaked == LeakAction::remove) take_out_leaked(watch, integ, res, opt.progress);
    if (auto bad = watch.check(P, rep.dt, integ.steps(), integ.time())) {
      res.stability = bad->cause;
      integ.restore_step_start();  // the last good state goes to disk, never the broken one
      if (writer) writer->write(P, eos, integ.time());
      break;
    }
    dt_sum += rep.dt;
    res.dt_min = std::min(res.dt_min, rep.dt);
    res.dt_max = std::max(res.dt_max, rep.dt);
    if (opt.on_step) opt.on_step(integ);
    if (writer && integ.time() >= next_output - eps_t) {
      writer->write(P, eos, integ.time());
      next_output += scene.output.interval;
    }
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_report).count();
    if (opt.progress && since > (tty ? 0.5 : 10.0)) {
      last_report = now;
      const double wall = std::chrono::duration<double>(now - t0).count();
      const double frac = (integ.time() - t_begin) / std::max(scene.time.end - t_begin, 1e-300);  // of this segment
      std::fprintf(stderr, "%st = %.4f s (%5.1f%%)  dt = %.3g s  %.0f steps/s  ETA %s%s", tty ? "\r" : "",
                   integ.time(), 100.0 * integ.time() / scene.time.end, rep.dt,
                   static_cast<double>(integ.steps() - steps_begin) / wall,
                   eta_text(wall * (1.0 - frac) / std::max(frac, 1e-12)).c_str(), tty ? "   " : "\n");
      std::fflush(stderr);
    }
    if (!checkpoint_path.empty() && opt.checkpoint_every > 0 && wall_now() - last_checkpoint >= opt.checkpoint_every) {
      save_checkpoint();
      last_checkpoint = wall_now();
    }
  }
  if (opt.progress && tty) std::fprintf(stderr, "\n");
  res.wall_seconds = wall_before + wall_now();
  const bool failed_in_step = res.stability.rfind("stopped at step", 0) == 0;
  res.steps = integ.steps() - (res.stability == "ok" || res.stability == "stopped by user" || failed_in_step ? 0 : 1);
  res.simulated_time = integ.time();
  res.dt_mean = res.steps > 0 ? dt_sum / static_cast<double>(res.steps) : 0.0;
  if (res.steps == 0) res.dt_min = 0.0;
  res.particle_steps_per_second = static_cast<double>(P.size()) * static_cast<double>(res.steps) /
                                  std::max(res.wall_seconds, 1e-9);
  if (gauges) {
    if (res.stability == "ok" && integ.time() >= next_gauge - 1e-3 * scene.gauge_settings.interval)
      gauges->sample(next_gauge, P, integ.grid());
    gauges->flush();
    const auto* regular = scene.paddle ? std::get_if<wavegen::RegularWave>(&scene.paddle->wave.wave) : nullptr;
    for (std::size_t k = 0; k < gauges->size(); ++k)
      res.gauges.push_back(gauges->statistics(k, scene.gauge_settings.analysis_start,
                                              scene.gauge_settings.analysis_end, regular ? regular->period : 0.0));
    if (!opt.out_dir.empty() && gauges->size() > 0) write_stats_csv(opt.out_dir + "/stats.csv", res.gauges);
  }
  if (writer) {
    if (res.stability == "stopped by user" && (writer->snapshots() == 0 || integ.time() > 0))
      writer->write(P, eos, integ.time());
    res.snapshots = writer->snapshots();
  }
  if (!opt.out_dir.empty()) write_run_json(opt.out_dir, scene, res);
  // A finished run's outputs are final; an unstable one keeps its last checkpoint (its state before the fault).
  if (res.stability == "ok" && !checkpoint_path.empty()) {
    std::error_code ec;
    std::filesystem::remove(checkpoint_path, ec);
  }
  return res;
}

}  // namespace sphflume
