#pragma once
// Checks of the wave input and the paddle spec; every finding names its scene key.
#include <vector>

#include <wavegen/issue.hpp>
#include <wavegen/paddle_spec.hpp>
#include <wavegen/wave_input.hpp>

namespace sphflume::wavegen {

// Range of kd = k d (at the period of a regular wave, at the peak of a spectrum) that the
// generator accepts; outside it the input is refused (see docs/wavegen.md for the reasons).
inline constexpr double kd_min = 0.05;
inline constexpr double kd_max = 4.0 * pi;
// Reflection left by the shallow-water absorber above which a warning is given.
inline constexpr double awas_reflection_tolerance = 0.05;

std::vector<Issue> validate(const WaveInput& input);
std::vector<Issue> validate(const PaddleSpec& spec);
// Both, plus: the command's |X| and |U| sampled over [0, duration] against the paddle limits
// (errors), and the AWAS shallow-water kd range (warning).
std::vector<Issue> validate(const WaveInput& input, const PaddleSpec& spec, double duration);

}  // namespace sphflume::wavegen
