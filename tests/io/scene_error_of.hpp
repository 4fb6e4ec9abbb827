#pragma once
// The SceneError message a scene text gives, or "no error": what the scene-loader tests compare against.
#include <span>
#include <string>
#include <vector>

#include "sphflume/io/scene_loader.hpp"

namespace sphflume::testing {

inline std::string scene_error_of(const std::string& text, const std::string& name = "scene.toml",
                                  const std::vector<std::string>& sets = {},
                                  std::span<const SceneSection> sections = {}) {
  try {
    load_scene_text(text, name, sets, sections);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace sphflume::testing
