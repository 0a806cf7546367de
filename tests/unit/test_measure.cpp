// fibersph-measure run as a program on synthetic snapshots with known answers: the flow front
// ignores spray and boundary particles, its speed is the central difference; the spread of a
// layer on a plate gives the brute-force sector radii and extents; orientation bands
// across y and z give hand-computed means and eigenvalues; bad input exits with code 1.
#include <gtest/gtest.h>

#include "test_files.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/sym_tensor.h"
#include "io/snapshot.h"
#include "particles/particle_view.h"

namespace fs = std::filesystem;
using namespace fsph;
using S = Sym3<double>;

namespace {

const std::string kTool = FIBERSPH_BIN_DIR "/fibersph-measure";
constexpr double kDp = 0.01;

using test::TempDir;
using test::slurp;

struct Result {
  int code;
  std::string out, err;
};
Result run_tool(const std::string& args, const TempDir& dir) {
  const std::string o = dir / "tool.out", e = dir / "tool.err";
  const int st = std::system(("'" + kTool + "' " + args + " > '" + o + "' 2> '" + e + "'").c_str());
  Result r{WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
  fs::remove(o);
  fs::remove(e);
  return r;
}

// CSV text -> rows of cells, header included.
std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

struct Particles {
  std::vector<double> pos, orient;
  std::vector<std::uint8_t> kind, has;
  void add(double x, double y, double z, std::uint8_t k, const S* a = nullptr, bool fibre = true) {
    pos.insert(pos.end(), {x, y, z});
    kind.push_back(k);
    has.push_back(a && fibre ? 1 : 0);
    const S t = a ? *a : S{0, 0, 0, 0, 0, 0};
    orient.insert(orient.end(), {t.xx, t.yy, t.zz, t.xy, t.xz, t.yz});
  }
  void write(const std::string& path, double t, bool with_orient, bool with_dp = true) const {
    Snapshot s;
    s.time = t;
    s.np = kind.size();
    if (with_dp) s.attributes["dp"] = "0.01";
    s.fields.push_back(SnapshotField::make("pos", FieldType::f64, 3, pos));
    s.fields.push_back(SnapshotField::make("vel", FieldType::f32, 3, std::vector<float>(3 * s.np, 0.f)));
    s.fields.push_back(SnapshotField::make("rho", FieldType::f32, 1, std::vector<float>(s.np, 1000.f)));
    s.fields.push_back(SnapshotField::make("mk", FieldType::u16, 1, std::vector<std::uint16_t>(s.np, 1)));
    s.fields.push_back(SnapshotField::make("kind", FieldType::u8, 1, kind));
    if (with_orient) {
      s.fields.push_back(SnapshotField::make("orient", FieldType::f64, 6, orient));
      s.fields.push_back(SnapshotField::make("has_orient", FieldType::u8, 1, has));
    }
    write_snapshot(path, s);
  }
};

double lat(int i) { return (i + 0.5) * kDp; }

// A 20 x 10 x 10 fluid block shifted by `shift` along x, with spray and boundary particles
// that must not define the front: a lone particle at x = 0.40, a pair at 0.30/0.31 (one
// neighbour each), one 1.6 dp ahead of the block's face, one high above it, and a dense
// boundary cube at x = 0.5.
Particles front_block(double shift) {
  Particles p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) p.add(lat(i) + shift, lat(j), lat(k), kKindFluid);
  p.add(0.40, 0.05, 0.05, kKindFluid);
  p.add(0.30, 0.05, 0.05, kKindFluid);
  p.add(0.31, 0.05, 0.05, kKindFluid);
  p.add(lat(19) + shift + 1.6 * kDp, lat(5), lat(5), kKindFluid);
  p.add(0.1, 0.05, 0.30, kKindFluid);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p.add(0.5 + i * kDp, 0.04 + j * kDp, 0.04 + k * kDp, kKindFixedBound);
  return p;
}

}  // namespace

TEST(MeasureFront, IgnoresSprayAndGivesCentralDifferenceSpeed) {
  TempDir dir("fsph_measure");
  const double t[3] = {0.0, 0.1, 0.3}, shift[3] = {0.0, 0.05, 0.08};
  for (int n = 0; n < 3; ++n) front_block(shift[n]).write(snapshot_path(dir.path.string(), n), t[n], false);
  const std::string outdir = "'" + dir.path.string() + "'";

  Result r = run_tool("front " + outdir, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 4u) << r.out;
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "front", "speed"}));
  const double front[3] = {0.195, 0.245, 0.275};
  const double speed[3] = {(0.245 - 0.195) / 0.1, (0.275 - 0.195) / 0.3, (0.275 - 0.245) / 0.2};
  for (int n = 0; n < 3; ++n) {
    ASSERT_EQ(rows[n + 1].size(), 3u);
    EXPECT_NEAR(std::stod(rows[n + 1][0]), t[n], 1e-12);
    EXPECT_NEAR(std::stod(rows[n + 1][1]), front[n], 1e-9) << "snapshot " << n;
    EXPECT_NEAR(std::stod(rows[n + 1][2]), speed[n], 1e-8) << "snapshot " << n;
  }

  // K = 0 takes every fluid particle (the lone one), K = 1 the pair, never the boundary cube.
  r = run_tool("front " + outdir + " --min-neighbours 0", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][1]), 0.40, 1e-12);
  r = run_tool("front " + outdir + " --min-neighbours 1", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][1]), 0.31, 1e-12);
  r = run_tool("front " + outdir + " --axis z", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[2][1]), 0.095, 1e-12);
  EXPECT_NEAR(std::stod(rows_of(r.out)[2][2]), 0.0, 1e-9);

  // --out: the same CSV in the file, nothing left beside it.
  r = run_tool("front " + outdir + " --out '" + (dir / "front.csv") + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(rows_of(slurp(dir / "front.csv")), rows);
  for (const auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(MeasureFront, SpacingFromOptionWhenSnapshotHasNone) {
  TempDir dir("fsph_measure");
  front_block(0).write(dir / "part_0000.fsph", 0.0, false, /*with_dp=*/false);
  const std::string outdir = "'" + dir.path.string() + "'";
  Result r = run_tool("front " + outdir, dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no dp attribute"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--dp"), std::string::npos) << r.err;
  r = run_tool("front " + outdir + " --dp 0.01", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][1]), 0.195, 1e-12);
  EXPECT_EQ(rows_of(r.out)[1][2], "nan");  // a single snapshot has no speed
  // 1.5 dp below the lattice spacing: nobody has neighbours, the front is undefined.
  r = run_tool("front " + outdir + " --dp 0.005", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(rows_of(r.out)[1][1], "nan");
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
}

namespace {

// Reference tensors: A along x, B along (1,1,0)/sqrt2, D along (1,0,1)/sqrt2, E along
// (0,1,1)/sqrt2, I3 isotropic.
const S kA = {1, 0, 0, 0, 0, 0}, kB = {0.5, 0.5, 0, 0.5, 0, 0}, kD = {0.5, 0, 0.5, 0, 0.5, 0},
        kE = {0, 0.5, 0.5, 0, 0, 0.5}, kI3 = {1. / 3, 1. / 3, 1. / 3, 0, 0, 0};

// Fibre block i 0..19, j 0..9 (y), k 0..9 (z) at dp = 0.01: walls y = 0 and 0.1, floor z = 0,
// top z = 0.1. Wall columns j 0,1,8,9 carry A (B in the top layers k 8,9), the centre j 4,5
// I3, the others D (E in the middle layers k 4,5). Behind it (x < 0) a taller reservoir of
// fluid without fibres (z up to 0.2); boundary particles outside the walls and floor; one fluid
// particle with a tensor but has_orient = 0. isotropic: every fibre particle I3.
Particles band_block(bool isotropic) {
  Particles p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        const bool wall = j <= 1 || j >= 8, centre = j == 4 || j == 5;
        const S* a = wall ? (k >= 8 ? &kB : &kA) : centre ? &kI3 : (k == 4 || k == 5 ? &kE : &kD);
        p.add(lat(i), lat(j), lat(k), kKindFluid, isotropic ? &kI3 : a);
      }
  for (int i = -5; i < 0; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 20; ++k) p.add(lat(i), lat(j), lat(k), kKindFluid);
  for (int i = -6; i < 21; ++i)
    for (int j = -1; j <= 10; ++j) {
      p.add(lat(i), lat(j), lat(-1), kKindFixedBound);
      for (int k = 0; k < 20; ++k)
        if (j == -1 || j == 10) p.add(lat(i), lat(j), lat(k), kKindFixedBound);
    }
  p.add(lat(10), lat(4), lat(4), kKindFluid, &kA, /*fibre=*/false);
  return p;
}

struct Band {
  std::size_t count;
  S mean;
  double lmax_of_mean, mean_lmax;
};

std::map<std::string, Band> bands_of(const std::string& csv) {
  const auto rows = rows_of(csv);
  EXPECT_EQ(rows.at(0), (std::vector<std::string>{"band", "count", "a_xx", "a_yy", "a_zz", "a_xy", "a_xz", "a_yz",
                                                   "lambda_max_of_mean", "mean_lambda_max", "mean_a_xx", "mean_a_yy"}));
  std::map<std::string, Band> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& c = rows[r];
    EXPECT_EQ(c.size(), 12u);
    if (c.size() != 12) continue;
    out[c[0]] = {std::stoul(c[1]), {std::stod(c[2]), std::stod(c[3]), std::stod(c[4]), std::stod(c[5]), std::stod(c[6]), std::stod(c[7])},
                 std::stod(c[8]), std::stod(c[9])};
    EXPECT_EQ(c[10], c[2]);
    EXPECT_EQ(c[11], c[3]);
  }
  return out;
}

void expect_band(const std::map<std::string, Band>& got, const std::string& name, std::size_t count, const S& mean,
                 double lmax_of_mean, double mean_lmax) {
  SCOPED_TRACE(name);
  ASSERT_EQ(got.count(name), 1u);
  const Band& b = got.at(name);
  EXPECT_EQ(b.count, count);
  EXPECT_LT(max_abs(b.mean - mean), 1e-9);
  EXPECT_NEAR(b.lmax_of_mean, lmax_of_mean, 1e-9);
  EXPECT_NEAR(b.mean_lmax, mean_lmax, 1e-9);
}

}  // namespace

TEST(MeasureOrient, BandMeansAndEigenvaluesMatchHandValues) {
  TempDir dir("fsph_measure");
  band_block(true).write(dir / "part_0000.fsph", 0.0, true);
  band_block(false).write(dir / "part_0001.fsph", 1.0, true);
  const std::string outdir = "'" + dir.path.string() + "'";

  Result r = run_tool("orient " + outdir + " --band 0.02 --xmin 0", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("part_0001.fsph"), std::string::npos) << r.err;  // default: the last snapshot
  auto b = bands_of(r.out);
  EXPECT_EQ(b.size(), 7u);
  // Each band below holds 2 layers of 200 particles; weights are the layer fractions.
  // wall_ymin/ymax: 8 of 10 z-layers A, 2 B -> xx 0.9, yy 0.1, xy 0.1; lambda 0.5 + sqrt(0.17).
  const S wall = 0.8 * kA + 0.2 * kB;
  expect_band(b, "wall_ymin", 400, wall, 0.5 + std::sqrt(0.17), 1.0);
  expect_band(b, "wall_ymax", 400, wall, 0.5 + std::sqrt(0.17), 1.0);
  expect_band(b, "centre_y", 400, kI3, 1. / 3, 1. / 3);
  // z-layers: 4 of 10 columns wall, 2 centre, 4 other; mean lambda 0.8 + 0.2/3 = 13/15.
  // floor: (2/3, 1/15, 4/15, 0, 0.2, 0): xz block eigenvalue 7/15 + sqrt(0.08).
  expect_band(b, "floor", 400, 0.4 * kA + 0.2 * kI3 + 0.4 * kD, 7. / 15 + std::sqrt(0.08), 13. / 15);
  // mid_z: (7/15, 4/15, 4/15, 0, 0, 0.2): yz block gives 4/15 + 0.2 = 7/15, equal to xx.
  expect_band(b, "mid_z", 400, 0.4 * kA + 0.2 * kI3 + 0.4 * kE, 7. / 15, 13. / 15);
  // top: (7/15, 4/15, 4/15, 0.2, 0.2, 0): on (e_x, (e_y+e_z)/sqrt2) [[7/15, 0.2 sqrt2], [., 4/15]] -> 2/3.
  expect_band(b, "top", 400, 0.4 * kB + 0.2 * kI3 + 0.4 * kD, 2. / 3, 13. / 15);
  // all: 640 A, 160 B, 400 I3, 640 D, 160 E of 2000; its largest eigenvalue checked as a root.
  const S all = 640.0 * kA + 160.0 * kB + 400.0 * kI3 + 640.0 * kD + 160.0 * kE;
  const S all_mean = (1.0 / 2000) * all;
  ASSERT_EQ(b.count("all"), 1u);
  EXPECT_EQ(b["all"].count, 2000u);
  EXPECT_LT(max_abs(b["all"].mean - all_mean), 1e-9);
  const double l = b["all"].lmax_of_mean;
  EXPECT_NEAR(det(all_mean - S{l, l, l, 0, 0, 0}), 0.0, 1e-9);
  EXPECT_GT(l, all_mean.xx);  // above every diagonal entry: the largest root
  EXPECT_NEAR(b["all"].mean_lmax, 13. / 15, 1e-9);

  // Without --xmin the reservoir sets the top at z = 0.2: no fibres in the top band, and mid_z
  // (|z - 0.1| < 0.01) is the block's top layer k = 9.
  r = run_tool("orient " + outdir + " --band 0.02", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  b = bands_of(r.out);
  EXPECT_EQ(b["top"].count, 0u);
  EXPECT_NE(r.out.find("\ntop,0,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan\n"), std::string::npos) << r.out;
  expect_band(b, "mid_z", 200, 0.4 * kB + 0.2 * kI3 + 0.4 * kD, 2. / 3, 13. / 15);
  expect_band(b, "floor", 400, 0.4 * kA + 0.2 * kI3 + 0.4 * kD, 7. / 15 + std::sqrt(0.08), 13. / 15);

  // An x window halves every count and keeps the means.
  r = run_tool("orient " + outdir + " --band 0.02 --xmin 0 --xmax 0.1", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  b = bands_of(r.out);
  expect_band(b, "wall_ymin", 200, wall, 0.5 + std::sqrt(0.17), 1.0);
  expect_band(b, "top", 200, 0.4 * kB + 0.2 * kI3 + 0.4 * kD, 2. / 3, 13. / 15);

  // --time picks the nearest snapshot: t = 0.2 -> the isotropic one at t = 0.
  r = run_tool("orient " + outdir + " --band 0.02 --xmin 0 --time 0.2 --out '" + (dir / "o.csv") + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("part_0000.fsph"), std::string::npos) << r.err;
  b = bands_of(slurp(dir / "o.csv"));
  for (const char* name : {"wall_ymin", "centre_y", "wall_ymax", "floor", "mid_z", "top"})
    expect_band(b, name, 400, kI3, 1. / 3, 1. / 3);

  r = run_tool("summary " + outdir + " --band 0.02 --xmin 0", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("part_0001.fsph"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wall_ymin"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.195 m"), std::string::npos) << r.out;  // the fibre block's face
}

// A two-layer disc of fluid, radius 0.2, centred at (0.3, -0.2) on a boundary plate, with a
// spray particle 0.5 out in one sector: every sector's radius is its outermost lattice point
// (found here by brute force) plus dp/2, the centre is found as the centroid, the spray and
// plate never count.
TEST(MeasureSpread, SectorRadiiExtentsAndHeightOfALayer) {
  TempDir dir("fsph_measure");
  const double cx = 0.3, cy = -0.2, R = 0.2, pi = std::acos(-1.0);
  const int sectors = 6;
  Particles p;
  std::vector<double> far(sectors, 0.0);
  double xlo = 1e9, xhi = -1e9, ylo = 1e9, yhi = -1e9;
  for (int i = -25; i <= 25; ++i)
    for (int j = -25; j <= 25; ++j) {
      const double x = i * kDp, y = j * kDp, r = std::hypot(x, y);
      for (int k = -2; k < 0; ++k) p.add(cx + x, cy + y, k * kDp, kKindFixedBound);
      if (r > R) continue;
      for (int k = 0; k < 2; ++k) p.add(cx + x, cy + y, k * kDp, kKindFluid);
      const int sec = std::min(sectors - 1, int((std::atan2(y, x) + pi) / (2 * pi / sectors)));
      far[sec] = std::max(far[sec], r);
      xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
    }
  p.add(cx + 0.5, cy + 0.01, 0.0, kKindFluid);  // spray, sector of angle ~0
  p.write(dir / "part_0000.fsph", 1.5, false);

  const Result r = run_tool("spread '" + dir.path.string() + "' --sectors 6", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 2u) << r.out;
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "radius_mean", "radius_min", "radius_max", "diameter_x",
                                                "diameter_y", "height", "on_mould", "edge_radius",
                                                "edge_min", "edge_max"}));
  double mean = 0, lo = 1e9, hi = 0;
  for (double f : far) mean += (f + kDp / 2) / sectors, lo = std::min(lo, f + kDp / 2), hi = std::max(hi, f + kDp / 2);
  // The spray particle shifts the centroid by 0.5/N, which is below 1e-4 here; the radii move by less.
  EXPECT_NEAR(std::stod(rows[1][0]), 1.5, 1e-12);
  EXPECT_NEAR(std::stod(rows[1][1]), mean, 2e-4);
  EXPECT_NEAR(std::stod(rows[1][2]), lo, 2e-4);
  EXPECT_NEAR(std::stod(rows[1][3]), hi, 2e-4);
  EXPECT_NEAR(std::stod(rows[1][4]), xhi - xlo + kDp, 1e-9);
  EXPECT_NEAR(std::stod(rows[1][5]), yhi - ylo + kDp, 1e-9);
  EXPECT_NEAR(std::stod(rows[1][6]), 2 * kDp, 1e-9);
  EXPECT_EQ(rows[1][7], "0");

  // The exact centre given: the radii are the brute-force ones to round-off.
  const Result c = run_tool("spread '" + dir.path.string() + "' --sectors 6 --cx 0.3 --cy -0.2", dir);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NEAR(std::stod(rows_of(c.out)[1][1]), mean, 1e-9);
  // Without the neighbour test the spray is the edge of its sector.
  const Result k0 = run_tool("spread '" + dir.path.string() + "' --sectors 6 --cx 0.3 --cy -0.2 --min-neighbours 0", dir);
  ASSERT_EQ(k0.code, 0) << k0.err;
  EXPECT_NEAR(std::stod(rows_of(k0.out)[1][3]), std::hypot(0.5, 0.01) + kDp / 2, 1e-9);
}

// The layer's edge, three snapshots of a disc of radius R with two particles per dp^2 (columns at
// cell centres about the origin), 4 sectors: (0) two layers; (1) the same with a two-layer finger
// one column wide out to x = 0.395, which decides its sector's outermost particle but holds far
// less than a full layer per annulus; (2) the same amount clumped, four layers on every other
// column. The edge lies within half an annulus of R, by the disc's symmetry the same in every
// sector, and neither the finger nor the clumping moves it by more than a tenth of a dp. (3) A graded
// pile: two layers out to r = 0.10, then 4/3 particles per dp^2 out to 0.155, then 2/3 out to 0.21:
// the edge is where the count falls through one per dp^2, at 0.155 (the threshold, the annulus'
// area and the interpolation each move it by more than the tolerance if wrong). Seen from a centre
// outside the pile, a sector holds no fluid and the edge is nan.
TEST(MeasureSpread, LayerEdgeIgnoresFingersAndClumping) {
  TempDir dir("fsph_measure");
  const double R = 0.15;
  for (int shot = 0; shot < 4; ++shot) {
    Particles p;
    for (int i = -30; i < 40; ++i)
      for (int j = -30; j < 30; ++j) {
        const double x = (i + 0.5) * kDp, y = (j + 0.5) * kDp, rr = std::hypot(x, y);
        p.add(x, y, -kDp, kKindFixedBound);
        if (shot == 3) {
          const bool third = (i + j + 90) % 3 == 0;
          const int layers = rr <= 0.10 ? 2 : rr <= 0.155 ? 1 + third : rr <= 0.21 ? !third : 0;
          for (int k = 0; k < layers; ++k) p.add(x, y, k * kDp, kKindFluid);
          continue;
        }
        const bool in_disc = std::hypot(x, y) <= R, in_finger = shot == 1 && j == 0 && x > 0;
        if (shot == 2 && in_disc) {
          if (i % 2 == 0)
            for (int k = 0; k < 4; ++k) p.add(x, y, k * kDp, kKindFluid);
          continue;
        }
        if (in_disc || in_finger)
          for (int k = 0; k < 2; ++k) p.add(x, y, k * kDp, kKindFluid);
      }
    p.write(dir / ("part_000" + std::to_string(shot) + ".fsph"), shot, false);
  }
  const Result r = run_tool("spread '" + dir.path.string() + "' --sectors 4 --cx 0 --cy 0", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 5u) << r.out;
  auto at = [&](int shot, int col) { return std::stod(rows.at(1 + shot).at(col)); };
  EXPECT_NEAR(at(0, 8), R, 0.75 * kDp);
  EXPECT_NEAR(at(0, 9), at(0, 10), 1e-9);  // every sector alike
  EXPECT_NEAR(at(1, 8), at(0, 8), 0.1 * kDp);
  EXPECT_NEAR(at(2, 8), at(0, 8), 0.1 * kDp);
  const double tip = std::hypot(39.5 * kDp, 0.5 * kDp) + kDp / 2;
  EXPECT_NEAR(at(1, 3), tip, 1e-9);                              // the finger is its sector's outermost particle
  EXPECT_GT(at(1, 1) - at(0, 1), 0.9 * (tip - at(0, 3)) / 4);   // and moves the sector mean by a quarter of it
  EXPECT_LT(at(1, 9), at(1, 8));
  EXPECT_LT(at(1, 8), at(1, 10));  // the finger's sector reaches a little further
  EXPECT_NEAR(at(3, 8), 0.155, 0.4 * kDp);
  const Result off = run_tool("spread '" + dir.path.string() + "' --sectors 4 --cx 0.25 --cy 0", dir);
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_EQ(rows_of(off.out).at(1).at(8), "nan");
}

// A lifted mould ring (moving boundary) 10 dp above a one-layer disc, with fluid stuck level with
// its lower edge and above it: that fluid is counted in on_mould and left out of the extents.
TEST(MeasureSpread, FluidInALiftedMouldIsCountedApart) {
  TempDir dir("fsph_measure");
  Particles p;
  int stuck = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      p.add(i * kDp, j * kDp, -kDp, kKindFixedBound);
      p.add(i * kDp, j * kDp, 0.0, kKindFluid);
      const double r = std::hypot(i, j);
      if (r > 4 && r <= 5) p.add(i * kDp, j * kDp, 10 * kDp, kKindMovingBound);
      if (r > 3 && r <= 4)
        for (int k = 10; k < 13; ++k) p.add(i * kDp, j * kDp, k * kDp, kKindFluid), ++stuck;
    }
  p.write(dir / "part_0000.fsph", 2.0, false);
  const Result r = run_tool("spread '" + dir.path.string() + "' --cx 0 --cy 0", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = rows_of(r.out);
  ASSERT_EQ(rows.size(), 2u) << r.out;
  EXPECT_GT(stuck, 0);
  EXPECT_EQ(rows[1][7], std::to_string(stuck));
  EXPECT_NEAR(std::stod(rows[1][6]), kDp, 1e-9);  // the layer alone
  EXPECT_NEAR(std::stod(rows[1][4]), 21 * kDp, 1e-9);
}

TEST(MeasureErrors, OneLineMessageAndExitCodeOne) {
  TempDir dir("fsph_measure");
  const std::string outdir = "'" + dir.path.string() + "'";
  auto expect_error = [&](const std::string& args, const std::string& needle) {
    SCOPED_TRACE(args);
    const Result r = run_tool(args, dir);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("fibersph-measure: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  };
  expect_error("front '" + (dir / "missing") + "'", "missing' is not a folder");
  expect_error("front " + outdir, "no snapshots");
  front_block(0).write(dir / "part_0000.fsph", 0.0, false);
  expect_error("orient " + outdir, "no orient field");
  expect_error("front " + outdir + " --bogus", "unknown option '--bogus'");
  expect_error("front " + outdir + " --axis w", "--axis needs x, y or z");
  expect_error("front " + outdir + " --min-neighbours 2.5", "--min-neighbours");
  expect_error("orient " + outdir + " --band -1", "--band needs a positive number");
  expect_error("orient " + outdir + " --time", "--time needs a number");
  expect_error("front " + outdir + " --band 0.02", "--band does not apply to 'front'");
  expect_error("orient " + outdir + " --xmin 1 --xmax 0", "--xmin is larger than --xmax");
  expect_error("measure " + outdir, "unknown subcommand 'measure'");
  expect_error("spread " + outdir + " --cx 0.1", "--cx and --cy go together");
  expect_error("spread " + outdir + " --sectors 0", "--sectors needs a positive number");
  expect_error("spread " + outdir + " --axis z", "--axis does not apply to 'spread'");
  expect_error("", "no subcommand");
  expect_error("front", "no output folder");
  std::ofstream(dir / "part_0001.fsph") << "FSPHSNAP";  // truncated
  expect_error("front " + outdir, "part_0001.fsph");
  expect_error("orient " + outdir + " --time 5", "part_0001.fsph");
  EXPECT_EQ(run_tool("--help", dir).code, 0);
}
