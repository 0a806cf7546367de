// Builds the cell grid over the simulation domain (host side, shared by both engines).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "neighbours/cell_grid.h"
#include "physics/particle_checks.h"

namespace fsph {

// Cells scanned on each side of a particle: FIBERSPH_CELL_REACH (1, 2 or 3, a benchmark knob; 0
// when unset), else the engine's default: 2 (cells of h) on the CPU, 13 % faster than 1; the GPU
// engine picks 2 or 3 by the cells' memory (gpu_cell_reach). A periodic axis too short for
// 2 reach + 1 cells, or a domain of more than kMaxCells cells, takes the next smaller reach.
inline int cell_reach_env() {
  const char* v = std::getenv("FIBERSPH_CELL_REACH");
  if (!v || !*v) return 0;
  const std::string s(v);
  if (s != "1" && s != "2" && s != "3")
    throw std::runtime_error("FIBERSPH_CELL_REACH is '" + s + "'; allowed: 1, 2 or 3 (cells of 2h, h or 2h/3), or unset");
  return s[0] - '0';
}
inline int cell_reach_setting() {
  const int r = cell_reach_env();
  return r ? r : 2;
}

// skin: how far a particle may leave its cell while the cells are kept (SymplecticSorts 1, m).
inline CellGrid make_cell_grid(const DomainBox& d, double h, int dim, int reach = cell_reach_setting(),
                               double skin = 0) {
  const auto fits = [&](int r) {  // the periodic cell count below, at reach r
    for (int a = 0; a < 3; ++a)
      if (d.periodic[a] && !(dim == 2 && a == 1) &&
          std::floor((d.max[a] - d.min[a]) / ((2 * h + 2 * skin) / r)) < 2 * r + 1)
        return false;
    return true;
  };
  // A periodic axis too short for the skin's wider cells at this reach keeps its cells and sorts
  // every pass instead (skin 0), rather than scanning fewer, larger cells.
  if (skin > 0 && !fits(reach)) return make_cell_grid(d, h, dim, reach, 0);
  while (reach > 1 && !fits(reach)) --reach;
  CellGrid g{};
  g.reach = reach;
  g.skin = skin;
  // reach cells hold the support plus a skin on either side: a particle and its neighbour may each
  // have left their kept cells by up to the skin.
  const double cell = (2 * h + 2 * skin) / reach;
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
  const double cells = double(g.n[0]) * g.n[1] * g.n[2];
  if (cells > kMaxCells && reach > 1) return make_cell_grid(d, h, dim, reach - 1, skin);
  if (cells > kMaxCells)
    throw std::runtime_error("the simulation domain needs more than 2^30 (1.07e9) cells of " + std::to_string(cell) +
                             " m; shrink the domain (pointmin/pointmax) or raise dp");
  return g;
}

// The GPU engine's reach. Cells of 2h/3 cut the interaction's time by 12 % against cells of h on an
// H100 (fewer candidates outside the support), but each cell costs a 4-byte start: taken while the
// starts stay within 24 bytes a particle (the 3-D dam break needs about 20), else cells of h, unless
// only cells of 2h/3 fit a short periodic axis.
inline int gpu_cell_reach(const DomainBox& d, double h, int dim, std::size_t particles, double skin = 0) {
  if (const int r = cell_reach_env()) return r;
  const CellGrid g = make_cell_grid(d, h, dim, 3, skin);  // throws only where every reach would
  if (g.reach != 3 || double(g.ncells()) <= 6.0 * double(particles)) return g.reach;
  try {
    return make_cell_grid(d, h, dim, 2, skin).reach;
  } catch (const std::runtime_error&) {
    return 3;
  }
}

}  // namespace fsph
