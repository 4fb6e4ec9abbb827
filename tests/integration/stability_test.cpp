// Integration: a run that goes unstable stops with a one-line cause naming step, time, particle and
// position, and the last snapshot on disk is the last good (finite) state.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume {
namespace {

std::vector<double> read_last(const std::string& file, const char* name, int snapshots) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  char path[64];
  std::snprintf(path, sizeof path, "/snapshot_%06d/%s", snapshots - 1, name);
  hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  hid_t sp = H5Dget_space(d);
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

TEST(StabilityWatch, TooLargeFixedStepStopsWithCauseAndKeepsLastGoodState) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/still_water.toml",
                                  {"time.dt=4e-3", "time.end=1.0", "output.interval=1.0"});
  const auto dir = std::filesystem::temp_directory_path() / "sphflume_stability_test";
  std::filesystem::remove_all(dir);
  RunOptions opt;
  opt.progress = false;
  opt.out_dir = dir.string();
  const RunResult r = run_scene(ls.scene, opt);
  EXPECT_EQ(r.status, RunStatus::unstable);
  EXPECT_NE(r.cause.find("at step "), std::string::npos) << r.cause;
  EXPECT_NE(r.cause.find("particle id "), std::string::npos) << r.cause;
  EXPECT_NE(r.cause.find("(x, z) = ("), std::string::npos) << r.cause;
  EXPECT_LT(r.simulated_time, 0.5);
  ASSERT_EQ(r.snapshots, 2);  // the initial state and the last good one
  for (const char* field : {"x", "z", "u", "w", "rho"})
    for (double v : read_last((dir / "particles.h5").string(), field, r.snapshots)) ASSERT_TRUE(std::isfinite(v)) << field;
  const auto rho = read_last((dir / "particles.h5").string(), "rho", r.snapshots);
  for (double v : rho) EXPECT_LT(v, 1300.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "run.json"));
}

TEST(StabilityWatch, TimeStepFloorIsACause) {
  const auto ls = load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/still_water.toml",
                                  {"time.dt_min=1e-3", "time.end=0.1"});
  RunOptions opt;
  opt.progress = false;
  const RunResult r = run_scene(ls.scene, opt);
  EXPECT_EQ(r.status, RunStatus::unstable);
  EXPECT_NE(r.cause.find("below the floor time.dt_min"), std::string::npos) << r.cause;
  // still water: the sound speed sets the step, at some particle the report names
  EXPECT_NE(r.cause.find("the step is set by the Courant-viscous condition of particle id "), std::string::npos) << r.cause;
  EXPECT_EQ(r.steps, 0);
}

// A dam break in a tank only just taller than the column: the run-up on the far wall leaves through the open
// top after t = 0.39 s. By default that stops the run; with stability.leaked = "remove" the particles that
// leave are taken out, reported, and the run goes on to its end.
TEST(StabilityWatch, LeakedParticlesStopTheRunOrAreRemovedAndReported) {
  const std::vector<std::string> base = {"tank.height=0.30", "time.end=0.45", "particles.dx=0.0073",
                                         "output.interval=0.45"};
  const std::string file = std::string(SPHFLUME_SOURCE_DIR) + "/cases/dam_break.toml";
  RunOptions opt;
  opt.progress = false;
  const RunResult stopped = run_scene(load_scene_file(file, base).scene, opt);
  EXPECT_EQ(stopped.status, RunStatus::unstable);
  EXPECT_NE(stopped.cause.find("fluid particle outside the tank"), std::string::npos) << stopped.cause;
  EXPECT_TRUE(stopped.removed.empty());
  EXPECT_LT(stopped.simulated_time, 0.45);

  auto with_remove = base;
  with_remove.push_back("stability.leaked=\"remove\"");
  const auto dir = std::filesystem::temp_directory_path() / "sphflume_leak_test";
  std::filesystem::remove_all(dir);
  opt.out_dir = dir.string();
  const RunResult r = run_scene(load_scene_file(file, with_remove).scene, opt);
  EXPECT_EQ(r.status, RunStatus::ok) << r.stability();
  EXPECT_NEAR(r.simulated_time, 0.45, 1e-9);
  ASSERT_FALSE(r.removed.empty());
  for (const auto& q : r.removed) {
    EXPECT_EQ(q.where, "outside the tank");
    EXPECT_GT(q.z, 0.30);
    EXPECT_GE(q.t, stopped.simulated_time - 1e-9);  // none before the stopping run's fault
  }
  // gone from the arrays: the last snapshot holds that many fewer particles
  ASSERT_EQ(r.snapshots, 2);
  const auto x = read_last((dir / "particles.h5").string(), "x", r.snapshots);
  EXPECT_EQ(x.size(), r.fluid + r.boundary - r.removed.size());
  std::printf("stopped at t = %.4f s; with removal %zu particles out, the first at t = %.4f s\n",
              stopped.simulated_time, r.removed.size(), r.removed.front().t);
}

}  // namespace
}  // namespace sphflume
