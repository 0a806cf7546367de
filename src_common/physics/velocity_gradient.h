// Velocity gradient of a particle (PHYSICS.md section 2):
//   L_a = sum_b V_b (v_b - v_a) (x) gradW_ab,  V_b = m_b / rho_b,  L_ij = dv_i/dx_j,
// optionally with the kernel-gradient correction L_a <- L_a B_a, B_a = (sum_b V_b (x_b - x_a) (x) gradW_ab)^-1,
// which makes L exact for linear fields also where the kernel support is truncated (free surface).
// Uncorrected, boundary neighbours contribute with their (wall) velocity; that flattens the
// field inside the wall and underestimates the shear next to it. Corrected, only fluid
// neighbours are used (the correction restores consistency where the wall cuts the support),
// which makes the wall shear exact for a linear profile. In 2-D (x-z plane) the y row and
// column of the correction matrix are set to identity.
#pragma once
#include "core/hd.h"
#include "core/vec3.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"

namespace fsph {

template <class Real> struct Mat3 {
  Real m[3][3];
};

// Inverse by cofactors; returns false (and leaves out untouched) for a near-singular matrix.
template <class Real> FIBERSPH_INL bool invert3(const Mat3<Real>& a, Mat3<Real>& out) {
  const Real (&m)[3][3] = a.m;
  const Real c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  const Real c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  const Real c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const Real det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  if (!(fabsr(det) > Real(1e-6))) return false;  // B is O(1) by construction: 1e-6 means degenerate
  const Real inv = Real(1) / det;
  out.m[0][0] = c00 * inv;
  out.m[1][0] = c01 * inv;
  out.m[2][0] = c02 * inv;
  out.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * inv;
  out.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * inv;
  out.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * inv;
  out.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * inv;
  out.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * inv;
  out.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * inv;
  return true;
}

// The neighbour sums of L and B, shared by velocity_gradient() and by the interaction loop,
// which accumulates them alongside the forces in runs with fibres (one neighbour loop, not two).
template <class Real> struct VelGradSums {
  Mat3<Real> L, B;
  bool correct;
  FIBERSPH_INL explicit VelGradSums(bool corrected) : L{}, B{}, correct(corrected) {}
  // Neighbour b of a takes part (the corrected form uses fluid neighbours only).
  FIBERSPH_INL bool uses(bool fluid_b) const { return fluid_b || !correct; }
  // vol = V_b, dv = v_b - v_a, gw = gradW_ab, dx = x_a - x_b.
  FIBERSPH_INL void add(Real vol, const Vec3<Real>& dv, const Vec3<Real>& gw, const Vec3<Real>& dx) {
    const Real d[3] = {vol * dv.x, vol * dv.y, vol * dv.z};
    const Real g[3] = {gw.x, gw.y, gw.z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) L.m[r][c] += d[r] * g[c];
    if (!correct) return;
    const Real xb[3] = {-vol * dx.x, -vol * dx.y, -vol * dx.z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) B.m[r][c] += xb[r] * g[c];
  }
  FIBERSPH_INL Mat3<Real> result(bool two_d) const {
    if (!correct) return L;
    Mat3<Real> b = B;
    if (two_d) {
      b.m[1][0] = b.m[1][2] = b.m[0][1] = b.m[2][1] = Real(0);
      b.m[1][1] = Real(1);
    }
    Mat3<Real> binv;
    if (!invert3(b, binv)) return L;  // too few neighbours to correct: keep the plain estimate
    Mat3<Real> out{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) out.m[r][c] += L.m[r][d] * binv.m[d][c];
    return out;
  }
};

template <class Real, class Kernel>
FIBERSPH_INL Mat3<Real> velocity_gradient(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                          const unsigned* cell_begin, const unsigned* cell_end,
                                          const SphParams<Real>& p, const Kernel& k, bool correct, bool two_d) {
  const Vec3<Real> vi = v.velrho[i].vel;
  VelGradSums<Real> sums(correct);
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto& dxd, auto r2d) {
    const bool fluid_j = v.fluid_nb(j);
    if (!sums.uses(fluid_j)) return;
    const VelRho<Real> qj = v.velrho[j];
    const Vec3<Real> dx = vcast<Real>(dxd);  // x_a - x_b
    const Real fac = k.fac(fsqrt(Real(r2d)));
    const Real vol = (fluid_j ? p.massfluid : p.massbound) / qj.rho;
    sums.add(vol, qj.vel - vi, fac * dx, dx);
  });
  return sums.result(two_d);
}

}  // namespace fsph
