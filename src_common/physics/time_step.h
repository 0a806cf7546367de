// Variable time step (PHYSICS.md section 1):
//   dt = min(CFL min(dt_f, dt_cv), dt_visc)
//   dt_f  = min_a sqrt(h/|f_a|),  dt_cv = h / (c0 + max_ab |h v_ab.r_ab/(r_ab^2+eta^2)|),
//   dt_visc = C_visc h^2 / max_a nu_a  (physical viscosity only; C_visc = 0.125, Morris 1997).
#pragma once
#include <limits>

#include "core/hd.h"
#include "core/math.h"

namespace fsph {

enum DtLimit : int { kDtForce = 0, kDtCourant = 1, kDtViscous = 2, kDtFixed = 3, kDtMinClamp = 4 };

struct DtChoice {
  double dt;
  int limit;  // DtLimit that decided it
};

FIBERSPH_INL DtChoice choose_dt(double h, double cfl, double c0, double max_ace, double max_viscdt, double max_nu,
                                double c_visc) {
  const double inf = 1e300;
  const double dt_f = max_ace > 0 ? fsqrt(h / max_ace) : inf;
  const double dt_cv = h / (c0 + max_viscdt);
  const double dt_visc = max_nu > 0 ? c_visc * h * h / max_nu : inf;
  const double dt_fc = cfl * fmin2(dt_f, dt_cv);
  if (dt_visc < dt_fc) return {dt_visc, kDtViscous};
  return {dt_fc, dt_f < dt_cv ? int(kDtForce) : int(kDtCourant)};
}

}  // namespace fsph
