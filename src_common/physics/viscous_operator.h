// The laminar viscous term as a matrix-free operator on a velocity field (PHYSICS.md section 1-2):
//   A(u)_a = sum_b m_b (mu_a + mu_b) r_ab.gradW_ab / (rho_a rho_b (r_ab^2 + eta^2)) (u_a - u_b)   [m/s^2]
// (Lo & Shao's Newtonian form is the case mu = rho nu with (mu_a + mu_b)/(rho_a rho_b) -> 4 nu/(rho_a + rho_b)).
// The interaction applies it to the particle velocities; an implicit solver can apply the same
// operator to any field u (Krylov vector) with the viscosities frozen.
#pragma once
#include <type_traits>

#include "core/hd.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"

namespace fsph {

// One pair's contribution. mu_sum_over_rho2 = (mu_a + mu_b)/(rho_a rho_b) [m^2/s]. The coefficient
// is computed in Real; du (and the result) may be wider: the implicit solve's Krylov vectors are double.
template <class Real, class U>
FIBERSPH_INL Vec3<U> laminar_viscous_pair(Vec3<U> du, Real fac, Real r2, Real mj, Real mu_sum_over_rho2, Real eta2) {
  return U(mj * mu_sum_over_rho2 * fac * r2 / (r2 + eta2)) * du;
}

// The viscosity a wall takes from fluid particle i, times the wall's factor: f mu_i; with
// ViscoBoundPlasticSlipLength the plastic part mu_pl (the consistency, or mu_i where a cap is below
// it) takes its own factor f_p and the yield part mu_i - mu_pl keeps f.
template <class Real>
FIBERSPH_INL Real wall_viscosity(const ParticleView<Real>& v, const SphParams<Real>& p, unsigned i, Real mui) {
  const int ph = p.nn.plastic_wall ? p.nn.phase_of(true, v.mk[i]) : -1;
  if (ph < 0) return mui * p.nn.visco_bound_factor;
  const Real k = p.nn.law[ph].k;
  const Real mupl = k < mui ? k : mui;
  return (mui - mupl) * p.nn.visco_bound_factor + mupl * p.nn.plastic_wall_factor;
}

// (mu_a + mu_b)/(rho_a rho_b) of a pair for the laminar forms. A wall particle takes the
// viscosity of the fluid particle it faces, and ViscoBoundFactor f scales the whole fluid-wall
// term (wall_viscosity, above), as Visco * f does in DualSPHysics' laminar form: f = 0 is a
// free-slip wall, 1 no slip.
// rhoi, rhoj: the densities of the pair (a caller that has loaded them passes them on).
template <class Real, int Visco>
FIBERSPH_INL Real laminar_mu_sum_over_rho2(const ParticleView<Real>& v, const SphParams<Real>& p, unsigned i, unsigned j,
                                           bool fluid_j, Real rhoi, Real rhoj) {
  if constexpr (Visco == kViscoLaminar) {
    return Real(4) * (fluid_j ? p.visco : p.visco_bound) / (rhoi + rhoj);
  } else {
    const Real mui = v.visc[i];
    if (!fluid_j) return Real(2) * wall_viscosity(v, p, i, mui) / (rhoi * rhoj);
    const Real muj = v.visc[j];
    // Harmonic: 4 mu_a mu_b / (mu_a + mu_b), the flux-continuous pair value where mu jumps
    // (a yield surface); geometric 2 sqrt(mu_a mu_b) lies between it and the arithmetic sum; all
    // three are mu_a + mu_b for equal viscosities.
    Real mu_sum = mui + muj;
    if (p.nn.pair_mean == kPairMeanHarmonic) mu_sum = mu_sum > Real(0) ? Real(4) * mui * muj / mu_sum : Real(0);
    else if (p.nn.pair_mean == kPairMeanGeometric) mu_sum = Real(2) * fsqrt(mui * muj);
    return mu_sum / (rhoi * rhoj);
  }
}
template <class Real, int Visco>
FIBERSPH_INL Real laminar_mu_sum_over_rho2(const ParticleView<Real>& v, const SphParams<Real>& p, unsigned i, unsigned j,
                                           bool fluid_j) {
  return laminar_mu_sum_over_rho2<Real, Visco>(v, p, i, j, fluid_j, v.velrho[i].rho, v.velrho[j].rho);
}

// The velocities of the particles themselves, as a field the operator can apply to.
template <class Real> struct VelocityField {
  const VelRho<Real>* velrho;
  FIBERSPH_INL Vec3<Real> operator[](unsigned i) const { return velrho[i].vel; }
};

// u: a field of every particle, u[i] -> Vec3<Real> (VelocityField) or Vec3<double> (a Krylov
// vector); the sum runs in u's precision.
template <class Real, class Kernel, int Visco, class Field>
FIBERSPH_INL auto viscous_operator(unsigned i, const ParticleView<Real>& v, const Field& u, const CellGrid& g,
                                   const unsigned* cell_begin, const unsigned* cell_end, const SphParams<Real>& p,
                                   const Kernel& k) {
  using V = std::decay_t<decltype(u[i])>;
  V acc{0, 0, 0};
  if (v.kind[i] != kKindFluid) return acc;
  const V ui = u[i];
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto&, auto r2d) {
    const bool fluid_j = v.fluid_nb(j);
    const Real r2 = Real(r2d);
    const Real fac = k.fac(fsqrt(r2));
    const Real mj = fluid_j ? p.massfluid : p.massbound;
    acc += laminar_viscous_pair(ui - u[j], fac, r2, mj, laminar_mu_sum_over_rho2<Real, Visco>(v, p, i, j, fluid_j), p.eta2);
  });
  return acc;
}

}  // namespace fsph
