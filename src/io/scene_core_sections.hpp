#pragma once
// The core's section readers, in the order the loader calls them (scene_loader.cpp). Each reads its keys
// with the generic reader, which takes their defaults and fixed ranges from the key table
// (scene_core_keys.cpp); what a reader adds is what depends on other keys.
#include <filesystem>
#include <string>
#include <vector>

#include "sphflume/io/scene.hpp"
#include "sphflume/io/scene_reader.hpp"

namespace sphflume {

// [tank], its bed inline or from a file (scene_tank.cpp).
void read_tank(SceneReader& r, Scene& s, const std::filesystem::path& scene_dir);
// [fluid] and its [[fluid.block]] boxes (scene_fluid.cpp).
void read_fluid(SceneReader& r, Scene& s);
// [particles], [sph], [eos], [viscosity], [density_diffusion], [shifting], [boundary] (scene_numerics.cpp).
void read_numerics(SceneReader& r, Scene& s, std::vector<std::string>& warnings);
// [time], [output], [stability] (scene_time.cpp).
void read_time(SceneReader& r, Scene& s);
// [[gauge]], [[pressure_sensor]], [gauges], [damping] (scene_gauges.cpp).
void read_gauges(SceneReader& r, Scene& s, std::vector<std::string>& warnings);

// After every section: still water that stops short of the right wall (scene_fluid.cpp).
void warn_partial_last_column(const SceneReader& r, const Scene& s, std::vector<std::string>& warnings);

}  // namespace sphflume
