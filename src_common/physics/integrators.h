// Per-particle time integration (PHYSICS.md section 1), as DualSPHysics does it.
// Verlet:  x+ = x + v dt + a dt^2/2;  v+ = v- + 2 dt a;  rho+ = rho- + 2 dt drho
//          (every VerletSteps an Euler step: v+ = v + dt a, rho+ = rho + dt drho).
// Symplectic (predictor-corrector, Leimkuhler):
//   predictor  x^ = x + dt/2 v;  v^ = v + dt/2 a;  rho^ = rho + dt/2 drho
//   corrector  eps = -(drho^/rho^) dt;  rho+ = rho (2 - eps)/(2 + eps);
//              v+ = v + dt a^;  x+ = x + dt (v + v+)/2
// Boundary particles (DBC) integrate density only and never drop below rho0, so that
// fluid is not drawn into the wall.
#pragma once
#include "core/hd.h"
#include "core/vec3.h"

namespace fsph {

template <class Real> struct FluidUpdate {
  Vec3d dpos;
  Vec3<Real> vel;
  Real rho;
};

template <class Real>
FIBERSPH_INL FluidUpdate<Real> verlet_fluid(Vec3<Real> vel, Vec3<Real> velm1, Real rho, Real rhom1, Vec3<Real> ace,
                                            Real arho, double dt, bool euler) {
  const Vec3d dpos{double(vel.x) * dt + 0.5 * double(ace.x) * dt * dt, double(vel.y) * dt + 0.5 * double(ace.y) * dt * dt,
                   double(vel.z) * dt + 0.5 * double(ace.z) * dt * dt};
  if (euler) return {dpos, vel + Real(dt) * ace, rho + Real(dt) * arho};
  return {dpos, velm1 + Real(2 * dt) * ace, rhom1 + Real(2 * dt) * arho};
}

template <class Real>
FIBERSPH_INL Real verlet_bound_rho(Real rho, Real rhom1, Real arho, double dt, bool euler, Real rho0) {
  const Real r = euler ? rho + Real(dt) * arho : rhom1 + Real(2 * dt) * arho;
  return r < rho0 ? rho0 : r;
}

template <class Real>
FIBERSPH_INL FluidUpdate<Real> symplectic_predict(Vec3<Real> velpre, Real rhopre, Vec3<Real> ace, Real arho, double dt) {
  const double h = 0.5 * dt;
  return {Vec3d{double(velpre.x) * h, double(velpre.y) * h, double(velpre.z) * h}, velpre + Real(h) * ace,
          rhopre + Real(h) * arho};
}

template <class Real>
FIBERSPH_INL Real symplectic_correct_rho(Real rhopre, Real rho_half, Real arho, double dt) {
  const double eps = -double(arho) / double(rho_half) * dt;
  return Real(double(rhopre) * (2.0 - eps) / (2.0 + eps));
}

// Corrector displacement from the predicted position x^ = x + dt/2 v to x+ = x + dt (v + v+)/2,
// so that x need not be kept.
template <class Real> FIBERSPH_INL Vec3d symplectic_correct_dpos(Vec3<Real> v_new, double dt) {
  return {0.5 * dt * double(v_new.x), 0.5 * dt * double(v_new.y), 0.5 * dt * double(v_new.z)};
}

// Corrector velocity v+ = v + dt a^ (the corrector's move, dpos, is dt/2 v+).
template <class Real> FIBERSPH_INL Vec3<Real> symplectic_correct_vel(Vec3<Real> velpre, Vec3<Real> ace, double dt) {
  return velpre + Real(dt) * ace;
}

// Corrector for fluid: dpos is relative to the predicted position.
template <class Real>
FIBERSPH_INL FluidUpdate<Real> symplectic_correct(Vec3<Real> velpre, Real rhopre, Real rho_half, Vec3<Real> ace,
                                                  Real arho, double dt) {
  const Vec3<Real> v = symplectic_correct_vel(velpre, ace, dt);
  return {symplectic_correct_dpos(v, dt), v, symplectic_correct_rho(rhopre, rho_half, arho, dt)};
}

}  // namespace fsph
