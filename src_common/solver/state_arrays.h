// Raw pointers to an engine's particle arrays (host memory on the CPU, device memory on the
// GPU), passed by value into the loop bodies. Arrays an algorithm does not use are null.
#pragma once
#include <cstdint>

#include "core/sym_tensor.h"
#include "core/vec3.h"
#include "physics/velocity_gradient.h"
#include "particles/particle_view.h"

namespace fsph {

template <class Real> struct StateArrays {
  unsigned n;
  Vec3d* pos;
  VelRho<Real>* velrho;  // velocity and density, one word
  PressInv<Real>* press;  // Tait pressure of rho and 1/rho (PressureBody, once per step)
  std::uint8_t* kind;
  std::uint16_t* mk;
  std::uint32_t* idp;
  std::uint8_t* excl;  // ExclusionReason, set when a particle must leave the run
  // Verlet: previous step. Symplectic: state at the start of the step (the corrector moves
  // particles on from the predicted position, so the start position is not kept).
  Vec3<Real>* velm1;
  Real* rhom1;
  Vec3<Real>* velpre;
  Real* rhopre;
  // Rates of the last interaction pass.
  Vec3<Real>* ace;
  Real* arho;
  Real* viscdt;
  // Non-Newtonian runs only (else null).
  Real* visc;  // apparent dynamic viscosity, Pa s
  Real* nu;    // visc / rho of fluid particles (0 elsewhere), for the viscous time step
  Real* tau;   // deviatoric stress 2 mu Ds, 6 per particle (stress-divergence form only)
  // Particle shifting only (else null).
  Vec3<Real>* gradc;  // concentration gradient
  Real* divr;         // divergence of position (free-surface test)
  // Runs with fibres only (else null): orientation tensor a (zero on particles without fibres),
  // its previous step (Verlet) or start of step (Symplectic), da/dt of the last interaction
  // pass, the velocity gradient of the fibre particles (written by the interaction pass), and 1
  // where the last update's restore_orientation corrected it (summed by the stepper).
  Sym3<Real>* orient;
  Sym3<Real>* orientm1;
  Sym3<Real>* orientpre;
  Sym3<Real>* dorient;
  Mat3<Real>* vgrad;
  std::uint32_t* orient_fix;
  // Single precision only (else null): positions relative to their cells at the last sort, with
  // the kinds in their cell words.
  CellPos* pc;

  FIBERSPH_INL ParticleView<Real> view() const { return {n, pos, velrho, press, kind, mk, visc, tau, pc}; }
};

}  // namespace fsph
