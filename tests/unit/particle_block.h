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
  std::vector<Vec3<double>> vel;  // set by the caller, packed into velrho by fill_fluid / pack
  std::vector<double> rho, press;
  std::vector<VelRho<double>> velrho;  // what the physics reads
  std::vector<PressInv<double>> pinv;  // press and 1/rho, as PressureBody stores them
  std::vector<std::uint8_t> kind;
  unsigned begin = 0, end = 0;  // the one cell holds every particle
  CellGrid grid{{-1, -1, -1}, {0, 0, 0}, {10, 10, 10}, {1, 1, 1}, {0, 0, 0}, 1, 0.0, 0.f};
  SphParams<double> p{};
  // Fluid at rest density 1000, pressure 0, for the particles in pos (vel set by the caller).
  void fill_fluid() {
    rho.assign(pos.size(), 1000.0);
    press.assign(pos.size(), 0.0);
    kind.assign(pos.size(), kKindFluid);
    end = unsigned(pos.size());
    pack();
  }
  // velrho and pinv from vel, rho and press.
  void pack() {
    velrho.resize(pos.size());
    pinv.resize(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) velrho[i] = {vel[i], rho[i]}, pinv[i] = {press[i], 1.0 / rho[i]};
  }
  ParticleView<double> view() const {
    return {unsigned(pos.size()), pos.data(), velrho.data(), pinv.data(), kind.data(), nullptr, nullptr, nullptr};
  }
};

}  // namespace fsph::test
