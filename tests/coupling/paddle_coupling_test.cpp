// Integration: the wavegen paddle drives the SPH paddle particles, and the gauges see the wave arrive.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <wavegen/paddle_ode.hpp>

#include "sphflume/io/checkpoint.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/run/run_scene.hpp"
#include "sphflume/coupling/wavegen_paddle.hpp"

#include "quiet_paddle_run.hpp"

namespace sphflume {
namespace {

using testing::quiet_paddle_run;

// An on_step that keeps the integrator's state at t_end in `out`.
std::function<void(const Integrator&)> state_at_end(double t_end, IntegratorState& out) {
  return [&out, t_end](const Integrator& it) { if (it.time() >= t_end - 1e-9) out = it.state(); };
}


// The regular example, coarse and short, with the boundary model `boundary`: the paddle's particles follow
// the command and the wave reaches the first gauge, not yet the last.
void paddle_follows_command_and_makes_a_wave(const std::string& boundary) {
  SCOPED_TRACE(boundary);
  const auto ls = load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_regular_order1.toml",
                                   {"particles.dx=0.04", "time.end=4.0", "paddle.wave.ramp=1.5", "gauges.interval=0.02",
                                    "gauges.analysis_start=2", "gauges.analysis_end=4", "boundary.model=" + boundary});
  const Scene& s = ls.scene;
  // The reference motion: the same ideal paddle integrated on its own.
  wavegen::PaddleIntegrator reference(s.paddle->wave, s.paddle->spec);
  double worst = 0.0, max_x = 0.0;
  RunOptions opt = quiet_paddle_run();
  double rest = 1e9;
  bool first = true;
  opt.on_step = [&](const Integrator& it) {
    const Particles& p = it.particles();
    double face = -1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::paddle) face = std::max(face, p.x[i]);
    if (first) { rest = face - it.paddle_state().x; first = false; }
    const double X = reference.advance_to(it.time()).X;
    worst = std::max(worst, std::abs(face - rest - X));
    max_x = std::max(max_x, std::abs(X));
  };
  const RunResult r = run_scene(s, opt);
  ASSERT_EQ(r.status, RunStatus::ok) << r.stability();
  EXPECT_GT(max_x, 0.005);          // the paddle did move
  EXPECT_LT(worst, 1e-6);          // and its particles with it (to the ODE tolerance)
  ASSERT_EQ(r.gauges.size(), 3u);
  // Statistics over [2, 4] s. g1 at 2 m: the wave (c_g about 1.6 m/s) has arrived; g3 at 8 m is still calm.
  EXPECT_GT(r.gauges[0].std, 0.002) << "no wave at g1";
  EXPECT_LT(r.gauges[2].std, 0.1 * r.gauges[0].std) << "g3 moved before the wave could reach it";
}

TEST(PaddleCoupling, PaddleParticlesFollowTheCommandAndTheWaveArrivesAtTheGauges) {
  paddle_follows_command_and_makes_a_wave("dynamic");
}

// The paddle is a wall of either boundary model: the repulsive one's force row moves with it.
TEST(PaddleCoupling, TheRepulsiveWallMakesAPaddleToo) { paddle_follows_command_and_makes_a_wave("repulsive"); }

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A run stopped part way and resumed from its checkpoint ends where the uninterrupted run ends, bit for bit:
// the particles, the gauge file and the statistics. With active absorption on, so the paddle's CVODE state
// and the elevations it was fed are part of what must come back; with shifting and density diffusion on,
// so their state (the time since the last shift) is too.
TEST(Resume, AStoppedRunGoesOnBitForBit) {
  const auto ls = load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/awas_check.toml",
                                   {"particles.dx=0.04", "time.end=2.0", "paddle.wave.ramp=1.0", "gauges.analysis_start=1",
                                    "gauges.analysis_end=2", "output.interval=0.5", "paddle.awas.enabled=true", "density_diffusion.model=\"fourtakas_2019\"",
                                    "shifting.coefficient=0.5", "shifting.every=3"});
  const Scene& s = ls.scene;
  const auto base = std::filesystem::temp_directory_path() / "sphflume_resume_test";
  std::filesystem::remove_all(base);
  RunOptions opt = quiet_paddle_run();
  IntegratorState end_whole, end_resumed;
  const double t_end = s.time.end;
  auto keep_end = [t_end](IntegratorState& out) { return state_at_end(t_end, out); };

  RunOptions whole = opt;
  whole.out_dir = (base / "whole").string();
  whole.on_step = keep_end(end_whole);
  const RunResult a = run_scene(s, whole);
  ASSERT_EQ(a.status, RunStatus::ok) << a.stability();
  EXPECT_FALSE(std::filesystem::exists(whole.out_dir + "/checkpoint.h5")) << "a finished run keeps no checkpoint";

  std::atomic<bool> stop{false};
  RunOptions first = opt;
  first.out_dir = (base / "parts").string();
  first.stop = &stop;
  first.on_step = [&stop, &a](const Integrator& it) { if (it.steps() == a.steps / 2) stop = true; };
  const RunResult b1 = run_scene(s, first);
  ASSERT_EQ(b1.status, RunStatus::stopped_by_user);
  ASSERT_TRUE(std::filesystem::exists(first.out_dir + "/checkpoint.h5"));
  EXPECT_LT(b1.simulated_time, 0.75 * t_end);

  RunOptions second = opt;
  second.out_dir = first.out_dir;
  second.resume = true;
  second.on_step = keep_end(end_resumed);
  const RunResult b2 = run_scene(s, second);
  ASSERT_EQ(b2.status, RunStatus::ok) << b2.stability();
  EXPECT_EQ(b2.segments, 2);
  EXPECT_EQ(b2.steps, a.steps);
  EXPECT_EQ(b2.snapshots, a.snapshots);
  EXPECT_EQ(b2.dt_min, a.dt_min);
  EXPECT_EQ(b2.dt_mean, a.dt_mean);
  EXPECT_FALSE(std::filesystem::exists(second.out_dir + "/checkpoint.h5"));
  ASSERT_EQ(end_resumed.x.size(), end_whole.x.size());
  EXPECT_EQ(end_resumed.t, end_whole.t);
  EXPECT_EQ(end_resumed.id, end_whole.id);
  EXPECT_EQ(end_resumed.x, end_whole.x);
  EXPECT_EQ(end_resumed.z, end_whole.z);
  EXPECT_EQ(end_resumed.u, end_whole.u);
  EXPECT_EQ(end_resumed.w, end_whole.w);
  EXPECT_EQ(end_resumed.rho, end_whole.rho);
  EXPECT_EQ(end_resumed.paddle.x, end_whole.paddle.x);
  EXPECT_EQ(file_text(second.out_dir + "/gauges.csv"), file_text(whole.out_dir + "/gauges.csv"));
  ASSERT_EQ(b2.gauges.size(), a.gauges.size());
  for (std::size_t k = 0; k < a.gauges.size(); ++k) {
    EXPECT_EQ(b2.gauges[k].std, a.gauges[k].std) << a.gauges[k].name;
    EXPECT_EQ(b2.gauges[k].wave_height, a.gauges[k].wave_height) << a.gauges[k].name;
  }
}

// A run killed some steps after its last periodic checkpoint: gauges.csv and particles.h5 hold rows and
// snapshots the checkpoint has not seen. The resumed run cuts them back and ends where the whole run ends.
TEST(Resume, AKilledRunGoesOnFromItsLastPeriodicCheckpoint) {
  const auto ls = load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/awas_check.toml",
                                   {"particles.dx=0.04", "time.end=2.0", "paddle.wave.ramp=1.0", "gauges.analysis_start=1",
                                    "gauges.analysis_end=2", "output.interval=0.25", "paddle.awas.enabled=true"});
  const Scene& s = ls.scene;
  const auto base = std::filesystem::temp_directory_path() / "sphflume_killed_test";
  std::filesystem::remove_all(base);
  RunOptions opt = quiet_paddle_run();
  IntegratorState end_whole, end_resumed;
  auto keep_end = [t_end = s.time.end](IntegratorState& out) { return state_at_end(t_end, out); };
  RunOptions whole = opt;
  whole.out_dir = (base / "whole").string();
  whole.on_step = keep_end(end_whole);
  const RunResult a = run_scene(s, whole);
  ASSERT_EQ(a.status, RunStatus::ok) << a.stability();

  const std::string dir = (base / "killed").string();
  const std::string saved = (base / "saved.h5").string();
  std::atomic<bool> stop{false};
  RunOptions first = opt;
  first.out_dir = dir;
  first.stop = &stop;
  first.checkpoint_every = 0.02;  // wall seconds: a checkpoint every few dozen steps
  double t_saved = 0.0;
  first.on_step = [&](const Integrator& it) {
    if (it.steps() == a.steps / 3) {
      ASSERT_TRUE(std::filesystem::exists(dir + "/checkpoint.h5"));
      std::filesystem::copy_file(dir + "/checkpoint.h5", saved);
      t_saved = read_checkpoint(saved).state.t;
    }
    if (it.steps() == 2 * a.steps / 3) stop = true;
  };
  ASSERT_EQ(run_scene(s, first).status, RunStatus::stopped_by_user);
  // The kill: the run's files as they were at the stop, its checkpoint the one taken at a third of the way.
  std::filesystem::copy_file(saved, dir + "/checkpoint.h5", std::filesystem::copy_options::overwrite_existing);
  EXPECT_GT(t_saved, 0.0);

  RunOptions second = opt;
  second.out_dir = dir;
  second.resume = true;
  second.on_step = keep_end(end_resumed);
  const RunResult b = run_scene(s, second);
  ASSERT_EQ(b.status, RunStatus::ok) << b.stability();
  EXPECT_EQ(b.steps, a.steps);
  EXPECT_EQ(b.snapshots, a.snapshots);
  EXPECT_EQ(end_resumed.x, end_whole.x);
  EXPECT_EQ(end_resumed.rho, end_whole.rho);
  EXPECT_EQ(file_text(dir + "/gauges.csv"), file_text(whole.out_dir + "/gauges.csv"));
  EXPECT_EQ(file_text(dir + "/particles.xdmf"), file_text(whole.out_dir + "/particles.xdmf"));
}

TEST(Resume, ACheckpointOfAnotherSceneIsRefusedNamingTheFile) {
  const std::string file = std::string(SPHFLUME_SOURCE_DIR) + "/cases/examples/paddle_regular_order1.toml";
  const std::vector<std::string> sets{"particles.dx=0.04", "time.end=0.2", "gauges.interval=0.02",
                                      "gauges.analysis_start=0", "gauges.analysis_end=0.2"};
  const auto dir = (std::filesystem::temp_directory_path() / "sphflume_resume_refused").string();
  std::filesystem::remove_all(dir);
  RunOptions opt = quiet_paddle_run();
  opt.out_dir = dir;
  opt.resume = true;
  try {
    run_scene(load_flume_scene(file, sets).scene, opt);
    FAIL() << "resumed without a checkpoint";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/checkpoint.h5: no checkpoint"), std::string::npos) << e.what();
  }
  std::atomic<bool> stop{true};  // stopped before the first step: a checkpoint of the initial state
  RunOptions first = opt;
  first.resume = false;
  first.stop = &stop;
  ASSERT_EQ(run_scene(load_flume_scene(file, sets).scene, first).status, RunStatus::stopped_by_user);
  auto other = sets;
  other.push_back("viscosity.alpha=0.02");
  try {
    run_scene(load_flume_scene(file, other).scene, opt);
    FAIL() << "resumed another scene";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("written by a run of another scene"), std::string::npos) << e.what();
  }
  // The same scene goes on from it.
  EXPECT_EQ(run_scene(load_flume_scene(file, sets).scene, opt).status, RunStatus::ok);
}

}  // namespace
}  // namespace sphflume
