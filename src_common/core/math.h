// Overloaded math wrappers that resolve to the right precision on host and device.
#pragma once
#include <cmath>
#include "hd.h"

namespace fsph {
FIBERSPH_INL float  fsqrt(float x)  { return sqrtf(x); }
FIBERSPH_INL double fsqrt(double x) { return sqrt(x); }
// A pair's distance and its one reciprocal (interaction.h). On the GPU these are the fast paths
// nvcc emits for IEEE sqrtf and 1/x (MUFU and one correction), without the range test and branch
// to the slow path that a pair's inputs never take: the same bits on the domain below, 6
// instructions less on a pair's path (sm_90).
// pair_sqrt(x): x a squared distance in support, finite and >= 0. Below 2^-100 (a distance
// under 1e-15 of any unit) it gives 0 on both engines: the pair is coincident (for the cubic
// kernel, fac 0 where sqrtf's tiny r gave a large fac times a distance of 1e-15 or less).
FIBERSPH_INL float pair_sqrt(float x) {
#ifdef __CUDA_ARCH__
  float s;
  asm("rsqrt.approx.ftz.f32 %0, %1;" : "=f"(s) : "f"(x));
  const float y = __fmul_rn(x, s), r = __fmaf_rn(__fmaf_rn(-y, y, x), __fmul_rn(s, 0.5f), y);
#else
  const float r = sqrtf(x);
#endif
  return x < 0x1p-100f ? 0.f : r;
}
// pair_rcp(x): x and 1/x normal (a pair's (r^2 + eta^2) (rho_a + rho_b) r, r >= 2^-50 or 1: for any h
// above about 1e-10 m and densities below 1e38); a non-finite x gives NaN on the GPU (1/inf is 0 in
// IEEE), a density that the check rejects on both engines anyway.
FIBERSPH_INL float pair_rcp(float x) {
#ifdef __CUDA_ARCH__
  float r;
  asm("rcp.approx.ftz.f32 %0, %1;" : "=f"(r) : "f"(x));
  return __fmaf_rn(r, __fmaf_rn(-x, r, 1.f), r);
#else
  return 1.f / x;
#endif
}
FIBERSPH_INL double pair_sqrt(double x) { return sqrt(x); }
FIBERSPH_INL double pair_rcp(double x) { return 1.0 / x; }
FIBERSPH_INL float  fpow(float x, float y)   { return powf(x, y); }
FIBERSPH_INL double fpow(double x, double y) { return pow(x, y); }
FIBERSPH_INL float  fexp(float x)  { return expf(x); }
FIBERSPH_INL double fexp(double x) { return exp(x); }
FIBERSPH_INL float  fexpm1(float x)  { return expm1f(x); }
FIBERSPH_INL double fexpm1(double x) { return expm1(x); }
FIBERSPH_INL float  fabsr(float x)  { return fabsf(x); }
FIBERSPH_INL double fabsr(double x) { return fabs(x); }
FIBERSPH_INL float  ffloor(float x)  { return floorf(x); }
FIBERSPH_INL double ffloor(double x) { return floor(x); }
template <class T> FIBERSPH_INL T fmin2(T a, T b) { return a < b ? a : b; }
template <class T> FIBERSPH_INL T fmax2(T a, T b) { return a > b ? a : b; }
// A running maximum a, never NaN (it starts finite): a NaN b leaves it as it is, on both engines
// (one FMNMX on the GPU where fmax2 takes a compare and a select).
template <class T> FIBERSPH_INL T fmax_run(T a, T b) {
#ifdef __CUDA_ARCH__
  if constexpr (sizeof(T) == sizeof(float)) return fmaxf(a, b);
  else return fmax(a, b);
#else
  return b > a ? b : a;
#endif
}
template <class T> FIBERSPH_INL bool ffinite(T x) { return x == x && x - x == T(0); }
// (1 + x)^a - 1 for one a (the hydrostatic term of density diffusion: x ~ 1e-3). In float,
// |x| < 1e-2 takes the binomial series to x^5, within float rounding of the exact value and several
// times cheaper than powf; its coefficients are formed once (make), so a pair loads them instead
// of forming them again (sm_90: one instruction less on a pair's path, 2-4 registers less). Double
// always calls pow.
template <class Real> struct Pow1pm1;
template <> struct Pow1pm1<float> {
  float a, c2, c3, c4, c5;
  FIBERSPH_INL static Pow1pm1 make(float a) {
    const float c2 = a * (a - 1) / 2, c3 = c2 * (a - 2) / 3, c4 = c3 * (a - 3) / 4, c5 = c4 * (a - 4) / 5;
    return {a, c2, c3, c4, c5};
  }
  FIBERSPH_INL float operator()(float x) const {
    if (fabsf(x) < 1e-2f) return x * (a + x * (c2 + x * (c3 + x * (c4 + x * c5))));
    return powf(1 + x, a) - 1;
  }
};
template <> struct Pow1pm1<double> {
  double a;
  FIBERSPH_INL static Pow1pm1 make(double a) { return {a}; }
  FIBERSPH_INL double operator()(double x) const { return pow(1 + x, a) - 1; }
};
constexpr double kPi = 3.14159265358979323846;
}  // namespace fsph
