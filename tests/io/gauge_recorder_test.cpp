#include "sphflume/io/gauge_recorder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume {
namespace {

// A 1 m tank, 0.4 m of water, flat to x = 0.5 and rising beyond.
Scene small_tank() {
  return load_scene_text(R"(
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
}

TEST(GaugeRecorder, StillWaterReadsZeroAndWritesTheHeader) {
  const Scene s = small_tank();
  Flume f = build_flume(s);
  NeighbourGrid g(-0.2, 1.2, -0.2, 1.0, 2.0 * s.numerics.h);
  g.sort(f.particles);
  const auto csv = (std::filesystem::temp_directory_path() / "sphflume_gauge_test.csv").string();
  {
    GaugeRecorder rec({{"a", 0.3, {0.1, 0.2}}, {"b", 0.8, {}}}, {{"wall", 0.0, 0.1}, {"dry", 0.3, 0.6}},
                      {s.numerics.kernel, s.numerics.h, s.numerics.dx, scene_eos(s)}, s.tank, 0.4, csv);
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
  EXPECT_EQ(header, "t,eta_a,eta_b,u_a_0.1,w_a_0.1,u_a_0.2,w_a_0.2,p_wall,p_dry");
  std::getline(in, line);
  EXPECT_EQ(line.substr(0, 9), "0.000000,");
  // The last two columns: the wall sensor 0.3 m under the surface reads rho0 g 0.3 (the fill is hydrostatic),
  // the one above the water reads the atmosphere.
  std::vector<double> row;
  for (std::size_t a = 0, b; a != std::string::npos; a = b == std::string::npos ? b : b + 1) {
    b = line.find(',', a);
    row.push_back(std::stod(line.substr(a, b == std::string::npos ? b : b - a)));
  }
  ASSERT_EQ(row.size(), 9u);
  EXPECT_NEAR(row[7], 1000.0 * 9.81 * 0.3, 0.01 * 1000.0 * 9.81 * 0.3);
  EXPECT_EQ(row[8], 0.0);
}

// A resumed recorder keeps the header and the rows its checkpoint had seen, drops the later ones, and
// appends; a file with fewer rows than the checkpoint is refused, naming it.
TEST(GaugeRecorder, ResumingCutsTheFileBackToTheCheckpointAndAppends) {
  const Scene s = small_tank();
  Flume f = build_flume(s);
  NeighbourGrid g(-0.2, 1.2, -0.2, 1.0, 2.0 * s.numerics.h);
  g.sort(f.particles);
  const ProbeContext ctx{s.numerics.kernel, s.numerics.h, s.numerics.dx, scene_eos(s)};
  const auto csv = (std::filesystem::temp_directory_path() / "sphflume_gauge_resume_test.csv").string();
  std::vector<double> t;
  std::vector<std::vector<double>> eta;
  {
    GaugeRecorder rec({{"a", 0.3, {0.1}}}, {}, ctx, s.tank, 0.4, csv);
    for (int k = 0; k < 5; ++k) rec.sample(0.1 * k, f.particles, g);
    t.assign(rec.times().begin(), rec.times().begin() + 3);  // a checkpoint after the third sample
    eta = {std::vector<double>(rec.eta(0).begin(), rec.eta(0).begin() + 3)};
  }
  auto lines = [&csv] {
    std::ifstream in(csv);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const auto before = lines();
  const std::size_t header = before.size() - 5;  // comment lines and the column names
  {
    GaugeRecorder rec({{"a", 0.3, {0.1}}}, {}, ctx, s.tank, 0.4, csv, t, eta);
    EXPECT_EQ(rec.times().size(), 3u);
    EXPECT_EQ(lines().size(), header + 3);
    rec.sample(0.3, f.particles, g);
    EXPECT_EQ(rec.eta(0).size(), 4u);
  }
  const auto after = lines();
  ASSERT_EQ(after.size(), header + 4);
  for (std::size_t i = 0; i < header + 4; ++i) EXPECT_EQ(after[i], before[i]) << "line " << i;
  t.push_back(0.3);
  t.push_back(0.4);
  t.push_back(0.5);
  t.push_back(0.6);  // 7 samples: more than the file's 4 rows
  eta[0].resize(7, 0.0);
  try {
    GaugeRecorder rec({{"a", 0.3, {0.1}}}, {}, ctx, s.tank, 0.4, csv, t, eta);
    FAIL() << "resumed from a file with fewer rows than the checkpoint";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(csv + ": 4 rows, the checkpoint has 7 samples"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sphflume
