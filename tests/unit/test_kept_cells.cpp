// SymplecticSorts 1 keeps a sort's cells for the next predictor: with cells of (2h + 2 skin) / reach
// and the chord cut reaching a skin further, both neighbour loops still find every pair of
// particles that have moved up to the skin since the sort (a brute-force search is the reference);
// cells of 2h / reach lose pairs under the same moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "neighbours/cell_grid_setup.h"

using namespace fsph;

namespace {

struct Kept {
  std::vector<Vec3d> pos;   // moved positions, in the order of the sort
  std::vector<CellPos> pc;  // relative to the cells of the sort
  std::vector<unsigned> begin, end;
};

// The cells of pos (sorted by cell), then every particle moved by its entry of move.
Kept keep_cells(const CellGrid& g, const std::vector<Vec3d>& pos, const std::vector<Vec3d>& move) {
  Kept k;
  const unsigned nc = g.ncells();
  k.begin.assign(nc, 0);
  k.end.assign(nc, 0);
  unsigned m = 0;
  for (unsigned c = 0; c < nc; ++c) {
    while (m < pos.size() && g.cell_of(pos[m]) < c) ++m;
    k.begin[c] = m;
  }
  for (unsigned c = 0; c < nc; ++c) k.end[c] = c + 1 < nc ? k.begin[c + 1] : unsigned(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    k.pos.push_back(pos[i] + move[i]);
    k.pc.push_back(g.cell_pos_in(k.pos.back(), g.cell_of(pos[i]), std::uint8_t(i % 3)));
  }
  return k;
}

// Sorts the particles by cell, then moves each by up to `move` (any direction) keeping its cell.
Kept sort_then_move(const CellGrid& g, std::vector<Vec3d> pos, double move, int dim, unsigned seed) {
  std::sort(pos.begin(), pos.end(), [&](const Vec3d& a, const Vec3d& b) { return g.cell_of(a) < g.cell_of(b); });
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0, 1);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<Vec3d> d(pos.size());
  for (Vec3d& x : d) {
    x = {n01(rng), dim == 2 ? 0.0 : n01(rng), n01(rng)};
    const double r = move * (u01(rng) < 0.5 ? 1.0 : u01(rng));  // half of them the whole way
    x = (r / std::sqrt(norm2(x))) * x;
  }
  return keep_cells(g, pos, d);
}

// |x_a - x_b|^2 to the nearest periodic image.
double image_r2(const DomainBox& d, const Vec3d& a, const Vec3d& b) {
  double x[3] = {a.x - b.x, a.y - b.y, a.z - b.z};
  for (int c = 0; c < 3; ++c)
    if (d.periodic[c]) {
      const double L = d.max[c] - d.min[c];
      x[c] -= L * std::round(x[c] / L);
    }
  return x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
}

// Pairs (i < j) within the support at the moved positions.
std::set<std::pair<unsigned, unsigned>> brute_force(const Kept& k, const DomainBox& d, double support2) {
  std::set<std::pair<unsigned, unsigned>> out;
  for (unsigned i = 0; i < k.pos.size(); ++i)
    for (unsigned j = i + 1; j < k.pos.size(); ++j)
      if (image_r2(d, k.pos[i], k.pos[j]) < support2) out.insert({i, j});
  return out;
}

struct Found {
  std::size_t pairs = 0, missed = 0, extra = 0;
};

// Both loops against the brute force; pairs within 1e-6 of the support's edge may fall either way.
Found compare(const DomainBox& d, double h, int dim, int reach, double skin, double move, unsigned seed) {
  CellGrid g = make_cell_grid(d, h, dim, reach, skin);
  g.pad = float(skin);
  std::mt19937 rng(seed);
  std::vector<Vec3d> pos;
  for (int n = 0; n < 1200; ++n) {
    double x[3];
    for (int a = 0; a < 3; ++a) x[a] = dim == 2 && a == 1 ? d.min[1] : std::uniform_real_distribution<double>(d.min[a], d.max[a])(rng);
    pos.push_back({x[0], x[1], x[2]});
  }
  const Kept k = sort_then_move(g, pos, move, dim, seed + 1);
  const double support2 = 4 * h * h;
  const auto ref = brute_force(k, d, support2);
  const auto near_edge = [&](unsigned i, unsigned j) {
    return std::abs(std::sqrt(image_r2(d, k.pos[i], k.pos[j])) - 2 * h) < 1e-6 * h;
  };
  Found f;
  // Loops: the host's cell-relative one, the absolute one, and the device's buffered one.
  for (int loop = 0; loop < 3; ++loop) {
    std::set<std::pair<unsigned, unsigned>> got;
    for (unsigned i = 0; i < k.pos.size(); ++i) {
      const auto add = [&](unsigned j) { got.insert({std::min(i, j), std::max(i, j)}); };
      const auto add_rel = [&](unsigned j, const Vec3<float>&, float) { add(j); };
      if (loop == 0)
        for_each_neighbour_rel<false>(g, k.begin.data(), k.end.data(), k.pc.data(), i, float(support2), add_rel);
      else if (loop == 2)
        for_each_neighbour_rel<true>(g, k.begin.data(), k.end.data(), k.pc.data(), i, float(support2), add_rel);
      else
        for_each_neighbour_abs(g, k.begin.data(), k.end.data(), k.pos.data(), k.pos[i],
                               [&](unsigned j, const Vec3d&, double r2) {
                                 if (r2 < support2 && j != i) add(j);
                               });
    }
    for (const auto& p : ref)
      if (!got.count(p) && !near_edge(p.first, p.second)) ++f.missed;
    for (const auto& p : got)
      if (!ref.count(p) && !near_edge(p.first, p.second)) ++f.extra;
    f.pairs += ref.size();
  }
  return f;
}

const DomainBox kBox{{0, 0, 0}, {0.05, 0.04, 0.045}, {0, 0, 0}};
const DomainBox kPeriodic{{-0.03, 0, 0.2}, {0.03, 0.04, 0.25}, {1, 1, 0}};
const DomainBox kSlab2d{{5, 0, 0}, {5.06, 0, 0.05}, {1, 0, 1}};

}  // namespace

TEST(KeptCells, EveryPairWithinTheSkin) {
  const double h = 0.005, skin = 0.1 * h;
  for (int reach : {1, 2, 3}) {
    for (const DomainBox* d : {&kBox, &kPeriodic}) {
      const Found f = compare(*d, h, 3, reach, skin, skin, 3 + unsigned(reach));
      EXPECT_GT(f.pairs, 20000u) << "reach " << reach;
      EXPECT_EQ(f.missed, 0u) << "reach " << reach;
      EXPECT_EQ(f.extra, 0u) << "reach " << reach;
    }
    const Found f2 = compare(kSlab2d, 0.004, 2, reach, 0.1 * 0.004, 0.1 * 0.004, 9);
    EXPECT_EQ(f2.missed, 0u) << "2-D, reach " << reach;
    EXPECT_EQ(f2.extra, 0u) << "2-D, reach " << reach;
  }
}

// The same moves without the skin lose pairs: what the skin is for (and what this test would see).
TEST(KeptCells, CellsWithoutTheSkinLosePairs) {
  const double h = 0.005;
  std::size_t missed = 0;
  for (int reach : {2, 3}) missed += compare(kBox, h, 3, reach, 0, 0.1 * h, 21).missed;
  EXPECT_GT(missed, 0u);
}

TEST(KeptCells, SkinWidensTheCells) {
  const double h = 0.005;
  const CellGrid g0 = make_cell_grid(kBox, h, 3, 3), g1 = make_cell_grid(kBox, h, 3, 3, 0.1 * h);
  EXPECT_NEAR(g0.cell_size(0), 2 * h / 3, 1e-12);
  EXPECT_NEAR(g1.cell_size(0), 2.2 * h / 3, 1e-12);
  EXPECT_EQ(g1.skin, 0.1 * h);
  // A periodic axis of 6.2 h holds 3 cells of 2h but not of 2.2 h: no skin there (sorted every pass).
  const DomainBox slab{{0, 0, 0}, {6.2 * h, 0.05, 0.05}, {1, 0, 0}};
  const CellGrid g2 = make_cell_grid(slab, h, 3, 1, 0.1 * h);
  EXPECT_EQ(g2.skin, 0.0);
  EXPECT_EQ(g2.n[0], 3);
}

// A neighbour sorted just inside a cell whose nearest face lies beyond the support, then moved a
// skin towards the particle: the chord cut must reach the skin further to keep it.
TEST(KeptCells, ChordCutReachesTheSkin) {
  const double h = 1, skin = 0.1;
  const DomainBox d{{0, 0, 0}, {5.5, 5.5, 5.5}, {0, 0, 0}};
  CellGrid g = make_cell_grid(d, h, 3, 3, skin);  // cells of 2.2 / 3
  const double s = g.cell_size(0);
  const std::vector<Vec3d> pos = {{0.15, 2.0, 2.0}, {3 * s + 0.001, 2.0, 2.0}};  // cells 0 and 3 along x
  const Kept k = keep_cells(g, pos, {{0, 0, 0}, {-skin, 0, 0}});
  ASSERT_LT(std::sqrt(norm2(k.pos[0] - k.pos[1])), 2 * h);  // neighbours once moved
  const auto found = [&](float pad) {
    g.pad = pad;
    bool seen = false;
    for_each_neighbour_rel(g, k.begin.data(), k.end.data(), k.pc.data(), 0, float(4 * h * h),
                           [&](unsigned j, const Vec3<float>&, float) { seen = seen || j == 1; });
    return seen;
  };
  EXPECT_FALSE(found(0.f));  // the cut alone drops the cell
  EXPECT_TRUE(found(float(skin)));
}
