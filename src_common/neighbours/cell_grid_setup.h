// Builds the cell grid over the simulation domain (host side, shared by both engines).
#pragma once
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "neighbours/cell_grid.h"
#include "physics/particle_checks.h"

namespace fsph {

inline CellGrid make_cell_grid(const DomainBox& d, double h, int dim) {
  CellGrid g{};
  const double cell = 2 * h;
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
                                 " m long; it must hold at least 3 cells of 2h = " + std::to_string(cell) + " m");
    } else {
      g.n[a] = std::max(1, int(std::ceil(L / cell)));
    }
    g.inv_size[a] = d.periodic[a] ? g.n[a] / L : 1.0 / cell;
  }
  if (double(g.n[0]) * g.n[1] * g.n[2] > 4e9) throw std::runtime_error("the simulation domain needs more than 4e9 cells");
  return g;
}

}  // namespace fsph
