#pragma once
// The piston command X_cmd(t), U_target(t) of a wave input, ramp and drift removal applied.
#include <memory>
#include <variant>

#include <wavegen/irregular_wave.hpp>
#include <wavegen/kinematics.hpp>
#include <wavegen/measured_motion.hpp>
#include <wavegen/regular_wave.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// U_target(t) = r(t) U_raw(t) + D r'(t)   (D term only with drift removal),
// X_cmd(t)    = integral of U_target from 0 = r X_raw - I(t) + D r(t),  D = I(ramp_duration),
// so the paddle starts at rest (X = U = A = 0) and, with drift removal, oscillates about X = 0
// after the ramp; without it, about -D. Without a ramp, X_cmd = X_raw(t) - X_raw(0).
// A MeasuredMotion is followed as it is (MotionSpline: its ramp tapers both ends, no drift to remove).
class WavemakerCommand {
 public:
  explicit WavemakerCommand(const WaveInput& input);

  Kinematics raw(double t) const;  // first (+ second) order motion, no ramp
  double velocity(double t) const;
  double acceleration(double t) const;
  double displacement(double t) const;
  Kinematics command(double t) const;  // {displacement, velocity, acceleration}
  double drift_offset() const { return drift_; }  // D = I(ramp_duration) [m]
  double highest_frequency() const { return f_top_; }  // [Hz]
  const WaveInput& input() const { return input_; }

 private:
  WaveInput input_;
  std::shared_ptr<const IrregularPaddleMotion> irregular_;  // shared: copies are cheap
  std::shared_ptr<const MotionSpline> measured_;
  RegularPaddleMotion regular_{};
  bool is_regular_ = true;
  double f_top_ = 0.0;
  double x0_ = 0.0;     // X_raw(0)
  double drift_ = 0.0;  // D
};

}  // namespace sphflume::wavegen
