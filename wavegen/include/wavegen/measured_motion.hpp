#pragma once
// The paddle following a displacement given as samples (wave_input.hpp's MeasuredMotion).
#include <vector>

#include <wavegen/kinematics.hpp>
#include <wavegen/spectrum.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// X(t) through the samples in Hermite form: with the measured velocities as the slopes at the knots where the
// motion has them (C1: the acceleration is piecewise linear and bounded), else the C2 cubic spline with zero
// end slopes (de Boor 1978, ch. IV). Before the first sample and after the last the paddle stands still.
// ramp > 0 multiplies X by r(t - t_first) r(t_last - t), r the quintic start-up ramp (ramp.hpp), so a record
// that starts or ends moving still starts and ends at rest with bounded acceleration.
class MotionSpline {
 public:
  MotionSpline(const MeasuredMotion& m, double ramp);
  Kinematics operator()(double t) const;
  double first_time() const { return t_.front(); }
  double last_time() const { return t_.back(); }

 private:
  Kinematics unramped(double t) const;
  std::vector<double> t_, x_, slope_;
  double ramp_;
};

// The median of the steps between successive times (>= 2 of them): the sampling step of a record that may have
// gaps or jitter.
double median_step(const std::vector<double>& t);

// Slopes at the knots of the C2 cubic spline through (t, x) with zero end slopes (the tridiagonal system of
// de Boor 1978, ch. IV, solved by the Thomas algorithm).
std::vector<double> clamped_spline_slopes(const std::vector<double>& t, const std::vector<double>& x);

// The elevation linear wavemaker theory says the motion makes at the paddle, as components: the displacement
// sampled at its median step over a window twice its length (zero after it: the signal the FFT sees is the
// motion once, followed by rest), each bin's displacement amplitude times the piston H/S (Biesel & Suquet
// 1951) and advanced a quarter period (eta is in phase with U). Bins under 1e-4 of the largest are left out.
std::vector<WaveComponent> motion_components(const MeasuredMotion& m, double ramp, double depth, double g);
// m with peak_period, height (4 sqrt(m0), m0 the variance over the motion's duration from t = 0) and f_top (the highest bin with an amplitude over 1e-3 of the
// largest) filled from motion_components; the peak is taken from the spectrum smoothed by triangular weights over +-2% of f_top.
MeasuredMotion describe_motion(MeasuredMotion m, double ramp, double depth, double g);

}  // namespace sphflume::wavegen
