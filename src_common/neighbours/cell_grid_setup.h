// Builds the cell grid over the simulation domain (host side, shared by both engines).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "neighbours/cell_grid.h"
#include "physics/particle_checks.h"

namespace fsph {

// Cells scanned on each side of a particle: FIBERSPH_CELL_REACH (1, 2 or 3, a benchmark knob; 0
// when unset), else the engine's default: 2 (cells of h) on the CPU, 13 % faster than 1; the GPU
// engine picks 2 or 3 by the cells' memory (gpu_engine.cu). A periodic axis too short for
// 2 reach + 1 cells, or a domain of more than kMaxCells cells, takes the next smaller reach.
inline int cell_reach_env() {
  const char* v = std::getenv("FIBERSPH_CELL_REACH");
  return v && (std::string(v) == "1" || std::string(v) == "2" || std::string(v) == "3") ? v[0] - '0' : 0;
}
inline int cell_reach_setting() {
  const int r = cell_reach_env();
  return r ? r : 2;
}

inline CellGrid make_cell_grid(const DomainBox& d, double h, int dim, int reach = cell_reach_setting()) {
  const auto fits = [&](int r) {
    for (int a = 0; a < 3; ++a)
      if (d.periodic[a] && !(dim == 2 && a == 1) && std::floor((d.max[a] - d.min[a]) * r / (2 * h)) < 2 * r + 1)
        return false;
    return true;
  };
  while (reach > 1 && !fits(reach)) --reach;
  CellGrid g{};
  g.reach = reach;
  const double cell = 2 * h / reach;
  for (int a = 0; a < 3; ++a) {
    const double L = d.max[a] - d.min[a];
    g.origin[a] = d.min[a];
    g.period[a] = L;
    g.periodic[a] = d.periodic[a];
    if (dim == 2 && a == 1) {
      g.n[a] = 1;
      g.inv_size[a] = 0;
      continue;
    }
    if (d.periodic[a]) {
      g.n[a] = int(std::floor(L / cell));
      if (g.n[a] < 3)
        throw std::runtime_error(std::string("periodic axis ") + "xyz"[a] + " is " + std::to_string(L) +
                                 " m long; it must hold at least 3 cells of 2h = " + std::to_string(2 * h) + " m");
    } else {
      g.n[a] = std::max(1, int(std::ceil(L / cell)));
    }
    g.inv_size[a] = d.periodic[a] ? g.n[a] / L : 1.0 / cell;
  }
  // Cell indices share their word with the particle kind (CellPos): at most 2^30 cells.
  if (double(g.n[0]) * g.n[1] * g.n[2] > kMaxCells && reach > 1) return make_cell_grid(d, h, dim, reach - 1);
  if (double(g.n[0]) * g.n[1] * g.n[2] > kMaxCells)
    throw std::runtime_error("the simulation domain needs more than 2^30 (1.07e9) cells of " + std::to_string(cell) +
                             " m; shrink the domain (pointmin/pointmax) or raise dp");
  return g;
}

}  // namespace fsph
