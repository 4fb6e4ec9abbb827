#pragma once
// Minimum and maximum as one instruction (SSE2 minsd/maxsd) for the pair loop. GCC compiles std::max on
// doubles to a compare and a jump when it can skip work behind it, and in a disordered particle cloud such a
// jump is a coin toss per pair. Same result as std::max / std::min for numbers (not NaN-symmetric).
#include <algorithm>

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

}  // namespace sphflume
