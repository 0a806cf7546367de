// Constants of one run, in the precision of the engine, passed by value to every kernel.
#pragma once
#include "core/vec3.h"
#include "physics/eos.h"

namespace fsph {

enum ViscoKind : int { kViscoArtificial = 1, kViscoLaminarSps = 2, kViscoLaminar = 3 };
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
  Vec3<Real> gravity;
};

}  // namespace fsph
