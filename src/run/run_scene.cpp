// One run of a scene: the time loop and what it records as it goes (snapshots, gauges, checkpoints), then
// the summary. SceneRun holds the loop's state; each of its members is one stage of a run.
#include "sphflume/run/run_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <omp.h>

#include "sphflume/io/particle_writer.hpp"
#include "sphflume/io/probes.hpp"
#include "sphflume/io/scene_fingerprint.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/parallel/process_group.hpp"
#include "sphflume/run/output_room.hpp"
#include "sphflume/run/progress.hpp"
#include "sphflume/run/run_summary.hpp"
#include "sphflume/run/shared_run.hpp"
#include "sphflume/solver/flume.hpp"
#include "sphflume/solver/stability.hpp"

#ifndef SPHFLUME_BUILD_TYPE
#define SPHFLUME_BUILD_TYPE "unknown"
#endif
#ifndef SPHFLUME_VERSION
#define SPHFLUME_VERSION "0"
#endif

namespace sphflume {

const char* sphflume_version() { return SPHFLUME_VERSION; }
std::string build_description() { return SPHFLUME_BUILD_TYPE; }

const char* run_status_word(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::stopped_by_user: return "stopped_by_user";
    case RunStatus::unstable: return "unstable";
    default: return "failed_in_step";
  }
}

RunStatus run_status_from_word(const char* word) {
  for (RunStatus s : {RunStatus::ok, RunStatus::stopped_by_user, RunStatus::unstable, RunStatus::failed_in_step})
    if (std::string(word) == run_status_word(s)) return s;
  throw std::invalid_argument(std::string("run status '") + word +
                              "': allowed ok, stopped_by_user, unstable, failed_in_step");
}

std::string RunResult::stability() const {
  if (status == RunStatus::ok) return "ok";
  if (status == RunStatus::stopped_by_user) return "stopped by user";
  return cause;
}

namespace {

std::unique_ptr<BoundaryMotion> paddle_motion(const Scene& scene, const RunOptions& opt) {
  if (!scene.paddle) return nullptr;
  if (!opt.make_paddle)
    throw std::runtime_error(scene.file + ": the scene has a [paddle] but the run was given no paddle motion");
  return opt.make_paddle(scene);
}

class SceneRun {
 public:
  SceneRun(const Scene& scene, const RunOptions& opt);
  RunResult run();

 private:
  void start_fresh();
  void share_among_processes();
  // Between two steps: whether to stop (a signal) and whether to write a checkpoint (checkpoint_every), the
  // same answers in every process of a shared run (one exchange).
  struct LoopSignals {
    bool stop = false, checkpoint = false;
  };
  LoopSignals signals() const;
  void resume_from_checkpoint();
  bool step_once();  // false: the run ends (res_ says why)
  std::string time_step_setter_text() const;  // which particle and condition set the step, for the floor's cause
  void save_checkpoint();
  void take_out_leaked();
  void write_snapshot(double t);
  void sample_gauges(double t);
  // Process 0 of a shared run, or the only one: the one that writes the run's files and its progress.
  static bool first() { return ProcessGroup::rank() == 0; }
  void finish();
  double wall_now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  // The OpenMP thread count, set before anything is built.
  struct Threads {
    explicit Threads(int n) {
      if (n > 0) omp_set_num_threads(n);
    }
  };

  const Scene& scene_;
  const RunOptions& opt_;
  Threads threads_;
  RunResult res_;
  Integrator integ_;
  std::unique_ptr<ParticleDomain> domain_;  // a run shared among processes (mpirun): this one's slab
  const TaitEos eos_;
  const ProbeContext probe_;
  const double swl_;
  StabilityWatch watch_;
  const std::string checkpoint_path_, csv_, build_;
  std::unique_ptr<ParticleWriter> writer_;  // on the first process only
  const bool snapshots_;                     // every process takes part in each snapshot
  std::unique_ptr<GaugeRecorder> gauges_;
  std::optional<BreakingRecord> breaking_record_;  // with [breaking]
  double next_output_ = 0.0, next_gauge_ = 0.0, dt_sum_ = 0.0, wall_before_ = 0.0, last_checkpoint_ = 0.0;
  double last_dt_ = 0.0;
  std::chrono::steady_clock::time_point t0_;
};

SceneRun::SceneRun(const Scene& scene, const RunOptions& opt)
    : scene_(scene), opt_(opt),
      threads_(opt.threads), integ_(scene, build_flume(scene), paddle_motion(scene, opt)),
      eos_(scene_eos(scene)), probe_{scene.numerics.kernel, scene.numerics.h, scene.numerics.dx, eos_},
      swl_(scene.fluid.level.value_or(scene.surface_level())), watch_(scene),
      checkpoint_path_(opt.out_dir.empty() ? std::string() : opt.out_dir + "/checkpoint.h5"),
      // a shared run's gauge file is the first process's
      csv_(opt.out_dir.empty() || ProcessGroup::rank() > 0 ? std::string() : opt.out_dir + "/gauges.csv"),
      build_(std::string(SPHFLUME_VERSION) + " " + build_description()),
      snapshots_(!opt.out_dir.empty() && scene.output.particles) {
  res_.processes = ProcessGroup::size();
  res_.threads = omp_get_max_threads();
  res_.fingerprint = scene_fingerprint(scene);
  res_.dt_min = INFINITY;
  res_.dt_max = 0.0;
  if (const BreakingViscosity* b = integ_.breaking())
    breaking_record_.emplace(*b, scene.gauge_settings.analysis_start, scene.gauge_settings.analysis_end);
}

// A snapshot of the particles, with each fluid particle's eddy viscosity when the run has the k-epsilon closure
// or the breaking model (the sum of the two when it has both).
void SceneRun::write_snapshot(double t) {
  if (domain_) {
    std::vector<double> nu_t;
    const Particles all = gathered_particles(integ_, *domain_, nu_t);
    if (writer_) writer_->write(all, eos_, t, nu_t);
    return;
  }
  const Particles& P = integ_.particles();
  const KEpsilonTurbulence* k = integ_.turbulence();
  std::vector<double> nu_t = k ? k->eddy_viscosities(P) : std::vector<double>{};
  if (const BreakingViscosity* b = integ_.breaking()) {
    const std::vector<double> nu_b = b->eddy_viscosities(P);
    if (nu_t.empty()) nu_t = nu_b;
    else for (std::size_t i = 0; i < nu_t.size(); ++i) nu_t[i] += nu_b[i];
  }
  writer_->write(P, eos_, t, nu_t);
}

void SceneRun::sample_gauges(double t) {
  if (domain_) gauges_->record(t, shared_gauge_row(*gauges_, integ_, *domain_));
  else gauges_->sample(t, integ_.particles(), integ_.grid());
}


// With more than one process: from the particles as they are (built, or resumed), each process keeps its
// slab. What a shared run cannot take is bad input, named by the scene.
void SceneRun::share_among_processes() {
  try {
    domain_ = slab_domain(integ_.particles(), 2.0 * scene_.numerics.h, scene_.numerics.dx);
    if (domain_) integ_.share(*domain_);
  } catch (const std::invalid_argument& e) {
    throw SceneError(scene_.file + ": " + e.what());
  }
}

// A stop asked of any process stops them all after the same step; every process writes its part of a
// checkpoint at the same step, when the first one's wall clock says so.
SceneRun::LoopSignals SceneRun::signals() const {
  std::vector<double> v{opt_.stop && opt_.stop->load() ? 1.0 : 0.0,
                        !checkpoint_path_.empty() && opt_.checkpoint_every > 0 && first() &&
                                wall_now() - last_checkpoint_ >= opt_.checkpoint_every
                            ? 1.0 : 0.0};
  if (domain_) domain_->sum_over_parts(v);
  return {v[0] > 0.0, v[1] > 0.0};
}

void SceneRun::resume_from_checkpoint() {
  // What cannot be resumed is bad input (exit 2 in the app), named by the file at fault.
  if (checkpoint_path_.empty()) throw SceneError("resume: the run has no output directory to resume from");
  try {
    RunCheckpoint c = read_checkpoint(checkpoint_path_);
    if (c.fingerprint != res_.fingerprint)
      throw std::runtime_error(checkpoint_path_ + ": written by a run of another scene (fingerprint " + c.fingerprint +
                               ", this scene " + res_.fingerprint +
                               "): resume with the scene file and --set options that started it");
    if (first() && (c.threads != res_.threads || c.build != build_))
      std::fprintf(stderr, "warning: %s was written by %s with %d threads, this is %s with %d: the run goes on, but "
                   "not bit for bit the run that was not stopped\n", checkpoint_path_.c_str(), c.build.c_str(),
                   c.threads, build_.c_str(), res_.threads);
    integ_.resume(std::move(c.state));
    if (scene_.output.particles && first()) writer_ = std::make_unique<ParticleWriter>(opt_.out_dir, c.snapshots);
    if (!scene_.gauges.empty() || !scene_.pressure_sensors.empty())
      gauges_ = std::make_unique<GaugeRecorder>(scene_.gauges, scene_.pressure_sensors, probe_, scene_.tank,
                                                swl_, csv_, c.gauge_t, c.gauge_eta);
    if (first()) res_.removed = std::move(c.removed);  // a shared run gathers them at its end
    res_.density = c.density;
    if (breaking_record_ && !c.breaking_record.empty()) breaking_record_->restore(c.breaking_record);
    res_.segments = c.segments + 1;
    next_output_ = c.next_output;
    next_gauge_ = c.next_gauge;
    dt_sum_ = c.dt_sum;
    res_.dt_min = c.dt_min;
    res_.dt_max = c.dt_max;
    wall_before_ = c.wall_seconds;
  } catch (const std::exception& e) {  // a damaged file: every reader error, the paddle record's too
    const std::string what = e.what();
    throw SceneError(what.find(opt_.out_dir) != std::string::npos ? what : checkpoint_path_ + ": " + what);
  }
}

void SceneRun::start_fresh() {
  if (!checkpoint_path_.empty() && first()) {  // another run's checkpoint must not be taken for this one's
    std::error_code ec;
    std::filesystem::remove(checkpoint_path_, ec);
  }
  if (snapshots_ && first()) writer_ = std::make_unique<ParticleWriter>(opt_.out_dir);
  if (snapshots_) {
    write_snapshot(0.0);
    next_output_ = scene_.output.interval;
  }
  if (!scene_.gauges.empty() || !scene_.pressure_sensors.empty())
    gauges_ = std::make_unique<GaugeRecorder>(scene_.gauges, scene_.pressure_sensors, probe_, scene_.tank,
                                              swl_, csv_);
}

// Between two steps: the state, the loop's counters and the gauge samples, all as the next step needs them.
// A checkpoint that cannot be written (disk full) is reported and the run goes on: the previous one stays.
void SceneRun::save_checkpoint() {
  RunCheckpoint c;
  c.fingerprint = res_.fingerprint;
  c.state = integ_.state();
  c.next_gauge = next_gauge_;
  c.next_output = next_output_;
  c.snapshots = writer_ ? writer_->snapshots() : 0;
  c.dt_sum = dt_sum_;
  c.dt_min = res_.dt_min;
  c.dt_max = res_.dt_max;
  c.wall_seconds = wall_before_ + wall_now();
  c.segments = res_.segments;
  c.threads = res_.threads;
  c.build = build_;
  c.removed = domain_ ? shared_removed(res_.removed, *domain_) : res_.removed;
  c.density = domain_ ? shared_density(res_.density, *domain_) : res_.density;
  if (breaking_record_) c.breaking_record = breaking_record_->saved();
  if (!first()) return;  // the first process writes the whole flume's
  if (gauges_) {
    gauges_->flush();  // gauges.csv holds at least the checkpoint's rows from now on
    c.gauge_t = gauges_->times();
    for (std::size_t k = 0; k < gauges_->size(); ++k) c.gauge_eta.push_back(gauges_->eta(k));
  }
  try {
    write_checkpoint(checkpoint_path_, c);
  } catch (const std::exception& e) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "warning: no checkpoint at t = %.6f s: ", integ_.time());
    ProgressLine(true, 0.0, 0, 1.0).announce(buf + std::string(e.what()));
  }
}

// stability.leaked = "remove": fluid particles that have left the fluid region leave the run, each one
// recorded (and announced on stderr).
void SceneRun::take_out_leaked() {
  const auto leaks = watch_.leaked(integ_.particles());
  if (leaks.empty()) return;
  const Particles& P = integ_.particles();
  std::vector<std::size_t> idx;
  for (const auto& l : leaks) {
    if (!integ_.owns(l.index)) continue;  // a halo copy: its owner takes it out
    idx.push_back(l.index);
    res_.removed.push_back({P.id[l.index], integ_.time(), P.x[l.index], P.z[l.index], l.where});
    if (opt_.progress) {
      char buf[192];
      std::snprintf(buf, sizeof buf, "removed fluid particle id %d %s at t = %.6f s, (x, z) = (%.5f, %.5f) m",
                    P.id[l.index], l.where, integ_.time(), P.x[l.index], P.z[l.index]);
      ProgressLine(true, 0.0, 0, 1.0).announce(buf);
    }
  }
  if (!idx.empty()) integ_.remove_particles(idx);
}

// One step, with the gauges sampled before it and the watch after it. Steps land on the gauge sampling
// times; a remaining gap under a thousandth of the interval counts as arrived (and is labelled with the
// nominal time), so no step is ever cut to a sliver.
bool SceneRun::step_once() {
  const double gap_tol = 1e-3 * scene_.gauge_settings.interval, eps_t = 1e-12 * scene_.time.end;
  if (gauges_ && integ_.time() >= next_gauge_ - gap_tol) {
    sample_gauges(next_gauge_);
    next_gauge_ += scene_.gauge_settings.interval;
  }
  double dt_cap = scene_.time.end - integ_.time();
  if (gauges_) dt_cap = std::min(dt_cap, next_gauge_ - integ_.time());
  StepReport rep;
  try {
    rep = integ_.step(dt_cap);
  } catch (const std::exception& e) {  // e.g. the paddle passed a stroke or velocity limit
    res_.status = RunStatus::failed_in_step;
    res_.cause = std::string("stopped at step ") + std::to_string(integ_.steps() + 1) + ", t = " +
                 std::to_string(integ_.time()) + " s: " + e.what();
    integ_.restore_step_start();
    if (snapshots_) write_snapshot(integ_.time());
    return false;
  }
  if (integ_.has_paddle()) watch_.set_paddle_face(integ_.paddle_state().x);
  if (scene_.stability.leaked == LeakAction::remove) take_out_leaked();
  auto bad = watch_.check(integ_.particles(), rep.dt, integ_.steps(), integ_.time(), &res_.density);
  if (bad && !(rep.dt >= scene_.time.dt_min)) bad->cause += time_step_setter_text();
  if (domain_) {  // one process's verdict stops them all, with its cause
    std::string cause = domain_->first_text_of_parts(bad ? bad->cause + " (process " + std::to_string(domain_->part()) + ")" : "");
    bad.reset();
    if (!cause.empty()) bad = Instability{std::move(cause)};
  }
  if (bad) {
    res_.status = RunStatus::unstable;
    res_.cause = bad->cause;
    integ_.restore_step_start();  // the last good state goes to disk, never the broken one
    if (snapshots_) write_snapshot(integ_.time());
    return false;
  }
  last_dt_ = rep.dt;
  dt_sum_ += rep.dt;
  if (breaking_record_) breaking_record_->sample(*integ_.breaking(), integ_.time() - rep.dt, rep.dt);
  res_.dt_min = std::min(res_.dt_min, rep.dt);
  res_.dt_max = std::max(res_.dt_max, rep.dt);
  if (opt_.on_step) opt_.on_step(integ_);
  if (snapshots_ && integ_.time() >= next_output_ - eps_t) {
    write_snapshot(integ_.time());
    next_output_ += scene_.output.interval;
  }
  return true;
}

// The dt floor's cause names what set the step: a particle whose acceleration (force condition, Monaghan &
// Kos 1999) or whose sound speed and approach speed (Courant-viscous) allow no more; it is where the run
// failed.
std::string SceneRun::time_step_setter_text() const {
  const auto st = integ_.time_step_setter();
  if (st.condition == "fixed") return " (the fixed time.dt)";
  const Particles& P = integ_.particles();
  char buf[256];
  std::snprintf(buf, sizeof buf, "; the step is set by the %s condition of particle id %d at (x, z) = (%.5g, %.5g) m (%.3g s before the CFL factor)",
                st.condition.c_str(), P.id[st.index], P.x[st.index], P.z[st.index], st.limit);
  return buf;
}

// The figures of the run, the gauges' last sample and statistics, the last snapshot of a stopped run, and
// run.json. A finished run's outputs are final; an unstable one keeps its last checkpoint (its state before
// the fault).
void SceneRun::finish() {
  const Particles& P = integ_.particles();
  res_.wall_seconds = wall_before_ + wall_now();
  // an unstable step was undone: it does not count
  res_.steps = integ_.steps() - (res_.status == RunStatus::unstable ? 1 : 0);
  res_.simulated_time = integ_.time();
  res_.dt_mean = res_.steps > 0 ? dt_sum_ / static_cast<double>(res_.steps) : 0.0;
  if (res_.steps == 0) res_.dt_min = 0.0;
  const ParticleCounts now = domain_ ? shared_counts(integ_, *domain_) : ParticleCounts{P.count(Kind::fluid), 0};
  const double particles = domain_ ? static_cast<double>(now.fluid + now.walls) : static_cast<double>(P.size());
  res_.particle_steps_per_second = particles * static_cast<double>(res_.steps) / std::max(res_.wall_seconds, 1e-9);
  if (domain_) {
    res_.density = shared_density(res_.density, *domain_);
    res_.removed = shared_removed(res_.removed, *domain_);
  }
  if (gauges_) {
    if (res_.status == RunStatus::ok && integ_.time() >= next_gauge_ - 1e-3 * scene_.gauge_settings.interval)
      sample_gauges(next_gauge_);
    gauges_->flush();
    const auto* regular = scene_.paddle ? std::get_if<wavegen::RegularWave>(&scene_.paddle->wave.wave) : nullptr;
    for (std::size_t k = 0; k < gauges_->size(); ++k)
      res_.gauges.push_back(gauges_->statistics(k, scene_.gauge_settings.analysis_start,
                                                scene_.gauge_settings.analysis_end, regular ? regular->period : 0.0));
    if (!opt_.out_dir.empty() && gauges_->size() > 0 && first())
      write_stats_csv(opt_.out_dir + "/stats.csv", res_.gauges);
  }
  if (breaking_record_ && breaking_record_->sampled()) {
    res_.breaking = breaking_record_->summary(*integ_.breaking());
    if (!opt_.out_dir.empty()) write_breaking_csv(opt_.out_dir + "/breaking.csv", *res_.breaking);
  }
  if (snapshots_) {
    double taken = writer_ ? writer_->snapshots() : 0;
    if (domain_) taken = domain_->max_over_parts(taken);
    if (res_.status == RunStatus::stopped_by_user && (taken == 0 || integ_.time() > 0)) write_snapshot(integ_.time());
    if (writer_) res_.snapshots = writer_->snapshots();
  }
  if (!opt_.out_dir.empty() && first()) write_run_json(opt_.out_dir, scene_, res_);
  if (res_.status == RunStatus::ok && !checkpoint_path_.empty() && first()) {
    std::error_code ec;
    std::filesystem::remove(checkpoint_path_, ec);
  }
}

RunResult SceneRun::run() {
  if (!opt_.out_dir.empty() && first())
    prepare_output_folder(opt_.out_dir, scene_, integ_.particles().size());
  if (opt_.resume) resume_from_checkpoint();
  share_among_processes();
  if (!opt_.resume) start_fresh();
  if (integ_.paddle())
    integ_.paddle()->attach_elevation_probe([this](double x) {
      const double eta =
          free_surface_z(probe_, integ_.particles(), integ_.grid(), x, scene_.tank.bed_z(x), scene_.tank.height) - swl_;
      if (!domain_) return eta;
      // every process moves its paddle alike: each asks, and the one whose slab holds x answers
      std::vector<double> v{domain_->holds(x) ? eta : 0.0};
      domain_->sum_over_parts(v);
      return v[0];
    });
  // As at the start of the run: the particles that leaked out before a checkpoint count.
  const Particles& P = integ_.particles();
  const ParticleCounts n = domain_ ? shared_counts(integ_, *domain_)
                                   : ParticleCounts{P.count(Kind::fluid), P.size() - P.count(Kind::fluid)};
  res_.boundary = n.walls;
  res_.fluid = n.fluid + res_.removed.size();
  t0_ = std::chrono::steady_clock::now();
  ProgressLine progress(opt_.progress && first(), integ_.time(), integ_.steps(), scene_.time.end);
  while (integ_.time() < scene_.time.end - 1e-12 * scene_.time.end) {
    const LoopSignals sig = signals();
    if (sig.stop) {
      res_.status = RunStatus::stopped_by_user;
      if (!checkpoint_path_.empty()) save_checkpoint();
      break;
    }
    if (sig.checkpoint) {
      save_checkpoint();
      last_checkpoint_ = wall_now();
    }
    if (!step_once()) break;
    progress.update(integ_.time(), integ_.steps(), last_dt_);
  }
  progress.finish();
  finish();
  return res_;
}

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& opt) { return SceneRun(scene, opt).run(); }

}  // namespace sphflume
