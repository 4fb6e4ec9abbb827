#pragma once
// The scene's [paddle] tables as a section of the loader (io/scene_section.hpp): their keys, their reader
// (into Scene::paddle, and FlumeParameters::piston for the flume builder), their checks across keys
// (wavegen::validate, the paddle's reach, particles per wave height) and their lines of `sphflume check`.
#include <span>

#include "sphflume/io/scene_section.hpp"

namespace sphflume {

std::span<const SceneKey> paddle_keys();  // its part of the key table
const SceneSection& paddle_section();

}  // namespace sphflume
