#pragma once
/// @brief Fixed-width float vectors for the pair loop (GCC/Clang vector extensions, declared
/// where the width is known as `float __attribute__((vector_size(4 * lanes)))`): `lanes` floats
/// per value, arithmetic and comparisons lane by lane (a comparison gives a mask of
/// -1 / 0 per lane), `mask ? a : b` selects lane by lane. The pair terms (kernels.hpp,
/// viscosity.hpp, density_diffusion.hpp) are written once as templates over the value type and
/// run on plain float (tests, post-processing) or on these vectors (pair_terms/).
///
/// The vectors are the width of the instruction set each translation unit is compiled for, so
/// each block of candidates is one instruction per operation and the compiler's loop
/// vectoriser (which gives up on short, branchy loops) is not needed.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace solidus::sph::simd {

template <class V>
[[gnu::always_inline]] inline V load(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// sqrt of every lane (IEEE, as std::sqrt).
template <class V>
[[gnu::always_inline]] inline V sqrt(V v) {
  if constexpr (std::is_same_v<V, float>) {
    return std::sqrt(v);
  } else {
#if defined(__AVX512F__)
    // (the masked form: GCC 12 warns about _mm512_sqrt_ps's undefined pass-through operand)
    if constexpr (sizeof(V) == 64) return V(_mm512_maskz_sqrt_ps(__mmask16(0xffff), __m512(v)));
#endif
#if defined(__AVX__)
    if constexpr (sizeof(V) == 32) return V(_mm256_sqrt_ps(__m256(v)));
#endif
#if defined(__SSE__)
    if constexpr (sizeof(V) == 16) return V(_mm_sqrt_ps(__m128(v)));
#endif
    V r;
    for (std::size_t l = 0; l < sizeof(V) / sizeof(float); ++l) r[l] = std::sqrt(v[l]);
    return r;
  }
}

/// pow(v, e) of every lane (no vector pow in the C library: lane by lane).
template <class V>
[[gnu::always_inline]] inline V pow(V v, float e) {
  if constexpr (std::is_same_v<V, float>) {
    return std::pow(v, e);
  } else {
    V r;
    for (std::size_t l = 0; l < sizeof(V) / sizeof(float); ++l) r[l] = std::pow(v[l], e);
    return r;
  }
}

template <class V>
[[gnu::always_inline]] inline V max0(V v) {
  return v > 0.0f ? v : V{};
}

template <class V>
[[gnu::always_inline]] inline V abs(V v) {
  return v < 0.0f ? -v : v;
}

}  // namespace solidus::sph::simd
