// Tait equation of state (PHYSICS.md section 1):
//   P = B ((rho/rho0)^gamma - 1),  B = c0^2 rho0 / gamma   [Pa]
// and its inverse rho(P) = rho0 (1 + P/B)^(1/gamma), used for hydrostatic initial density.
#pragma once
#include "core/hd.h"
#include "core/math.h"

namespace fsph {

template <class Real> struct TaitEos {
  Real rho0, b, gamma;
  FIBERSPH_INL Real pressure(Real rho) const { return b * (fpow(rho / rho0, gamma) - Real(1)); }
  FIBERSPH_INL Real density(Real p) const { return rho0 * fpow(Real(1) + p / b, Real(1) / gamma); }
  // Speed of sound at density rho: c^2 = dP/drho = c0^2 (rho/rho0)^(gamma-1).
  FIBERSPH_INL Real sound_speed2(Real rho) const { return b * gamma / rho0 * fpow(rho / rho0, gamma - Real(1)); }
};

}  // namespace fsph
