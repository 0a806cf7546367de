// Particles drawn from a CaseDef, before the solver's derived constants are applied.
#pragma once
#include <cstdint>
#include <vector>

#include "case/case_def.h"

namespace fsph {

enum ParticleKind : std::uint8_t { kFixedBound = 0, kMovingBound = 1, kFluid = 2 };

struct GeneratedParticles {
  std::vector<Vec3d> pos;
  std::vector<std::uint16_t> mk;    // mk of setmkfluid/setmkbound that drew it
  std::vector<std::uint8_t> kind;   // ParticleKind; bound mks with a motion are kMovingBound
  std::size_t count(ParticleKind k) const {
    std::size_t c = 0;
    for (auto v : kind) c += (v == k);
    return c;
  }
};

}  // namespace fsph
