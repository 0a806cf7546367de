// A handful of particles in one cell, with everything a neighbour-loop function needs: the
// fixture of the tests that call physics functions directly (no engine).
#pragma once
#include <cstdint>
#include <vector>

#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"
#include "physics/sph_params.h"

namespace fsph::test {

struct ParticleBlock {
  std::vector<Vec3d> pos;
  std::vector<Vec3<double>> vel;
  std::vector<double> rho, press;
  std::vector<std::uint8_t> kind;
  unsigned begin = 0, end = 0;  // the one cell holds every particle
  CellGrid grid{{-1, -1, -1}, {0, 0, 0}, {10, 10, 10}, {1, 1, 1}, {0, 0, 0}, 1};
  SphParams<double> p{};
  // Fluid at rest density 1000, pressure 0, for the particles in pos (vel set by the caller).
  void fill_fluid() {
    rho.assign(pos.size(), 1000.0);
    press.assign(pos.size(), 0.0);
    kind.assign(pos.size(), kKindFluid);
    end = unsigned(pos.size());
  }
  ParticleView<double> view() const {
    return {unsigned(pos.size()), pos.data(), vel.data(), rho.data(), press.data(), kind.data(), nullptr, nullptr, nullptr};
  }
};

}  // namespace fsph::test
