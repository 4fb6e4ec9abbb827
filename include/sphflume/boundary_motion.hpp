#pragma once
// What the SPH core knows of a moving boundary: its rigid displacement, velocity and acceleration at time t.
// A motion may be known only step by step (integrated, with feedback from a gauge), so advance_to() is
// called with non-decreasing times, once per integrator stage.
#include <memory>

namespace sphflume {

struct MotionState {
  double x = 0.0, z = 0.0;    // displacement from the rest position [m]
  double u = 0.0, w = 0.0;    // velocity [m/s]
  double ax = 0.0, az = 0.0;  // acceleration [m/s^2]
};

class BoundaryMotion {
 public:
  virtual ~BoundaryMotion() = default;
  virtual MotionState advance_to(double t) = 0;
};

}  // namespace sphflume
