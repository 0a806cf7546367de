// Spread of a fluid on a plate (slump flow): radius per angular sector, diameters, height.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fibersph_measure.h"
#include "particles/particle_view.h"

namespace fsph::tools {

namespace {

// The angular sector of (x, y) about the centre, of `sectors` equal ones from angle -pi.
int sector_of(double x, double y, int sectors) {
  const double pi = std::acos(-1.0);
  return std::min(sectors - 1, int((std::atan2(y, x) + pi) / (2 * pi / sectors)));
}

// The layer's edge per sector: fluid below the rim counted in annuli 1.5 dp wide; the edge is where
// the count per plate area falls below one particle per dp^2 (one full layer, on either lattice),
// linearly between the annuli's mid radii, from the outermost annulus at or above it.
void layer_edge(const FluidCloud& f, double rim, const SpreadOptions& o, SpreadStats& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), pi = std::acos(-1.0), dr = 1.5 * o.dp;
  const double width = 2 * pi / o.sectors;
  std::vector<std::vector<double>> n(o.sectors);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.pos(i)[0] - r.cx, y = f.pos(i)[1] - r.cy;
    if (!(f.pos(i)[2] < rim) || !std::isfinite(x) || !std::isfinite(y)) continue;
    auto& row = n[sector_of(x, y, o.sectors)];
    const std::size_t b = std::size_t(std::hypot(x, y) / dr);
    if (row.size() <= b) row.resize(b + 1, 0.0);
    row[b] += 1;
  }
  r.edge_radius = 0, r.edge_min = std::numeric_limits<double>::infinity(), r.edge_max = 0;
  for (auto& row : n) {
    for (std::size_t b = 0; b < row.size(); ++b)  // particles per dp^2 of the annulus' sector
      row[b] *= o.dp * o.dp / (0.5 * width * dr * dr * double(2 * b + 1));
    std::size_t last = row.size();
    for (std::size_t b = row.size(); b-- > 0;)
      if (row[b] >= 1) {
        last = b;
        break;
      }
    if (last == row.size()) {
      r.edge_radius = r.edge_min = r.edge_max = nan;
      return;
    }
    const double next = last + 1 < row.size() ? row[last + 1] : 0.0;
    const double e = (double(last) + 0.5 + (row[last] - 1) / (row[last] - next)) * dr;
    r.edge_radius += e / o.sectors, r.edge_min = std::min(r.edge_min, e), r.edge_max = std::max(r.edge_max, e);
  }
}

}  // namespace

SpreadStats spread_stats(const Snapshot& s, const SpreadOptions& o) {
  if (o.sectors < 1) throw std::runtime_error("spread needs at least one sector");
  const FluidCloud f(s, o.radius);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SpreadStats r;
  r.cx = o.cx, r.cy = o.cy;
  // A fluid particle level with the rim or above it sits in or on the mould.
  double rim = std::numeric_limits<double>::infinity();
  const SnapshotField *pos = s.find("pos"), *kind = s.find("kind");
  for (std::size_t i = 0; i < s.np; ++i)
    if (kind->get(i) == kKindMovingBound) rim = std::min(rim, pos->get(i, 2));
  for (std::size_t i = 0; i < f.size(); ++i) r.on_mould += f.pos(i)[2] >= rim;
  if (f.size() == 0) {
    r.radius_mean = r.radius_min = r.radius_max = r.diameter_x = r.diameter_y = r.height = nan;
    r.edge_radius = r.edge_min = r.edge_max = nan;
    r.sector_radius.assign(o.sectors, nan);
    return r;
  }
  if (std::isnan(r.cx) || std::isnan(r.cy)) {
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < f.size(); ++i) sx += f.pos(i)[0], sy += f.pos(i)[1];
    r.cx = sx / double(f.size()), r.cy = sy / double(f.size());
  }
  const int k = o.min_neighbours;
  // One walk from the outermost particle in: each sector takes its first supported particle.
  std::vector<std::pair<double, std::uint32_t>> by_radius(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    by_radius[i] = {std::hypot(f.pos(i)[0] - r.cx, f.pos(i)[1] - r.cy), std::uint32_t(i)};
  std::sort(by_radius.begin(), by_radius.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  r.sector_radius.assign(o.sectors, nan);
  int filled = 0;
  for (const auto& [rr, i] : by_radius) {
    const int sec = sector_of(f.pos(i)[0] - r.cx, f.pos(i)[1] - r.cy, o.sectors);
    if (!std::isnan(r.sector_radius[sec]) || !f.supported(i, k)) continue;
    r.sector_radius[sec] = rr + 0.5 * o.dp;
    if (++filled == o.sectors) break;
  }
  double sum = 0;
  int counted = 0;
  r.radius_min = std::numeric_limits<double>::infinity(), r.radius_max = -r.radius_min;
  for (const double edge : r.sector_radius) {
    if (std::isnan(edge)) continue;
    sum += edge, ++counted;
    r.radius_min = std::min(r.radius_min, edge), r.radius_max = std::max(r.radius_max, edge);
  }
  r.radius_mean = counted ? sum / counted : nan;
  if (!counted) r.radius_min = r.radius_max = nan;
  auto extent = [&](int c) {
    auto below = [rim, nan](const double* x, double v) { return x[2] < rim ? v : nan; };
    return f.largest([&](const double* x) { return below(x, x[c]); }, k) +
           f.largest([&](const double* x) { return below(x, -x[c]); }, k) + o.dp;
  };
  r.diameter_x = extent(0), r.diameter_y = extent(1);
  r.height = extent(2);
  layer_edge(f, rim, o, r);
  return r;
}

}  // namespace fsph::tools
