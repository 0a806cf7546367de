// Particle shifting (Lind et al. 2012, as DualSPHysics applies it), PHYSICS.md / CASE_FORMAT.md:
//   dr_a = A h |v_a| dt gradC_a,   gradC_a = sum_b V_b gradW_ab,   A = ShiftCoef (< 0: away from crowding)
// Particles whose divergence of position divr_a = sum_b V_b (x_b - x_a).gradW_ab is below ShiftTFS
// (free surface; about the dimension inside the fluid) are not shifted. Modes: 1 ignores boundary
// neighbours, 2 ignores fixed boundaries, 3 counts every neighbour. Units: m.
#pragma once
#include "core/hd.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"

namespace fsph {

template <class Real> struct ShiftSums {
  Vec3<Real> gradc;
  Real divr;
};

template <class Real, class Kernel>
FIBERSPH_INL ShiftSums<Real> shifting_sums(unsigned i, const ParticleView<Real>& v, const CellGrid& g,
                                           const unsigned* cell_begin, const unsigned* cell_end,
                                           const SphParams<Real>& p, const Kernel& k, int mode) {
  Vec3<Real> gc{0, 0, 0};
  Real divr = 0;
  for_each_neighbour(g, cell_begin, cell_end, v, i, p.support2, [&](unsigned j, const auto& dxd, auto r2d) {
    const std::uint8_t kj = v.kind_nb(j);
    // gradC (the crowding) uses the neighbours the mode allows; divr (the surface test) uses all.
    const bool counts = kj == kKindFluid || mode == 3 || (mode == 2 && kj == kKindMovingBound);
    const Vec3<Real> dx = vcast<Real>(dxd);
    const Real fac = k.fac(fsqrt(Real(r2d)));
    const Real vol = (kj == kKindFluid ? p.massfluid : p.massbound) / v.velrho[j].rho;
    if (counts) gc += (vol * fac) * dx;
    divr += -vol * fac * Real(r2d);  // (x_b - x_a).gradW_ab = -fac r^2
  });
  return {gc, divr};
}

// Displacement of one step for a fluid particle.
template <class Real>
FIBERSPH_INL Vec3d shift_displacement(const ShiftSums<Real>& s, Vec3<Real> vel, Real h, Real coef, Real tfs, double dt) {
  if (tfs > Real(0) && s.divr < tfs) return Vec3d{0, 0, 0};
  const double f = double(coef) * double(h) * double(fsqrt(norm2(vel))) * dt;
  return Vec3d{f * double(s.gradc.x), f * double(s.gradc.y), f * double(s.gradc.z)};
}

}  // namespace fsph
