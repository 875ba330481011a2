// Arithmetic written once for one lane (float) or four (f4, a GCC and Clang vector
// type that the compilers lower to wasm_simd128 in the browser build and to SSE
// natively). Each operation is the IEEE operation lane by lane, so four lanes give
// the bits that four one-lane runs of the same code give: there is no fused
// multiply-add to change them. The vertex loops run four vertices at a time and
// the last few one at a time, with the same code.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#ifdef __wasm_simd128__
#include <wasm_simd128.h>
#endif

namespace easel {

using f4 = float __attribute__((vector_size(16)));
using i4 = int32_t __attribute__((vector_size(16)));  // a comparison of f4: -1 where true, 0 where false
using f2 = float __attribute__((vector_size(8)));
using d2 = double __attribute__((vector_size(16)));

// x in every lane (T{} + x would turn -0 into +0).
template <class T>
T splat(float x) {
  if constexpr (std::is_arithmetic_v<T>) return T(x);
  else return T{x, x, x, x};
}

inline float sqrt_lanes(float x) { return std::sqrt(x); }
inline f4 sqrt_lanes(f4 x) {
#ifdef __wasm_simd128__
  return f4(wasm_f32x4_sqrt(v128_t(x)));
#else
  return f4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

inline float pow_lanes(float x, float n) { return std::pow(x, n); }
inline f4 pow_lanes(f4 x, float n) {
  return f4{std::pow(x[0], n), std::pow(x[1], n), std::pow(x[2], n), std::pow(x[3], n)};
}

// Round to nearest, half to even (the default rounding mode), and then to int32.
inline float nearest_lanes(float x) { return std::nearbyint(x); }
inline double nearest_lanes(double x) { return std::nearbyint(x); }
inline f4 nearest_lanes(f4 x) {
#ifdef __wasm_simd128__
  return f4(wasm_f32x4_nearest(v128_t(x)));
#else
  return f4{std::nearbyint(x[0]), std::nearbyint(x[1]), std::nearbyint(x[2]), std::nearbyint(x[3])};
#endif
}
template <class T>
int32_t int_lanes(T x) {
  return int32_t(x);
}
inline i4 int_lanes(f4 x) { return __builtin_convertvector(x, i4); }
inline f4 float_lanes(i4 x) { return __builtin_convertvector(x, f4); }
// The low and high halves of four ints in double.
inline d2 widen_low(i4 x) { return __builtin_convertvector(__builtin_shufflevector(x, x, 0, 1), d2); }
inline d2 widen_high(i4 x) { return __builtin_convertvector(__builtin_shufflevector(x, x, 2, 3), d2); }

// `mask ? a : b` in each lane, for a mask made by comparisons.
template <class T>
T select_lanes(bool mask, T a, T b) {
  return mask ? a : b;
}
inline i4 select_lanes(i4 mask, i4 a, i4 b) {
#ifdef __wasm_simd128__
  return i4(wasm_v128_bitselect(v128_t(a), v128_t(b), v128_t(mask)));
#else
  return (mask & a) | (~mask & b);
#endif
}
inline f4 select_lanes(i4 mask, f4 a, f4 b) { return f4(select_lanes(mask, i4(a), i4(b))); }

// `bit` where the mask holds, 0 elsewhere.
inline uint32_t bit_where(bool mask, uint32_t bit) { return mask ? bit : 0; }
inline i4 bit_where(i4 mask, uint32_t bit) { return mask & int32_t(bit); }

inline bool any_lane(bool mask) { return mask; }
inline bool any_lane(i4 mask) {
#ifdef __wasm_simd128__
  return wasm_v128_any_true(v128_t(mask));
#else
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
#endif
}

// glm::max and glm::min in each lane: (x < y) ? y : x and (y < x) ? y : x.
template <class T>
T max_lanes(T x, T y) {
  return select_lanes(x < y, y, x);
}
template <class T>
T min_lanes(T x, T y) {
  return select_lanes(y < x, y, x);
}

// The low and high halves of four floats in double, and back.
inline d2 widen_low(f4 x) { return __builtin_convertvector(__builtin_shufflevector(x, x, 0, 1), d2); }
inline d2 widen_high(f4 x) { return __builtin_convertvector(__builtin_shufflevector(x, x, 2, 3), d2); }
inline f4 narrow(d2 low, d2 high) {
  return __builtin_shufflevector(__builtin_convertvector(low, f2), __builtin_convertvector(high, f2), 0, 1, 2, 3);
}

// Three coordinates, of one vector or of four (one lane each).
template <class T>
struct Vec3 {
  T x, y, z;
};

template <class T>
Vec3<T> splat3(float x, float y, float z) {
  return {splat<T>(x), splat<T>(y), splat<T>(z)};
}
template <class T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
Vec3<T> operator*(T s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
Vec3<T> operator/(const Vec3<T>& a, T s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T>
Vec3<T> operator*(const Vec3<T>& a, T s) {
  return {a.x * s, a.y * s, a.z * s};
}
// In glm's order: (x + y) + z.
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// In glm's order.
template <class T>
Vec3<T> cross(const Vec3<T>& x, const Vec3<T>& y) {
  return {x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y};
}
template <class T, class Mask>
Vec3<T> select3(Mask mask, const Vec3<T>& a, const Vec3<T>& b) {
  return {select_lanes(mask, a.x, b.x), select_lanes(mask, a.y, b.y), select_lanes(mask, a.z, b.z)};
}

// Vertex v of an xyz stream, or vertices v .. v + 3.
template <class T>
Vec3<T> load3(const float* s, uint32_t v);
template <>
inline Vec3<float> load3(const float* s, uint32_t v) {
  return {s[3 * v], s[3 * v + 1], s[3 * v + 2]};
}
// Four vertices are three whole vectors, x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3,
// dealt out to x, y and z by shuffles.
template <>
inline Vec3<f4> load3(const float* s, uint32_t v) {
  f4 q[3];
  std::memcpy(q, s + 3 * v, sizeof q);
  const f4 x01 = __builtin_shufflevector(q[0], q[1], 0, 3, 6, 6), y01 = __builtin_shufflevector(q[0], q[1], 1, 4, 7, 7),
           z01 = __builtin_shufflevector(q[0], q[1], 2, 5, 5, 5);
  return {__builtin_shufflevector(x01, q[2], 0, 1, 2, 5), __builtin_shufflevector(y01, q[2], 0, 1, 2, 6),
          __builtin_shufflevector(z01, q[2], 0, 1, 4, 7)};
}

// Vertex v[k] of an xyz stream in lane k: the corners of one face or of four.
inline Vec3<float> gather3(const float* s, const uint32_t* v, float) { return load3<float>(s, v[0]); }
inline Vec3<f4> gather3(const float* s, const uint32_t* v, f4) {
  const auto lanes = [&](int k) { return f4{s[3 * v[0] + k], s[3 * v[1] + k], s[3 * v[2] + k], s[3 * v[3] + k]}; };
  return {lanes(0), lanes(1), lanes(2)};
}

// Lane k of one vector or of four.
inline Vec3<float> lane(const Vec3<float>& v, int) { return v; }
inline Vec3<float> lane(const Vec3<f4>& v, int k) { return {v.x[k], v.y[k], v.z[k]}; }

inline void store3(float* s, uint32_t v, const Vec3<float>& q) {
  s[3 * v] = q.x;
  s[3 * v + 1] = q.y;
  s[3 * v + 2] = q.z;
}
inline void store3(float* s, uint32_t v, const Vec3<f4>& p) {
  const f4 xy = __builtin_shufflevector(p.x, p.y, 0, 4, 1, 5), yz = __builtin_shufflevector(p.y, p.z, 1, 5, 2, 6),
           zx = __builtin_shufflevector(p.z, p.x, 2, 6, 3, 7);
  const f4 q[3] = {__builtin_shufflevector(xy, p.z, 0, 1, 4, 2), __builtin_shufflevector(yz, p.x, 0, 1, 6, 2),
                   __builtin_shufflevector(zx, p.y, 0, 3, 7, 2)};
  std::memcpy(s + 3 * v, q, sizeof q);
}

// Four vectors with x y z in lanes 0 to 2, one a point, dealt out to the x, y and z
// of four lanes.
inline Vec3<f4> transpose3(const f4 p[4]) {
  const f4 xy01 = __builtin_shufflevector(p[0], p[1], 0, 4, 1, 5),
           xy23 = __builtin_shufflevector(p[2], p[3], 0, 4, 1, 5);
  const f4 z01 = __builtin_shufflevector(p[0], p[1], 2, 6, 3, 7), z23 = __builtin_shufflevector(p[2], p[3], 2, 6, 3, 7);
  return {__builtin_shufflevector(xy01, xy23, 0, 1, 4, 5), __builtin_shufflevector(xy01, xy23, 2, 3, 6, 7),
          __builtin_shufflevector(z01, z23, 0, 1, 4, 5)};
}

// body(lanes, v) for vertices [first, first + count): with lanes an f4 for v .. v + 3
// while four remain, then a float for each of the rest. A body that captures by
// value lets the compiler keep what it captured in registers.
template <class Body>
void for_vertices(uint32_t first, uint32_t count, Body body) {
  const uint32_t end = first + count;
  uint32_t v = first;
  for (; v + 4 <= end; v += 4) body(f4{}, v);
  for (; v < end; ++v) body(float{}, v);
}

}  // namespace easel
