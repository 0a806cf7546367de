// Closures for the fourth-order orientation tensor a4 and its contraction (a4:D)_ij = a4_ijkl D_kl
// (PHYSICS.md section 3). a is the second-order orientation tensor (trace 1), D the strain rate
// [1/s]; a4 is dimensionless. Every closure is written in one basis of fully symmetric tensors,
//   a4 = b1 S(d d) + b2 S(d a) + b3 S(a a) + b4 S(d a2) + b5 S(a a2) + b6 S(a2 a2) + q a (x) a,
// d the identity, a2 = a.a, S() the symmetric part over all index permutations:
//   linear (Hand 1962; Advani & Tucker 1987):  b1 = -3/35, b2 = 6/7     (exact for a = I/3)
//   quadratic (Doi 1981):                      q = 1                    (exact for a = p (x) p)
//   hybrid (Advani & Tucker 1990): (1 - f) linear + f quadratic, f = 1 - 27 det(a)   (exact for both)
//   IBOF (Chung & Kwon 2002, J. Rheol. 46(1):169-194): b3, b4, b6 fitted as complete
//     5th-order polynomials in the invariants II, III of a; b1, b2, b5 from a4:I = a.
// S(.) is not applied to q a (x) a: the quadratic and hybrid closures keep only the pair
// symmetries ij, kl, (ij)(kl); every closure satisfies a4_ijkk = a_ij when tr a = 1.
#pragma once
#include "core/hd.h"
#include "core/math.h"
#include "core/sym_tensor.h"

namespace fsph {

enum class Closure : int { ibof = 0, hybrid = 1, quadratic = 2, linear = 3 };

FIBERSPH_INL const char* closure_name(Closure c) {
  switch (c) {
    case Closure::ibof: return "ibof";
    case Closure::hybrid: return "hybrid";
    case Closure::quadratic: return "quadratic";
    case Closure::linear: return "linear";
  }
  return "?";
}
// Named values as in the case file (closure value="ibof"); false if the name is unknown.
FIBERSPH_INL bool closure_from_name(const char* s, Closure& c) {
  for (int k = 0; k < 4; ++k) {
    const char* n = closure_name(Closure(k));
    int i = 0;
    while (s[i] != '\0' && s[i] == n[i]) ++i;
    if (s[i] == '\0' && n[i] == '\0') { c = Closure(k); return true; }
  }
  return false;
}

// Coefficients of a4 in the basis above.
template <class T> struct A4Basis {
  T b1, b2, b3, b4, b5, b6, q;
};

// b1, b2, b5 that make a4:I = a for any b3, b4, b6 (Chung & Kwon 2002, appendix; Cayley-Hamilton).
FIBERSPH_INL A4Basis<double> ibof_normalised(double b3, double b4, double b6, double ii, double iii) {
  A4Basis<double> c;
  c.b3 = b3; c.b4 = b4; c.b6 = b6; c.q = 0.0;
  c.b1 = 3.0 / 5.0 * (-1.0 / 7.0 + b3 / 5.0 * (1.0 / 7.0 + 4.0 / 7.0 * ii + 8.0 / 3.0 * iii)
                      - b4 * (1.0 / 5.0 - 8.0 / 15.0 * ii - 14.0 / 15.0 * iii)
                      - b6 * (1.0 / 35.0 - 24.0 / 105.0 * iii - 4.0 / 35.0 * ii + 16.0 / 15.0 * ii * iii
                              + 8.0 / 35.0 * ii * ii));
  c.b2 = 6.0 / 7.0 * (1.0 - b3 / 5.0 * (1.0 + 4.0 * ii) + 7.0 / 5.0 * b4 * (1.0 / 6.0 - ii)
                      - b6 * (-1.0 / 5.0 + 2.0 / 3.0 * iii + 4.0 / 5.0 * ii - 8.0 / 5.0 * ii * ii));
  c.b5 = -4.0 / 5.0 * b3 - 7.0 / 5.0 * b4 - 6.0 / 5.0 * b6 * (1.0 - 4.0 / 3.0 * ii);
  return c;
}

// IBOF coefficients: Chung & Kwon (2002), appendix table of the fitted b3, b4, b6, as typed in
// C. L. Tucker's closure code for "Fundamentals of Fiber Orientation" (Hanser 2022) and
// identical digit for digit to fiberoripy (Meyer et al., v1.1). Some public ports differ (e.g.
// b4[20] = -0.160...e0 instead of e10): a4:I = a and the isotropic state hold by construction
// whatever the table, so the tests check the fit against exact affine solutions (shear and
// elongation, lambda = 1), which that error fails by 0.17 in a11. Double always: terms reach 1e3.
// Monomial k (0-based): 1, II, II^2, III, III^2, II III, II^2 III, II III^2, II^3, III^3,
// II^3 III, II^2 III^2, II III^3, II^4, III^4, II^4 III, II^3 III^2, II^2 III^3, II III^4, II^5, III^5.
FIBERSPH_INL A4Basis<double> ibof_basis(double ii, double iii) {
  constexpr double c3[21] = {
      0.24940908165786e+02,  -0.435101153160329e+03, 0.372389335663877e+04,  0.703443657916476e+04,
      0.823995187366106e+06, -0.133931929894245e+06, 0.880683515327916e+06,  -0.991630690741981e+07,
      -0.159392396237307e+05, 0.800970026849796e+07, -0.237010458689252e+07, 0.379010599355267e+08,
      -0.337010820273821e+08, 0.322219416256417e+05, -0.257258805870567e+09, 0.214419090344474e+07,
      -0.449275591851490e+08, -0.213133920223355e+08, 0.157076702372204e+10, -0.232153488525298e+05,
      -0.395769398304473e+10};
  constexpr double c4[21] = {
      -0.497217790110754e+00, 0.234980797511405e+02, -0.391044251397838e+03, 0.153965820593506e+03,
      0.152772950743819e+06, -0.213755248785646e+04, -0.400138947092812e+04, -0.185949305922308e+07,
      0.296004865275814e+04, 0.247717810054366e+07,  0.101013983339062e+06,  0.732341494213578e+07,
      -0.147919027644202e+08, -0.104092072189767e+05, -0.635149929624336e+08, -0.247435106210237e+06,
      -0.902980378929272e+07, 0.724969796807399e+07, 0.487093452892595e+09,  0.138088690964946e+05,
      -0.160162178614234e+10};
  constexpr double c6[21] = {
      0.234146291570999e+02, -0.412048043372534e+03, 0.319553200392089e+04,  0.573259594331015e+04,
      -0.485212803064813e+05, -0.605006113515592e+05, -0.477173740017567e+05, 0.599066486689836e+07,
      -0.110656935176569e+05, -0.460543580680696e+08, 0.203042960322874e+07, -0.556606156734835e+08,
      0.567424911007837e+09, 0.128967058686204e+05,  -0.152752854956514e+10, -0.499321746092534e+07,
      0.132124828143333e+09, -0.162359994620983e+10, 0.792526849882218e+10,  0.466767581292985e+04,
      -0.128050778279459e+11};
  const double i2 = ii * ii, i3 = i2 * ii, i4 = i3 * ii, j2 = iii * iii, j3 = j2 * iii, j4 = j3 * iii;
  const double m[21] = {1.0,      ii,      i2,      iii,     j2,      ii * iii, i2 * iii, ii * j2,  i3,
                        j3,       i3 * iii, i2 * j2, ii * j3, i4,      j4,       i4 * iii, i3 * j2,  i2 * j3,
                        ii * j4,  i4 * ii, j4 * iii};
  double b3 = 0.0, b4 = 0.0, b6 = 0.0;
  for (int k = 0; k < 21; ++k) {
    b3 += c3[k] * m[k];
    b4 += c4[k] * m[k];
    b6 += c6[k] * m[k];
  }
  return ibof_normalised(b3, b4, b6, ii, iii);
}

template <Closure C, class T> FIBERSPH_INL A4Basis<T> closure_basis(const Sym3<T>& a) {
  const T z = T(0);
  const T l1 = T(-3.0 / 35.0), l2 = T(6.0 / 7.0);
  if constexpr (C == Closure::linear) return {l1, l2, z, z, z, z, z};
  else if constexpr (C == Closure::quadratic) return {z, z, z, z, z, z, T(1)};
  else if constexpr (C == Closure::hybrid) {
    const T f = T(1) - T(27) * det(a);
    const T g = T(1) - f;
    return {g * l1, g * l2, z, z, z, z, f};
  } else {
    const A4Basis<double> c = ibof_basis(double(invariant2(a)), double(det(a)));
    return {T(c.b1), T(c.b2), T(c.b3), T(c.b4), T(c.b5), T(c.b6), T(c.q)};
  }
}

// (a4:D)_ij for a4 = the basis expansion c at a (see the header comment for the terms).
// with_sq = false skips the a.a terms (b4 = b5 = b6 = 0).
template <bool with_sq, class T>
FIBERSPH_INL Sym3<T> a4_contract(const A4Basis<T>& c, const Sym3<T>& a, const Sym3<T>& d) {
  const Sym3<T> id = sym3_identity<T>();
  const T trd = trace(d), ad = ddot(a, d);
  const T h = T(1) / T(6), t = T(1) / T(3);
  Sym3<T> r = (c.b1 * t) * (trd * id + T(2) * d);
  r = r + (c.b2 * h) * (ad * id + trd * a + T(2) * sym_mul2(a, d));
  r = r + (c.b3 * t * ad) * a + (T(2) * c.b3 * t) * sym_sandwich(a, d);
  r = r + (c.q * ad) * a;
  if constexpr (with_sq) {
    const Sym3<T> b = sym_sq(a);
    const T bd = ddot(b, d);
    r = r + (c.b4 * h) * (bd * id + trd * b + T(2) * sym_mul2(b, d));
    // a.D.b + b.D.a = 2 sym(a.D.b) since (a.D.b)^T = b.D.a
    r = r + (c.b5 * h) * (bd * a + ad * b + T(4) * sym_triple(a, d, b));
    r = r + (c.b6 * t * bd) * b + (T(2) * c.b6 * t) * sym_sandwich(b, d);
  }
  return r;
}

// a4:D for closure C. IBOF runs in double whatever T is (its coefficients are large).
template <Closure C, class T> FIBERSPH_INL Sym3<T> closure_a4_dot(const Sym3<T>& a, const Sym3<T>& d) {
  if constexpr (C == Closure::ibof) {
    const Sym3<double> ad = scast<double>(a);
    return scast<T>(a4_contract<true>(closure_basis<C>(ad), ad, scast<double>(d)));
  } else {
    return a4_contract<false>(closure_basis<C>(a), a, d);
  }
}

template <class T> FIBERSPH_INL Sym3<T> closure_a4_dot(Closure c, const Sym3<T>& a, const Sym3<T>& d) {
  switch (c) {
    case Closure::hybrid: return closure_a4_dot<Closure::hybrid>(a, d);
    case Closure::quadratic: return closure_a4_dot<Closure::quadratic>(a, d);
    case Closure::linear: return closure_a4_dot<Closure::linear>(a, d);
    default: return closure_a4_dot<Closure::ibof>(a, d);
  }
}

// One component a4_ijkl of the basis expansion: the reference form for tests and tools.
template <class T> FIBERSPH_INL T a4_component(const A4Basis<T>& c, const Sym3<T>& a, int i, int j, int k, int l) {
  const Sym3<T> b = sym_sq(a);
  auto d = [](int p, int q) { return p == q ? T(1) : T(0); };
  // S(x y) for symmetric x, y: (1/6) sum over the 6 ways of splitting ijkl into two pairs, both orders.
  auto s6 = [&](const Sym3<T>& x, const Sym3<T>& y) {
    return (x(i, j) * y(k, l) + y(i, j) * x(k, l) + x(i, k) * y(j, l) + y(i, k) * x(j, l) + x(i, l) * y(j, k) +
            y(i, l) * x(j, k)) / T(6);
  };
  const T sdd = (d(i, j) * d(k, l) + d(i, k) * d(j, l) + d(i, l) * d(j, k)) / T(3);
  const Sym3<T> id = sym3_identity<T>();
  return c.b1 * sdd + c.b2 * s6(id, a) + c.b3 * s6(a, a) + c.b4 * s6(id, b) + c.b5 * s6(a, b) + c.b6 * s6(b, b) +
         c.q * a(i, j) * a(k, l);
}

}  // namespace fsph
