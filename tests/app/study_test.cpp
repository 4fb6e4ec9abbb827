// The study's plan and table: --vary parsed and refused, the combinations in order with their folders, a
// run.json turned into a row, study.csv's columns.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/study.hpp"
#include "sphflume/io/scene_loader.hpp"

namespace sphflume::app {
namespace {

std::string error_of(const std::vector<std::string>& vary) {
  try {
    parse_study_axes(vary);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Study, VaryIsParsedAndBadOnesNamed) {
  const auto axes = parse_study_axes({"particles.dx=0.02,0.01", "density_diffusion.model=fourtakas_2019"});
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].key, "particles.dx");
  EXPECT_EQ(axes[0].values, (std::vector<std::string>{"0.02", "0.01"}));
  EXPECT_EQ(axes[1].values.size(), 1u);
  EXPECT_EQ(error_of({"particles.dx"}), "option --vary 'particles.dx': allowed key.path=v1,v2,... (the key as --set takes it)");
  EXPECT_NE(error_of({"particles.dx=0.02,"}).find("an empty value"), std::string::npos);
  EXPECT_NE(error_of({"particles.dx=0.02,,0.01"}).find("an empty value"), std::string::npos);
  EXPECT_NE(error_of({"a.b=1", "a.b=2"}).find("key 'a.b' is varied twice"), std::string::npos);
}

TEST(Study, EveryCombinationTheFirstKeySlowest) {
  const auto runs = study_runs(parse_study_axes({"particles.dx=0.02,0.01", "viscosity.alpha=0,0.01,0.02"}));
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].sets, (std::vector<std::string>{"particles.dx=0.02", "viscosity.alpha=0"}));
  EXPECT_EQ(runs[2].values, (std::vector<std::string>{"0.02", "0.02"}));
  EXPECT_EQ(runs[3].folder, "particles.dx=0.01_viscosity.alpha=0");
  const auto odd = study_runs(parse_study_axes({"reference[0].start=2", "fluid.block[0].z_max=\"x y\""}));
  EXPECT_EQ(odd[0].folder, "reference_0_.start=2_fluid.block_0_.z_max=_x_y_");
}

TEST(Study, ARowHoldsTheValuesTheCostAndEveryNumericMetric) {
  const auto axes = parse_study_axes({"particles.dx=0.02", "density_diffusion.model=fourtakas_2019"});
  const auto run = study_runs(axes)[0];
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(R"({
    "status": "ok", "particles": {"fluid": 90, "boundary": 10, "total": 100}, "steps": 50, "simulated_time": 2.0,
    "wall_seconds": 4.0, "particle_steps_per_second": 1250.0,
    "errors": {"wall_seconds": 4.0, "references": {
      "g1_record": {"compared": true, "window": [1, 2], "correlation": 0.9, "lag": 0.01},
      "height_points": {"compared": true, "rms_error": 0.004, "largest_sph": {"x": 3.0, "height": 0.1}}}},
    "gauges": {"s47": {"x": 13.26, "mean": 0.012, "std": 0.03, "skewness": 0.8, "wave_height": 0.09, "period_height": 0.1},
               "g2": {"x": 2.0, "mean": 0.0, "std": 0.01, "skewness": 0.1, "wave_height": 0.04, "period_height": 0.0}}})");
  const auto row = study_row(axes, run, j);
  EXPECT_DOUBLE_EQ(row["particles.dx"].get<double>(), 0.02);  // a number where it reads as one
  EXPECT_EQ(row["density_diffusion.model"], "fourtakas_2019");
  EXPECT_EQ(row["particles"].get<int>(), 100);
  EXPECT_DOUBLE_EQ(row["particle_steps_per_second"].get<double>(), 1250.0);
  EXPECT_DOUBLE_EQ(row["g1_record.correlation"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(row["height_points.largest_sph.height"].get<double>(), 0.1);
  EXPECT_FALSE(row.contains("g1_record.compared"));
  EXPECT_FALSE(row.contains("g1_record.window"));
  // each gauge's height (the period height of a regular wave, else the zero-crossing height), mean, std, skewness
  EXPECT_DOUBLE_EQ(row["gauge.s47.height"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(row["gauge.g2.height"].get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(row["gauge.s47.skewness"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(row["gauge.s47.mean"].get<double>(), 0.012);
  EXPECT_EQ(study_row(axes, run, nlohmann::ordered_json::object())["status"], "not run");
}

TEST(Study, TheCsvTakesEveryRowsColumnsInFirstSeenOrder) {
  const auto path = (std::filesystem::temp_directory_path() / "sphflume_study_test.csv").string();
  write_study_csv(path, {nlohmann::ordered_json{{"a", 1}, {"b", "x,y"}}, nlohmann::ordered_json{{"a", 2.5}, {"c", true}}});
  std::ifstream in(path);
  std::string header, r1, r2;
  std::getline(in, header);
  std::getline(in, r1);
  std::getline(in, r2);
  EXPECT_EQ(header, "a,b,c");
  EXPECT_EQ(r1, "1,\"x,y\",");
  EXPECT_EQ(r2, "2.5,,true");
}

}  // namespace
}  // namespace sphflume::app
