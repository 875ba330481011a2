// Values drawn from the fuzzer's bytes that the targets share: floats that are
// often special (NaN, infinities, the extremes, signed zeros, a denormal, values
// just past 1) and otherwise anything, or mostly plain and now and then special.
#pragma once
#include <fuzzer/FuzzedDataProvider.h>

#include <cfloat>
#include <cmath>

namespace fuzz {

inline float any_float(FuzzedDataProvider& in) {
  const float kSpecial[] = {NAN,  INFINITY, -INFINITY, FLT_MAX, -FLT_MAX,   1e30f,  -1e30f, 1e-40f,
                            0.0f, -0.0f,    0.5f,      1.0f,    1.0000001f, -1e-7f, 2.0f};
  if (in.ConsumeBool()) return in.PickValueInArray(kSpecial);
  return in.ConsumeFloatingPoint<float>();
}

// In [lo, hi] fifteen times in sixteen, where a caller with sense would stay.
inline float some_float(FuzzedDataProvider& in, float lo, float hi) {
  if (in.ConsumeIntegralInRange(0, 15) == 0) return any_float(in);
  return in.ConsumeFloatingPointInRange(lo, hi);
}

}  // namespace fuzz
