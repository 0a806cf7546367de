// Uniform grid of cells of side >= 2h / reach over the simulation domain; a particle's
// neighbours lie within `reach` cells of its own along each axis. reach 2 (cells of h) scans
// 5^3 h^3 = 125 h^3 around a particle instead of 27 x 8 h^3 = 216 h^3 with reach 1 (cells of
// 2h): 40 % fewer candidates for the same 4/3 pi (2h)^3 of real neighbours. Particles are sorted by
// cell index so that the members of a cell are contiguous (coherent memory on CPU and GPU).
// Periodic axes have an integer number of cells over the period; a neighbour found across
// the period is shifted by it.
#pragma once
#include "core/hd.h"
#include "core/vec3.h"

namespace fsph {

struct CellGrid {
  double origin[3];
  double inv_size[3];
  double period[3];  // domain length along each axis
  int n[3];          // cells per axis (1 along y in 2-D)
  int periodic[3];
  int reach;         // cells scanned on each side

  FIBERSPH_INL unsigned ncells() const { return unsigned(n[0]) * unsigned(n[1]) * unsigned(n[2]); }
  FIBERSPH_INL int coord(double x, int a) const {
    int c = int(floor((x - origin[a]) * inv_size[a]));
    return c < 0 ? 0 : (c >= n[a] ? n[a] - 1 : c);
  }
  FIBERSPH_INL unsigned index(int cx, int cy, int cz) const {
    return unsigned(cx) + unsigned(n[0]) * (unsigned(cy) + unsigned(n[1]) * unsigned(cz));
  }
  FIBERSPH_INL unsigned cell_of(const Vec3d& p) const { return index(coord(p.x, 0), coord(p.y, 1), coord(p.z, 2)); }
};

// Calls f(j, dx, r2) for every particle j in the cells around position pi, with
// dx = pi - x_j (period-shifted) in double. cell_begin/cell_end index the sorted arrays.
template <class F>
FIBERSPH_INL void for_each_neighbour(const CellGrid& g, const unsigned* cell_begin, const unsigned* cell_end,
                                     const Vec3d* pos, const Vec3d& pi, F&& f) {
  const int c0[3] = {g.coord(pi.x, 0), g.coord(pi.y, 1), g.coord(pi.z, 2)};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = g.n[a] == 1 ? 0 : -g.reach;
    hi[a] = g.n[a] == 1 ? 0 : g.reach;
  }
  for (int dz = lo[2]; dz <= hi[2]; ++dz) {
    int cz = c0[2] + dz;
    double sz = 0;
    if (cz < 0 || cz >= g.n[2]) {
      if (!g.periodic[2]) continue;
      sz = cz < 0 ? -g.period[2] : g.period[2];
      cz = cz < 0 ? cz + g.n[2] : cz - g.n[2];
    }
    for (int dy = lo[1]; dy <= hi[1]; ++dy) {
      int cy = c0[1] + dy;
      double sy = 0;
      if (cy < 0 || cy >= g.n[1]) {
        if (!g.periodic[1]) continue;
        sy = cy < 0 ? -g.period[1] : g.period[1];
        cy = cy < 0 ? cy + g.n[1] : cy - g.n[1];
      }
      // The row of cells along x is one contiguous range of the sorted arrays, unless it wraps.
      const int xlo = c0[0] + lo[0], xhi = c0[0] + hi[0];
      if (!g.periodic[0] || (xlo >= 0 && xhi < g.n[0])) {
        const int a0 = xlo < 0 ? 0 : xlo, a1 = xhi >= g.n[0] ? g.n[0] - 1 : xhi;
        const unsigned e = cell_end[g.index(a1, cy, cz)];
        for (unsigned j = cell_begin[g.index(a0, cy, cz)]; j < e; ++j) {
          const Vec3d d{pi.x - pos[j].x, pi.y - (pos[j].y + sy), pi.z - (pos[j].z + sz)};
          f(j, d, d.x * d.x + d.y * d.y + d.z * d.z);
        }
        continue;
      }
      for (int dx = lo[0]; dx <= hi[0]; ++dx) {
        int cx = c0[0] + dx;
        double sx = 0;
        if (cx < 0 || cx >= g.n[0]) {
          sx = cx < 0 ? -g.period[0] : g.period[0];
          cx = cx < 0 ? cx + g.n[0] : cx - g.n[0];
        }
        const unsigned c = g.index(cx, cy, cz);
        const unsigned e = cell_end[c];
        for (unsigned j = cell_begin[c]; j < e; ++j) {
          // Neighbour j seen from the cell that was wrapped: its image sits one period away.
          const Vec3d d{pi.x - (pos[j].x + sx), pi.y - (pos[j].y + sy), pi.z - (pos[j].z + sz)};
          f(j, d, d.x * d.x + d.y * d.y + d.z * d.z);
        }
      }
    }
  }
}

}  // namespace fsph
