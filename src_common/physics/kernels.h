// SPH kernels with support 2h, normalised in 2-D and 3-D (PHYSICS.md section 1).
//   q = r/h.
//   Cubic spline (Monaghan & Lattanzio 1985):
//     W = a (1 - 1.5 q^2 + 0.75 q^3) for q < 1,  a 0.25 (2 - q)^3 for 1 <= q < 2,
//     a = 10/(7 pi h^2) (2-D), 1/(pi h^3) (3-D).
//   Wendland C2 (DualSPHysics "Wendland"):
//     W = a (1 - q/2)^4 (2 q + 1) for q < 2,  a = 7/(4 pi h^2) (2-D), 21/(16 pi h^3) (3-D).
// gradW_ab = fac(r) * r_ab with r_ab = x_a - x_b; fac = (dW/dr)/r (units 1/m^(dim+2)).
#pragma once
#include "core/hd.h"
#include "core/math.h"

namespace fsph {

// fac_with(r, inv_r) is fac with 1/r from inv_r(), called only where the kernel needs it: a pair
// loop hands in 1/r from the division it shares with its other reciprocals (kUsesInvR: whether the
// kernel ever reads it). The gradient's constants are products formed once, in double.
template <class Real> struct CubicKernel {
  static constexpr bool kUsesInvR = true;
  Real h, inv_h, a;  // a: normalisation
  Real g_in, g_out;  // a / h^2 and a / h: fac's factors inside and outside q = 1
  FIBERSPH_INL static CubicKernel make(double h, int dim) {
    const double a = dim == 2 ? 10.0 / (7.0 * kPi * h * h) : 1.0 / (kPi * h * h * h);
    return {Real(h), Real(1.0 / h), Real(a), Real(a / (h * h)), Real(a / h)};
  }
  FIBERSPH_INL Real w(Real r) const {
    const Real q = r * inv_h;
    if (q < Real(1)) return a * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    if (q < Real(2)) { const Real t = Real(2) - q; return a * Real(0.25) * t * t * t; }
    return Real(0);
  }
  // dW/dr = a/h * (-3 q + 2.25 q^2) for q < 1, a/h * (-0.75 (2-q)^2) otherwise; inside q < 1
  // the 1/r cancels (dW/dr / r = a/h^2 (-3 + 2.25 q)), which saves the pair a division.
  // Alone, 1/r costs a division.
  FIBERSPH_INL Real fac(Real r) const { return fac_with(r, [r] { return Real(1) / r; }); }
  // Both sides formed and selected (most pairs lie beyond q = 1 and need 1/r anyway): no branch and
  // no convergence barrier in the GPU's pair body.
  template <class InvR> FIBERSPH_INL Real fac_with(Real r, const InvR& inv_r) const {
    const Real q = r * inv_h;
    const Real in = g_in * (Real(-3) + Real(2.25) * q);
    const Real out = g_out * (Real(-0.75) * (Real(2) - q) * (Real(2) - q)) * inv_r();
    return q >= Real(2) || r <= Real(0) ? Real(0) : (q < Real(1) ? in : out);
  }
};

template <class Real> struct WendlandKernel {
  static constexpr bool kUsesInvR = false;
  Real h, inv_h, a;
  Real g;           // -5 a / h^2
  Real half_inv_h;  // inv_h / 2 exactly, so r * half_inv_h is q / 2 to the bit
  FIBERSPH_INL static WendlandKernel make(double h, int dim) {
    const double a = dim == 2 ? 7.0 / (4.0 * kPi * h * h) : 21.0 / (16.0 * kPi * h * h * h);
    return {Real(h), Real(1.0 / h), Real(a), Real(-5.0 * a / (h * h)), Real(1.0 / h) * Real(0.5)};
  }
  FIBERSPH_INL Real w(Real r) const {
    const Real q = r * inv_h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    return a * t * t * t * t * (Real(2) * q + Real(1));
  }
  // dW/dr = a/h * (-5 q (1 - q/2)^3), so fac = -5 a (1 - q/2)^3 / h^2: finite at r = 0.
  // Beyond q = 2, t <= 0 is clamped to 0 (one max instead of a compare and a select): fac is then
  // -0, which leaves every sum it enters as +0 would.
  // 1 - q/2 as 1 - r half_inv_h: the same bits as 1 - 0.5 (r inv_h) (halving is exact), without
  // the register the constant 0.5 took on the GPU.
  template <class InvR> FIBERSPH_INL Real fac_with(Real r, const InvR&) const {
    const Real t = fmax_run(Real(0), Real(1) - r * half_inv_h);
    return g * (t * t * t);
  }
  FIBERSPH_INL Real fac(Real r) const { return fac_with(r, [] { return Real(0); }); }
};

}  // namespace fsph
