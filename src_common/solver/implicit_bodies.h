// Loop bodies of the implicit viscous solve (physics/implicit_viscosity.h) and of the time
// integration split around it: a kick without the viscous term gives v* (also kept as the right-hand
// side), the solve replaces v* by v in place, and the rest of the update (positions from the solved
// velocity, densities) follows. Used only with ViscoImplicit = 1; the explicit bodies are untouched.
#pragma once
#include "physics/implicit_viscosity.h"
#include "physics/integrators.h"
#include "solver/state_arrays.h"
#include "solver/step_bodies.h"

namespace fsph {

// The Krylov vectors' precision whatever Real is. Float vectors cannot hold a residual of 1e-6 for a
// stiff M (their true residual stalled at ~3e-4 on the Bingham Poiseuille), so a float solve stopped
// where rounding let its recursive residual claim it (gpu_parity.md, session 28). M's coefficients
// stay in Real; only the vectors and sums are double (+64 bytes a particle in single).
using KrylovReal = double;
using KVec = Vec3<KrylovReal>;

// Krylov vectors (allocated by the engines only with ViscoImplicit = 1). Their wall entries are zero
// but in x, which holds the walls' velocities: the Dirichlet values of the residual.
template <class Real> struct KrylovArrays {
  Vec3<Real>* rhs;    // v*
  KVec* x;            // the solution while it is solved (a.velrho takes it at the end)
  KVec* r;            // residual v* - M x
  KVec* p;            // search direction
  KVec* q;            // M p (and M cd inside the Chebyshev preconditioner)
  KrylovReal* dinv;   // 1 / M_aa (0 on walls)
  KVec* z;            // Chebyshev only (else null): preconditioned residual
  KVec* cd;           //   inner update direction
  KVec* cr;           //   inner residual
  Vec3<Real>* av;     // viscous acceleration of the last solve: the next initial guess (kept across sorts)
};

// --- integration split around the solve ---

// Verlet: v* = v- + 2 dt a (v + dt a on Euler steps), a without the viscous term; velm1 takes v.
template <class Real> struct ImplicitVerletKick {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  double dt;
  bool euler;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) {
      kv.rhs[i] = Vec3<Real>{0, 0, 0};
      return;
    }
    const VelRho<Real> q = a.velrho[i];
    const Vec3<Real> vs = verlet_fluid(q.vel, a.velm1[i], q.rho, a.rhom1[i], a.ace[i], a.arho[i], dt, euler).vel;
    a.velm1[i] = q.vel;
    a.velrho[i].vel = vs;
    kv.rhs[i] = vs;
  }
};

// Verlet after the solve: x+ = x + v dt + (a + a_visc) dt^2 / 2 with a_visc = (v+ - v*) / theta
// the viscous acceleration the solve applied, and the densities.
template <class Real> struct ImplicitVerletFinish {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  double dt;
  bool euler;
  Real rho0;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] == kKindFluid) {
      const Real inv_theta = Real(1.0 / (euler ? dt : 2 * dt));
      const VelRho<Real> q = a.velrho[i];
      const Vec3<Real> ace = a.ace[i] + inv_theta * (q.vel - kv.rhs[i]);
      // velm1 holds the velocity at the start of the step since the kick.
      const FluidUpdate<Real> u = verlet_fluid(a.velm1[i], a.velm1[i], q.rho, a.rhom1[i], ace, a.arho[i], dt, euler);
      a.pos[i] = a.pos[i] + u.dpos;
      a.rhom1[i] = q.rho;
      a.velrho[i].rho = u.rho;
    } else {
      verlet_boundary(a, i, dt, euler, rho0);
    }
  }
};

// Symplectic: v* = v_start + h a, a without the viscous term (h = dt/2 predictor, dt corrector).
template <class Real> struct ImplicitSymplecticKick {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  double h;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) {
      kv.rhs[i] = Vec3<Real>{0, 0, 0};
      return;
    }
    const Vec3<Real> vs = a.velpre[i] + Real(h) * a.ace[i];
    a.velrho[i].vel = vs;
    kv.rhs[i] = vs;
  }
};

// --- the Krylov loop's bodies ---

// Initial guess x = v* + theta a_v with a_v the viscous acceleration of the previous solve (the
// viscous term varies slowly from one update to the next); walls: their velocity.
template <class Real> struct ImplicitGuessBody {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  KrylovReal theta;
  FIBERSPH_INL void operator()(unsigned i) const {
    kv.x[i] = a.kind[i] == kKindFluid ? vcast<KrylovReal>(kv.rhs[i]) + theta * vcast<KrylovReal>(kv.av[i])
                                      : vcast<KrylovReal>(a.velrho[i].vel);
  }
};
// The fluid takes the solution, and a_v of this solve (from the velocity as stored) is kept.
template <class Real> struct ImplicitTakeSolutionBody {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  Real inv_theta;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) {
      kv.av[i] = Vec3<Real>{0, 0, 0};
      return;
    }
    const Vec3<Real> v = vcast<Real>(kv.x[i]);
    a.velrho[i].vel = v;
    kv.av[i] = inv_theta * (v - kv.rhs[i]);
  }
};

template <class Real, class Kernel, int Visco> struct ImplicitDiagBody {  // dinv = 1 / M_aa
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  KrylovArrays<Real> kv;
  KrylovReal theta;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) {
      kv.dinv[i] = 0;
      return;
    }
    const KrylovReal d = viscous_operator_diagonal<Real, Kernel, Visco, KrylovReal>(i, a.view(), nb.grid, nb.cell_begin,
                                                                                  nb.cell_end, nb.p, nb.k);
    kv.dinv[i] = 1 / (1 - theta * d);
  }
};

template <class Real, class Kernel, int Visco> struct ImplicitResidualBody {  // r = v* - M x
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  KrylovArrays<Real> kv;
  KrylovReal theta;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) {
      kv.r[i] = KVec{0, 0, 0};
      return;
    }
    // x as a const field, as the apply's input: the same read-only loads (a mutable pointer changed the SASS).
    const KVec mx = implicit_matrix_apply<Real, Kernel, Visco>(i, a.view(), static_cast<const KVec*>(kv.x), nb.grid,
                                                               nb.cell_begin, nb.cell_end, nb.p, nb.k, theta);
    kv.r[i] = vcast<KrylovReal>(kv.rhs[i]) - mx;
  }
};

template <class Real, class Kernel, int Visco> struct ImplicitApplyBody {  // out = M in (in: zero on walls)
  StateArrays<Real> a;
  Neighbours<Real, Kernel> nb;
  const KVec* in;
  KVec* out;
  KrylovReal theta;
  FIBERSPH_INL void operator()(unsigned i) const {
    out[i] = implicit_matrix_apply<Real, Kernel, Visco>(i, a.view(), in, nb.grid, nb.cell_begin, nb.cell_end, nb.p, nb.k, theta);
  }
};

// Reduction terms (Backend::sum_over), accumulated in double whatever Real is.
template <class Real> FIBERSPH_INL double ddot(const Vec3<Real>& x, const Vec3<Real>& y) {
  return double(x.x) * double(y.x) + double(x.y) * double(y.y) + double(x.z) * double(y.z);
}
template <class Real> struct DotTerm {  // x . y
  const Vec3<Real>* x;
  const Vec3<Real>* y;
  FIBERSPH_INL double operator()(unsigned i) const { return ddot(x[i], y[i]); }
};
template <class Real> struct VelocityScaleTerm {  // |v*|^2: v* on fluid particles, the velocity on walls
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  FIBERSPH_INL double operator()(unsigned i) const {
    const Vec3<Real> v = a.kind[i] == kKindFluid ? kv.rhs[i] : a.velrho[i].vel;
    return ddot(v, v);
  }
};
template <class Real> struct JacobiDotTerm {  // r . D^-1 r
  const Vec3<Real>* r;
  const Real* dinv;
  FIBERSPH_INL double operator()(unsigned i) const { return double(dinv[i]) * ddot(r[i], r[i]); }
};

// x += alpha p, r -= alpha q (fluid only: walls keep their velocity).
template <class Real> struct CgStepBody {
  StateArrays<Real> a;
  KrylovArrays<Real> kv;
  KrylovReal alpha;
  FIBERSPH_INL void operator()(unsigned i) const {
    if (a.kind[i] != kKindFluid) return;
    kv.x[i] += alpha * kv.p[i];
    kv.r[i] += (-alpha) * kv.q[i];
  }
};

// p = z + beta p, z = D^-1 r (Jacobi, not stored) or kv.z; beta < 0: the first direction p = z.
template <class Real> struct CgDirectionBody {
  KrylovArrays<Real> kv;
  KrylovReal beta;
  bool jacobi;
  FIBERSPH_INL void operator()(unsigned i) const {
    const KVec z = jacobi ? kv.dinv[i] * kv.r[i] : kv.z[i];
    kv.p[i] = beta < 0 ? z : z + beta * kv.p[i];
  }
};

// Chebyshev preconditioner z = P(D^-1 M) D^-1 r (Saad, Iterative Methods, alg. 12.1 from zero):
// start: cr = r, cd = D^-1 r / c, z = cd; then per step, with q = M cd: cr -= q,
// cd = s1 cd + s2 D^-1 cr, z += cd.
template <class Real> struct ChebStartBody {
  KrylovArrays<Real> kv;
  KrylovReal inv_c;
  FIBERSPH_INL void operator()(unsigned i) const {
    kv.cr[i] = kv.r[i];
    kv.cd[i] = (inv_c * kv.dinv[i]) * kv.r[i];
    kv.z[i] = kv.cd[i];
  }
};
template <class Real> struct ChebStepBody {
  KrylovArrays<Real> kv;
  KrylovReal s1, s2;
  FIBERSPH_INL void operator()(unsigned i) const {
    kv.cr[i] += KrylovReal(-1) * kv.q[i];
    kv.cd[i] = s1 * kv.cd[i] + (s2 * kv.dinv[i]) * kv.cr[i];
    kv.z[i] += kv.cd[i];
  }
};

}  // namespace fsph
