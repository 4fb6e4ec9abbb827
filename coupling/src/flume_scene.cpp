#include "sphflume/coupling/flume_scene.hpp"

#include "sphflume/coupling/paddle_section.hpp"
#include "sphflume/coupling/reference_section.hpp"

namespace sphflume {

std::span<const SceneSection> flume_sections() {
  static const SceneSection sections[] = {paddle_section(), reference_section()};
  return sections;
}

LoadedScene load_flume_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return load_scene_file(path, overrides, flume_sections());
}

LoadedScene load_flume_scene_text(const std::string& text, const std::string& name_for_errors,
                                  const std::vector<std::string>& overrides) {
  return load_scene_text(text, name_for_errors, overrides, flume_sections());
}

}  // namespace sphflume
