// Constants of one run, in the precision of the engine, passed by value to every kernel.
#pragma once
#include "core/vec3.h"
#include "physics/eos.h"
#include "physics/rheology.h"

namespace fsph {

// 1-3 are DualSPHysics' ViscoTreatment codes; 4 and 5 are the per-particle apparent viscosity
// of non-Newtonian phases in the variable-viscosity laminar form and the stress-divergence form.
// kViscoNone: an interaction without a viscous term (implicit viscosity adds it by a solve after the update).
enum ViscoKind : int { kViscoNone = 0, kViscoArtificial = 1, kViscoLaminarSps = 2, kViscoLaminar = 3, kViscoNnLaminar = 4, kViscoNnStress = 5 };

constexpr int kMaxPhases = 8;
constexpr int kMaxPhaseMk = 64;

enum PairMean : int { kPairMeanArithmetic = 0, kPairMeanHarmonic = 1, kPairMeanGeometric = 2 };

// Per-fluid-mk rheology: the law of each phase, and which phase each fluid mk uses.
template <class Real> struct PhaseTable {
  HbpLaw<Real> law[kMaxPhases];
  signed char phase_of_mk[kMaxPhaseMk];  // -1: not a non-Newtonian fluid
  Real visco_bound_factor;
  int plastic_wall;                      // 1: the plastic part of the wall stress takes plastic_wall_factor
  Real plastic_wall_factor;              // ViscoBoundPlasticSlipLength's factor (physics/viscous_operator.h)
  int vgrad_correction;                  // 1: kernel-gradient corrected velocity gradient
  int pair_mean;                         // pair viscosity of the laminar form: kPairMean*
  int first_moment;                      // 1: first-moment correction of the laminar form (physics/first_moment.h)
  int two_d;
  // Phase of a particle: that of its mk for a fluid one, -1 for a wall or a Newtonian fluid.
  FIBERSPH_INL int phase_of(bool fluid, unsigned mk) const { return fluid && mk < unsigned(kMaxPhaseMk) ? phase_of_mk[mk] : -1; }
};

// Closure template argument of the orientation bodies when the fibre mks of a run use
// different closures: the body then reads each mk's closure at run time.
constexpr int kClosurePerMk = -1;

// Per-fluid-mk fibre orientation (Folgar-Tucker, PHYSICS.md section 3): the parameters of each
// fibre suspension, and which one each fluid mk carries. Used only by runs with fibres.
template <class Real> struct OrientTable {
  Real lambda[kMaxPhases];                // shape factor (r_e^2 - 1)/(r_e^2 + 1)
  Real ci[kMaxPhases];                    // interaction coefficient C_I
  signed char closure[kMaxPhases];        // Closure (physics/closures.h) of each suspension
  signed char fibre_of_mk[kMaxPhaseMk];   // -1: the fluid mk carries no orientation
  int vgrad_correction;                   // 1: kernel-gradient corrected velocity gradient (fluid neighbours)
  int two_d;
  FIBERSPH_INL int fibre_of(bool fluid, unsigned mk) const {
    return fluid && mk < unsigned(kMaxPhaseMk) ? fibre_of_mk[mk] : -1;
  }
};

enum DdtKind : int { kDdtNone = 0, kDdtMolteni = 1, kDdtFourtakas = 2, kDdtFourtakasFull = 3 };

template <class Real> struct SphParams {
  Real h;
  Real support2;     // (2h)^2
  Real eta2;         // 0.01 h^2
  Real c0;           // reference speed of sound
  TaitEos<Real> eos;
  Real massfluid, massbound;
  Real visco;        // alpha (artificial) or nu (laminar), fluid-fluid
  Real visco_bound;  // the same times ViscoBoundFactor, fluid-boundary
  Real ddt_coef;     // 2 delta h c0 (density diffusion)
  Vec3<Real> ddt_g;  // rho0 g / B: hydrostatic part of Fourtakas' diffusion
  Pow1pm1<Real> ddt_root;  // (1 + x)^(1/gamma) - 1 of that hydrostatic density (core/math.h)
  Vec3<Real> gravity;
  PhaseTable<Real> nn;  // used by kViscoNnLaminar / kViscoNnStress only
  OrientTable<Real> orient;  // used by runs with fibres only
};

}  // namespace fsph
