// The whole key table, with every section: well formed, read key for key by the loader over the shipped
// scenes, and documented key for key in docs/scene.md and docs/scene_paddle.md.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/scene_key_checks.hpp"
#include "sphflume/coupling/flume_scene.hpp"
#include "sphflume/io/scene_key_text.hpp"

namespace sphflume {
namespace {

const std::string kSource = SPHFLUME_SOURCE_DIR;

std::vector<std::string> shipped_scenes() {
  std::vector<std::string> out;
  for (const char* dir : {"/cases", "/cases/examples"})
    for (const auto& e : std::filesystem::directory_iterator(kSource + dir))
      if (e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SceneKeyTable, IsWellFormedWithEverySection) {
  const auto table = scene_key_table(flume_sections());
  testing::expect_well_formed(table);
  EXPECT_NE(find_key(table, "paddle.wave.kind"), nullptr);
}

// The reader refuses a key the table does not declare (a std::logic_error), so each shipped scene loading is
// the first half; the second is that the scenes together look up every key the table declares, so that the
// table holds no key the loader has stopped reading.
TEST(SceneKeyTable, TheShippedScenesLookUpEveryKeyAndOnlyDeclaredOnes) {
  const auto table = scene_key_table(flume_sections());
  std::set<std::string> looked_up;
  const auto scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 15u);
  for (const auto& file : scenes) {
    SCOPED_TRACE(file);
    const LoadedScene ls = load_flume_scene(file);
    for (const auto& key : ls.keys) {
      const std::string schema = schema_path(key);
      EXPECT_NE(find_key(table, schema), nullptr) << "'" << key << "' is not in the key table";
      looked_up.insert(schema);
    }
  }
  for (const SceneKey& k : table)
    EXPECT_TRUE(looked_up.count(std::string(k.path))) << "no shipped scene looks up '" << k.path << "'";
}

// The markdown rows of the key tables (the ones under the generated header) of a doc, by key.
std::map<std::string, std::vector<std::string>> documented_rows(const std::string& doc) {
  std::ifstream in(kSource + "/docs/" + doc);
  EXPECT_TRUE(in) << doc;
  const std::string header = std::string(key_markdown_header.substr(0, key_markdown_header.find('\n')));
  std::map<std::string, std::vector<std::string>> rows;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line == header) { in_table = true; continue; }
    if (!line.starts_with("|")) { in_table = false; continue; }
    if (!in_table || line.starts_with("|---")) continue;
    const auto open = line.find('`'), close = line.find('`', open + 1);
    EXPECT_TRUE(open == 2 && close != std::string::npos) << doc << ": a row without a `key`: " << line;
    if (open == 2 && close != std::string::npos) rows[line.substr(3, close - 3)].push_back(line);
  }
  return rows;
}

// Every key once in the docs, its row as `sphflume keys --markdown` prints it; every documented key in the
// table. (Regenerate a section's rows with `sphflume keys --markdown PREFIX`.)
TEST(SceneKeyTable, TheDocsListEveryKeyOnceAsTheTableHasIt) {
  const auto table = scene_key_table(flume_sections());
  std::map<std::string, std::vector<std::string>> rows;
  for (const char* doc : {"scene.md", "scene_paddle.md"})
    for (auto& [key, lines] : documented_rows(doc)) rows[key].insert(rows[key].end(), lines.begin(), lines.end());
  for (const SceneKey& k : table) {
    const auto it = rows.find(std::string(k.path));
    if (it == rows.end()) {
      ADD_FAILURE() << "docs/scene*.md do not list '" << k.path << "'; its row:\n" << markdown_row(k);
      continue;
    }
    EXPECT_EQ(it->second.size(), 1u) << "'" << k.path << "' is listed " << it->second.size() << " times";
    EXPECT_EQ(it->second.front(), markdown_row(k)) << "'" << k.path << "' differs from the table";
  }
  for (const auto& [key, lines] : rows)
    EXPECT_NE(find_key(table, key), nullptr) << "docs/scene*.md list '" << key << "', which the table does not declare";
}

}  // namespace
}  // namespace sphflume
