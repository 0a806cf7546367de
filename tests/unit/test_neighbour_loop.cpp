// The single-precision neighbour loop (cell-relative float positions) finds the same pairs at
// the same distances as the double one, across periods, at grid edges and far from the origin;
// its device form (pairs buffered per row of cells) hands over the very same pairs in the same
// order as its host form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "neighbours/cell_grid_setup.h"

using namespace fsph;

namespace {

struct Sorted {
  std::vector<Vec3d> pos;
  std::vector<CellPos> pc;
  std::vector<unsigned> begin, end;
};

// Particles sorted by cell, with the cell ranges both loops read.
Sorted sort_into(const CellGrid& g, std::vector<Vec3d> pos) {
  std::sort(pos.begin(), pos.end(), [&](const Vec3d& a, const Vec3d& b) { return g.cell_of(a) < g.cell_of(b); });
  Sorted s;
  s.pos = pos;
  const unsigned nc = g.ncells();
  s.begin.assign(nc, unsigned(pos.size()));
  s.end.assign(nc, 0);
  // Every kind in the cell words: the loop must read the cells past the kind bits.
  for (unsigned i = 0; i < pos.size(); ++i) s.pc.push_back(g.cell_pos(pos[i], std::uint8_t(i % 3)));
  // Lower bounds: empty cells start where the next one does, as the engines build them.
  unsigned k = 0;
  for (unsigned c = 0; c < nc; ++c) {
    while (k < pos.size() && g.cell_of(pos[k]) < c) ++k;
    s.begin[c] = k;
  }
  for (unsigned c = 0; c < nc; ++c) s.end[c] = c + 1 < nc ? s.begin[c + 1] : unsigned(pos.size());
  return s;
}

// Checks every particle's neighbour list (r < support) from both loops.
void expect_same_pairs(const DomainBox& d, double h, int dim, int reach, const std::vector<Vec3d>& pos) {
  const CellGrid g = make_cell_grid(d, h, dim, reach);
  const Sorted s = sort_into(g, pos);
  const double support2 = 4 * h * h;
  std::size_t pairs = 0;
  for (unsigned i = 0; i < s.pos.size(); ++i) {
    std::map<unsigned, Vec3d> ref;
    for_each_neighbour_abs(g, s.begin.data(), s.end.data(), s.pos.data(), s.pos[i], [&](unsigned j, const Vec3d& dx, double r2) {
      if (r2 < support2 && j != i) ref[j] = dx;
    });
    std::map<unsigned, Vec3<float>> got;
    for_each_neighbour_rel(g, s.begin.data(), s.end.data(), s.pc.data(), i, float(support2),
                           [&](unsigned j, const Vec3<float>& dx, float r2) {
                             EXPECT_LT(r2, float(support2));
                             EXPECT_NE(j, i);
                             EXPECT_TRUE(got.emplace(j, dx).second) << "pair " << i << "-" << j << " seen twice";
                           });
    // Pairs at the support edge may fall either way in float; every other pair must match.
    for (const auto& [j, dx] : ref) {
      const double r = std::sqrt(norm2(dx));
      const auto it = got.find(j);
      if (it == got.end()) {
        EXPECT_GT(r, 2 * h * (1 - 1e-6)) << "pair " << i << "-" << j << " missed at r/h " << r / h;
        continue;
      }
      ++pairs;
      for (double e : {it->second.x - dx.x, it->second.y - dx.y, it->second.z - dx.z})
        EXPECT_LT(std::abs(e), 1e-6 * h) << "pair " << i << "-" << j;
    }
    for (const auto& [j, dx] : got) {
      if (!ref.count(j)) {
        EXPECT_GT(std::sqrt(norm2(vcast<double>(dx))), 2 * h * (1 - 1e-6)) << "extra pair " << i << "-" << j;
      }
    }
  }
  EXPECT_GT(pairs, 10 * pos.size());  // the test saw real neighbourhoods
}

std::vector<Vec3d> random_in(const DomainBox& d, int n, int dim, unsigned seed, double outside = 0) {
  std::mt19937 rng(seed);
  std::vector<Vec3d> p;
  for (int k = 0; k < n; ++k) {
    double x[3];
    for (int a = 0; a < 3; ++a) {
      const double L = d.max[a] - d.min[a];
      std::uniform_real_distribution<double> u(d.min[a] - outside * L, d.max[a] + outside * L);
      x[a] = dim == 2 && a == 1 ? d.min[1] : u(rng);
    }
    p.push_back({x[0], x[1], x[2]});
  }
  return p;
}

}  // namespace

TEST(NeighbourLoop, FloatCellRelativeMatchesDoubleFarFromOrigin) {
  // 1 km from the origin, where absolute float positions would be off by 3e-5 m (h / 100).
  const DomainBox d{{1000, 2000, -500}, {1000.06, 2000.05, -499.96}, {0, 0, 0}};
  for (int reach : {1, 2, 3}) expect_same_pairs(d, 0.005, 3, reach, random_in(d, 1500, 3, 7));
}

TEST(NeighbourLoop, FloatCellRelativeMatchesDoubleAcrossPeriods) {
  const DomainBox d{{-0.03, 0, 0.2}, {0.03, 0.04, 0.25}, {1, 1, 0}};
  for (int reach : {1, 2, 3}) expect_same_pairs(d, 0.005, 3, reach, random_in(d, 1500, 3, 11));
  const DomainBox d2{{5, 0, 0}, {5.05, 0, 0.04}, {1, 0, 1}};
  for (int reach : {1, 2, 3}) expect_same_pairs(d2, 0.004, 2, reach, random_in(d2, 800, 2, 13));
}

TEST(NeighbourLoop, FloatCellRelativeMatchesDoubleOutsideTheGrid) {
  // Particles beyond the domain are clamped into the edge cells by both loops.
  const DomainBox d{{0, 0, 0}, {0.05, 0.05, 0.05}, {0, 0, 0}};
  for (int reach : {2, 3}) expect_same_pairs(d, 0.005, 3, reach, random_in(d, 1500, 3, 17, 0.05));
}

namespace {
struct Pair {
  unsigned j;
  Vec3<float> d;
  float r2;
};
// buffered: the device's loop (pairs handed over a row at a time), else the host's direct one.
std::vector<Pair> pairs_of(const CellGrid& g, const Sorted& s, unsigned i, float support2, bool buffered) {
  std::vector<Pair> out;
  const auto f = [&](unsigned j, const Vec3<float>& d, float r2) { out.push_back({j, d, r2}); };
  if (buffered)
    for_each_neighbour_rel<true>(g, s.begin.data(), s.end.data(), s.pc.data(), i, support2, f);
  else
    for_each_neighbour_rel<false>(g, s.begin.data(), s.end.data(), s.pc.data(), i, support2, f);
  return out;
}
}  // namespace

// Dense enough (about 300 neighbours, more than kPairBuffer in a row of cells) that the buffer fills mid-row.
TEST(NeighbourLoop, BufferedPairsAreTheHostsPairsInTheSameOrder) {
  const DomainBox open{{0, 0, 0}, {0.05, 0.04, 0.03}, {0, 0, 0}};
  const DomainBox periodic{{0, 0, 0}, {0.05, 0.04, 0.03}, {1, 1, 1}};
  const DomainBox flat{{0, 0, 0}, {0.06, 0, 0.03}, {1, 0, 0}};
  for (const auto& [d, dim, n] : {std::tuple{open, 3, 12000}, std::tuple{periodic, 3, 12000}, std::tuple{flat, 2, 2500}})
    for (int reach : {1, 2, 3}) {
      const double h = 0.005;
      const CellGrid g = make_cell_grid(d, h, dim, reach);
      const Sorted s = sort_into(g, random_in(d, n, dim, 23, 0.02));
      std::size_t most = 0, most_in_row = 0;
      for (unsigned i = 0; i < s.pos.size(); i += 7) {
        const auto a = pairs_of(g, s, i, float(4 * h * h), false);
        const auto b = pairs_of(g, s, i, float(4 * h * h), true);
        ASSERT_EQ(a.size(), b.size()) << "particle " << i << " reach " << reach;
        for (std::size_t k = 0; k < a.size(); ++k) {
          ASSERT_EQ(a[k].j, b[k].j) << "particle " << i << " pair " << k;
          EXPECT_EQ(a[k].d.x, b[k].d.x);
          EXPECT_EQ(a[k].d.y, b[k].d.y);
          EXPECT_EQ(a[k].d.z, b[k].d.z);
          EXPECT_EQ(a[k].r2, b[k].r2);
        }
        most = std::max(most, a.size());
        std::map<std::pair<int, int>, std::size_t> per_row;  // (y, z) cell of j: a row (the image's row across a period)
        for (const Pair& p : a) most_in_row = std::max(most_in_row, ++per_row[{g.coord(s.pos[p.j].y, 1), g.coord(s.pos[p.j].z, 2)}]);
      }
      EXPECT_GT(most, dim == 3 ? 200u : 60u) << "reach " << reach;
      EXPECT_GT(most_in_row, std::size_t(kPairBuffer)) << "reach " << reach;  // the buffer filled and flushed mid-row
    }
}

TEST(NeighbourLoop, KindRidesInTheCellWord) {
  const DomainBox d{{0, 0, 0}, {0.05, 0.05, 0.05}, {0, 0, 0}};
  const CellGrid g = make_cell_grid(d, 0.005, 3, 2);
  for (const Vec3d& p : random_in(d, 200, 3, 19, 0.05))
    for (std::uint8_t k : {kKindFixedBound, kKindMovingBound, kKindFluid}) {
      const CellPos c = g.cell_pos(p, k);
      EXPECT_EQ(c.cell(), g.cell_of(p));
      EXPECT_EQ(c.kind(), k);
    }
  // Cell indices must stay below the kind bits: a grid of more than 2^30 cells takes a smaller reach
  // (1.1e9 cells of h, 1.4e8 of 2h here), and one too large at reach 1 is refused.
  const DomainBox big{{0, 0, 0}, {11, 10, 10}, {0, 0, 0}};
  EXPECT_EQ(make_cell_grid(big, 0.01, 3, 2).reach, 1);
  EXPECT_EQ(make_cell_grid(big, 0.01, 3, 3).reach, 1);
  EXPECT_EQ(make_cell_grid(big, 0.015, 3, 3).reach, 2);  // 1.1e9 cells of 2h/3, 3.3e8 of h
  const DomainBox huge{{0, 0, 0}, {22, 20, 20}, {0, 0, 0}};
  EXPECT_THROW(make_cell_grid(huge, 0.01, 3, 2), std::runtime_error);
}

TEST(NeighbourLoop, CellReachDefaultsAndKnob) {
  unsetenv("FIBERSPH_CELL_REACH");
  const DomainBox box{{0, 0, 0}, {0.1, 0.1, 0.1}, {0, 0, 0}};
  const double h = 0.005;  // 30^3 cells of 2h/3, 20^3 of h
  EXPECT_EQ(make_cell_grid(box, h, 3).reach, 2);        // the CPU's default
  EXPECT_EQ(gpu_cell_reach(box, h, 3, 4500), 3);         // 6 cells of 2h/3 a particle
  EXPECT_EQ(gpu_cell_reach(box, h, 3, 4499), 2);         // a sparse scene: cells of h
  // A periodic x 4.8 h long holds 7 cells of 2h/3 but not 5 of h: the sparse scene keeps 2h/3.
  const DomainBox slab{{0, 0, 0}, {4.8 * h, 0.1, 0.1}, {1, 0, 0}};
  EXPECT_EQ(make_cell_grid(slab, h, 3, 3).n[0], 7);
  EXPECT_THROW(make_cell_grid(slab, h, 3, 2), std::runtime_error);
  EXPECT_EQ(gpu_cell_reach(slab, h, 3, 10), 3);
  setenv("FIBERSPH_CELL_REACH", "1", 1);
  EXPECT_EQ(gpu_cell_reach(box, h, 3, 4500), 1);
  EXPECT_EQ(make_cell_grid(box, h, 3).reach, 1);
  setenv("FIBERSPH_CELL_REACH", "4", 1);
  EXPECT_THROW(make_cell_grid(box, h, 3), std::runtime_error);
  unsetenv("FIBERSPH_CELL_REACH");
}

