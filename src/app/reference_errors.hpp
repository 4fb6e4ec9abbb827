#pragma once
// After a run: each of the scene's [[reference]] tables (io/reference_scene.hpp) evaluated against the run's
// gauges.csv and the gauges' statistics in run.json, and written to run.json "errors" beside the run's wall
// time, particle-steps/s and particles, so that accuracy and cost stand in one place (docs/references.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sphflume/io/scene.hpp"

namespace sphflume::app {

struct ReferenceError {
  std::string name;
  std::string line;             // one line for the run's summary
  nlohmann::ordered_json json;  // its metrics, run.json errors.references.<name>
};

// Every reference of the scene against the run in out_dir (its run.json and gauges.csv); run.json "errors"
// rewritten. A reference the run cannot judge (too few samples in its window, no point between two gauges)
// gets {"compared": false, "why": ...} and says so in its line. Nothing without references.
std::vector<ReferenceError> evaluate_references(const Scene& s, const std::string& out_dir);

// The height a gauge's statistics give a wave: the mean height over whole periods for a regular wave (not
// lowered by the secondary crests a broken or cnoidal wave has), else the mean zero-crossing height.
double gauge_height(const nlohmann::ordered_json& gauge_stats);

}  // namespace sphflume::app
