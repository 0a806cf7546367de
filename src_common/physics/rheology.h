// Bingham-Papanastasiou (Herschel-Bulkley-Papanastasiou) apparent viscosity with the fibre
// factor of Ghanbari & Karihaloo (PHYSICS.md section 2). SI units: viscosities Pa s, stresses Pa,
// shear rate 1/s, m in s.
//   mu_pl  = mu_bar ((1 - c) + pi c re^2 / (3 ln(2 re)))              (fibre volume fraction c, aspect ratio re)
//   mu_app = K gdot^(n-1) + tau_y (1 - exp(-m gdot)) / gdot           (n = 1: K = mu_pl, Bingham)
//   tau    = 2 mu_app Ds, gdot = sqrt(2 Ds:Ds)
// In simple shear tau_xy = mu_pl G + tau_y (1 - exp(-m G)); as gdot -> 0, mu_app -> mu_pl + tau_y m.
#pragma once
#include "core/hd.h"
#include "core/math.h"

namespace fsph {

// Ghanbari & Karihaloo factor multiplying the plastic viscosity of the matrix.
FIBERSPH_INL double fibre_viscosity_factor(double c, double re) {
  return (1.0 - c) + kPi * c * re * re / (3.0 * log(2.0 * re));
}

// (1 - exp(-x)) / x without cancellation: series below 1e-4 (error < 1e-17), -expm1(-x)/x above.
template <class Real> FIBERSPH_INL Real one_minus_exp_over_x(Real x) {
  if (x < Real(1e-4)) return Real(1) - x * (Real(0.5) - x * (Real(1) / Real(6) - x * Real(1) / Real(24)));
  return -fexpm1(-x) / x;
}

template <class Real> struct HbpLaw {
  Real k;      // consistency (mu_pl for n = 1), Pa s^n
  Real n;      // flow index (1: Bingham)
  Real tau_y;  // yield stress, Pa
  Real m;      // Papanastasiou exponent, s
  Real mu_max; // cap on the apparent viscosity (<= 0: none), Pa s
  FIBERSPH_INL Real apparent_viscosity(Real gdot) const {
    Real mu = tau_y * m * one_minus_exp_over_x(m * gdot);
    if (n == Real(1)) mu += k;
    else mu += k * fpow(fmax2(gdot, Real(1e-30)), n - Real(1));
    return (mu_max > Real(0) && mu > mu_max) ? mu_max : mu;
  }
};

}  // namespace fsph
