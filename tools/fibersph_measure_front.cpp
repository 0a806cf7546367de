// Flow front: candidates are visited from the largest coordinate down, and the first one with
// enough fluid neighbours is the front, so only a few neighbour counts are needed even for
// millions of particles. Neighbours come from a cell hash: particles sorted by a packed
// cell key of cell size = radius, each query reading the 27 surrounding cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "fibersph_measure.h"
#include "particles/particle_view.h"

namespace fsph::tools {
namespace {

constexpr int kBits = 21;  // per axis in a 64-bit key
constexpr std::int64_t kMaxCells = (std::int64_t(1) << kBits) - 3;  // cells 1..2^21-2: a spare one each side

std::uint64_t pack(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  return std::uint64_t(ix) << (2 * kBits) | std::uint64_t(iy) << kBits | std::uint64_t(iz);
}

}  // namespace

double front_position(const Snapshot& s, int axis, int min_neighbours, double radius) {
  const SnapshotField *pos = s.find("pos"), *kind = s.find("kind");
  if (!pos || pos->ncomp != 3 || !kind) throw std::runtime_error("snapshot lacks the pos or kind field");
  std::vector<double> p;  // fluid positions, xyz interleaved
  p.reserve(3 * s.np);
  for (std::size_t i = 0; i < s.np; ++i)
    if (kind->get(i) == kKindFluid)
      for (int c = 0; c < 3; ++c) p.push_back(pos->get(i, c));
  const std::size_t n = p.size() / 3;
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();

  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return p[3 * a + axis] > p[3 * b + axis]; });
  if (min_neighbours <= 0) return p[3 * order[0] + axis];

  double lo[3], hi[3];
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = p[c];
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], p[3 * i + c]);
      hi[c] = std::max(hi[c], p[3 * i + c]);
    }
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(lo[c]) || !std::isfinite(hi[c]) || (hi[c] - lo[c]) / radius > double(kMaxCells))
      throw std::runtime_error("fluid extent too large or not finite for a cell grid of size 1.5 dp");
  // Cell indices start at 1 so that the neighbour cells of the first one stay non-negative.
  auto cell = [&](std::size_t i, int c) { return std::int64_t((p[3 * i + c] - lo[c]) / radius) + 1; };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) keyed[i] = {pack(cell(i, 0), cell(i, 1), cell(i, 2)), std::uint32_t(i)};
  std::sort(keyed.begin(), keyed.end());

  const double r2 = radius * radius;
  for (const std::uint32_t i : order) {
    const std::int64_t cx = cell(i, 0), cy = cell(i, 1), cz = cell(i, 2);
    int count = 0;
    for (std::int64_t dx = -1; dx <= 1 && count < min_neighbours; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && count < min_neighbours; ++dy)
        for (std::int64_t dz = -1; dz <= 1 && count < min_neighbours; ++dz) {
          const std::uint64_t key = pack(cx + dx, cy + dy, cz + dz);
          auto it = std::lower_bound(keyed.begin(), keyed.end(), std::make_pair(key, std::uint32_t(0)));
          for (; it != keyed.end() && it->first == key; ++it) {
            const std::uint32_t j = it->second;
            if (j == i) continue;
            const double ex = p[3 * j] - p[3 * i], ey = p[3 * j + 1] - p[3 * i + 1], ez = p[3 * j + 2] - p[3 * i + 2];
            if (ex * ex + ey * ey + ez * ez <= r2 && ++count >= min_neighbours) break;
          }
        }
    if (count >= min_neighbours) return p[3 * i + axis];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> front_speeds(const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> v(n, std::numeric_limits<double>::quiet_NaN());
  if (n < 2) return v;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v[i] = (x[b] - x[a]) / (t[b] - t[a]);  // equal times give inf/NaN, printed as such
  }
  return v;
}

}  // namespace fsph::tools
