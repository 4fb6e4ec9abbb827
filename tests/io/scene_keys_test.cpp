// The key table's core part, how it is printed, and how the reader holds the sections to it.
#include "sphflume/io/scene_keys.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "io/minimal_scene.hpp"
#include "io/scene_error_of.hpp"
#include "io/scene_key_checks.hpp"
#include "sphflume/io/scene_key_text.hpp"
#include "sphflume/io/scene_loader.hpp"
#include "sphflume/io/scene_reader.hpp"

namespace sphflume {
namespace {

const char* const kMinimal = testing::kMinimalScene;

TEST(SceneKeys, TheCoreTableIsWellFormed) { testing::expect_well_formed(core_scene_keys()); }

TEST(SceneKeys, DefaultsAndRangesReadAsTheDocsWriteThem) {
  const auto keys = core_scene_keys();
  const SceneKey& dx = *find_key(keys, "particles.dx");
  EXPECT_EQ(dx.presence(), Presence::required);
  EXPECT_EQ(dx.default_text(), "required");
  EXPECT_EQ(dx.allowed_text(), "(0, min(tank.length, tank.height)/4]; at most 5e7 particles in the tank");
  EXPECT_EQ(find_key(keys, "time.dt_min")->default_text(), "1e-7");
  EXPECT_EQ(find_key(keys, "sph.kernel")->default_text(), "\"cubic_spline\"");
  EXPECT_EQ(find_key(keys, "sph.kernel")->allowed_text(),
            "\"cubic_spline\", \"wendland_c2\"; wendland_c2 warned about under h/dx = 1.4");
  EXPECT_EQ(find_key(keys, "shifting.every")->allowed_text(), "an integer in [1, 100]");
  EXPECT_EQ(find_key(keys, "fluid.gravity")->allowed_text(), ">= 0");
  EXPECT_EQ(find_key(keys, "output.interval")->presence(), Presence::derived);
  EXPECT_EQ(find_key(keys, "sph.h")->presence(), Presence::optional);
  EXPECT_EQ(schema_path("gauge[12].velocity_heights"), "gauge[].velocity_heights");
}

TEST(SceneKeys, APrefixSelectsTheKeyAndWhatIsBelowIt) {
  const auto keys = core_scene_keys();
  const auto tank = keys_under(keys, "tank");
  ASSERT_EQ(tank.size(), 5u);
  EXPECT_EQ(tank.front()->path, "tank");
  EXPECT_EQ(keys_under(keys, "gauge[3]").size(), 3u);  // an entry's keys, by a --set path
  EXPECT_EQ(keys_under(keys, "gauge").size(), 4u);
  EXPECT_TRUE(keys_under(keys, "tan").empty());
  EXPECT_EQ(keys_under(keys, "").size(), keys.size());
}

TEST(SceneKeys, TheListingAndTheMarkdownShowEveryColumn) {
  const auto keys = core_scene_keys();
  const std::string listing = key_listing(keys_under(keys, "fluid.rho0"));
  EXPECT_EQ(listing, "fluid.rho0  number [kg/m^3]  default 1000  allowed > 0  reference density\n");
  EXPECT_EQ(markdown_row(*find_key(keys, "viscosity.alpha")),
            "| `viscosity.alpha` | artificial viscosity coefficient | number |  | 0.01 | [0, 1] | Monaghan 1992 |");
  // A `|` in a cell is escaped, so that the row keeps its columns.
  EXPECT_NE(markdown_row(*find_key(keys, "shifting.coefficient")).find("D = A h \\|u\\| dt"), std::string::npos);
}

// A section beyond the core's, as coupling/ plugs one in: its keys come with it, and the reader holds its
// reads to them.
const SceneKey kExtraKeys[] = {
    {.path = "extra", .type = KeyType::table, .absent = "none", .meaning = "a section of the test"},
    {.path = "extra.value", .value = 1.5, .range = closed(0.0, 2.0), .meaning = "a number with a default"},
    {.path = "extra.limit", .value = 1.0, .range = closed(0.0, "tank.length"), .meaning = "a bound from the scene"},
};
double g_read = 0.0;
void read_extra(SceneReader& r, Scene& s) {
  const toml::table& t = r.table(r.root(), "", "extra");
  g_read = r.number(t, "extra", "value") + r.number(t, "extra", "limit", {.hi = s.tank.length});
}
SceneSection extra_section(void (*read)(SceneReader&, Scene&)) { return {kExtraKeys, read, nullptr, nullptr}; }

TEST(SceneKeys, ASectionReadsItsKeysWithTheirDefaultsAndRanges) {
  const SceneSection extra[] = {extra_section(read_extra)};
  load_scene_text(kMinimal, "scene.toml", {}, extra);
  EXPECT_DOUBLE_EQ(g_read, 2.5);
  load_scene_text(std::string(kMinimal) + "[extra]\nvalue = 0.5\n", "scene.toml", {}, extra);
  EXPECT_DOUBLE_EQ(g_read, 1.5);
  EXPECT_EQ(testing::scene_error_of(std::string(kMinimal) + "[extra]\nvalue = 3.0\n", "scene.toml", {}, extra),
            "scene.toml:12:9: key 'extra.value' = 3.0: allowed [0, 2]");
  EXPECT_EQ(testing::scene_error_of(kMinimal, "scene.toml", {"extra.limit=1.5"}, extra),
            "scene.toml (--set): key 'extra.limit' = 1.5: allowed [0, 1]");
  EXPECT_EQ(scene_key_table(extra).size(), core_scene_keys().size() + 3);
  // Without the section its table is an unknown key.
  EXPECT_NE(testing::scene_error_of(std::string(kMinimal) + "[extra]\nvalue = 0.5\n").find("unknown key 'extra'"),
            std::string::npos);
}

TEST(SceneKeys, AReaderThatStraysFromTheTableIsAProgrammingError) {
  auto undeclared = [](SceneReader& r, Scene&) { r.number(r.root(), "", "undeclared"); };
  auto wrong_type = [](SceneReader& r, Scene&) { r.boolean(r.table(r.root(), "", "extra"), "extra", "value"); };
  auto own_default = [](SceneReader& r, Scene&) { r.number(r.table(r.root(), "", "extra"), "extra", "value", {.def = 1.0}); };
  auto fixed_bound = [](SceneReader& r, Scene&) { r.number(r.table(r.root(), "", "extra"), "extra", "value", {.hi = 1.0}); };
  auto missing_bound = [](SceneReader& r, Scene&) { r.number(r.table(r.root(), "", "extra"), "extra", "limit"); };
  for (void (*read)(SceneReader&, Scene&) : {+undeclared, +wrong_type, +own_default, +fixed_bound, +missing_bound}) {
    const SceneSection extra[] = {extra_section(read)};
    EXPECT_THROW(load_scene_text(kMinimal, "scene.toml", {}, extra), std::logic_error);
  }
}

}  // namespace
}  // namespace sphflume
