#pragma once
// The scene's [[reference]] tables as a section of the loader (io/scene_section.hpp): their keys, their
// reader (into Scene::references, each file read and checked row by row), their checks across keys (a
// linear reference needs the paddle's wave; a flat bed for linear_elevation) and their lines of
// `sphflume check`. In coupling because the analytic references are the paddle's wave by wavegen's theory.
#include <span>

#include "sphflume/io/scene_section.hpp"

namespace sphflume {

std::span<const SceneKey> reference_keys();  // its part of the key table
const SceneSection& reference_section();

}  // namespace sphflume
