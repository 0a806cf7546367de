// Strain rate of a velocity gradient L (L_ij = dv_i/dx_j), PHYSICS.md section 2:
//   D = (L + L^T)/2,  Ds = D - tr(D)/3 I,  gdot = sqrt(2 Ds:Ds)   [1/s]
// In simple shear v = (G y, 0, 0): gdot = G.
#pragma once
#include "core/hd.h"
#include "core/math.h"
#include "physics/velocity_gradient.h"

namespace fsph {

// Symmetric tensor components in the order xx yy zz xy xz yz.
template <class Real> struct StrainRate {
  Real ds[6];  // deviatoric strain rate
  Real gdot;
};

template <class Real> FIBERSPH_INL StrainRate<Real> deviatoric_strain_rate(const Mat3<Real>& L) {
  const Real tr3 = (L.m[0][0] + L.m[1][1] + L.m[2][2]) / Real(3);
  StrainRate<Real> s;
  s.ds[0] = L.m[0][0] - tr3;
  s.ds[1] = L.m[1][1] - tr3;
  s.ds[2] = L.m[2][2] - tr3;
  s.ds[3] = Real(0.5) * (L.m[0][1] + L.m[1][0]);
  s.ds[4] = Real(0.5) * (L.m[0][2] + L.m[2][0]);
  s.ds[5] = Real(0.5) * (L.m[1][2] + L.m[2][1]);
  const Real dd = s.ds[0] * s.ds[0] + s.ds[1] * s.ds[1] + s.ds[2] * s.ds[2] +
                  Real(2) * (s.ds[3] * s.ds[3] + s.ds[4] * s.ds[4] + s.ds[5] * s.ds[5]);
  s.gdot = fsqrt(Real(2) * dd);
  return s;
}

}  // namespace fsph
