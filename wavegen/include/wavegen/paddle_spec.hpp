#pragma once
// How the paddle moves: actuator model, limits, ODE settings, absorption (the formulas: docs/wavegen.md).
#include <limits>

namespace sphflume::wavegen {

enum class PaddleModel { ideal, servo };
enum class OdeMethod { automatic, bdf, adams };

// Servo natural frequency above which `automatic` picks BDF [rad/s].
inline constexpr double stiff_omega_n = 1000.0;

struct AwasSpec {
  bool enabled = false;
  double gauge_offset = 0.0;         // gauge distance in front of the paddle [m]
  double gain = 1.0;                 // (0, 2]; 1 absorbs fully
  double drift_time_constant = 0.0;  // leak of the correction [s]; 0 = 20 Tp
  double stroke_limit = std::numeric_limits<double>::infinity();  // max |correction displacement| [m]
};

struct PaddleSpec {
  PaddleModel model = PaddleModel::ideal;
  double omega_n = 100.0;  // servo natural frequency [rad/s]
  double zeta = 0.7;       // servo damping ratio
  double stroke_limit = std::numeric_limits<double>::infinity();    // max |X| [m]
  double velocity_limit = std::numeric_limits<double>::infinity();  // max |U| [m/s]
  OdeMethod method = OdeMethod::automatic;
  double rtol = 1e-8;
  double atol = 1e-10;        // [m, m/s]
  long max_steps = 1000000;   // CVODE steps per advance_to call
  AwasSpec awas{};
};

// BDF for a servo with omega_n > stiff_omega_n, Adams otherwise (unless the spec names one).
OdeMethod resolve_method(const PaddleSpec& spec);

}  // namespace sphflume::wavegen
