// The [[reference]] section of the loader: each kind's keys and files read, and every bad input named by file,
// line, key and value with what is allowed.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "coupling/paddle_tank_scene.hpp"
#include "io/scene_error_of.hpp"
#include "sphflume/coupling/flume_scene.hpp"

namespace sphflume {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The paddle tank with a regular wave, two gauges and a bed sensor (lines 1-25); a test's tables follow.
std::string tank() {
  return std::string(testing::kPaddleTank) +
         "[paddle]\n[paddle.wave]\nkind = \"regular\"\nheight = 0.05\nperiod = 1.5\n"
         "[[gauge]]\nname = \"g1\"\nx = 2.0\n[[gauge]]\nname = \"g2\"\nx = 4.0\n"
         "[[pressure_sensor]]\nname = \"bed\"\nx = 2.0\nz = 0.0\n";
}

std::string error_of(const std::string& text) { return testing::scene_error_of(text, "scene.toml", {}, flume_sections()); }

// A file in the test's temporary folder, its absolute path.
std::string file_with(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("sphflume_reference_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(SceneReference, EachKindReadsItsKeysAndNamesItself) {
  const std::string rec = file_with("rec.csv", "t,eta\n0,0\n1,0.01\n2,nan\n3,-0.01\n");
  const std::string pts = file_with("pts.txt", "0.5 0.04 0.001\n1.5 0.05 0.002\n");
  const auto ls = load_flume_scene_text(
      tank() + "[[reference]]\nkind = \"record\"\ngauge = \"g1\"\nfile = \"" + rec + "\"\nscale = 0.5\ntime_offset = 2\n"
               "[[reference]]\nkind = \"linear_elevation\"\ngauge = \"g2\"\nstart = 4\nend = 9\n"
               "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g2\"\nname = \"shoal\"\n"
               "[[reference]]\nkind = \"hydrostatic\"\nsensor = \"bed\"\n"
               "[[reference]]\nkind = \"points\"\nquantity = \"mean_level\"\nfile = \"" + pts + "\"\ncolumn = \"3\"\nx_offset = 1\n"
               "[[reference]]\nkind = \"points\"\nquantity = \"height\"\nfile = \"" + pts + "\"\n",
      "scene.toml");
  const auto& r = ls.scene.references;
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r[0].name, "g1_record");
  EXPECT_EQ(r[0].kind, ReferenceKind::record);
  ASSERT_EQ(r[0].at.size(), 3u);  // the NaN row left out
  EXPECT_DOUBLE_EQ(r[0].at[1], 3.0);
  EXPECT_DOUBLE_EQ(r[0].value[1], 0.005);
  EXPECT_DOUBLE_EQ(r[0].start, 5.0);  // the gauges' analysis window: the run's second half
  EXPECT_EQ(r[1].name, "g2_linear_elevation");
  EXPECT_DOUBLE_EQ(r[1].start, 4.0);
  EXPECT_DOUBLE_EQ(r[1].end, 9.0);
  EXPECT_EQ(r[2].name, "shoal");
  EXPECT_EQ(r[3].name, "bed_hydrostatic");
  EXPECT_EQ(r[4].name, "mean_level_points");
  EXPECT_DOUBLE_EQ(r[4].at[0], 1.5);
  EXPECT_DOUBLE_EQ(r[4].value[1], 0.002);
  EXPECT_DOUBLE_EQ(r[4].normal, 0.0);  // a mean level has no reference height of its own
  EXPECT_EQ(r[5].name, "height_points");
  EXPECT_DOUBLE_EQ(r[5].normal, 0.04);  // the offshore-most point's height
}

TEST(SceneReference, AGaugeThatIsNotThereIsNamedWithThoseThatAre) {
  const std::string e = error_of(tank() + "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g7\"\n");
  EXPECT_TRUE(has(e, "scene.toml:28:9: key 'reference[0].gauge' = \"g7\": allowed the name of a [[gauge]]: g1, g2")) << e;
}

TEST(SceneReference, AnotherKindsKeyIsUnknown) {
  const std::string e = error_of(tank() + "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g1\"\nfile = \"x.csv\"\n");
  EXPECT_TRUE(has(e, "reference[0].file")) << e;
  EXPECT_TRUE(has(e, "unknown")) << e;
}

TEST(SceneReference, ARecordNeedsOneOfGaugeAndSensor) {
  const std::string rec = file_with("one.csv", "t,eta,p\n0,0,1\n1,0,1\n");
  EXPECT_TRUE(has(error_of(tank() + "[[reference]]\nkind = \"record\"\nfile = \"" + rec + "\"\n"), "reference[0].sensor' is missing"));
  const std::string both = error_of(tank() + "[[reference]]\nkind = \"record\"\ngauge = \"g1\"\nsensor = \"bed\"\nfile = \"" + rec + "\"\n");
  EXPECT_TRUE(has(both, "key 'reference[0].sensor' conflicts with reference[0].gauge")) << both;
}

TEST(SceneReference, ARecordsTimesMustIncreaseAndItsColumnExist) {
  const std::string back = file_with("back.csv", "t,eta\n0,0\n2,0.01\n1,0.02\n");
  const std::string e = error_of(tank() + "[[reference]]\nkind = \"record\"\ngauge = \"g1\"\nfile = \"" + back + "\"\n");
  EXPECT_TRUE(has(e, "key 'reference[0].file'")) << e;
  EXPECT_TRUE(has(e, back + ":4: 1 is not after the previous row's: allowed strictly increasing values")) << e;
  const std::string col = error_of(tank() + "[[reference]]\nkind = \"record\"\ngauge = \"g1\"\nfile = \"" + back + "\"\ncolumn = \"elevation\"\n");
  EXPECT_TRUE(has(col, "reference[0].column")) << col;
  EXPECT_TRUE(has(col, "eta")) << col;  // the columns there are
}

TEST(SceneReference, AnArrivalNeedsItsThresholdAndTimeAndOneOfGaugeAndSensor) {
  const auto ls = load_flume_scene_text(
      tank() + "[[reference]]\nkind = \"arrival\"\nsensor = \"bed\"\nthreshold = 300\narrival_time = 0.42\n", "scene.toml");
  ASSERT_EQ(ls.scene.references.size(), 1u);
  EXPECT_EQ(ls.scene.references[0].name, "bed_arrival");
  EXPECT_DOUBLE_EQ(ls.scene.references[0].threshold, 300.0);
  EXPECT_DOUBLE_EQ(ls.scene.references[0].arrival_time, 0.42);
  const std::string no_time = error_of(tank() + "[[reference]]\nkind = \"arrival\"\ngauge = \"g1\"\nthreshold = 0.01\n");
  EXPECT_TRUE(has(no_time, "reference[0].arrival_time' is missing")) << no_time;
  const std::string both = error_of(tank() + "[[reference]]\nkind = \"arrival\"\ngauge = \"g1\"\nsensor = \"bed\"\n"
                                             "threshold = 0.01\narrival_time = 1\n");
  EXPECT_TRUE(has(both, "key 'reference[0].sensor' conflicts with reference[0].gauge: an arrival judges one of them")) << both;
}

// Linear theory has no wavenumber where the bed stands above the still water: refused when the scene loads,
// not after the run.
TEST(SceneReference, ALinearReferenceAtADryGaugeIsRefused) {
  const std::string e = testing::scene_error_of(
      tank() + "[[gauge]]\nname = \"beach\"\nx = 9.0\n[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"beach\"\n",
      "scene.toml", {"tank.bed=[[0.0, 0.0], [5.0, 0.0], [10.0, 0.75]]"}, flume_sections());
  EXPECT_TRUE(has(e, "key 'reference[0].kind' = \"linear_shoaling\": gauge beach (x = 9 m) stands where the bed is above "
                     "the still water (depth -0.1 m): allowed a gauge in water at rest")) << e;
}

// Shuto's laws follow a wave into shallower water only: a bar's lee between the paddle and the gauge is refused.
TEST(SceneReference, NonlinearShoalingOverABedThatDeepensIsRefused) {
  const std::string e = testing::scene_error_of(
      tank() + "[[reference]]\nkind = \"nonlinear_shoaling\"\ngauge = \"g2\"\n", "scene.toml",
      {"tank.bed=[[0.0, 0.0], [2.5, 0.0], [3.0, 0.2], [3.5, 0.1], [10.0, 0.3]]"}, flume_sections());
  EXPECT_TRUE(has(e, "key 'reference[0].kind' = \"nonlinear_shoaling\": the bed between the paddle and gauge g2 (x = 4 m) "
                     "deepens at x = 3.5 m (z = 0.1): allowed a bed that does not fall from the paddle to the gauge")) << e;
  EXPECT_EQ(testing::scene_error_of(tank() + "[[reference]]\nkind = \"nonlinear_shoaling\"\ngauge = \"g2\"\n",
                                    "scene.toml", {"tank.bed=[[0.0, 0.0], [2.5, 0.0], [10.0, 0.3]]"}, flume_sections()),
            "no error");
}

TEST(SceneReference, NamesMustBeUnique) {
  const std::string e = error_of(tank() + "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g1\"\n"
                                          "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g1\"\n");
  EXPECT_TRUE(has(e, "key 'reference[1].name' = \"g1_linear_shoaling\": already the name of reference[0]")) << e;
}

TEST(SceneReference, TheLinearKindsNeedTheirWave) {
  const std::string slope = tank() + "[[reference]]\nkind = \"linear_elevation\"\ngauge = \"g2\"\n";
  std::string sloped = slope;
  sloped.replace(sloped.find("height = 0.8"), 12, "height = 0.8\nbed = [[0.0, 0.0], [3.0, 0.0], [10.0, 0.2]]");
  const std::string e = error_of(sloped);
  EXPECT_TRUE(has(e, "key 'reference[0].kind' = \"linear_elevation\": the bed between the paddle and gauge g2 (x = 4 m) is not flat")) << e;
  std::string jonswap = tank() + "[[reference]]\nkind = \"linear_shoaling\"\ngauge = \"g2\"\n";
  jonswap.replace(jonswap.find("kind = \"regular\"\nheight = 0.05\nperiod = 1.5"), 43, "kind = \"jonswap\"\nHs = 0.05\nTp = 1.5");
  const std::string j = error_of(jonswap);
  EXPECT_TRUE(has(j, "needs [paddle.wave] kind = \"regular\"")) << j;
}

TEST(SceneReference, AReflectionRowIsSortedByXAndTakesItsBandFromTheWave) {
  const auto ls = load_flume_scene_text(tank() + "[[reference]]\nkind = \"reflection\"\ngauges = [\"g2\", \"g1\"]\n", "scene.toml");
  const auto& r = ls.scene.references.at(0);
  EXPECT_EQ(r.name, "reflection_g1");
  EXPECT_EQ(r.gauges, (std::vector<std::string>{"g1", "g2"}));
  EXPECT_NEAR(r.f_lo, 0.5 / 1.5, 1e-12);  // half the regular wave's frequency
  EXPECT_NEAR(r.f_hi, 1.5 / 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.period, 1.5);
  const std::string one = error_of(tank() + "[[reference]]\nkind = \"reflection\"\ngauges = [\"g1\"]\n");
  EXPECT_TRUE(has(one, "key 'reference[0].gauges' = (array): allowed an array of two or more [[gauge]] names")) << one;
  const std::string unknown = error_of(tank() + "[[reference]]\nkind = \"reflection\"\ngauges = [\"g1\", \"g9\"]\n");
  EXPECT_TRUE(has(unknown, "key 'reference[0].gauges[1]' = \"g9\": allowed the name of a [[gauge]]")) << unknown;
  std::string sloped = tank() + "[[reference]]\nkind = \"reflection\"\ngauges = [\"g1\", \"g2\"]\n";
  sloped.replace(sloped.find("height = 0.8"), 12, "height = 0.8\nbed = [[0.0, 0.0], [3.0, 0.0], [10.0, 0.2]]");
  EXPECT_TRUE(has(error_of(sloped), "allowed a row over a flat bed")) << error_of(sloped);
}

TEST(SceneReference, AWindowPastAShorterRunIsClippedToItWithAWarning) {
  const auto ls = load_flume_scene_text(tank() + "[[reference]]\nkind = \"hydrostatic\"\nsensor = \"bed\"\nstart = 2\nend = 12\n"
                                                 "[[reference]]\nkind = \"hydrostatic\"\nsensor = \"bed\"\nstart = 11\nend = 12\nname = \"late\"\n",
                                        "scene.toml");
  EXPECT_DOUBLE_EQ(ls.scene.references[0].start, 2.0);
  EXPECT_DOUBLE_EQ(ls.scene.references[0].end, 10.0);
  EXPECT_DOUBLE_EQ(ls.scene.references[1].start, 5.0);  // the gauges' window, the run's second half
  EXPECT_DOUBLE_EQ(ls.scene.references[1].end, 10.0);
  std::string all;
  for (const auto& w : ls.warnings) all += w + "\n";
  EXPECT_TRUE(has(all, "scene.toml:30:7: key 'reference[0].end' = 12 lies past time.end = 10: the comparison ends at 10")) << all;
  EXPECT_TRUE(has(all, "key 'reference[1].start' = 11 leaves nothing of the run: the comparison takes the gauges' window [5, 10]")) << all;
  EXPECT_TRUE(has(error_of(tank() + "[[reference]]\nkind = \"hydrostatic\"\nsensor = \"bed\"\nstart = 4\nend = 3\n"),
                  "key 'reference[0].end' = 3: must exceed reference[0].start = 4"));
}

}  // namespace
}  // namespace sphflume
