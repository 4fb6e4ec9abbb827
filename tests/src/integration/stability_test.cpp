// Integration: a run that goes unstable stops with a one-line cause naming step, time, particle and
// position, and the last snapshot on disk is the last good (finite) state.
#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "sphflume/scene_loader.hpp"
#include "sphflume/simulation.hpp"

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
  EXPECT_NE(r.stability, "ok");
  EXPECT_NE(r.stability.find("at step "), std::string::npos) << r.stability;
  EXPECT_NE(r.stability.find("particle id "), std::string::npos) << r.stability;
  EXPECT_NE(r.stability.find("(x, z) = ("), std::string::npos) << r.stability;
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
  EXPECT_NE(r.stability.find("below the floor time.dt_min"), std::string::npos) << r.stability;
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace sphflume
