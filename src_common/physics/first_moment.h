// First-moment correction of the laminar viscous operator (NNViscousFirstMoment, PHYSICS.md
// section 2). For a linear velocity field u_b - u_a = L_a (x_b - x_a) the operator of
// viscous_operator.h gives, with the pair viscosity of a's own mu_a,
//   A(u)_a = sum_b c_ab (u_a - u_b) = -L_a m_a,   m_a = sum_b c_ab (x_b - x_a)   [m/s]
// (c_ab = m_b 2 mu_a fac w / (rho_a rho_b), w = r^2/(r^2 + eta^2)): zero on a regular lattice, not
// where the neighbours are not symmetric about a. Sliding particle rows are displaced by ~5e-3 dp,
// and this error alone swings the Bingham plug half-width by -1.7 to +1.2 %
// (bench/results/bingham_poiseuille_study.md); adding +L_a m_a removes it. L_a is the velocity
// gradient the apparent viscosity uses. Added to the explicit acceleration, so the implicit
// solve's matrix stays symmetric; the term is lagged over an update (|m_a| / nu_a ~ 1e-2 / dp: on
// every resolved wavelength the implicit diffusion dominates it).
#pragma once
#include "core/hd.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"
#include "physics/velocity_gradient.h"
#include "physics/viscous_operator.h"

namespace fsph {

// m_a of a fluid particle: the walls enter as in the operator (ViscoBoundFactor f scales them).
template <class Real, class Kernel>
FIBERSPH_INL Vec3<Real> laminar_first_moment(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                             const unsigned* cell_begin, const unsigned* cell_end,
                                             const SphParams<Real>& p, const Kernel& k) {
  Vec3<Real> m{0, 0, 0};
  const Real two_mu = Real(2) * v.visc[i];
  const Real two_mu_wall = Real(2) * wall_viscosity(v, p, i, v.visc[i]);
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto& dxd, auto r2d) {
    const bool fluid_j = v.fluid_nb(j);
    const Real r2 = Real(r2d);
    const Real mj = fluid_j ? p.massfluid : p.massbound;
    // The operator's pair term with a's viscosity on both sides, applied to x_b - x_a (dxd = x_a - x_b).
    m += laminar_viscous_pair(Real(-1) * vcast<Real>(dxd), k.fac(fsqrt(r2)), r2, mj, (fluid_j ? two_mu : two_mu_wall) / (v.velrho[i].rho * v.velrho[j].rho),
                              p.eta2);
  });
  return m;
}

// The correction +L_a m_a [m/s^2] of a non-Newtonian fluid particle (zero elsewhere).
template <class Real, class Kernel>
FIBERSPH_INL Vec3<Real> laminar_first_moment_acc(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                                 const unsigned* cell_begin, const unsigned* cell_end,
                                                 const SphParams<Real>& p, const Kernel& k) {
  if (p.nn.phase_of(v.kind[i] == kKindFluid, v.mk[i]) < 0) return {0, 0, 0};
  const Mat3<Real> L = velocity_gradient<Real, Kernel>(i, v, g, cell_begin, cell_end, p, k, p.nn.vgrad_correction != 0,
                                                       p.nn.two_d != 0);
  const Vec3<Real> m = laminar_first_moment<Real, Kernel>(i, v, g, cell_begin, cell_end, p, k);
  return {L.m[0][0] * m.x + L.m[0][1] * m.y + L.m[0][2] * m.z, L.m[1][0] * m.x + L.m[1][1] * m.y + L.m[1][2] * m.z,
          L.m[2][0] * m.x + L.m[2][1] * m.y + L.m[2][2] * m.z};
}

}  // namespace fsph
