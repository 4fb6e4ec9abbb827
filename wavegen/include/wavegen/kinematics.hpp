#pragma once

namespace sphflume::wavegen {

// Displacement [m], velocity [m/s] and acceleration [m/s^2] of a paddle at one time.
struct Kinematics {
  double X = 0.0;
  double U = 0.0;
  double A = 0.0;
};

}  // namespace sphflume::wavegen
