// Loop bodies of a time step: one particle each, called as body(i) by the CPU engine's
// OpenMP loops and by the GPU engine's kernels alike. They hold only plain values and
// pointers, and every formula they apply lives in src_common/physics.
#pragma once
#include <type_traits>

#include "neighbours/cell_grid.h"
#include "physics/first_moment.h"
#include "physics/integrators.h"
#include "physics/interaction.h"
#include "physics/orientation.h"
#include "physics/particle_checks.h"
#include "physics/shifting.h"
#include "physics/strain_rate.h"
#include "physics/velocity_gradient.h"
#include "solver/state_arrays.h"

namespace fsph {

// What a body with a neighbour loop needs besides the arrays: cells, constants, kernel.
template <class Real, class Kernel> struct Neighbours {
  CellGrid grid;
  const unsigned* cell_begin;
  const unsigned* cell_end;
  SphParams<Real> p;
  Kernel k;
};

// Single precision: every particle's position relative to its cell, and its kind, after each sort.
template <class Real> struct CellPosBody {
  StateArrays<Real> a;
  CellGrid g;
  FIBERSPH_INL void operator()(unsigned i) const { a.pc[i] = g.cell_pos(a.pos[i], a.kind[i]); }
};

// The same in the cells of the last sort (SymplecticSorts 1, before the predictor).
template <class Real> struct CellKeepBody {
  StateArrays<Real> a;
  CellGrid g;
  FIBERSPH_INL void operator()(unsigned i) const { a.pc[i] = g.cell_pos_in(a.pos[i], a.pc[i].cell(), a.kind[i]); }
};

template <class Real> struct PressureBody {
  StateArrays<Real> a;
  TaitEos<Real> eos;
  FIBERSPH_INL void operator()(unsigned i) const {
    const Real rho = a.velrho[i].rho;
    a.press[i] = {eos.pressure(rho), Real(1) / rho};
  }
};

// Grad (runs with fibres): also the velocity gradient of every fibre particle, into a.vgrad.
template <class Real, class Kernel, int Visco, int Ddt, bool Grad> struct InteractionBody {
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  FIBERSPH_INL void operator()(unsigned i) const {
    VelGradSums<Real> g(nb.p.orient.vgrad_correction != 0);
    const bool fibre = Grad && nb.p.orient.fibre_of(a.kind[i] == kKindFluid, a.mk[i]) >= 0;
    const InteractionResult<Real> r = interaction_forces<Real, Kernel, Visco, Ddt, Grad>(
        i, a.view(), nb.grid, nb.cell_begin, nb.cell_end, nb.p, nb.k, fibre ? &g : nullptr);
    if constexpr (Grad) {
      if (fibre) a.vgrad[i] = g.result(nb.p.orient.two_d != 0);
    }
    Vec3<Real> ace = a.kind[i] == kKindFluid ? r.ace + nb.p.gravity : r.ace;
#ifndef __CUDACC__  // CPU only for now: make_gpu_engine refuses it (no device parity yet)
    if (nb.p.nn.first_moment)  // explicit also with implicit viscosity: the solve keeps a symmetric matrix
      ace += laminar_first_moment_acc<Real, Kernel>(i, a.view(), nb.grid, nb.cell_begin, nb.cell_end, nb.p, nb.k);
#endif
#if defined(__CUDA_ARCH__) && defined(FIBERSPH_BENCH_SCAN_TWICE)
    // Benchmark diagnostic (bench/diag_variants.txt), never a default: the neighbour scan once more with a
    // trivial pair body, so that its time minus the default's is the scan's share. i goes through an
    // opaque move, or the compiler could merge the two loops; the sum enters as 0 * s (kept: no fast-math).
    unsigned i2;
    asm volatile("mov.u32 %0, %1;" : "=r"(i2) : "r"(i));
    float s = 0;
    for_each_neighbour(nb.grid, nb.cell_begin, nb.cell_end, a.view(), i2, nb.p.support2,
                       [&](unsigned, const auto&, auto r2) { s += float(r2); });
    ace.x += Real(0) * Real(s);
#endif
    a.ace[i] = ace;
    a.arho[i] = r.arho;
    a.viscdt[i] = r.viscdt;
  }
};

// Terms of the time-step reductions (Backend::max_over). A non-finite rate excludes its
// particle after the step; it must not decide dt.
template <class Real> struct FluidAce2 {  // |dv/dt|^2 of fluid particles, 0 elsewhere
  StateArrays<Real> a;
  FIBERSPH_INL Real operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) return Real(0);
    const Real q = norm2(a.ace[i]);
    return ffinite(q) ? q : Real(0);
  }
};

template <class Real> struct FluidSpeed2 {  // |v|^2 of fluid particles (non-finite: infinite)
  StateArrays<Real> a;
  FIBERSPH_INL Real operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid || a.excl[i] != kKeep) return Real(0);
    const Real q = norm2(a.velrho[i].vel);
    return ffinite(q) ? q : Real(1e30);
  }
};

template <class Real> struct FluidSpeed2Sum {  // |v|^2 of fluid particles, in double for sums
  StateArrays<Real> a;
  FIBERSPH_INL double operator()(unsigned i) const { return double(FluidSpeed2<Real>{a}(i)); }
};

template <class Real> struct FiniteValue {  // x[i], 0 where not finite
  const Real* x;
  FIBERSPH_INL Real operator()(unsigned i) const { return ffinite(x[i]) ? x[i] : Real(0); }
};

// |v_n+1|^2 of a fluid particle as the Symplectic corrector will make it (symplectic_correct),
// from the rates of its pass: the corrector's move is dt/2 v_n+1 (SymplecticSorts 1 bounds it).
template <class Real> struct CorrectedSpeed2 {
  StateArrays<Real> a;
  double dt;
  FIBERSPH_INL Real operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) return Real(0);
    const Real v2 = norm2(symplectic_correct_vel(a.velpre[i], a.ace[i], dt));
    return v2 >= Real(0) ? v2 : Real(INFINITY);  // NaN: no bound (the check then excludes it)
  }
};

// The maxima of a pass in one reduction (Backend::max_terms_over): the time step's |dv/dt|^2 and
// viscous term, and with move_dt > 0 (a Symplectic corrector of SymplecticSorts 1) the |v_n+1|^2
// that bounds its moves (CorrectedSpeed2).
template <class Real> struct MaxTerms {
  Real a, b, c;
};
template <class Real> struct DtRateTerms {
  StateArrays<Real> a;
  double move_dt = 0;
  FIBERSPH_INL MaxTerms<Real> operator()(unsigned i) const {
    return {FluidAce2<Real>{a}(i), FiniteValue<Real>{a.viscdt}(i),
            move_dt > 0 ? CorrectedSpeed2<Real>{a, move_dt}(i) : Real(0)};
  }
};

// Apparent viscosity (and, for the stress form, the stress) of every fluid particle of a
// non-Newtonian run, from its velocity gradient and the law of its phase.
template <class Real, class Kernel, bool Stress> struct ViscosityBody {
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  FIBERSPH_INL void operator()(unsigned i) const {
    const int ph = nb.p.nn.phase_of(a.kind[i] == kKindFluid, a.mk[i]);
    if (ph < 0) {  // boundary (takes the viscosity of the fluid it faces) or a Newtonian fluid
      a.visc[i] = a.kind[i] == kKindFluid ? nb.p.visco * a.velrho[i].rho : Real(0);
      a.nu[i] = a.kind[i] == kKindFluid ? nb.p.visco : Real(0);
      if constexpr (Stress)
        for (int c = 0; c < 6; ++c) a.tau[6 * i + c] = Real(0);
      return;
    }
    const Mat3<Real> L = velocity_gradient<Real, Kernel>(i, a.view(), nb.grid, nb.cell_begin, nb.cell_end, nb.p, nb.k,
                                                         nb.p.nn.vgrad_correction != 0, nb.p.nn.two_d != 0);
    const StrainRate<Real> sr = deviatoric_strain_rate(L);
    const Real mu = nb.p.nn.law[ph].apparent_viscosity(sr.gdot);
    a.visc[i] = mu;
    a.nu[i] = mu / a.velrho[i].rho;
    if constexpr (Stress)
      for (int c = 0; c < 6; ++c) a.tau[6 * i + c] = Real(2) * mu * sr.ds[c];
  }
};

template <class Real, class Kernel> struct ShiftSumsBody {
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  int mode;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) return;
    const ShiftSums<Real> s = shifting_sums<Real, Kernel>(i, a.view(), nb.grid, nb.cell_begin, nb.cell_end, nb.p, nb.k, mode);
    a.gradc[i] = s.gradc;
    a.divr[i] = s.divr;
  }
};

template <class Real> struct ShiftApplyBody {
  StateArrays<Real> a;
  Real h, coef, tfs;
  double dt;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) return;
    a.pos[i] = a.pos[i] + shift_displacement(ShiftSums<Real>{a.gradc[i], a.divr[i]}, a.velrho[i].vel, h, coef, tfs, dt);
  }
};

// Prescribed motion of one boundary object over the step.
template <class Real> struct MotionBody {
  StateArrays<Real> a;
  int mk;
  Vec3d disp;
  Vec3<Real> vel;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindMovingBound || a.mk[i] != mk) return;
    a.pos[i] = a.pos[i] + disp;
    a.velrho[i].vel = vel;
    if (a.velm1) a.velm1[i] = vel;
    if (a.velpre) a.velpre[i] = vel;
  }
};

// Verlet for a boundary particle (the same with and without implicit viscosity): density only.
template <class Real>
FIBERSPH_INL void verlet_boundary(const StateArrays<Real>& a, unsigned i, double dt, bool euler, Real rho0) {
  const Real rho = a.velrho[i].rho;
  const Real r = verlet_bound_rho(rho, a.rhom1[i], a.arho[i], dt, euler, rho0);
  a.rhom1[i] = rho;
  a.velrho[i].rho = r;
}

template <class Real> struct VerletBody {
  StateArrays<Real> a;
  double dt;
  bool euler;
  Real rho0;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] == kKindFluid) {
      const VelRho<Real> q = a.velrho[i];
      const FluidUpdate<Real> u = verlet_fluid(q.vel, a.velm1[i], q.rho, a.rhom1[i], a.ace[i], a.arho[i], dt, euler);
      a.pos[i] = a.pos[i] + u.dpos;
      a.velm1[i] = q.vel;
      a.rhom1[i] = q.rho;
      a.velrho[i] = {u.vel, u.rho};
    } else {
      verlet_boundary(a, i, dt, euler, rho0);
    }
  }
};

template <class Real> struct SaveStartBody {  // symplectic: remember the state at the start of the step
  StateArrays<Real> a;
  FIBERSPH_INL void operator()(unsigned i) const {
    const VelRho<Real> q = a.velrho[i];
    a.velpre[i] = q.vel;
    a.rhopre[i] = q.rho;
  }
};

// solved: the velocity is already the implicit viscous solve's (ViscoImplicit); positions and
// densities do not depend on it in the predictor, and follow it in the corrector.
template <class Real> struct SymplecticPredictBody {
  StateArrays<Real> a;
  double dt;
  Real rho0;
  bool solved = false;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] == kKindFluid) {
      const FluidUpdate<Real> u = symplectic_predict(a.velpre[i], a.rhopre[i], a.ace[i], a.arho[i], dt);
      a.pos[i] = a.pos[i] + u.dpos;
      if (solved) a.velrho[i].rho = u.rho;
      else a.velrho[i] = {u.vel, u.rho};
    } else {
      const Real r = a.rhopre[i] + Real(0.5 * dt) * a.arho[i];
      a.velrho[i].rho = r < rho0 ? rho0 : r;
    }
  }
};

template <class Real> struct SymplecticCorrectBody {
  StateArrays<Real> a;
  double dt;
  Real rho0;
  bool solved = false;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] == kKindFluid) {
      const VelRho<Real> q = a.velrho[i];
      const FluidUpdate<Real> u = symplectic_correct(a.velpre[i], a.rhopre[i], q.rho, a.ace[i], a.arho[i], dt);
      if (solved) {
        a.pos[i] = a.pos[i] + symplectic_correct_dpos(q.vel, dt);
        a.velrho[i].rho = u.rho;
      } else {
        a.pos[i] = a.pos[i] + u.dpos;
        a.velrho[i] = {u.vel, u.rho};
      }
    } else {
      const Real r = symplectic_correct_rho(a.rhopre[i], a.velrho[i].rho, a.arho[i], dt);
      a.velrho[i].rho = r < rho0 ? rho0 : r;
    }
  }
};

// --- Fibre orientation (runs with fibres only; PHYSICS.md section 3) ---

// da/dt (Folgar-Tucker) of every fluid particle whose mk carries fibres, from its velocity
// gradient; zero elsewhere. Cl is the closure all fibre mks share (a Closure value), or
// kClosurePerMk to read each particle's closure from the table at run time.
// da/dt of the fibre particles from the velocity gradient of the interaction pass.
template <class Real, int Cl> struct OrientRateBody {
  StateArrays<Real> a;
  OrientTable<Real> t;
  FIBERSPH_INL void operator()(unsigned i) const {
    const int f = t.fibre_of(a.kind[i] == kKindFluid, a.mk[i]);
    if (f < 0) {
      a.dorient[i] = Sym3<Real>{0, 0, 0, 0, 0, 0};
      return;
    }
    const FolgarTuckerParams<Real> ft{t.lambda[f], t.ci[f]};
    if constexpr (Cl >= 0) a.dorient[i] = folgar_tucker_rhs<Closure(Cl)>(a.orient[i], a.vgrad[i], ft);
    else a.dorient[i] = folgar_tucker_rhs(Closure(t.closure[f]), a.orient[i], a.vgrad[i], ft);
  }
};

// Verlet: a+ = a- + 2 dt da/dt, or a + dt da/dt on the Euler steps (as the velocity), restored.
template <class Real> struct OrientVerletBody {
  StateArrays<Real> a;
  double dt;
  bool euler;
  OrientTable<Real> t;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (t.fibre_of(a.kind[i] == kKindFluid, a.mk[i]) < 0) {
      a.orient_fix[i] = 0;
      return;
    }
    const Sym3<Real> cur = a.orient[i];
    Sym3<Real> next;
    const bool fixed = euler ? advance_orientation(cur, a.dorient[i], dt, next)
                             : advance_orientation(a.orientm1[i], a.dorient[i], 2 * dt, next);
    a.orientm1[i] = cur;
    a.orient[i] = next;
    a.orient_fix[i] = fixed ? 1u : 0u;
  }
};

template <class Real> struct OrientSaveStartBody {  // symplectic: a at the start of the step
  StateArrays<Real> a;
  FIBERSPH_INL void operator()(unsigned i) const { a.orientpre[i] = a.orient[i]; }
};

// Symplectic: a = restore(a_start + h da/dt), h = dt/2 (predictor) or dt (corrector, with the
// rate evaluated at the predicted state).
template <class Real> struct OrientSymplecticBody {
  StateArrays<Real> a;
  double h;
  OrientTable<Real> t;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (t.fibre_of(a.kind[i] == kKindFluid, a.mk[i]) < 0) {
      a.orient_fix[i] = 0;
      return;
    }
    Sym3<Real> next;
    a.orient_fix[i] = advance_orientation(a.orientpre[i], a.dorient[i], h, next) ? 1u : 0u;
    a.orient[i] = next;
  }
};

// Wraps periodic axes (fluid and moving boundaries: a plate sliding along a periodic axis
// stays in the period) and marks fluid particles that must be excluded. With wrap false
// (SymplecticSorts 1) the wrap waits for the next sort (WrapBody): a particle keeps the cell
// it was sorted into until then, and its image one period away would not lie there.
template <class Real> struct CheckBody {
  StateArrays<Real> a;
  DomainBox domain;
  Real rho_min, rho_max;
  bool wrap = true;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] == kKindFixedBound || a.excl[i] != kKeep) return;
    if (wrap) a.pos[i] = wrap_periodic(a.pos[i], domain);
    if (a.kind[i] != kKindFluid) return;
    const VelRho<Real> q = a.velrho[i];
    a.excl[i] = check_fluid_particle(a.pos[i], q.vel, q.rho, domain, rho_min, rho_max);
  }
};

// An update and the check in one pass over the particles (nothing moves them in between: no
// shifting): the same writes in the same order per particle as the two passes, one launch less.
template <class Update, class Real> struct UpdateAndCheck {
  Update u;
  CheckBody<Real> c;
  FIBERSPH_INL void operator()(unsigned i) const {
    u(i);
    c(i);
  }
};
// Bodies that flag particles for exclusion (the GPU counts flags only after them).
template <class F> struct SetsFlags : std::false_type {};
template <class Real> struct SetsFlags<CheckBody<Real>> : std::true_type {};
template <class U, class Real> struct SetsFlags<UpdateAndCheck<U, Real>> : std::true_type {};

template <class Real> struct WrapBody {
  StateArrays<Real> a;
  DomainBox domain;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFixedBound) a.pos[i] = wrap_periodic(a.pos[i], domain);
  }
};

}  // namespace fsph
