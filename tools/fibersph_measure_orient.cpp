// Orientation statistics in bands across the width (y) and height (z) of the channel. Walls,
// floor and top are placed from the fluid itself (dp/2 beyond its outermost particles in the
// selected x range), so the tool needs no geometry from the case.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/eigen_sym3.h"
#include "fibersph_measure.h"
#include "particles/particle_view.h"

namespace fsph::tools {

std::vector<BandStats> orient_bands(const Snapshot& s, const OrientRegion& r) {
  const SnapshotField *pos = s.find("pos"), *kind = s.find("kind"), *orient = s.find("orient"),
                      *has = s.find("has_orient");
  if (!pos || pos->ncomp != 3 || !kind) throw std::runtime_error("snapshot lacks the pos or kind field");
  if (!orient || orient->ncomp != 6)
    throw std::runtime_error("snapshot has no orient field (6 components): the run carried no fibres");
  auto selected = [&](std::size_t i) {
    const double x = pos->get(i, 0);
    return kind->get(i) == kKindFluid && x >= r.xmin && x <= r.xmax;
  };
  const double inf = std::numeric_limits<double>::infinity();
  double ylo = inf, yhi = -inf, zlo = inf, zhi = -inf;
  for (std::size_t i = 0; i < s.np; ++i) {
    if (!selected(i)) continue;
    const double y = pos->get(i, 1), z = pos->get(i, 2);
    ylo = std::min(ylo, y), yhi = std::max(yhi, y), zlo = std::min(zlo, z), zhi = std::max(zhi, z);
  }
  if (ylo > yhi) throw std::runtime_error("no fluid particles in the selected x range");
  const double y0 = ylo - r.dp / 2, y1 = yhi + r.dp / 2, ym = (y0 + y1) / 2;
  const double z0 = zlo - r.dp / 2, z1 = zhi + r.dp / 2, zm = (z0 + z1) / 2;
  const double b = r.band, hb = r.band / 2;

  std::vector<BandStats> out(7);
  const char* names[7] = {"all", "wall_ymin", "centre_y", "wall_ymax", "floor", "mid_z", "top"};
  double sum[7][6] = {}, lsum[7] = {};
  for (int k = 0; k < 7; ++k) out[k].name = names[k];
  for (std::size_t i = 0; i < s.np; ++i) {
    if (!selected(i)) continue;
    const Sym3<double> a{orient->get(i, 0), orient->get(i, 1), orient->get(i, 2),
                         orient->get(i, 3), orient->get(i, 4), orient->get(i, 5)};
    if (has ? has->get(i) == 0 : max_abs(a) == 0) continue;  // no fibres on this particle
    const double y = pos->get(i, 1), z = pos->get(i, 2);
    const bool in[7] = {true, y - y0 < b, std::fabs(y - ym) < hb, y1 - y < b, z - z0 < b, std::fabs(z - zm) < hb, z1 - z < b};
    const double lmax = eigen_sym3(a).w[0];
    const double c[6] = {a.xx, a.yy, a.zz, a.xy, a.xz, a.yz};
    for (int k = 0; k < 7; ++k) {
      if (!in[k]) continue;
      ++out[k].count;
      for (int m = 0; m < 6; ++m) sum[k][m] += c[m];
      lsum[k] += lmax;
    }
  }
  for (int k = 0; k < 7; ++k) {
    BandStats& st = out[k];
    const double n = double(st.count);  // 0: NaN throughout, an empty band
    for (int m = 0; m < 6; ++m) st.mean[m] = sum[k][m] / n;
    const Sym3<double> mean{st.mean[0], st.mean[1], st.mean[2], st.mean[3], st.mean[4], st.mean[5]};
    st.lambda_max_of_mean = st.count ? eigen_sym3(mean).w[0] : std::nan("");
    st.mean_lambda_max = lsum[k] / n;
  }
  return out;
}

}  // namespace fsph::tools
