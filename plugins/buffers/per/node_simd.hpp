// What the priority tree repeats most on a node of 16 floats (one 64-byte aligned cache
// line), in SIMD: 4 compares or minimums of 4 lanes and a horizontal step, where scalar
// code is a chain of 16 dependent operations.
#pragma once

#include <cstddef>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace vn::per {

// How many of the 16 floats at `node` are <= u.
inline int count_at_most(const float* node, float u) {
#if defined(__AVX512F__)
  return __builtin_popcount(_mm512_cmp_ps_mask(_mm512_load_ps(node), _mm512_set1_ps(u), _CMP_LE_OQ));
#elif defined(__SSE2__)
  const __m128 limit = _mm_set1_ps(u);
  int count = 0;
  for (int j = 0; j < 16; j += 4)
    count += __builtin_popcount(_mm_movemask_ps(_mm_cmple_ps(_mm_load_ps(node + j), limit)));
  return count;
#else
  int count = 0;
  for (std::size_t j = 0; j < 16; ++j) count += node[j] <= u;
  return count;
#endif
}

#if defined(__SSE2__)
inline float horizontal_min(__m128 a, __m128 b, __m128 c, __m128 d) {
  __m128 m = _mm_min_ps(_mm_min_ps(a, b), _mm_min_ps(c, d));
  m = _mm_min_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm_min_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm_cvtss_f32(m);
}
#endif

// The least of the 16 floats at `node` (no NaN).
inline float node_min(const float* node) {
#if defined(__SSE2__)
  return horizontal_min(_mm_load_ps(node), _mm_load_ps(node + 4), _mm_load_ps(node + 8), _mm_load_ps(node + 12));
#else
  float m = node[0];
  for (std::size_t j = 1; j < 16; ++j) m = node[j] < m ? node[j] : m;
  return m;
#endif
}

// The least of the positive floats at `node`, or +inf when none is.
inline float positive_min(const float* node) {
  constexpr float kNone = std::numeric_limits<float>::infinity();
#if defined(__SSE2__)
  const __m128 zero = _mm_setzero_ps(), none = _mm_set1_ps(kNone);
  auto lanes = [&](int j) {
    const __m128 v = _mm_load_ps(node + j), positive = _mm_cmpgt_ps(v, zero);
    return _mm_or_ps(_mm_and_ps(positive, v), _mm_andnot_ps(positive, none));
  };
  return horizontal_min(lanes(0), lanes(4), lanes(8), lanes(12));
#else
  float m = kNone;
  for (std::size_t j = 0; j < 16; ++j) m = node[j] > 0 && node[j] < m ? node[j] : m;
  return m;
#endif
}

}  // namespace vn::per
