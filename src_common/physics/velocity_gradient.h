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

template <class Real, class Kernel>
FIBERSPH_INL Mat3<Real> velocity_gradient(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                          const unsigned* cell_begin, const unsigned* cell_end,
                                          const SphParams<Real>& p, const Kernel& k, bool correct, bool two_d) {
  const Vec3d pi = v.pos[i];
  const Vec3<Real> vi = v.vel[i];
  Mat3<Real> L{}, B{};
  for_each_neighbour(g, cell_begin, cell_end, v.pos, pi, [&](unsigned j, const Vec3d& dxd, double r2d) {
    if (r2d >= double(p.support2) || j == i) return;
    if (correct && v.kind[j] != kKindFluid) return;
    const Vec3<Real> dx = vcast<Real>(dxd);  // x_a - x_b
    const Real fac = k.fac(fsqrt(Real(r2d)));
    const Real vol = (v.kind[j] == kKindFluid ? p.massfluid : p.massbound) / v.rho[j];
    const Real gw[3] = {fac * dx.x, fac * dx.y, fac * dx.z};
    const Real dv[3] = {v.vel[j].x - vi.x, v.vel[j].y - vi.y, v.vel[j].z - vi.z};
    const Real xb[3] = {-dx.x, -dx.y, -dx.z};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        L.m[a][c] += vol * dv[a] * gw[c];
        B.m[a][c] += vol * xb[a] * gw[c];
      }
  });
  if (!correct) return L;
  if (two_d) {
    B.m[1][0] = B.m[1][2] = B.m[0][1] = B.m[2][1] = Real(0);
    B.m[1][1] = Real(1);
  }
  Mat3<Real> Binv;
  if (!invert3(B, Binv)) return L;  // too few neighbours to correct: keep the plain estimate
  Mat3<Real> out{};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d) out.m[a][c] += L.m[a][d] * Binv.m[d][c];
  return out;
}

}  // namespace fsph
