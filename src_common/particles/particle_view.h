// Plain views of the particle arrays (structure of arrays), passed by value to physics.
// Positions are double on every engine and precision, so large domains keep sub-dp accuracy;
// Real (float or double) is the precision of everything else. Single-precision runs also keep
// each particle's position relative to its cell (CellPos, rebuilt at every sort), so that the
// neighbour loops compute distances in float without losing accuracy far from the origin.
#pragma once
#include <cstdint>

#include "core/vec3.h"

namespace fsph {

// Position relative to the origin of the particle's cell, and that cell's index: 16 bytes, one
// vector load per neighbour candidate.
struct alignas(16) CellPos {
  float x, y, z;
  unsigned cell;
};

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
  const CellPos* pc = nullptr;  // single precision: positions at the last sort, relative to their cells
};

// Rates an interaction pass produces per particle.
template <class Real> struct RatesView {
  Vec3<Real>* ace;  // dv/dt without gravity
  Real* arho;       // drho/dt
  Real* viscdt;     // max_b |h v_ab.r_ab / (r_ab^2 + eta^2)| for the Courant limit
};

}  // namespace fsph
