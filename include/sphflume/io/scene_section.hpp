#pragma once
// A section of the scene beyond the core's (the paddle's, coupling/): its keys, its reader, its checks across
// keys and its lines of the check report, plugged into the loader (scene_loader.hpp) and the report
// (scene_report.hpp), so that io knows nothing of what the section needs (wave theory). Without its section
// a scene's table of that name is an unknown key.
#include <span>
#include <string>
#include <vector>

#include "sphflume/io/scene_keys.hpp"

namespace sphflume {

class SceneReader;
struct Scene;

struct SceneSection {
  std::span<const SceneKey> keys;  // its part of the key table
  // Reads its keys into the scene, after the core's sections and before the unknown-key pass.
  void (*read)(SceneReader& r, Scene& s) = nullptr;
  // Its checks across keys, after the unknown-key pass (a misspelt key must not surface as a range error of
  // its default): SceneErrors, or warnings appended to `warnings`.
  void (*check)(const SceneReader& r, Scene& s, std::vector<std::string>& warnings) = nullptr;
  // Its lines of `sphflume check`'s report, after the output line; "" for none.
  std::string (*report)(const Scene& s) = nullptr;
};

// The key table of a load with these sections: the core's keys, then each section's.
std::vector<SceneKey> scene_key_table(std::span<const SceneSection> sections = {});

}  // namespace sphflume
