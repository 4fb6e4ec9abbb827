#pragma once
// Reads a TOML scene into a Scene, checking every key: unknown keys, wrong types, missing required keys and
// out-of-range values are SceneErrors naming file:line:column, the key, the value and what is allowed.
// Physically suspect but legal choices are returned as warnings. The core's sections are read here; others
// (the paddle, coupling/flume_scene.hpp) come in as SceneSections.
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphflume/io/scene.hpp"
#include "sphflume/io/scene_section.hpp"

namespace sphflume {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Under this many particle spacings per wave height (regular: H, spectra: Hs) the SPH wave loses a visible
// share of its height to the numerics; the paddle section (coupling/) warns with the text below (`sphflume
// transfer`, which sets its own height and spacing per period, checks each period instead of the scene).
inline constexpr double min_particles_per_height = 5.0;
inline constexpr const char* few_particles_per_height_text = "fewer than 5 particles per wave height";
inline bool few_particles_per_height(double height, double dx) {
  return height / dx < min_particles_per_height - 1e-9;
}

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;
  // Every dotted key the loader looked up for this scene, given or defaulted ("paddle.wave.height",
  // "gauge[0].x"): the paths --set takes; each is a key of the key table (scene_keys.hpp), by its schema path.
  std::vector<std::string> keys;
};

// overrides: "dotted.key=value" strings from --set; value is parsed as TOML (a bare word becomes a string).
// sections: read after the core's, in order.
LoadedScene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {},
                            std::span<const SceneSection> sections = {});
// Same, from text (tests, and files already read); `name_for_errors` stands in for the file name.
LoadedScene load_scene_text(const std::string& text, const std::string& name_for_errors,
                            const std::vector<std::string>& overrides = {},
                            std::span<const SceneSection> sections = {});

}  // namespace sphflume
