#pragma once
// The scene's [paddle] tables: the wavegen structs they fill, plus what the app needs around them.
// Kept apart from scene.hpp so that only these two plain-struct wavegen headers (no SUNDIALS, no FFTW)
// reach the core's users.
#include <wavegen/paddle_spec.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume {

// A piston paddle at the offshore wall, x = 0 at rest, moving in +x into the tank.
struct PaddleScene {
  wavegen::WaveInput wave;   // [paddle.wave]; depth and gravity resolved from the tank when not given
  wavegen::PaddleSpec spec;  // [paddle], [paddle.servo], [paddle.awas]
  double output_interval = 0.01;  // sampling of `sphflume paddle` [s], resolved (paddle.output_interval)
  bool depth_from_tank = true;    // paddle.wave.depth absent: fluid.level - bed z at x = 0
  bool gravity_from_fluid = true; // paddle.wave.gravity absent: fluid.gravity
};

}  // namespace sphflume
