// Scene loading: parse, apply --set, read the core's sections and the given ones with one reader (which
// records every key it read, so that what is left over is an unknown key), then the checks across keys.
#include "sphflume/io/scene_loader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_core_sections.hpp"
#include "sphflume/io/scene_fingerprint.hpp"
#include "sphflume/io/scene_reader.hpp"

namespace sphflume {

std::vector<SceneKey> scene_key_table(std::span<const SceneSection> sections) {
  const auto core = core_scene_keys();
  std::vector<SceneKey> table(core.begin(), core.end());
  for (const SceneSection& sec : sections) table.insert(table.end(), sec.keys.begin(), sec.keys.end());
  return table;
}

namespace {

LoadedScene load(toml::table root, const std::string& shown, const std::filesystem::path& dir,
                 const std::vector<std::string>& overrides, std::span<const SceneSection> sections) {
  for (const auto& o : overrides) apply_override(root, o);
  SceneReader r(shown, root, scene_key_table(sections));
  LoadedScene out;
  Scene& s = out.scene;
  s.file = shown;
  s.name = r.string(root, "", "name", std::filesystem::path(shown).stem().string());
  read_tank(r, s, dir);
  read_fluid(r, s);
  read_numerics(r, s, out.warnings);
  read_time(r, s);
  read_gauges(r, s, out.warnings);
  // Allocation guard: refuse scenes whose particle count would not fit before anything is built, and before the
  // sections' checks walk the tank at fractions of dx.
  const double cells = s.particle_bound();
  if (!(cells <= Scene::max_particles))
    throw SceneError(shown + ": key 'particles.dx' = " + fmt_num(s.numerics.dx) + " gives up to " + fmt_num(cells) +
                     " particles: allowed at most 5e7 (raise dx)");
  for (const SceneSection& sec : sections)
    if (sec.read) sec.read(r, s);
  r.reject_unknown();
  for (const SceneSection& sec : sections)
    if (sec.check) sec.check(r, s, out.warnings);
  warn_partial_last_column(r, s, out.warnings);
  out.keys = r.keys();
  return out;
}

}  // namespace

LoadedScene load_scene_text(const std::string& text, const std::string& name_for_errors,
                            const std::vector<std::string>& overrides, std::span<const SceneSection> sections) {
  toml::table root;
  try {
    root = toml::parse(text, name_for_errors);
  } catch (const toml::parse_error& e) {
    throw SceneError(name_for_errors + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " + std::string(e.description()));
  }
  auto dir = std::filesystem::path(name_for_errors).parent_path();
  LoadedScene out = load(std::move(root), name_for_errors, dir, overrides, sections);
  out.scene.file_hash = fnv1a64_hex(text);
  return out;
}

LoadedScene load_scene_file(const std::string& path, const std::vector<std::string>& overrides,
                            std::span<const SceneSection> sections) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_scene_text(buf.str(), path, overrides, sections);
}

}  // namespace sphflume
