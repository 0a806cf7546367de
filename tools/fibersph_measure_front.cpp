// Flow front. Neighbours come from a cell hash: fluid particles sorted by a packed cell key of
// cell size = radius, each query reading the 27 surrounding cells.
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

FluidCloud::FluidCloud(const Snapshot& s, double radius) : radius_(radius) {
  const SnapshotField *pos = s.find("pos"), *kind = s.find("kind");
  if (!pos || pos->ncomp != 3 || !kind) throw std::runtime_error("snapshot lacks the pos or kind field");
  p_.reserve(3 * s.np);
  for (std::size_t i = 0; i < s.np; ++i)
    if (kind->get(i) == kKindFluid)
      for (int c = 0; c < 3; ++c) p_.push_back(pos->get(i, c));
  const std::size_t n = size();
  if (n == 0) return;
  double hi[3];
  for (int c = 0; c < 3; ++c) lo_[c] = hi[c] = p_[c];
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      lo_[c] = std::min(lo_[c], p_[3 * i + c]);
      hi[c] = std::max(hi[c], p_[3 * i + c]);
    }
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(lo_[c]) || !std::isfinite(hi[c]) || (hi[c] - lo_[c]) / radius > double(kMaxCells))
      throw std::runtime_error("fluid extent too large or not finite for a cell grid of size 1.5 dp");
  keyed_.resize(n);
  for (std::size_t i = 0; i < n; ++i) keyed_[i] = {pack(cell(i, 0), cell(i, 1), cell(i, 2)), std::uint32_t(i)};
  std::sort(keyed_.begin(), keyed_.end());
}

// Cell indices start at 1 so that the neighbour cells of the first one stay non-negative.
std::int64_t FluidCloud::cell(std::size_t i, int c) const { return std::int64_t((p_[3 * i + c] - lo_[c]) / radius_) + 1; }

bool FluidCloud::supported(std::size_t i, int min_neighbours) const {
  if (min_neighbours <= 0) return true;
  const std::int64_t cx = cell(i, 0), cy = cell(i, 1), cz = cell(i, 2);
  const double r2 = radius_ * radius_;
  int count = 0;
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const std::uint64_t key = pack(cx + dx, cy + dy, cz + dz);
        auto it = std::lower_bound(keyed_.begin(), keyed_.end(), std::make_pair(key, std::uint32_t(0)));
        for (; it != keyed_.end() && it->first == key; ++it) {
          const std::uint32_t j = it->second;
          if (j == i) continue;
          const double ex = p_[3 * j] - p_[3 * i], ey = p_[3 * j + 1] - p_[3 * i + 1], ez = p_[3 * j + 2] - p_[3 * i + 2];
          if (ex * ex + ey * ey + ez * ez <= r2 && ++count >= min_neighbours) return true;
        }
      }
  return false;
}

double front_position(const Snapshot& s, int axis, int min_neighbours, double radius) {
  const FluidCloud f(s, radius);
  return f.largest([axis](const double* x) { return x[axis]; }, min_neighbours);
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
