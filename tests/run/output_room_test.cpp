// The output folder checked before a run writes anything: the estimate of what a run writes, a folder that
// cannot be made, and a disk without the room.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sphflume/io/scene_loader.hpp"
#include "sphflume/run/output_room.hpp"

namespace sphflume {
namespace {

Scene still_water(const std::vector<std::string>& sets = {}) {
  return load_scene_file(std::string(SPHFLUME_SOURCE_DIR) + "/cases/still_water.toml", sets).scene;
}

TEST(OutputRoom, TheEstimateCountsSnapshotsGaugeRowsAndACheckpoint) {
  const Scene s = still_water({"time.end=2", "output.interval=0.5"});
  const OutputEstimate e = estimate_output(s, 1000);
  EXPECT_DOUBLE_EQ(e.snapshots, 5 * 1000 * 77.0);  // t = 0, 0.5, 1, 1.5, 2
  EXPECT_DOUBLE_EQ(e.checkpoint, 1000 * 120.0);
  EXPECT_DOUBLE_EQ(estimate_output(still_water({"output.particles=false"}), 1000).snapshots, 0.0);
}

TEST(OutputRoom, AFolderThatCannotBeMadeIsNamed) {
  const auto file = std::filesystem::temp_directory_path() / "sphflume_output_room_file";
  std::ofstream(file) << "a file, not a folder";
  const std::string dir = (file / "out").string();
  try {
    prepare_output_folder(dir, still_water(), 100);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + ": cannot make the output folder"), std::string::npos) << e.what();
  }
}

TEST(OutputRoom, ADiskWithoutTheRoomIsRefusedBeforeTheRun) {
  const auto dir = std::filesystem::temp_directory_path() / "sphflume_output_room";
  try {
    prepare_output_folder(dir.string(), still_water(), 1e12);  // a checkpoint of 120 TB
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("free: raise output.interval, set output.particles = false or choose another --out"),
              std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(prepare_output_folder(dir.string(), still_water(), 1000));
}

}  // namespace
}  // namespace sphflume
