#pragma once
// How the paddle moves: actuator model, limits, ODE settings, absorption.
// Scene keys: [paddle], [paddle.servo], [paddle.awas] (see docs/wavegen.md).
#include <limits>

namespace sphflume::wavegen {

enum class PaddleModel { ideal, servo };
enum class OdeMethod { automatic, bdf, adams };

// Servo natural frequency above which `automatic` picks BDF [rad/s].
inline constexpr double stiff_omega_n = 1000.0;

struct AwasSpec {
  bool enabled = false;              // paddle.awas.enabled
  double gauge_offset = 0.0;         // gauge distance in front of the paddle [m]  paddle.awas.gauge_offset
  double gain = 1.0;                 // (0, 2]; 1 absorbs fully               paddle.awas.gain
  double drift_time_constant = 0.0;  // leak of the correction [s]; 0 = 20 Tp  paddle.awas.drift_time_constant
  double stroke_limit = std::numeric_limits<double>::infinity();  // max |correction displacement| [m]
                                                                   // paddle.awas.stroke_limit
};

struct PaddleSpec {
  PaddleModel model = PaddleModel::ideal;  // paddle.model = ideal | servo
  double omega_n = 100.0;                  // servo natural frequency [rad/s] paddle.servo.omega_n
  double zeta = 0.7;                       // servo damping ratio             paddle.servo.zeta
  double stroke_limit = std::numeric_limits<double>::infinity();    // max |X| [m]  paddle.stroke_limit
  double velocity_limit = std::numeric_limits<double>::infinity();  // max |U| [m/s] paddle.velocity_limit
  OdeMethod method = OdeMethod::automatic;  // paddle.ode_method = auto | bdf | adams
  double rtol = 1e-8;                       // paddle.rtol
  double atol = 1e-10;                      // [m, m/s]  paddle.atol
  long max_steps = 1000000;                 // CVODE steps per advance_to call  paddle.max_steps
  AwasSpec awas{};
};

// BDF for a servo with omega_n > stiff_omega_n, Adams otherwise (unless the spec names one).
OdeMethod resolve_method(const PaddleSpec& spec);

}  // namespace sphflume::wavegen
