// Validation (ctest -L validation, about 10 minutes on 2 cores): sphflume's preset for the paper's
// regular-wave flume (cases/regular_slope.toml) against its targets: wave heights at sections 76 and 55
// within 10% of linear shoaling (H = H0 sqrt(cg0 / cg), docs/cases.md depths), at section 49 (Ursell number
// 230) between 0.9 of linear shoaling and 1.1 of Shuto's (1974) nonlinear shoaling, breaking starting
// between sections 49 and 47 (the break point: where the period height peaks along sections 51-44, placed
// between them by a parabola, in x = 12.38-13.26 m), and no instability.
// Reported in docs/validation/regular_slope.md.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <wavegen/shoaling.hpp>

#include "../coupling/quiet_paddle_run.hpp"
#include "sphflume/io/break_point.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume {
namespace {

// At section 49 the wave is past Ursell number 50, where it grows faster than linear theory says: Hansen &
// Svendsen's (1979) measured heights past Ursell number 100 stand 1.01-1.61 times linear shoaling and
// 0.87-1.02 times Shuto's (tests/wavegen/shoaling_test.cpp; docs/validation/regular_slope.md, "Shoaling past
// Ursell number 30"): the band from linear shoaling to Shuto's, widened by the other sections' 10%.
TEST(RegularSlopePreset, HeightsWithin10PercentOfShoalingTheoryAtSections76To49) {
  const auto ls = load_flume_scene(std::string(SPHFLUME_SOURCE_DIR) + "/cases/regular_slope.toml", {"output.particles=false"});
  const RunResult r = run_scene(ls.scene, testing::quiet_paddle_run());
  ASSERT_EQ(r.status, RunStatus::ok) << r.stability();
  std::printf("regular_slope preset: %.0f s wall, %.3g particle-steps/s\n", r.wall_seconds, r.particle_steps_per_second);
  const std::map<std::string, double> depth{{"s76", 0.70}, {"s55", 0.31}, {"s49", 0.165}};
  int compared = 0;
  for (const auto& g : r.gauges) {
    const auto it = depth.find(g.name);
    if (it == depth.end()) continue;
    const double theory = wavegen::linear_shoaled_height(0.11, 2.0, 0.70, it->second);
    const double shuto = wavegen::shuto_1974_shoaled_height(0.11, 2.0, 0.70, it->second);
    std::printf("%s: H = %.4f m, linear shoaling %.4f m, ratio %.3f; Shuto %.4f m, ratio %.3f\n", g.name.c_str(),
                g.wave_height, theory, g.wave_height / theory, shuto, g.wave_height / shuto);
    if (g.name == "s49") {
      EXPECT_GE(g.wave_height / theory, 0.90) << g.name;
      EXPECT_LE(g.wave_height / shuto, 1.10) << g.name;
    } else {
      EXPECT_NEAR(g.wave_height / theory, 1.0, 0.10) << g.name;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 3);
  // the break point: where the period height peaks along sections 51-44, placed between the sections by the
  // parabola through the largest and its neighbours (io/break_point.hpp); between s49 and s47 in x
  std::vector<GaugeStatistics> row;
  for (const auto& g : r.gauges) {
    const int section = std::stoi(g.name.substr(1));
    if (section > 51 || section < 44) continue;
    std::printf("%s: x = %.2f m, period height %.4f m\n", g.name.c_str(), g.x, g.period_height);
    row.push_back(g);
  }
  const auto b = break_point(row);
  ASSERT_TRUE(b.has_value());
  std::printf("break point: x = %.3f m (largest at %s), still-water depth there %.3f m (the paper's s49 / s47: "
              "0.165 / 0.113 m)\n", b->x, row[b->gauge].name.c_str(), ls.scene.surface_level() - ls.scene.tank.bed_z(b->x));
  EXPECT_TRUE(b->bracketed);
  EXPECT_GE(b->x, 12.38) << "break point before section 49";
  EXPECT_LE(b->x, 13.26) << "break point past section 47";
}

}  // namespace
}  // namespace sphflume
