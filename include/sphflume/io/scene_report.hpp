#pragma once
// The resolved scene as `sphflume check` prints it: counts by kind, h, c0, first dt, estimated steps,
// memory, and the modules the scene uses; each section beyond the core's adds its lines (SceneSection::report).
#include <span>
#include <string>

#include "sphflume/solver/flume.hpp"
#include "sphflume/io/scene.hpp"
#include "sphflume/io/scene_section.hpp"

namespace sphflume {

// Estimate of the first time step before any rates exist: CFL min(h / c0, sqrt(h / g)).
double estimated_first_dt(const Scene& s);
std::string scene_report(const Scene& s, const Flume& f, std::span<const SceneSection> sections = {});

}  // namespace sphflume
