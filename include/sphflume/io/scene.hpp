#pragma once
// A scene: the solver's parameters (solver/flume_parameters.hpp) and what the outputs, the gauges and the
// paddle's wave input need; plain structs in SI units, every value checked by the loader (scene_loader.hpp).
#include <optional>
#include <string>
#include <vector>

#include "sphflume/io/paddle_scene.hpp"
#include "sphflume/io/reference_scene.hpp"
#include "sphflume/solver/flume_parameters.hpp"

namespace sphflume {

struct Output {
  double interval = 0.1;
  bool particles = true;
};

// A free-surface gauge, [[gauge]], with optional velocity probes above it.
struct GaugeScene {
  std::string name;  // unique; a CSV column suffix, so letters, digits, '_' and '-'
  double x = 0.0;    // distance from the paddle's rest position (the wall at x = 0) [m]
  std::vector<double> velocity_heights;  // probe heights above the bed [m]
};

// A pressure sensor, [[pressure_sensor]]: the fluid's pressure at a point, as a flush-mounted transducer on a
// wall reads it (sampled with the gauges, probes.hpp).
struct PressureSensorScene {
  std::string name;  // unique among the sensors; the CSV column p_<name>
  double x = 0.0, z = 0.0;  // the point [m]: on a wall, its face (x = 0 or x = tank.length for an end wall)
};
// [gauges]: sampling and the window of the per-gauge statistics.
struct GaugeSettings {
  double interval = 0.02;       // sampling interval [s]
  double analysis_start = 0.0;  // resolved: default the second half of the run
  double analysis_end = 0.0;    // resolved: default time.end
};

struct Scene : FlumeParameters {
  std::string name;
  std::string file;         // path it was read from
  std::string file_hash;    // fnv1a64 of the file bytes, hex
  Output output;
  // [paddle]: absent = no wavemaker. Its reader (coupling/) also sets FlumeParameters::piston.
  std::optional<PaddleScene> paddle;
  std::vector<GaugeScene> gauges;     // [[gauge]]
  std::vector<PressureSensorScene> pressure_sensors;  // [[pressure_sensor]]
  GaugeSettings gauge_settings;       // [gauges]: the sensors' sampling interval too
  std::vector<ReferenceScene> references;  // [[reference]]
  // Upper bound on the particles the tank can hold at its dx (walls included): the allocation guard.
  double particle_bound() const;
  static constexpr double max_particles = 5e7;
};

}  // namespace sphflume
