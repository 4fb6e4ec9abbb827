#pragma once
// Minimum and maximum as one instruction (SSE2 minsd/maxsd) for the pair loop. GCC compiles std::max on
// doubles to a compare and a jump when it can skip work behind it, and in a disordered particle cloud such a
// jump is a coin toss per pair. Same result as std::max / std::min for numbers (not NaN-symmetric).
#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sphflume {

inline double branchless_max(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return std::max(a, b);
#endif
}

inline double branchless_min(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return std::min(a, b);
#endif
}

// max(x, 0) and min(x, 0) as arithmetic, exact for every x (x + |x| is 2x or 0): no compare at all, so a
// loop of them vectorises (the intrinsics above are 2-lane vectors, which the vectoriser cannot widen).
inline double positive_part(double x) { return 0.5 * (x + std::abs(x)); }
inline double negative_part(double x) { return 0.5 * (x - std::abs(x)); }

// max(x, 0): the scalar instruction one pair at a time, the arithmetic form in a vectorised loop (Lanes).
template <bool Lanes>
inline double clamp_below_at_zero(double x) {
  if constexpr (Lanes) return positive_part(x);
  else return branchless_max(x, 0.0);
}

}  // namespace sphflume
