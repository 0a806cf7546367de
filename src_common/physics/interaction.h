// The per-particle interaction body (PHYSICS.md section 1), the same on every engine.
//   Continuity: drho_a/dt = sum_b m_b v_ab . gradW_ab + D_a
//   Momentum:   dv_a/dt   = -sum_b m_b (P_a + P_b)/(rho_a rho_b) gradW_ab + viscous_a   (+ g, added later)
//   Artificial viscosity (Monaghan): Pi_ab = -alpha c0 mu_ab / rhobar for v_ab.r_ab < 0,
//     mu_ab = h v_ab.r_ab / (r_ab^2 + eta^2); acceleration -sum_b m_b Pi_ab gradW_ab.
//   Laminar (Lo & Shao): sum_b m_b 4 nu r_ab.gradW_ab / ((rho_a + rho_b)(r_ab^2 + eta^2)) v_ab.
//   Non-Newtonian, per-particle apparent viscosity mu (section 2), either the variable-viscosity
//     laminar form sum_b m_b (mu_a + mu_b) r_ab.gradW_ab / (rho_a rho_b (r_ab^2 + eta^2)) v_ab
//     or the stress divergence sum_b m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . gradW_ab, tau = 2 mu Ds.
//     A wall particle carries the viscosity and stress of the fluid particle it faces, and
//     ViscoBoundFactor scales the whole fluid-wall term (0: free slip).
//   Density diffusion D_a = 2 delta h c0 sum_b psi_ab r_ab.gradW_ab / (r_ab^2 + eta^2) V_b with
//     psi_ab = rho_a - rho_b (Molteni-Colagrossi) or rho_a - rho_b - rho^H_ab (Fourtakas),
//     rho^H_ab = rho0 ((1 + rho0 g.r_ab / B)^(1/gamma) - 1).
// The neighbour's velocity and density are one VelRho load, its kind rides with its position,
// its pressure and 1/rho (stored once per step by PressureBody) are one 8-byte load.
// Boundary particles (DBC) only integrate continuity, from fluid neighbours.
// With Grad (runs with fibres) and a non-null grad, the same loop also sums the velocity
// gradient of particle a (velocity_gradient.h).
// Units: SI. r_ab = x_a - x_b, v_ab = v_a - v_b.
#pragma once
#include "core/hd.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"
#include "physics/velocity_gradient.h"
#include "physics/viscous_operator.h"

namespace fsph {

template <class Real> struct InteractionResult {
  Vec3<Real> ace;
  Real arho;
  Real viscdt;
};

template <class Real, class Kernel, int Visco, int Ddt, bool Grad = false>
FIBERSPH_INL InteractionResult<Real> interaction_forces(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                                        const unsigned* cell_begin, const unsigned* cell_end,
                                                        const SphParams<Real>& p, const Kernel& k,
                                                        VelGradSums<Real>* grad = nullptr) {
  const VelRho<Real> qi = v.velrho[i];
  const Vec3<Real> vi = qi.vel;
  const PressInv<Real> ppi = v.press[i];
  const Real rhoi = qi.rho, pri = ppi.p, inv_rhoi = ppi.inv_rho;
  const bool fluid_i = v.kind[i] == kKindFluid;
  Vec3<Real> ace{0, 0, 0};
  Real arho = 0, ddt = 0, viscdt = 0;
  [[maybe_unused]] const Real av_fluid = -p.visco * p.c0 * p.h, av_bound = -p.visco_bound * p.c0 * p.h;
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto& dxd, auto r2d) {
    const bool fluid_j = v.fluid_nb(j);
    if (!fluid_i && !fluid_j) return;  // boundary-boundary pairs do not interact
    const VelRho<Real> qj = v.velrho[j];  // with pc[j] (kind, distance) and press[j]: all this pair loads
    const Real r2 = Real(r2d);
    const Vec3<Real> dx = vcast<Real>(dxd);
    const Real r = pair_sqrt(r2);
    [[maybe_unused]] const Real rhoj = qj.rho;  // not every form reads it
    // One IEEE reciprocal a pair (the costliest arithmetic of the pair with the distance's square
    // root; both by math.h's pair_ forms, the IEEE bits without the GPU's slow-path branch) for
    // all its reciprocals: 1/(r^2 + eta^2), with artificial viscosity 1/rhobar as well, with the cubic
    // kernel 1/r (coincident particles, r = 0, have fac = 0: 1 stands in). 1/rho_b is stored per particle.
    // A wall particle never reads 1/rhobar: its densities stay out, so a neighbour's non-finite
    // density cannot reach its continuity through the shared division.
    constexpr bool kAv = Visco == kViscoArtificial, kInvR = Kernel::kUsesInvR;
    const Real r2e = r2 + p.eta2;
    const Real rsum = kAv && fluid_i ? rhoi + rhoj : Real(1), rr = kInvR && r > Real(0) ? r : Real(1);
    const Real rec = pair_rcp(r2e * rsum * rr);
    const Real q_av = rec * rr;  // 1/((r^2 + eta^2)(rho_a + rho_b)), or 1/(r^2 + eta^2) without AV
    const Real inv_r2e = q_av * rsum;
    // 1/r formed before the kernel's branch on q: 3 fewer sm_90 instructions in the pair than inside it.
    const Real inv_r = rec * r2e * rsum;
    const Real fac = k.fac_with(r, [inv_r] { return inv_r; });
    const Real mj = fluid_j ? p.massfluid : p.massbound;
    const Vec3<Real> dv = vi - qj.vel;
    const Real dvdx = dot(dv, dx);
    if constexpr (Grad) {
      if (grad && grad->uses(fluid_j)) grad->add(mj / rhoj, qj.vel - vi, fac * dx, dx);
    }
    const Real mf = mj * fac;
    arho += mf * dvdx;
    const Real dot_rr2 = dvdx * inv_r2e;
    viscdt = fmax_run(viscdt, fabsr(dot_rr2));  // times h once at the end: the same bits, h > 0
    if (!fluid_i) return;
    const PressInv<Real> ppj = v.press[j];
    const Real inv_rhoj = ppj.inv_rho;
    // Pressure.
    const Real prs = (pri + ppj.p) * inv_rhoi * inv_rhoj;
    [[maybe_unused]] const Real f = -mj * prs * fac;  // acceleration = f * r_ab
    // Viscosity.
    if constexpr (Visco == kViscoArtificial) {  // -m_b (prs + Pi_ab) gradW_ab; Pi_ab = av v.r / (r^2 + eta^2) / rhobar
      const Real pi_ab = dvdx < Real(0) ? (fluid_j ? av_fluid : av_bound) * (Real(2) * dvdx * q_av) : Real(0);
      ace += (-mf * (prs + pi_ab)) * dx;
    } else if constexpr (Visco == kViscoLaminar || Visco == kViscoNnLaminar) {
      ace += f * dx;
      ace += laminar_viscous_pair(dv, fac, r2, mj, laminar_mu_sum_over_rho2<Real, Visco>(v, p, i, j, fluid_j, rhoi, rhoj),
                                 p.eta2);
    } else if constexpr (Visco == kViscoNone) {  // implicit viscosity: solved after the update
      ace += f * dx;
    } else {  // kViscoNnStress
      ace += f * dx;
      const Real* ti = v.tau + 6 * i;
      const Real* tj = fluid_j ? v.tau + 6 * j : ti;
      // A wall carries the stress of the fluid it faces; ViscoBoundFactor scales the whole pair.
      const Real ci = Real(1) / (rhoi * rhoi), cj = fluid_j ? Real(1) / (rhoj * rhoj) : ci;
      const Real wall = fluid_j ? Real(1) : p.nn.visco_bound_factor;
      Real t[6];
      for (int c = 0; c < 6; ++c) t[c] = wall * (ti[c] * ci + tj[c] * cj);
      const Vec3<Real> gw = fac * dx;  // gradW_ab
      ace += mj * Vec3<Real>{t[0] * gw.x + t[3] * gw.y + t[4] * gw.z, t[3] * gw.x + t[1] * gw.y + t[5] * gw.z,
                             t[4] * gw.x + t[5] * gw.y + t[2] * gw.z};
    }
    // Density diffusion: fluid-fluid pairs, and fluid-boundary for the "full" Fourtakas.
    if constexpr (Ddt != kDdtNone) {
      if (fluid_j || Ddt == kDdtFourtakasFull) {
        Real psi = rhoi - rhoj;
        if constexpr (Ddt == kDdtFourtakas || Ddt == kDdtFourtakasFull) {
          psi -= p.eos.rho0 * p.ddt_root(dot(p.ddt_g, dx));
        }
        ddt += psi * fac * r2 * inv_r2e * (mj * inv_rhoj);
      }
    }
  });
  return {ace, arho + p.ddt_coef * ddt, p.h * viscdt};
}

}  // namespace fsph
