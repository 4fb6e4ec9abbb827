#pragma once
// A scene with every section, the core's and the paddle's: what the app, the tests and the benchmarks load
// a scene with when it may have a [paddle]. (io's load_scene_file alone reads the core's sections, and
// refuses a [paddle] table as an unknown key.)
#include <span>
#include <string>
#include <vector>

#include "sphflume/io/scene_loader.hpp"

namespace sphflume {

// Every section beyond the core's: the paddle.
std::span<const SceneSection> flume_sections();

LoadedScene load_flume_scene(const std::string& path, const std::vector<std::string>& overrides = {});
LoadedScene load_flume_scene_text(const std::string& text, const std::string& name_for_errors,
                                  const std::vector<std::string>& overrides = {});

}  // namespace sphflume
