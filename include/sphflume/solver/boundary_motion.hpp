#pragma once
// What the SPH core knows of a moving boundary: its rigid displacement, velocity and acceleration at time t.
// A motion may be known only step by step (integrated, with feedback from a gauge), so advance_to() is
// called with non-decreasing times, once per integrator stage.
#include <functional>
#include <memory>
#include <vector>

namespace sphflume {

struct MotionState {
  double x = 0.0, z = 0.0;    // displacement from the rest position [m]
  double u = 0.0, w = 0.0;    // velocity [m/s]
  double ax = 0.0, az = 0.0;  // acceleration [m/s^2]
};

// Free-surface elevation above still water at x in the current SPH state (NaN where dry): how a motion with
// feedback (active absorption) reads the tank.
using ElevationProbe = std::function<double(double x)>;

class BoundaryMotion {
 public:
  virtual ~BoundaryMotion() = default;
  virtual MotionState advance_to(double t) = 0;
  // Called once before the run by motions that need the tank's elevation; the default ignores it.
  virtual void attach_elevation_probe(ElevationProbe) {}
  // What restore() needs to go on from here exactly as this motion would have (a checkpoint keeps it). A motion
  // known in closed form needs nothing; an integrated one keeps what it was given.
  virtual std::vector<double> restart_record() const { return {}; }
  // Called on a motion just built (after the integrator's advance_to(0)) with another run's restart_record().
  virtual void restore(const std::vector<double>& /*record*/) {}
};

}  // namespace sphflume
