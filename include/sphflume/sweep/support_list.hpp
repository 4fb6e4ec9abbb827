#pragma once
// Which candidates j of a contiguous run lie within particle i's kernel support (0 < r_ij^2 < support2),
// none of two walls, listed in order with the fluid flag of j and r_ij = r_i - r_j. With AVX2 four
// candidates are tested at once and the ones inside packed to the front of the list (the "left-pack": one
// compare, a 4-bit mask, a permutation from a 16-entry table). One candidate at a time, the test and its
// data-dependent stores took about a third of the pair sweep at h = 1.75 dx, where two in three candidates
// of the half stencil lie outside the support (perf on the regular_slope preset).
#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "sphflume/sweep/particles.hpp"

namespace sphflume {

// The list's arrays, each with room for a block of kBlock entries (list_within_support).
struct SupportList {
  std::uint32_t* j;
  double *fj, *dx, *dz, *r2;
};

// Candidate j of i at (xi, zi): appended at n when inside (it is written there either way); the new count.
[[gnu::always_inline]] inline std::uint32_t pack_one(const SupportList& out, std::uint32_t n, std::uint32_t j,
                                                     const double* px, const double* pz, const Kind* kind,
                                                     double xi, double zi, double support2, bool fluid_i) {
  const double dx = xi - px[j], dz = zi - pz[j];
  const double r2 = dx * dx + dz * dz;
  const bool fluid_j = kind[j] == Kind::fluid;
  out.j[n] = j; out.fj[n] = fluid_j ? 1.0 : 0.0; out.dx[n] = dx; out.dz[n] = dz; out.r2[n] = r2;
  return n + (static_cast<std::uint32_t>(r2 < support2) & static_cast<std::uint32_t>(r2 > 0.0) &
              static_cast<std::uint32_t>(fluid_i | fluid_j));
}

#if defined(__AVX2__)
// For each 4-bit mask of the lanes kept, the source of each packed lane: for 64-bit lanes as pairs of 32-bit
// ones (vpermps over 8) and for 32-bit lanes (vpermilps over 4); the entries past the kept count are 0.
struct LeftPackTable {
  alignas(32) std::int32_t wide[16][8];
  alignas(16) std::int32_t narrow[16][4];
};

constexpr LeftPackTable make_left_pack_table() {
  LeftPackTable t{};
  for (int m = 0; m < 16; ++m) {
    int k = 0;
    for (int lane = 0; lane < 4; ++lane)
      if ((m >> lane) & 1) {
        t.wide[m][2 * k] = 2 * lane;
        t.wide[m][2 * k + 1] = 2 * lane + 1;
        t.narrow[m][k] = lane;
        ++k;
      }
  }
  return t;
}

inline constexpr LeftPackTable kLeftPack = make_left_pack_table();
#endif

// Candidates j0 .. j0 + 3 at once, as four pack_one: the same entries in the same order. Writes 4 slots
// from n whatever it keeps.
[[gnu::always_inline]] inline std::uint32_t pack_four(const SupportList& out, std::uint32_t n, std::uint32_t j0,
                                                      const double* px, const double* pz, const Kind* kind,
                                                      double xi, double zi, double support2, bool fluid_i) {
#if defined(__AVX2__)
  static_assert(static_cast<int>(Kind::fluid) == 0 && sizeof(Kind) == 1);
  const __m256d dx = _mm256_sub_pd(_mm256_set1_pd(xi), _mm256_loadu_pd(px + j0));
  const __m256d dz = _mm256_sub_pd(_mm256_set1_pd(zi), _mm256_loadu_pd(pz + j0));
  const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dz, dz));
  std::int32_t kinds;
  std::memcpy(&kinds, kind + j0, sizeof kinds);
  // Kind::fluid is 0: a byte compare with zero, widened to all-ones 64-bit lanes
  const __m256d fluid_j =
      _mm256_castsi256_pd(_mm256_cvtepi8_epi64(_mm_cmpeq_epi8(_mm_cvtsi32_si128(kinds), _mm_setzero_si128())));
  __m256d keep = _mm256_and_pd(_mm256_cmp_pd(r2, _mm256_set1_pd(support2), _CMP_LT_OQ),
                               _mm256_cmp_pd(r2, _mm256_setzero_pd(), _CMP_GT_OQ));
  if (!fluid_i) keep = _mm256_and_pd(keep, fluid_j);
  const int mask = _mm256_movemask_pd(keep);
  const __m256i wide = _mm256_load_si256(reinterpret_cast<const __m256i*>(kLeftPack.wide[mask]));
  const auto packed = [wide](__m256d v) {
    return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), wide));
  };
  _mm256_storeu_pd(out.fj + n, packed(_mm256_and_pd(fluid_j, _mm256_set1_pd(1.0))));
  _mm256_storeu_pd(out.dx + n, packed(dx));
  _mm256_storeu_pd(out.dz + n, packed(dz));
  _mm256_storeu_pd(out.r2 + n, packed(r2));
  const __m128i js = _mm_add_epi32(_mm_set1_epi32(static_cast<std::int32_t>(j0)), _mm_setr_epi32(0, 1, 2, 3));
  const __m128i narrow = _mm_load_si128(reinterpret_cast<const __m128i*>(kLeftPack.narrow[mask]));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out.j + n),
                   _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(js), narrow)));
  return n + static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(mask)));
#else
  for (std::uint32_t j = j0; j < j0 + 4; ++j) n = pack_one(out, n, j, px, pz, kind, xi, zi, support2, fluid_i);
  return n;
#endif
}

// All of i's candidates in the runs [run[0], run[1]), listed into blocks of at most kBlock entries; each
// full block and the last (if not empty) handed to take(n), after which the list starts again at 0.
template <std::uint32_t kBlock, class Take>
[[gnu::always_inline]] inline void list_within_support(const SupportList& out, const std::uint32_t (&runs)[2][2],
                                                       const double* px, const double* pz, const Kind* kind,
                                                       std::uint32_t i, double support2, Take&& take) {
  static_assert(kBlock >= 4);
  const double xi = px[i], zi = pz[i];
  const bool fluid_i = kind[i] == Kind::fluid;
  std::uint32_t n = 0;
  for (const auto& run : runs) {
    std::uint32_t j = run[0];
    for (; j + 4 <= run[1]; j += 4) {
      if (n > kBlock - 4) { take(n); n = 0; }
      n = pack_four(out, n, j, px, pz, kind, xi, zi, support2, fluid_i);
    }
    for (; j < run[1]; ++j) {
      if (n == kBlock) { take(n); n = 0; }
      n = pack_one(out, n, j, px, pz, kind, xi, zi, support2, fluid_i);
    }
  }
  if (n) take(n);
}

}  // namespace sphflume
