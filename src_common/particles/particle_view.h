// Plain views of the particle arrays (structure of arrays), passed by value to physics.
// Positions are double on every engine and precision, so large domains keep sub-dp accuracy;
// Real (float or double) is the precision of everything else.
#pragma once
#include <cstdint>

#include "core/vec3.h"

namespace fsph {

enum ParticleKindCode : std::uint8_t { kKindFixedBound = 0, kKindMovingBound = 1, kKindFluid = 2 };

template <class Real> struct ParticleView {
  unsigned n;
  const Vec3d* pos;
  const Vec3<Real>* vel;
  const Real* rho;
  const Real* press;
  const std::uint8_t* kind;
  const std::uint16_t* mk;
  const Real* visc;  // apparent dynamic viscosity (non-Newtonian runs), else null
  const Real* tau;   // deviatoric stress, 6 per particle: xx yy zz xy xz yz (stress form), else null
};

// Rates an interaction pass produces per particle.
template <class Real> struct RatesView {
  Vec3<Real>* ace;  // dv/dt without gravity
  Real* arho;       // drho/dt
  Real* viscdt;     // max_b |h v_ab.r_ab / (r_ab^2 + eta^2)| for the Courant limit
};

}  // namespace fsph
