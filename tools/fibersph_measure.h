// Measurements from snapshots for fibersph-measure: the flow front (fibersph_measure_front.cpp)
// and orientation statistics in bands across the channel (fibersph_measure_orient.cpp).
// Errors throw std::runtime_error with a one-line message.
#pragma once
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace fsph::tools {

// Particle spacing: `override_dp` when > 0, else the snapshot's "dp" attribute; throws when
// neither exists.
double snapshot_dp(const Snapshot& s, const std::string& path, double override_dp);
// Time of a snapshot from its header only (snapshots of big runs are tens of MB each).
double snapshot_time(const std::string& path);

// Flow front: the largest coordinate along `axis` (0 x, 1 y, 2 z) among fluid particles with at
// least `min_neighbours` other fluid particles within `radius`; NaN when none qualifies.
double front_position(const Snapshot& s, int axis, int min_neighbours, double radius);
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

}  // namespace fsph::tools
