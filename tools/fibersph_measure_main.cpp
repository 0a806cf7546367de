// fibersph-measure: flow front, spread and fibre-orientation statistics from a run's snapshots.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fibersph_measure.h"
#include "io/atomic_file.h"
#include "io/snapshot.h"

namespace fs = std::filesystem;
using namespace fsph;
using namespace fsph::tools;

namespace {

const char* const kUsage =
    "usage: fibersph-measure front OUTDIR [--axis x|y|z] [--min-neighbours K] [--dp X] [--out FILE.csv]\n"
    "       fibersph-measure orient OUTDIR [--time T] [--band W] [--xmin X] [--xmax X] [--dp X] [--out FILE.csv]\n"
    "       fibersph-measure spread OUTDIR [--sectors N] [--cx X --cy Y] [--min-neighbours K] [--dp X] [--out FILE.csv]\n"
    "       fibersph-measure summary OUTDIR [--time T] [front and orient options, no --out]\n"
    "       fibersph-measure --help\n"
    "Reads OUTDIR/part_NNNN.fsph. CSV goes to stdout, or atomically to --out. Lengths in m, times in s.\n"
    "dp is the snapshot's dp attribute unless --dp is given.\n"
    "\n"
    "front: one row per snapshot, columns t,front,speed.\n"
    "  front = largest coordinate along --axis (default x) among fluid particles that have at least\n"
    "  K (--min-neighbours, default 3) other fluid particles within 1.5 dp, so that detached spray\n"
    "  does not count; nan when no particle qualifies. speed = central difference of front over t\n"
    "  (one-sided at the first and last snapshot; nan for a single snapshot).\n"
    "\n"
    "spread: one row per snapshot, columns t,radius_mean,radius_min,radius_max,diameter_x,diameter_y,height,on_mould,\n"
    "  edge_radius,edge_min,edge_max.\n"
    "  For a fluid spreading on a horizontal plate (z up), e.g. a slump flow. The radius of each of\n"
    "  N equal angular sectors (--sectors, default 8) about (cx, cy) (default: the fluid's centroid)\n"
    "  is the horizontal distance to its outermost particle that has K fluid neighbours within\n"
    "  1.5 dp (as for front), plus dp/2: the fluid's edge. diameter_x, diameter_y: extents of those\n"
    "  particles along x and y plus dp (the two diameters of a slump-flow test); height: their\n"
    "  extent along z plus dp. Where the case has a moving boundary (a mould), fluid level with its\n"
    "  lowest particle or above is in the mould or stuck to it: on_mould counts it, and the\n"
    "  extents leave it out. edge_radius, edge_min, edge_max: mean, min and max\n"
    "  over the sectors of the layer's edge, where the fluid below the mould thins below one full layer\n"
    "  (one particle per dp^2 of plate, counted in annuli 1.5 dp wide, linear between their mid radii).\n"
    "  A few fingers or particles ahead of the rim, which set a sector's outermost particle at fine dp,\n"
    "  do not move it, nor do particles clumped into columns. All three are nan if any sector holds no\n"
    "  full layer.\n"
    "\n"
    "orient: one snapshot (nearest to --time, default the last), one row per band, columns\n"
    "  band,count,a_xx,a_yy,a_zz,a_xy,a_xz,a_yz,lambda_max_of_mean,mean_lambda_max,mean_a_xx,mean_a_yy\n"
    "  Particles: fluid with xmin <= x <= xmax (--xmin/--xmax, default all). Walls from that fluid:\n"
    "  y0 = min y - dp/2, y1 = max y + dp/2 (side walls), z0 = min z - dp/2 (floor),\n"
    "  z1 = max z + dp/2 (top of the fluid in the x range, not the local free surface).\n"
    "  Bands of width W (--band, default 0.01): all; wall_ymin y - y0 < W; centre_y |y - (y0+y1)/2| < W/2;\n"
    "  wall_ymax y1 - y < W; floor z - z0 < W; mid_z |z - (z0+z1)/2| < W/2; top z1 - z < W.\n"
    "  Statistics over the band's fibre particles (has_orient = 1): count; a_ij the mean tensor;\n"
    "  lambda_max_of_mean its largest eigenvalue (1 all fibres parallel, 1/3 isotropic);\n"
    "  mean_lambda_max the mean of each particle's largest eigenvalue (>= lambda_max_of_mean: the\n"
    "  difference is disorder between particles); mean_a_xx, mean_a_yy repeat a_xx, a_yy.\n"
    "  An empty band has count 0 and nan statistics.\n"
    "\n"
    "summary: the front (with its speed from the neighbouring snapshots) and the orient bands of\n"
    "  the snapshot nearest to --time, as a table.\n"
    "Errors: a one-line message and exit code 1.\n";

struct Options {
  std::string cmd, outdir, out;
  int axis = 0, min_neighbours = 3, sectors = 8;
  double cx = std::numeric_limits<double>::quiet_NaN(), cy = std::numeric_limits<double>::quiet_NaN();
  double dp = 0, time = std::numeric_limits<double>::quiet_NaN(), band = 0.01;
  double xmin = -std::numeric_limits<double>::infinity(), xmax = std::numeric_limits<double>::infinity();
};

int fail(const std::string& msg) {
  std::fprintf(stderr, "fibersph-measure: error: %s\n", msg.c_str());
  return 1;
}

bool parse_double(const char* s, double* out) {
  if (!s || !*s) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (errno || *end || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";  // printf may write -nan for 0/0
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<std::string> snapshots_of(const std::string& outdir) {
  std::error_code ec;
  if (!fs::is_directory(outdir, ec)) throw std::runtime_error("'" + outdir + "' is not a folder");
  auto files = list_snapshots(outdir);
  if (files.empty()) throw std::runtime_error("no snapshots (part_NNNN.fsph) found in '" + outdir + "'");
  return files;
}

// Index of the snapshot nearest to t (the earlier one on a tie); the last one for NaN.
std::size_t nearest(const std::vector<std::string>& files, double t) {
  if (std::isnan(t)) return files.size() - 1;
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const double di = std::fabs(snapshot_time(files[i]) - t);
    if (di < d) d = di, best = i;
  }
  return best;
}

void emit(const Options& o, const std::string& text, const std::string& what) {
  if (o.out.empty()) {
    std::fputs(text.c_str(), stdout);
    return;
  }
  write_file_atomic(o.out, text);
  std::printf("fibersph-measure: %s written to %s\n", what.c_str(), o.out.c_str());
}

double front_of(const Snapshot& s, const std::string& file, const Options& o) {
  const double x = front_position(s, o.axis, o.min_neighbours, 1.5 * snapshot_dp(s, file, o.dp));
  if (std::isnan(x))
    std::fprintf(stderr, "fibersph-measure: warning: %s: no fluid particle has %d fluid neighbours within 1.5 dp\n",
                 file.c_str(), o.min_neighbours);
  return x;
}

int run_front(const Options& o) {
  const auto files = snapshots_of(o.outdir);
  std::vector<double> t(files.size()), x(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Snapshot s = read_snapshot(files[i]);
    t[i] = s.time;
    x[i] = front_of(s, files[i], o);
  }
  const auto v = front_speeds(t, x);
  std::string csv = "t,front,speed\n";
  for (std::size_t i = 0; i < files.size(); ++i) csv += fmt(t[i]) + "," + fmt(x[i]) + "," + fmt(v[i]) + "\n";
  emit(o, csv, "front of " + std::to_string(files.size()) + " snapshots");
  return 0;
}

int run_spread(const Options& o) {
  const auto files = snapshots_of(o.outdir);
  std::string csv =
      "t,radius_mean,radius_min,radius_max,diameter_x,diameter_y,height,on_mould,edge_radius,edge_min,edge_max\n";
  for (const auto& file : files) {
    const Snapshot s = read_snapshot(file);
    const double dp = snapshot_dp(s, file, o.dp);
    const SpreadStats r = spread_stats(s, SpreadOptions{o.cx, o.cy, o.sectors, o.min_neighbours, 1.5 * dp, dp});
    csv += fmt(s.time) + "," + fmt(r.radius_mean) + "," + fmt(r.radius_min) + "," + fmt(r.radius_max) + "," +
           fmt(r.diameter_x) + "," + fmt(r.diameter_y) + "," + fmt(r.height) + "," + std::to_string(r.on_mould) + "," +
           fmt(r.edge_radius) + "," + fmt(r.edge_min) + "," + fmt(r.edge_max) + "\n";
  }
  emit(o, csv, "spread of " + std::to_string(files.size()) + " snapshots");
  return 0;
}

std::vector<BandStats> bands_of(const Snapshot& s, const std::string& file, const Options& o) {
  return orient_bands(s, OrientRegion{o.xmin, o.xmax, o.band, snapshot_dp(s, file, o.dp)});
}

int run_orient(const Options& o) {
  const auto files = snapshots_of(o.outdir);
  const std::string& file = files[nearest(files, o.time)];
  const Snapshot s = read_snapshot(file);
  std::vector<BandStats> bands;
  try {
    bands = bands_of(s, file, o);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  std::string csv = "band,count,a_xx,a_yy,a_zz,a_xy,a_xz,a_yz,lambda_max_of_mean,mean_lambda_max,mean_a_xx,mean_a_yy\n";
  for (const auto& b : bands) {
    csv += b.name + "," + std::to_string(b.count);
    for (double m : b.mean) csv += "," + fmt(m);
    csv += "," + fmt(b.lambda_max_of_mean) + "," + fmt(b.mean_lambda_max) + "," + fmt(b.mean[0]) + "," + fmt(b.mean[1]) + "\n";
  }
  std::fprintf(stderr, "fibersph-measure: orient: %s (t = %s)\n", file.c_str(), fmt(s.time).c_str());
  emit(o, csv, "orientation bands of " + fs::path(file).filename().string());
  return 0;
}

int run_summary(const Options& o) {
  const auto files = snapshots_of(o.outdir);
  const std::size_t i = nearest(files, o.time);
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == files.size() ? i : i + 1;
  std::vector<double> t, x;
  Snapshot s;
  for (std::size_t k = a; k <= b; ++k) {
    Snapshot sk = read_snapshot(files[k]);
    t.push_back(sk.time);
    x.push_back(front_of(sk, files[k], o));
    if (k == i) s = std::move(sk);
  }
  const double speed = front_speeds(t, x)[i - a];
  std::printf("snapshot %s  t = %s s  dp = %s m\n", fs::path(files[i]).filename().string().c_str(),
              fmt(s.time).c_str(), fmt(snapshot_dp(s, files[i], o.dp)).c_str());
  std::printf("front (%c, >= %d fluid neighbours within 1.5 dp): %s m  speed %s m/s\n", "xyz"[o.axis],
              o.min_neighbours, fmt(x[i - a]).c_str(), fmt(speed).c_str());
  if (!s.find("orient")) {
    std::printf("orientation: none (the run carried no fibres)\n");
    return 0;
  }
  const auto bands = bands_of(s, files[i], o);
  std::printf("orientation, band %s m, x in [%s, %s]:\n", fmt(o.band).c_str(), fmt(o.xmin).c_str(), fmt(o.xmax).c_str());
  std::printf("%-10s %8s %7s %7s %7s %7s %7s %7s %10s %10s\n", "band", "count", "a_xx", "a_yy", "a_zz", "a_xy",
              "a_xz", "a_yz", "lmax(mean)", "mean(lmax)");
  for (const auto& bs : bands)
    std::printf("%-10s %8zu %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %10.3f %10.3f\n", bs.name.c_str(), bs.count,
                bs.mean[0], bs.mean[1], bs.mean[2], bs.mean[3], bs.mean[4], bs.mean[5], bs.lambda_max_of_mean,
                bs.mean_lambda_max);
  return 0;
}

// Returns an error message, empty when the options are valid.
std::string parse(int argc, char** argv, Options* o) {
  if (argc < 2) return "no subcommand given (front, spread, orient or summary; see --help)";
  o->cmd = argv[1];
  if (o->cmd != "front" && o->cmd != "spread" && o->cmd != "orient" && o->cmd != "summary")
    return "unknown subcommand '" + o->cmd + "' (front, spread, orient or summary; see --help)";
  const bool spread = o->cmd == "spread", front = o->cmd == "front" || o->cmd == "summary",
             orient = o->cmd == "orient" || o->cmd == "summary";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto number = [&](double* out, bool positive) {
      ++i;
      if (!parse_double(v, out) || (positive && !(*out > 0))) return a + " needs a " + (positive ? "positive " : "") + "number";
      return std::string();
    };
    std::string err;
    if (a.empty() || a[0] != '-') {
      if (!o->outdir.empty()) return "more than one output folder given ('" + o->outdir + "', '" + a + "')";
      o->outdir = a;
      continue;
    }
    const bool applies = a == "--dp" || (a == "--out" && o->cmd != "summary") ||
                         (front && (a == "--axis" || a == "--min-neighbours")) ||
                         (spread && (a == "--sectors" || a == "--cx" || a == "--cy" || a == "--min-neighbours")) ||
                         (orient && (a == "--time" || a == "--band" || a == "--xmin" || a == "--xmax"));
    const bool known = a == "--dp" || a == "--out" || a == "--axis" || a == "--min-neighbours" || a == "--time" ||
                       a == "--band" || a == "--xmin" || a == "--xmax" || a == "--sectors" || a == "--cx" || a == "--cy";
    if (!known) return "unknown option '" + a + "' (see --help)";
    if (!applies) return "option " + a + " does not apply to '" + o->cmd + "'";
    if (a == "--dp") err = number(&o->dp, true);
    else if (a == "--band") err = number(&o->band, true);
    else if (a == "--time") err = number(&o->time, false);
    else if (a == "--xmin") err = number(&o->xmin, false);
    else if (a == "--xmax") err = number(&o->xmax, false);
    else if (a == "--cx") err = number(&o->cx, false);
    else if (a == "--cy") err = number(&o->cy, false);
    else if (a == "--sectors") {
      double k = 0;
      err = number(&k, true);
      if (err.empty() && (k != std::floor(k) || k > 360)) err = "--sectors needs a whole number 1-360";
      o->sectors = int(k);
    }
    else if (a == "--out") {
      ++i;
      if (!v || !*v) return "--out needs a file name";
      o->out = v;
    } else if (a == "--axis") {
      ++i;
      const std::string s = v ? v : "";
      if (s != "x" && s != "y" && s != "z") return "--axis needs x, y or z";
      o->axis = s[0] - 'x';
    } else {  // --min-neighbours
      double k = 0;
      err = number(&k, false);
      if (err.empty() && (k < 0 || k != std::floor(k) || k > 1000)) err = "--min-neighbours needs a whole number 0-1000";
      o->min_neighbours = int(k);
    }
    if (!err.empty()) return err;
  }
  if (o->outdir.empty()) return "no output folder given (see --help)";
  if (o->xmin > o->xmax) return "--xmin is larger than --xmax";
  if (std::isnan(o->cx) != std::isnan(o->cy)) return "--cx and --cy go together";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  Options o;
  const std::string err = parse(argc, argv, &o);
  if (!err.empty()) return fail(err);
  try {
    if (o.cmd == "front") return run_front(o);
    if (o.cmd == "orient") return run_orient(o);
    if (o.cmd == "spread") return run_spread(o);
    return run_summary(o);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
