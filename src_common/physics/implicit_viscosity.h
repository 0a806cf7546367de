// Per-particle pieces of the implicit (backward-Euler) viscous term. Over an update of span theta
// the fluid velocities solve
//   M v = v*,   M = I - theta A,
// A the laminar viscous operator of viscous_operator.h with the viscosity frozen, v* the velocity
// updated without the viscous term; wall particles enter A with their own velocity (Dirichlet
// values). Written as A(u)_a = sum_b c_ab (u_a - u_b) with c_ab = m_b (mu_a + mu_b) fac r^2 /
// (rho_a rho_b (r^2 + eta^2)) <= 0 (fac <= 0 for both kernels), M restricted to the fluid has
// M_aa = 1 - theta sum_b c_ab >= 1 and M_ab = theta c_ab: symmetric (c_ab = c_ba for one fluid
// mass), positive definite (M >= I) and diagonally dominant, so conjugate gradients applies, and
// |M^-1 r| <= |r|: a residual r bounds the velocity error directly. Units: c [1/s], theta [s].
#pragma once
#include "core/hd.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"
#include "physics/viscous_operator.h"

namespace fsph {

// sum_b c_ab over every neighbour: the diagonal of A (<= 0; 0 for a wall particle), summed in Acc.
// The same pair expression as the operator, so that it equals A(e_a)_a (summed in Acc) to the bit.
template <class Real, class Kernel, int Visco, class Acc = Real>
FIBERSPH_INL Acc viscous_operator_diagonal(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                          const unsigned* cell_begin, const unsigned* cell_end,
                                          const SphParams<Real>& p, const Kernel& k) {
  Acc d = 0;
  if (v.kind[i] != kKindFluid) return d;
  const Vec3<Acc> e{1, 0, 0};
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto&, auto r2d) {
    const bool fluid_j = v.fluid_nb(j);
    const Real r2 = Real(r2d);
    const Real fac = k.fac(fsqrt(r2));
    const Real mj = fluid_j ? p.massfluid : p.massbound;
    d += laminar_viscous_pair(e, fac, r2, mj, laminar_mu_sum_over_rho2<Real, Visco>(v, p, i, j, fluid_j), p.eta2).x;
  });
  return d;
}

// (M u)_a = u_a - theta A(u)_a for a fluid particle, 0 for a wall particle, in the precision S of
// u. u holds every particle: the velocities (walls at their velocity) for a residual, or a Krylov
// vector with zero wall entries for the fluid block alone (Field: viscous_operator's u).
template <class Real, class Kernel, int Visco, class Field, class S>
FIBERSPH_INL Vec3<S> implicit_matrix_apply(unsigned i, const ParticleView<Real>& v, const Field& u, const CellGrid& g,
                                          const unsigned* cell_begin, const unsigned* cell_end,
                                          const SphParams<Real>& p, const Kernel& k, S theta) {
  if (v.kind[i] != kKindFluid) return Vec3<S>{0, 0, 0};
  const Vec3<S> au = viscous_operator<Real, Kernel, Visco>(i, v, u, g, cell_begin, cell_end, p, k);
  return u[i] - theta * au;
}

}  // namespace fsph
