// Spread of a fluid on a plate (slump flow): radius per angular sector, diameters, height.
#include <stdexcept>

#include "fibersph_measure.h"

namespace fsph::tools {

SpreadStats spread_stats(const Snapshot& s, const SpreadOptions& o) {
  if (o.sectors < 1) throw std::runtime_error("spread needs at least one sector");
  const FluidCloud f(s, o.radius);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SpreadStats r;
  r.cx = o.cx, r.cy = o.cy;
  if (f.size() == 0) {
    r.radius_mean = r.radius_min = r.radius_max = r.diameter_x = r.diameter_y = r.height = nan;
    r.sector_radius.assign(o.sectors, nan);
    return r;
  }
  if (std::isnan(r.cx) || std::isnan(r.cy)) {
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < f.size(); ++i) sx += f.pos(i)[0], sy += f.pos(i)[1];
    r.cx = sx / double(f.size()), r.cy = sy / double(f.size());
  }
  const double pi = std::acos(-1.0), width = 2 * pi / o.sectors, cx = r.cx, cy = r.cy;
  const int k = o.min_neighbours;
  double sum = 0;
  int counted = 0;
  r.radius_min = std::numeric_limits<double>::infinity(), r.radius_max = -r.radius_min;
  for (int sec = 0; sec < o.sectors; ++sec) {
    const double rr = f.largest([&](const double* x) {
      const double a = std::atan2(x[1] - cy, x[0] - cx) + pi;  // 0 .. 2 pi
      const int in = std::min(o.sectors - 1, int(a / width));
      return in == sec ? std::hypot(x[0] - cx, x[1] - cy) : nan;
    }, k);
    const double edge = rr + 0.5 * o.dp;
    r.sector_radius.push_back(edge);
    if (std::isnan(edge)) continue;
    sum += edge, ++counted;
    r.radius_min = std::min(r.radius_min, edge), r.radius_max = std::max(r.radius_max, edge);
  }
  r.radius_mean = counted ? sum / counted : nan;
  if (!counted) r.radius_min = r.radius_max = nan;
  auto extent = [&](int c) {
    return f.largest([c](const double* x) { return x[c]; }, k) + f.largest([c](const double* x) { return -x[c]; }, k) + o.dp;
  };
  r.diameter_x = extent(0), r.diameter_y = extent(1);
  r.height = extent(2);
  return r;
}

}  // namespace fsph::tools
