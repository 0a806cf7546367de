// Plain views of the particle arrays (structure of arrays), passed by value to physics.
// Positions are double on every engine and precision, so large domains keep sub-dp accuracy;
// Real (float or double) is the precision of everything else. Single-precision runs also keep
// each particle's position relative to its cell (CellPos, rebuilt at every sort), so that the
// neighbour loops compute distances in float without losing accuracy far from the origin.
// What a neighbour loop reads per neighbour is packed into as few aligned words as possible:
// velocity and density share one VelRho (16 bytes in float), and in single precision the kind
// rides in the top bits of the CellPos cell word, so a neighbour costs two 16-byte loads and the
// stored pressure with 1/rho (computed once per particle per step, PressureBody) one 8-byte load.
#pragma once
#include <cstdint>

#include "core/vec3.h"

namespace fsph {

enum ParticleKindCode : std::uint8_t { kKindFixedBound = 0, kKindMovingBound = 1, kKindFluid = 2 };

// Velocity and density of one particle: 16 bytes in float (one vector load), 32 in double (two).
template <class Real> struct alignas(16) VelRho {
  Vec3<Real> vel;
  Real rho;
};
static_assert(sizeof(VelRho<float>) == 16 && sizeof(VelRho<double>) == 32, "VelRho must be 4 packed Reals");

// The cell word of CellPos: the cell index in the low kCellBits bits, the particle's kind above.
constexpr unsigned kCellBits = 30;
constexpr unsigned kCellMask = (1u << kCellBits) - 1;
constexpr double kMaxCells = double(1u << kCellBits);  // cell indices must fit below the kind bits

// Position relative to the origin of the particle's cell, that cell's index and the particle's
// kind: 16 bytes, one vector load per neighbour candidate.
struct alignas(16) CellPos {
  float x, y, z;
  unsigned ck;  // cell | kind << kCellBits
  FIBERSPH_INL unsigned cell() const { return ck & kCellMask; }
  FIBERSPH_INL std::uint8_t kind() const { return std::uint8_t(ck >> kCellBits); }
};

// Tait pressure and 1/rho of one particle, stored once per step: the pair body then divides by
// rho_b no more (the same quotient, computed once per particle instead of once per pair).
template <class Real> struct alignas(2 * sizeof(Real)) PressInv {
  Real p, inv_rho;
};

template <class Real> struct ParticleView {
  unsigned n;
  const Vec3d* pos;
  const VelRho<Real>* velrho;
  const PressInv<Real>* press;  // Tait pressure and 1/rho, written once per step before the interaction
  const std::uint8_t* kind;
  const std::uint16_t* mk;
  const Real* visc;  // apparent dynamic viscosity (non-Newtonian runs), else null
  const Real* tau;   // deviatoric stress, 6 per particle: xx yy zz xy xz yz (stress form), else null
  const CellPos* pc = nullptr;  // single precision: positions at the last sort, relative to their cells

  // Kind of neighbour j inside a neighbour loop: single precision takes it from the cell word
  // of pc[j], the word the loop has just loaded for the distance (no load of its own).
  FIBERSPH_INL std::uint8_t kind_nb(unsigned j) const {
    if constexpr (sizeof(Real) == sizeof(float)) return pc[j].kind();
    else return kind[j];
  }
  FIBERSPH_INL bool fluid_nb(unsigned j) const { return kind_nb(j) == kKindFluid; }
};

// Rates an interaction pass produces per particle.
template <class Real> struct RatesView {
  Vec3<Real>* ace;  // dv/dt without gravity
  Real* arho;       // drho/dt
  Real* viscdt;     // max_b |h v_ab.r_ab / (r_ab^2 + eta^2)| for the Courant limit
};

}  // namespace fsph
