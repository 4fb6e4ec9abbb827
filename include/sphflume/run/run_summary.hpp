#pragma once
// What a run leaves beside its records: run.json, the run's figures (particles, steps, wall time,
// particle-steps/s, time steps, the status, the gauges' statistics and the break point), and stats.csv, the
// gauges' statistics as a table. Both written whole: to a temporary name, then renamed.
#include <string>
#include <vector>

#include "sphflume/io/gauge_recorder.hpp"
#include "sphflume/io/scene.hpp"
#include "sphflume/run/run_scene.hpp"

namespace sphflume {

void write_run_json(const std::string& dir, const Scene& s, const RunResult& r);
void write_stats_csv(const std::string& path, const std::vector<GaugeStatistics>& stats);

}  // namespace sphflume
