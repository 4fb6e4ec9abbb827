#include "sphflume/gauge_recorder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sphflume/flume.hpp"
#include "sphflume/scene_loader.hpp"

namespace sphflume {
namespace {

TEST(GaugeRecorder, StillWaterReadsZeroAndWritesTheHeader) {
  const Scene s = load_scene_text(R"(
[tank]
length = 1.0
height = 0.8
bed = [[0.0, 0.0], [0.5, 0.0], [1.0, 0.2]]
[fluid]
level = 0.4
[particles]
dx = 0.02
[time]
end = 1.0
)", "g.toml").scene;
  Flume f = build_flume(s);
  NeighbourGrid g(-0.2, 1.2, -0.2, 1.0, 2.0 * s.numerics.h);
  g.sort(f.particles);
  const auto csv = (std::filesystem::temp_directory_path() / "sphflume_gauge_test.csv").string();
  {
    GaugeRecorder rec({{"a", 0.3, {0.1, 0.2}}, {"b", 0.8, {}}}, {s.numerics.kernel, s.numerics.h, s.numerics.dx}, s.tank,
                      0.4, csv);
    for (int k = 0; k < 10; ++k) rec.sample(0.1 * k, f.particles, g);
    ASSERT_EQ(rec.times().size(), 10u);
    for (std::size_t k = 0; k < 2; ++k)
      for (double e : rec.eta(k)) EXPECT_NEAR(e, 0.0, 0.002);
    const GaugeStatistics st = rec.statistics(0, 0.0, 1.0);
    EXPECT_NEAR(st.mean, 0.0, 0.002);
    EXPECT_NEAR(st.std, 0.0, 1e-9);
    EXPECT_EQ(st.samples, 10u);
    EXPECT_EQ(rec.statistics(0, 0.45, 1.0).samples, 5u);
  }
  std::ifstream in(csv);
  std::string line, header;
  while (std::getline(in, line))
    if (line[0] != '#') { header = line; break; }
  EXPECT_EQ(header, "t,eta_a,eta_b,u_a_0.1,w_a_0.1,u_a_0.2,w_a_0.2");
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 9), "0.000000,");
}

}  // namespace
}  // namespace sphflume
