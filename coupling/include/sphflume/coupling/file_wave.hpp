#pragma once
// A wave read from a file: a logged paddle motion the paddle follows, or an elevation record at a gauge that
// the linear inversion turns into the paddle motion making it there (docs/coupling.md). Used by the scene's
// [paddle.wave] kind = "motion" / "record" and by `sphflume invert`.
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include <wavegen/wave_input.hpp>

#include "sphflume/io/paddle_scene.hpp"
#include "sphflume/io/scene.hpp"

namespace sphflume {

// Input that cannot be used: key() is the scene key it concerns, what() says why (naming the file's line).
class FileWaveError : public std::runtime_error {
 public:
  FileWaveError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

struct FileWaveRequest {
  std::string file;                            // path as opened
  std::string time_column = "t";               // name or 1-based number
  std::string column;                          // displacement (motion) or elevation (record)
  std::optional<std::string> velocity_column;  // motion only
  double scale = 1.0;                          // into metres
  double max_gap = 0.0;                        // [s]; 0 = 3 median steps
  std::optional<double> time_offset;           // motion: the file's time at t = 0; default its first
  // record only:
  double gauge_x = 0.0;                        // [m] in front of the paddle at rest
  double f_lo = 0.0, f_hi = 0.0, taper = 0.2;  // band [Hz] (0 = 0.5 fp, 3 fp) and its roll-off
  int order = 1;                               // 1 linear, 2 second order (record_inversion.hpp)
  double subharmonic_cut = 0.0;                // [Hz] order 2: the paddle's difference terms cut below
  std::function<double(double)> depth_at;      // still-water depth over [0, gauge_x]; empty: flat
  // A record of whole periods of a regular wave (wavegen/periodic_record.hpp): period > 0 fits `harmonics`
  // harmonics of 1 / period to the samples and plays them over at least `duration` seconds.
  double record_period = 0.0;  // [s]; 0: the record is played once, as sampled
  int harmonics = 8;
  double period_search = 0.03; // the samples' own period sought within record_period (1 +- this); 0: times as given
  double duration = 0.0;       // [s]
};

// The motion the paddle follows, described (wavegen::describe_motion) with the depth, gravity and ramp of `in`;
// fills `out` (its issues are warnings). Throws FileWaveError.
wavegen::MeasuredMotion read_motion_file(const FileWaveRequest& request, const wavegen::WaveInput& in, PaddleFileWave& out);
wavegen::MeasuredMotion read_record_file(const FileWaveRequest& request, const wavegen::WaveInput& in, PaddleFileWave& out);

// The [[gauge]] standing at paddle.wave.gauge_x (within half a particle spacing) of a scene driven from a record:
// where the run is compared with the record. nullptr for another scene or without such a gauge.
const GaugeScene* driving_gauge(const Scene& s);

}  // namespace sphflume
