// Symmetric 3x3 tensor usable on host and device (aggregate, no constructors).
//   Sym3: 6 components stored as xx yy zz xy xz yz, i.e. a11 a22 a33 a12 a13 a23.
//         This order is the snapshot order of "orient" (load_sym3 / store_sym3); keep it.
// Full 3x3 products work on plain row-major arrays m[i][j], so that they apply to the Mat3 of
// physics/velocity_gradient.h (L_ij = dv_i/dx_j) as sym_part(L.m) without core depending on it.
// Double contraction A:B = A_ij B_ij (off-diagonals of a Sym3 count twice).
#pragma once
#include "hd.h"
#include "math.h"

namespace fsph {

template <class T> struct Sym3 {
  T xx, yy, zz, xy, xz, yz;
  FIBERSPH_INL T operator()(int i, int j) const {
    if (i == j) return i == 0 ? xx : (i == 1 ? yy : zz);
    const int s = i + j;  // 1: (0,1), 2: (0,2), 3: (1,2)
    return s == 1 ? xy : (s == 2 ? xz : yz);
  }
};

template <class T> FIBERSPH_INL Sym3<T> sym3_identity() { return {T(1), T(1), T(1), T(0), T(0), T(0)}; }
template <class T> FIBERSPH_INL Sym3<T> sym3_isotropic() {
  const T t = T(1) / T(3);
  return {t, t, t, T(0), T(0), T(0)};
}
// p (x) p: the orientation tensor of a single fibre along p (p need not be unit).
template <class T> FIBERSPH_INL Sym3<T> sym3_outer(T px, T py, T pz) {
  return {px * px, py * py, pz * pz, px * py, px * pz, py * pz};
}

template <class T> FIBERSPH_INL Sym3<T> load_sym3(const T* p) { return {p[0], p[1], p[2], p[3], p[4], p[5]}; }
template <class T> FIBERSPH_INL void store_sym3(const Sym3<T>& s, T* p) {
  p[0] = s.xx; p[1] = s.yy; p[2] = s.zz; p[3] = s.xy; p[4] = s.xz; p[5] = s.yz;
}
template <class U, class T> FIBERSPH_INL Sym3<U> scast(const Sym3<T>& s) {
  return {U(s.xx), U(s.yy), U(s.zz), U(s.xy), U(s.xz), U(s.yz)};
}

template <class T> FIBERSPH_INL Sym3<T> operator+(const Sym3<T>& a, const Sym3<T>& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
template <class T> FIBERSPH_INL Sym3<T> operator-(const Sym3<T>& a, const Sym3<T>& b) {
  return {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
}
template <class T> FIBERSPH_INL Sym3<T> operator*(T s, const Sym3<T>& a) {
  return {s * a.xx, s * a.yy, s * a.zz, s * a.xy, s * a.xz, s * a.yz};
}
template <class T> FIBERSPH_INL T trace(const Sym3<T>& a) { return a.xx + a.yy + a.zz; }
template <class T> FIBERSPH_INL T ddot(const Sym3<T>& a, const Sym3<T>& b) {
  return a.xx * b.xx + a.yy * b.yy + a.zz * b.zz + T(2) * (a.xy * b.xy + a.xz * b.xz + a.yz * b.yz);
}
template <class T> FIBERSPH_INL T det(const Sym3<T>& a) {
  return a.xx * (a.yy * a.zz - a.yz * a.yz) - a.xy * (a.xy * a.zz - a.yz * a.xz) + a.xz * (a.xy * a.yz - a.yy * a.xz);
}
// Second invariant (1/2)((tr a)^2 - a:a).
template <class T> FIBERSPH_INL T invariant2(const Sym3<T>& a) {
  const T t = trace(a);
  return T(0.5) * (t * t - ddot(a, a));
}
template <class T> FIBERSPH_INL T max_abs(const Sym3<T>& a) {
  T m = fabsr(a.xx);
  m = fmax2(m, fabsr(a.yy)); m = fmax2(m, fabsr(a.zz));
  m = fmax2(m, fabsr(a.xy)); m = fmax2(m, fabsr(a.xz)); m = fmax2(m, fabsr(a.yz));
  return m;
}

template <class T> FIBERSPH_INL void sym3_to_array(const Sym3<T>& a, T (&r)[3][3]) {
  r[0][0] = a.xx; r[0][1] = a.xy; r[0][2] = a.xz;
  r[1][0] = a.xy; r[1][1] = a.yy; r[1][2] = a.yz;
  r[2][0] = a.xz; r[2][1] = a.yz; r[2][2] = a.zz;
}
// r = a.b for row-major 3x3 arrays (r must not alias a or b).
template <class T> FIBERSPH_INL void mat3_mul(const T (&a)[3][3], const T (&b)[3][3], T (&r)[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
}
// Symmetric part (M + M^T)/2.
template <class T> FIBERSPH_INL Sym3<T> sym_part(const T (&m)[3][3]) {
  const T h = T(0.5);
  return {m[0][0], m[1][1], m[2][2], h * (m[0][1] + m[1][0]), h * (m[0][2] + m[2][0]), h * (m[1][2] + m[2][1])};
}
// sym(a.b.c) for symmetric a, b, c; a.b.a and a.a are symmetric themselves.
template <class T> FIBERSPH_INL Sym3<T> sym_triple(const Sym3<T>& a, const Sym3<T>& b, const Sym3<T>& c) {
  T am[3][3], bm[3][3], cm[3][3], ab[3][3], abc[3][3];
  sym3_to_array(a, am); sym3_to_array(b, bm); sym3_to_array(c, cm);
  mat3_mul(am, bm, ab);
  mat3_mul(ab, cm, abc);
  return sym_part(abc);
}
// a.b + b.a for symmetric a, b: twice the symmetric part of a.b.
template <class T> FIBERSPH_INL Sym3<T> sym_mul2(const Sym3<T>& a, const Sym3<T>& b) {
  T am[3][3], bm[3][3], ab[3][3];
  sym3_to_array(a, am); sym3_to_array(b, bm);
  mat3_mul(am, bm, ab);
  return T(2) * sym_part(ab);
}
template <class T> FIBERSPH_INL Sym3<T> sym_sandwich(const Sym3<T>& a, const Sym3<T>& b) { return sym_triple(a, b, a); }
template <class T> FIBERSPH_INL Sym3<T> sym_sq(const Sym3<T>& a) { return T(0.5) * sym_mul2(a, a); }

}  // namespace fsph
