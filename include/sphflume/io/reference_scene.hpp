#pragma once
// [[reference]]: what a gauge or a pressure sensor is judged against after a run, and the error metrics of
// the comparison land in run.json's "errors" beside the run's wall time (src/app/reference_errors.hpp). The
// reader is coupling's (reference_section.hpp): the analytic kinds need the paddle's wave.
#include <string>
#include <vector>

namespace sphflume {

enum class ReferenceKind {
  record,            // a time series from a file (measured, or another model's) at a gauge or a sensor
  linear_elevation,  // the paddle's wave by linear theory over a flat bed, at a gauge (wavegen::TargetElevation)
  linear_shoaling,   // the paddle's regular wave height shoaled by linear theory to a gauge's depth
  nonlinear_shoaling,  // the same shoaled by Shuto's (1974) nonlinear long-wave laws (wavegen/shoaling.hpp)
  hydrostatic,       // rho0 g (still level - z) at a pressure sensor
  points,            // measured values along the flume (a wave height or a mean level) against the gauges'
  reflection,        // a row of gauges split into incident and reflected waves (Mansard & Funke 1980)
  arrival,           // the first time a gauge's elevation or a sensor's pressure passes a threshold (a front, an impact)
};
enum class PointsQuantity { height, mean_level };

struct ReferenceScene {
  std::string name;  // unique among the references: its key under run.json "errors"
  ReferenceKind kind = ReferenceKind::record;
  std::string gauge;   // a [[gauge]]'s name, or empty
  std::string sensor;  // a [[pressure_sensor]]'s name, or empty
  std::string file;    // record, points: the path as resolved from the scene's folder
  // record: run times [s] (the file's plus time_offset) and values [m or Pa] (times scale), NaN rows left out;
  // points: tank x [m] (the file's plus x_offset) and values [m] (times scale), in the order of x
  std::vector<double> at, value;
  PointsQuantity quantity = PointsQuantity::height;
  double normal = 0.0;        // points: the RMS error is also given over this [m]; 0 = not
  double start = 0.0, end = 0.0;  // record, linear_elevation, hydrostatic, reflection: the window compared [s]
  std::vector<std::string> gauges;  // reflection: the row of [[gauge]]s, by x
  double f_lo = 0.0, f_hi = 0.0;    // reflection: the band [Hz]
  double period = 0.0;              // reflection: a regular paddle wave's period [s] (the window is cut to whole periods); 0: none
  double threshold = 0.0;           // arrival: the elevation [m] or pressure [Pa] that marks it
  double arrival_time = 0.0;        // arrival: the measured arrival [s]
};

}  // namespace sphflume
