// Uniform grid of cells of side >= (2h + 2 skin) / reach over the simulation domain (skin 0 but for
// SymplecticSorts 1, cell_grid_setup.h); a particle's neighbours lie within `reach` cells of its own along each axis. reach 2 (cells of h) scans
// 5^3 h^3 = 125 h^3 around a particle instead of 27 x 8 h^3 = 216 h^3 with reach 1 (cells of
// 2h): 40 % fewer candidates for the same 4/3 pi (2h)^3 of real neighbours. Particles are sorted by
// cell index so that the members of a cell are contiguous (coherent memory on CPU and GPU).
// Periodic axes have an integer number of cells over the period; a neighbour found across
// the period is shifted by it.
#pragma once
#include <type_traits>

#include "core/hd.h"
#include "core/vec3.h"
#include "particles/particle_view.h"

namespace fsph {

struct CellGrid {
  double origin[3];
  double inv_size[3];
  double period[3];  // domain length along each axis
  int n[3];          // cells per axis (1 along y in 2-D)
  int periodic[3];
  int reach;         // cells scanned on each side
  // SymplecticSorts 1 keeps a sort's cells for the next step's predictor: cells of (2h + 2 skin) / reach
  // hold every pair while no particle has left its cell by more than skin (m; 0: cells of 2h / reach).
  double skin;
  float pad;  // this pass's extra reach of the chord cut: the skin while cells are kept, else 0

  FIBERSPH_INL unsigned ncells() const { return unsigned(n[0]) * unsigned(n[1]) * unsigned(n[2]); }
  FIBERSPH_INL int coord(double x, int a) const {
    int c = int(floor((x - origin[a]) * inv_size[a]));
    return c < 0 ? 0 : (c >= n[a] ? n[a] - 1 : c);
  }
  FIBERSPH_INL unsigned index(int cx, int cy, int cz) const {
    return unsigned(cx) + unsigned(n[0]) * (unsigned(cy) + unsigned(n[1]) * unsigned(cz));
  }
  FIBERSPH_INL unsigned cell_of(const Vec3d& p) const { return index(coord(p.x, 0), coord(p.y, 1), coord(p.z, 2)); }
  FIBERSPH_INL int span(int a) const { return n[a] == 1 ? 0 : reach; }  // cells scanned each side
  FIBERSPH_INL double cell_size(int a) const { return inv_size[a] > 0 ? 1.0 / inv_size[a] : 0.0; }
  // p relative to the origin of its cell (clamped to the grid like coord()), the cell and the
  // particle's kind (ncells() <= kMaxCells: make_cell_grid takes a smaller reach or refuses).
  FIBERSPH_INL CellPos cell_pos(const Vec3d& p, std::uint8_t kind = 0) const {
    const int c[3] = {coord(p.x, 0), coord(p.y, 1), coord(p.z, 2)};
    return cell_pos_at(p, c, kind);
  }
  // p relative to a given cell, the one it was sorted into and may since have left by up to the
  // skin (SymplecticSorts 1: the predictor keeps the last sort's cells).
  FIBERSPH_INL CellPos cell_pos_in(const Vec3d& p, unsigned cell, std::uint8_t kind) const {
    const unsigned nx = unsigned(n[0]), ny = unsigned(n[1]);
    const int c[3] = {int(cell % nx), int((cell / nx) % ny), int(cell / (nx * ny))};
    return cell_pos_at(p, c, kind);
  }
  FIBERSPH_INL CellPos cell_pos_at(const Vec3d& p, const int (&c)[3], std::uint8_t kind) const {
    return {float(p.x - (origin[0] + c[0] * cell_size(0))), float(p.y - (origin[1] + c[1] * cell_size(1))),
            float(p.z - (origin[2] + c[2] * cell_size(2))), index(c[0], c[1], c[2]) | unsigned(kind) << kCellBits};
  }
};

// Calls f(j, dx, r2) for every particle j in the cells around position pi, with
// dx = pi - x_j (period-shifted) in double. cell_begin/cell_end index the sorted arrays.
template <class F>
FIBERSPH_INL void for_each_neighbour_abs(const CellGrid& g, const unsigned* cell_begin, const unsigned* cell_end,
                                     const Vec3d* pos, const Vec3d& pi, F&& f) {
  const int c0[3] = {g.coord(pi.x, 0), g.coord(pi.y, 1), g.coord(pi.z, 2)};
  const int hi[3] = {g.span(0), g.span(1), g.span(2)}, lo[3] = {-hi[0], -hi[1], -hi[2]};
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

// The same in float from cell-relative positions: x_i - x_j = (r_i - r_j) + (c_i - c_j) size per
// axis, where c_i - c_j is the cell offset the loop is at (the image's, across a period), so no
// absolute coordinate enters and the error stays ~1e-7 of the cell size anywhere in the domain.
// Along x the offset comes from the neighbour's cell index (a row of cells is one range).
// Only pairs within r2 < support2 (j != i) reach f; f may read pc[j] again (the kind in its cell
// word, ParticleView::kind_nb): the compiler reuses the load the distance made.
// Two savings, neither of which changes a result bit (same pairs, same order, same arithmetic):
// - each row of cells is cut to the chord of the support sphere: a row whose nearest point is
//   beyond the support is skipped, the others lose the cells outside the sphere's x extent;
// - on the GPU, in-support pairs are collected per row of cells and then handed to f in order, so
//   that the threads of a warp run f together on real neighbours instead of each idling through
//   the candidates outside the support. The CPU hands each pair over at once (same order). The
//   buffer holds one row's pairs, so an entry is the bare index and its distance is rebuilt with
//   the row's offsets, as the scan made it.
// Benchmark knob (-D in CMAKE_CUDA_FLAGS; the same pairs in the same order): FIBERSPH_PAIR_BUFFER_SIZE
// entries (default 32). A plane's pairs at once (sessions 9-16) was 1.6-3x slower on an H100, a ring of
// pairs that the warp's lanes run as they agree between rows 21 % slower (session 21), and the buffer
// handed over every two rows 8 % slower (session 27): bench/results/gpu_pair_buffer_variants.md,
// gpu_register_cap.md.
constexpr unsigned kMaxNeighbourIndex = 0xFFFFFFFFu;  // particle indices are unsigned
#ifdef __CUDA_ARCH__
constexpr bool kBufferPairs = true;
#else
constexpr bool kBufferPairs = false;  // the host may ask for the buffer (a test of the device's path)
#endif
#ifndef FIBERSPH_PAIR_BUFFER_SIZE
#define FIBERSPH_PAIR_BUFFER_SIZE 32
#endif
constexpr int kPairBuffer = FIBERSPH_PAIR_BUFFER_SIZE;

struct alignas(16) PairBuffer {  // in local memory: indexed at run time
  unsigned b[kPairBuffer];
  FIBERSPH_INL PairBuffer() {}  // left uninitialised: every entry is written before it is read
  FIBERSPH_INL unsigned& operator[](int k) { return b[k]; }
};

template <bool Buffered = kBufferPairs, class F>
FIBERSPH_INL void for_each_neighbour_rel(const CellGrid& g, const unsigned* cell_begin, const unsigned* cell_end,
                                         const CellPos* pc, unsigned i, float support2, F&& f) {
  const CellPos pi = pc[i];
  const unsigned ci = pi.cell(), nxy = unsigned(g.n[0]) * unsigned(g.n[1]);
  const int c0[3] = {int(ci % unsigned(g.n[0])), int((ci / unsigned(g.n[0])) % unsigned(g.n[1])), int(ci / nxy)};
  const float sx = float(g.cell_size(0)), sy = float(g.cell_size(1)), sz = float(g.cell_size(2));
  const float inv_sx = 1.f / sx;  // the chord's cells by a product: reach2's margin covers its rounding
  const int hi[3] = {g.span(0), g.span(1), g.span(2)}, lo[3] = {-hi[0], -hi[1], -hi[2]};
  // The cut keeps a relative margin of 1e-4 on support2, far above the float error (~1e-7) of
  // the distances it bounds, so no pair that the exact test accepts is cut. Kept cells (g.pad > 0):
  // a neighbour may lie up to the skin (any direction) from its cell, while the cut measures from
  // where the particle is now, so the cut reaches a skin further (the cells' size holds both
  // particles' moves along the scanned axes).
  const float padded = g.pad > 0.f ? sqrtf(support2) + g.pad : 0.f;
  const float reach2 = (g.pad > 0.f ? padded * padded : support2) * 1.0001f;
  // Nearest distance along an axis from the particle (at r relative to its cell of size s) to the
  // cells at offset d: a lower bound wherever r lies (outside [0, s) for a particle clamped at the
  // grid's edge, or one that left a kept cell).
  const auto gap = [](int d, float r, float s) {
    const float e = d > 0 ? float(d) * s - r : (d < 0 ? r - float(d + 1) * s : 0.f);
    return e > 0 ? e : 0.f;
  };
  PairBuffer buf;
  int nbuf = 0;
  const auto dist = [&](const CellPos& pj, unsigned base, float oy, float oz) {
    return Vec3<float>{pi.x - pj.x + float(int(base - pj.cell())) * sx, oy - pj.y, oz - pj.z};
  };
  // The row's buffered pairs, with the row's offsets: base - cell_j is the x cell offset c_i - c_j.
  const auto flush = [&](unsigned base, float oy, float oz) {
    for (int k = 0; k < nbuf; ++k) {
      const unsigned j = buf[k];
      const Vec3<float> d = dist(pc[j], base, oy, oz);
      f(j, d, d.x * d.x + d.y * d.y + d.z * d.z);
    }
    nbuf = 0;
  };
  // Candidates j in [b, e) of a row, x offsets from base. Direct: handed over at once (a cell of
  // a wrapped row, scanned cell by cell).
  // Buffered, the candidates go in chunks no longer than the buffer's room, so it cannot fill inside
  // one: every candidate's index is stored and the count steps past those in support, no branch a
  // candidate (a row rarely has more than a chunk: the flush between chunks keeps the pairs' order).
  // Only the particle's own row (its image's, across a period) can hold i: the other rows' chunks
  // skip the test j != i (one instruction a candidate).
  const auto chunk = [&](unsigned b, unsigned stop, unsigned base, float oy, float oz, auto own_row) {
    for (unsigned j = b; j < stop; ++j) {
      const Vec3<float> d = dist(pc[j], base, oy, oz);
      buf[nbuf] = j;
      const bool in = d.x * d.x + d.y * d.y + d.z * d.z < support2;
      nbuf += decltype(own_row)::value ? in & (j != i) : in;
    }
  };
  const unsigned own_row = ci - unsigned(c0[0]);
  const auto scan = [&](unsigned b, unsigned e, unsigned base, float oy, float oz, bool direct) {
    if (Buffered && !direct) {
      const bool own = base - unsigned(c0[0]) == own_row;
      while (b < e) {
        const unsigned room = unsigned(kPairBuffer - nbuf), stop = e - b > room ? b + room : e;
        if (own) chunk(b, stop, base, oy, oz, std::true_type{});
        else chunk(b, stop, base, oy, oz, std::false_type{});
        b = stop;
        if (b < e) flush(base, oy, oz);
      }
      return;
    }
    for (unsigned j = b; j < e; ++j) {
      const Vec3<float> d = dist(pc[j], base, oy, oz);
      const float r2 = d.x * d.x + d.y * d.y + d.z * d.z;
      if (r2 < support2 && j != i) f(j, d, r2);  // at once: the same pairs in the same order
    }
  };
  for (int dz = lo[2]; dz <= hi[2]; ++dz) {
    const float ez = gap(dz, pi.z, sz);
    if (ez * ez >= reach2) continue;
    int cz = c0[2] + dz;
    if (cz < 0 || cz >= g.n[2]) {
      if (!g.periodic[2]) continue;
      cz = cz < 0 ? cz + g.n[2] : cz - g.n[2];
    }
    const float oz = pi.z - float(dz) * sz;
    for (int dy = lo[1]; dy <= hi[1]; ++dy) {
      const float ey = gap(dy, pi.y, sy), rem = reach2 - ez * ez - ey * ey;
      if (rem <= 0) continue;
      int cy = c0[1] + dy;
      if (cy < 0 || cy >= g.n[1]) {
        if (!g.periodic[1]) continue;
        cy = cy < 0 ? cy + g.n[1] : cy - g.n[1];
      }
      const float oy = pi.y - float(dy) * sy;
      // The x cells that the chord of half-length sqrt(rem) touches.
      // On the GPU by the reciprocal square root (a few ulps, far inside reach2's margin): the chord
      // only bounds the cells, so the pairs and every result bit stay those of sqrtf.
#ifdef __CUDA_ARCH__
      const float ext = rem * rsqrtf(rem);
#else
      const float ext = sqrtf(rem);
#endif
      int xl = int(floorf((pi.x - ext) * inv_sx)), xh = int(floorf((pi.x + ext) * inv_sx));
      xl = xl < lo[0] ? lo[0] : xl;
      xh = xh > hi[0] ? hi[0] : xh;
      const int xlo = c0[0] + xl, xhi = c0[0] + xh;
      const unsigned row = g.index(0, cy, cz);
      if (!g.periodic[0] || (xlo >= 0 && xhi < g.n[0])) {
        const int a0 = xlo < 0 ? 0 : xlo, a1 = xhi >= g.n[0] ? g.n[0] - 1 : xhi;
        if (a0 > a1) continue;
        const unsigned base = unsigned(c0[0]) + row;
        scan(cell_begin[row + unsigned(a0)], cell_end[row + unsigned(a1)], base, oy, oz, false);
        flush(base, oy, oz);
        continue;
      }
      for (int dx = xl; dx <= xh; ++dx) {  // the row wraps: cell by cell, images one period away
        int cx = c0[0] + dx;
        if (cx < 0 || cx >= g.n[0]) cx = cx < 0 ? cx + g.n[0] : cx - g.n[0];
        const unsigned c = row + unsigned(cx);
        scan(cell_begin[c], cell_end[c], c - unsigned(dx), oy, oz, true);
      }
    }
  }
}

// The neighbours of particle i within the kernel support: f(j, dx, r2) for r2 < support2, j != i,
// with dx = x_i - x_j and r2 in Real. Double runs read the double positions, single runs the
// cell-relative ones (pc, valid since the last sort).
template <class Real, class F>
FIBERSPH_INL void for_each_neighbour(const CellGrid& g, const unsigned* cell_begin, const unsigned* cell_end,
                                     const ParticleView<Real>& v, unsigned i, Real support2, F&& f) {
  if constexpr (sizeof(Real) == sizeof(float)) {
    for_each_neighbour_rel(g, cell_begin, cell_end, v.pc, i, support2, f);
  } else {
    for_each_neighbour_abs(g, cell_begin, cell_end, v.pos, v.pos[i], [&](unsigned j, const Vec3d& d, double r2) {
      if (r2 < support2 && j != i) f(j, d, r2);
    });
  }
}

}  // namespace fsph
