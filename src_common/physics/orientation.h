// Folgar-Tucker fibre orientation (PHYSICS.md section 3; the paper's eq. (4)):
//   da/dt = W.a - a.W + lambda (D.a + a.D - 2 a4:D) + 2 C_I gdot (I - 3 a)        [1/s]
//   L_ij = dv_i/dx_j [1/s], W = (L - L^T)/2, D = (L + L^T)/2, gdot = sqrt(2 D:D),
//   lambda = (r_e^2 - 1)/(r_e^2 + 1) (r_e = length/diameter), C_I >= 0 the interaction
//   coefficient, a4 from a closure (closures.h). a is the material derivative: SPH is Lagrangian.
// Sign: in simple shear v = (G y, 0, 0) a fibre along y (a = e2 (x) e2) starts with
//   da12/dt = G (1 + lambda)/2 > 0: it tilts toward +x (Jeffery 1922).
// restore_orientation() is the correction that keeps a physical (trace 1, eigenvalues in
// [0, 1]) after an integration step; engines apply it identically and count its corrections.
#pragma once
#include "core/eigen_sym3.h"
#include "core/hd.h"
#include "core/math.h"
#include "core/sym_tensor.h"
#include "physics/closures.h"
#include "physics/velocity_gradient.h"  // Mat3: L.m[i][j] = dv_i/dx_j

namespace fsph {

template <class Real> struct FolgarTuckerParams {
  Real lambda;  // shape factor (r_e^2 - 1)/(r_e^2 + 1)
  Real ci;      // interaction coefficient C_I
  FIBERSPH_INL static FolgarTuckerParams make(double aspect, double ci) {
    const double r2 = aspect * aspect;
    return {Real((r2 - 1.0) / (r2 + 1.0)), Real(ci)};
  }
};

// Jeffery period of a fibre of aspect ratio r_e in simple shear of rate G: 2 pi (r_e + 1/r_e)/G.
FIBERSPH_INL double jeffery_period(double aspect, double shear_rate) {
  return 2.0 * kPi * (aspect + 1.0 / aspect) / shear_rate;
}

template <Closure C, class Real>
FIBERSPH_INL Sym3<Real> folgar_tucker_rhs(const Sym3<Real>& a, const Mat3<Real>& l, const FolgarTuckerParams<Real>& p) {
  const Sym3<Real> d = sym_part(l.m);
  Real am[3][3], w[3][3], wa[3][3];
  sym3_to_array(a, am);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w[i][j] = Real(0.5) * (l.m[i][j] - l.m[j][i]);
  mat3_mul(w, am, wa);
  // W.a - a.W = W.a + (W.a)^T because W^T = -W and a^T = a.
  const Sym3<Real> rot = Real(2) * sym_part(wa);
  const Sym3<Real> stretch = sym_mul2(a, d) - Real(2) * closure_a4_dot<C>(a, d);
  Sym3<Real> r = rot + p.lambda * stretch;
  if (p.ci != Real(0)) {
    const Real gdot = fsqrt(Real(2) * ddot(d, d));
    r = r + (Real(2) * p.ci * gdot) * (sym3_identity<Real>() - Real(3) * a);
  }
  return r;
}

template <class Real>
FIBERSPH_INL Sym3<Real> folgar_tucker_rhs(Closure c, const Sym3<Real>& a, const Mat3<Real>& l,
                                          const FolgarTuckerParams<Real>& p) {
  switch (c) {
    case Closure::hybrid: return folgar_tucker_rhs<Closure::hybrid>(a, l, p);
    case Closure::quadratic: return folgar_tucker_rhs<Closure::quadratic>(a, l, p);
    case Closure::linear: return folgar_tucker_rhs<Closure::linear>(a, l, p);
    default: return folgar_tucker_rhs<Closure::ibof>(a, l, p);
  }
}

// Deviation below which restore_orientation() corrects silently (round-off, not a correction).
template <class Real> FIBERSPH_INL double orientation_tolerance() { return sizeof(Real) < 8 ? 1e-5 : 1e-12; }

// Restores a physical orientation state in place, in double: trace re-normalised to 1;
// negative eigenvalues clipped to 0 and the rest re-normalised (so all lie in [0, 1]).
// A non-finite or non-positive-trace state becomes isotropic. The eigen-decomposition runs only
// when a principal minor is negative (a is positive semi-definite iff all 7 are >= 0).
// Returns true when the state was corrected by more than tol (trace or eigenvalue off by
// more than tol): that is what engines count.
template <class Real>
FIBERSPH_INL bool restore_orientation(Sym3<Real>& a, double tol = orientation_tolerance<Real>()) {
  Sym3<double> s = scast<double>(a);
  const double tr = trace(s);
  if (!(tr > 0.0) || !ffinite(tr) || !ffinite(max_abs(s))) {
    a = sym3_isotropic<Real>();
    return true;
  }
  bool corrected = fabs(tr - 1.0) > tol;
  s = (1.0 / tr) * s;
  const bool psd = s.xx >= 0.0 && s.yy >= 0.0 && s.zz >= 0.0 && s.xx * s.yy - s.xy * s.xy >= 0.0 &&
                   s.xx * s.zz - s.xz * s.xz >= 0.0 && s.yy * s.zz - s.yz * s.yz >= 0.0 && det(s) >= 0.0;
  if (!psd) {
    EigenSym3 e = eigen_sym3(s);
    if (e.w[2] < -tol) corrected = true;
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      e.w[k] = fmax2(e.w[k], 0.0);
      sum += e.w[k];
    }
    for (int k = 0; k < 3; ++k) e.w[k] /= sum;  // sum >= w[0] >= 1/3 after the trace scaling
    s = sym3_from_eigen(e);
  }
  a = scast<Real>(s);
  return corrected;
}

// One integration stage of the orientation, restored afterwards: out = restore(base + h da/dt).
// The flow's own scheme (PHYSICS.md section 1) picks base and h: Verlet a+ = a- + 2 dt da/dt
// (a + dt da/dt on its Euler steps); Symplectic a^ = a + dt/2 da/dt, a+ = a + dt da/dt^.
// Returns whether restore_orientation() corrected the state (what engines count).
template <class Real>
FIBERSPH_INL bool advance_orientation(const Sym3<Real>& base, const Sym3<Real>& rate, double h, Sym3<Real>& out) {
  out = base + Real(h) * rate;
  return restore_orientation(out);
}

}  // namespace fsph
