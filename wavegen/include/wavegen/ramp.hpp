#pragma once
// Start-up ramp of the paddle velocity and the mean offset (drift) it leaves.
#include <functional>

namespace sphflume::wavegen {

// Ramp r(t) = 10 s^3 - 15 s^4 + 6 s^5, s = t/T (quintic smoothstep; r, r', r'' vanish at t = 0,
// so the paddle starts at rest with zero acceleration); r = 1 for t >= T, r = 0 for t <= 0.
double ramp_factor(double t, double duration);
// r'(t) = 30 s^2 (1 - s)^2 / T.
double ramp_rate(double t, double duration);
// r''(t) = 60 s (1 - s)(1 - 2 s) / T^2.
double ramp_curvature(double t, double duration);
// I(t) = integral over (0, t) of r'(tau) X(tau) dtau, composite 5-point Gauss-Legendre with panels no
// longer than 1/(8 f_top); X is the unramped displacement. Ramping the velocity, U = r U_raw, leaves
// the paddle offset by -I(T) after the ramp: the drift that drift removal cancels.
double ramp_offset_integral(const std::function<double(double)>& X, double t, double duration, double f_top);

}  // namespace sphflume::wavegen
