// Measurements from snapshots for fibersph-measure: the flow front (fibersph_measure_front.cpp),
// the spread on a plate (fibersph_measure_spread.cpp) and orientation statistics in bands
// across the channel (fibersph_measure_orient.cpp).
// Errors throw std::runtime_error with a one-line message.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "io/snapshot.h"

namespace fsph::tools {

// Particle spacing: `override_dp` when > 0, else the snapshot's "dp" attribute; throws when
// neither exists.
double snapshot_dp(const Snapshot& s, const std::string& path, double override_dp);
// Time of a snapshot from its header only (snapshots of big runs are tens of MB each).
double snapshot_time(const std::string& path);

// The fluid particles of a snapshot, hashed in cells of size `radius`, for the question the
// front measurements ask: does a particle have at least K other fluid particles within radius
// (part of the bulk), or is it detached spray?
class FluidCloud {
 public:
  FluidCloud(const Snapshot& s, double radius);
  std::size_t size() const { return p_.size() / 3; }
  const double* pos(std::size_t i) const { return &p_[3 * i]; }
  bool supported(std::size_t i, int min_neighbours) const;
  // Largest score over the supported particles; score(x) NaN skips a particle; NaN when none.
  template <class F> double largest(const F& score, int min_neighbours) const;

 private:
  std::int64_t cell(std::size_t i, int c) const;
  std::vector<double> p_;  // xyz interleaved
  double radius_, lo_[3] = {0, 0, 0};
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed_;  // (cell key, particle), sorted
};

// Flow front: the largest coordinate along `axis` (0 x, 1 y, 2 z) among fluid particles with at
// least `min_neighbours` other fluid particles within `radius`; NaN when none qualifies.
double front_position(const Snapshot& s, int axis, int min_neighbours, double radius);

// Spread of a fluid on a horizontal plate (z up), e.g. a slump flow. Radii are measured from
// (cx, cy) (the fluid's centroid where NaN) to the outermost supported particle of each of
// `sectors` equal angular sectors, plus dp/2 (the particle's own extent): the fluid's edge.
// The layer's edge is where the fluid thins below one full layer of particles (by count per plate
// area, in annuli): a few fingers or particles ahead of the rim, which decide a sector's outermost
// particle at fine dp, do not move it, nor do particles clumped into columns.
struct SpreadOptions {
  double cx, cy;
  int sectors, min_neighbours;
  double radius, dp;
};
struct SpreadStats {
  double cx = 0, cy = 0;
  double radius_mean = 0, radius_min = 0, radius_max = 0;  // over the sectors
  double diameter_x = 0, diameter_y = 0;  // extent of the supported fluid along x and y, edges included
  double height = 0;                      // top of the supported fluid above its bottom, edges included,
                                          // below a mould's lower edge (where there is a mould)
  // Fluid above the lowest moving-boundary particle: in a lifted mould or stuck to it, not on the
  // plate (0 without moving boundaries). A stoppage relation takes the volume without it.
  std::size_t on_mould = 0;
  std::vector<double> sector_radius;      // NaN for a sector without fluid
  // The layer's edge: mean, min and max over the sectors; all three NaN if any sector holds no full layer.
  double edge_radius = 0, edge_min = 0, edge_max = 0;
};
SpreadStats spread_stats(const Snapshot& s, const SpreadOptions& o);
// Central differences of x over t, one-sided at the ends; NaN for a single point.
std::vector<double> front_speeds(const std::vector<double>& t, const std::vector<double>& x);

struct BandStats {
  std::string name;
  std::size_t count = 0;
  double mean[6] = {0, 0, 0, 0, 0, 0};  // xx yy zz xy xz yz
  double lambda_max_of_mean = 0;
  double mean_lambda_max = 0;
};
struct OrientRegion {
  double xmin, xmax;  // particles outside are ignored (infinite when not given)
  double band;        // band width
  double dp;          // walls and floor lie dp/2 beyond the outermost fluid particles
};
// Bands all, wall_ymin, centre_y, wall_ymax, floor, mid_z, top (definitions in the --help
// text of fibersph_measure_main.cpp). Throws when the snapshot has no "orient" field.
std::vector<BandStats> orient_bands(const Snapshot& s, const OrientRegion& r);

template <class F> double FluidCloud::largest(const F& score, int min_neighbours) const {
  std::vector<std::pair<double, std::uint32_t>> c;
  c.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) {
    const double v = score(pos(i));
    if (!std::isnan(v)) c.emplace_back(v, std::uint32_t(i));
  }
  // Visited from the largest score down: the first supported one ends the search, so only a
  // few neighbour counts are needed even for millions of particles.
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [v, i] : c)
    if (supported(i, min_neighbours)) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fsph::tools
