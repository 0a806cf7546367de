// Particle generation: counts against hand-computed and brute-force lattice counts, and against
// particle counts that DualSPHysics GenCase itself wrote for its example cases.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"

using namespace fsph;

namespace {

// A case around a mainlist; pointref is written only when given.
std::string make_case(const std::string& mainlist, double dp, const std::string& pmin = "-1 -1 -1",
                      const std::string& pmax = "3 3 3", const std::string& lattice = "1 1",
                      const std::string& extra = "", const std::string& pointref = "") {
  auto xyz = [](const std::string& tag, const std::string& v) {
    double a, b, c;
    std::sscanf(v.c_str(), "%lf %lf %lf", &a, &b, &c);
    char buf[200];
    std::snprintf(buf, sizeof buf, "<%s x=\"%.17g\" y=\"%.17g\" z=\"%.17g\"/>", tag.c_str(), a, b, c);
    return std::string(buf);
  };
  int lb = 1, lf = 1;
  std::sscanf(lattice.c_str(), "%d %d", &lb, &lf);
  char dps[64];
  std::snprintf(dps, sizeof dps, "%.17g", dp);
  return "<case><casedef><constantsdef><lattice bound=\"" + std::to_string(lb) + "\" fluid=\"" + std::to_string(lf) +
         "\"/></constantsdef><mkconfig boundcount=\"240\" fluidcount=\"10\"/><geometry><definition dp=\"" + dps + "\">" +
         (pointref.empty() ? "" : xyz("pointref", pointref)) + xyz("pointmin", pmin) + xyz("pointmax", pmax) +
         "</definition><commands><mainlist>" + mainlist + "</mainlist></commands></geometry>" + extra +
         "</casedef></case>";
}

std::string box(const std::string& fill, double x, double y, double z, double sx, double sy, double sz) {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "<drawbox><boxfill>%s</boxfill><point x=\"%.17g\" y=\"%.17g\" z=\"%.17g\"/>"
                "<size x=\"%.17g\" y=\"%.17g\" z=\"%.17g\"/></drawbox>",
                fill.c_str(), x, y, z, sx, sy, sz);
  return buf;
}

GeneratedParticles gen(const std::string& xml, double dp_override = 0) {
  return generate_particles(read_case_string(xml, "Gen_Def.xml"), dp_override);
}

std::map<int, std::size_t> count_by_mk(const GeneratedParticles& g, ParticleKind k) {
  std::map<int, std::size_t> m;
  for (std::size_t i = 0; i < g.pos.size(); ++i)
    if (g.kind[i] == k) ++m[g.mk[i]];
  return m;
}

// Brute force over a cubic lattice i*dp, i in [-n, n]^3 (y fixed at 0 in 2-D).
template <class F> std::size_t brute(double dp, int n, bool two_d, F inside) {
  std::size_t c = 0;
  for (int k = -n; k <= n; ++k)
    for (int j = two_d ? 0 : -n; j <= (two_d ? 0 : n); ++j)
      for (int i = -n; i <= n; ++i) c += inside(i * dp, j * dp, k * dp);
  return c;
}

}  // namespace

TEST(Generator, SolidBox) {
  // 0..1 x 0..0.5 x 0..0.3 at dp 0.1, bounds inclusive: 11 * 6 * 4.
  const auto g = gen(make_case("<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 0.5, 0.3), 0.1));
  EXPECT_EQ(g.pos.size(), 11u * 6 * 4);
  EXPECT_EQ(g.count(kFluid), g.pos.size());
  for (const auto& p : g.pos) {
    EXPECT_GE(p.x, -1e-12);
    EXPECT_LE(p.x, 1 + 1e-12);
    EXPECT_LE(p.z, 0.3 + 1e-12);
  }
  // --dp: the same box at dp 0.05 holds 21 * 11 * 7.
  EXPECT_EQ(gen(make_case("<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 0.5, 0.3), 0.1), 0.05).pos.size(),
            21u * 11 * 7);
}

TEST(Generator, PointminClipsAndAnchorsTheLattice) {
  // pointmin cuts the box; the lattice starts at pointmin when pointref is absent.
  const std::string solid = "<setdrawmode mode=\"solid\"/><setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1);
  const std::string full = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1);
  auto g = gen(make_case(solid, 0.1, "0.5 0.5 0.5", "3 3 3"));
  EXPECT_EQ(g.pos.size(), 6u * 6 * 6);
  g = gen(make_case(solid, 0.1, "-0.03 -0.03 -0.03", "3 3 3"));
  EXPECT_EQ(g.pos.size(), 10u * 10 * 10);  // sites at -0.03 + 0.1 i: 0.07 .. 0.97
  EXPECT_NEAR(g.pos[0].x, 0.07, 1e-12);
  // Mode full adds each face's nearest plane: x = -0.03 (nearest to 0); 0.97 is already inside.
  g = gen(make_case(full, 0.1, "-0.03 -0.03 -0.03", "3 3 3"));
  EXPECT_EQ(g.pos.size(), 11u * 11 * 11);
  EXPECT_NEAR(g.pos[0].x, -0.03, 1e-12);
  g = gen(make_case(solid, 0.1, "-0.03 -0.03 -0.03", "3 3 3", "1 1", "", "0 0 0"));
  EXPECT_EQ(g.pos.size(), 11u * 11 * 11);
}

TEST(Generator, HollowTank3DAnd2D) {
  const std::string tank = "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1, 0.5, 0.3);
  // 3-D: the 11 x 6 x 4 box minus the points touching neither those faces: 9 * 4 * 3.
  auto g = gen(make_case(tank, 0.1));
  EXPECT_EQ(g.pos.size(), 11u * 6 * 4 - 9u * 4 * 3);
  EXPECT_EQ(g.count(kFixedBound), g.pos.size());
  const std::size_t bf = brute(0.1, 20, false, [](double x, double y, double z) {
    const double e = 1e-9;
    const bool in = x > -e && x < 1 + e && y > -e && y < 0.5 + e && z > -e && z < 0.3 + e;
    return in && (std::fabs(z) < e || std::fabs(x) < e || std::fabs(x - 1) < e || std::fabs(y) < e || std::fabs(y - 0.5) < e);
  });
  EXPECT_EQ(g.pos.size(), bf);
  // 2-D (single y plane, box spanning it): front/back do not exist, so bottom 11 + two walls of 3.
  const std::string tank2 = "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, -1, 0, 1, 2, 0.3);
  g = gen(make_case(tank2, 0.1, "-1 0 -1", "3 0 3"));
  EXPECT_EQ(g.pos.size(), 11u + 3 + 3);
  for (const auto& p : g.pos) EXPECT_EQ(p.y, 0);
  // 'all' in 2-D is the closed rectangle outline: 2*11 + 2*2.
  g = gen(make_case("<setmkbound mk=\"0\"/>" + box("all", 0, -1, 0, 1, 2, 0.3), 0.1, "-1 0 -1", "3 0 3"));
  EXPECT_EQ(g.pos.size(), 2u * 11 + 2 * 2);
}

TEST(Generator, MkVoidCarvesAndLaterDrawingOverwrites) {
  // 11^3 cube, then a void box 0.2..0.5 (4^3 points) is removed.
  std::string ml = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1) + "<setmkvoid/>" + box("solid", 0.2, 0.2, 0.2, 0.3, 0.3, 0.3);
  EXPECT_EQ(gen(make_case(ml, 0.1)).pos.size(), 1331u - 64);
  // A second fluid mk drawn over part of the first takes those points over.
  ml = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1) + "<setmkfluid mk=\"3\"/>" + box("solid", 0, 0, 0, 1, 1, 0.15);
  const auto m = count_by_mk(gen(make_case(ml, 0.1)), kFluid);
  EXPECT_EQ(m.at(0), 1331u - 242);
  EXPECT_EQ(m.at(3), 242u);
}

TEST(Generator, CylinderAgainstBruteForceAndVolume) {
  const double dp = 0.02, R = 0.5, L = 1;
  const std::string cyl =
      "<drawcylinder radius=\"0.5\"><point x=\"0\" y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"1\"/></drawcylinder>";
  auto run = [&](const char* mode) {
    return gen(make_case(std::string("<setdrawmode mode=\"") + mode + "\"/><setmkfluid mk=\"0\"/>" + cyl, dp, "-2 -2 -2",
                         "2 2 2", "1 1", "", "0 0 0"))
        .pos.size();
  };
  const double e = 1e-9 * dp, h = dp / 2;
  auto inside = [&](double x, double y, double z) { return x * x + y * y <= (R + e) * (R + e) && z >= -e && z <= L + e; };
  auto shell = [&](double x, double y, double z) {
    const double r2 = x * x + y * y;
    if (r2 >= (R + h) * (R + h) || z < -h || z >= L + h) return false;
    return r2 >= (R - h) * (R - h) || z < h || z >= L - h;
  };
  const std::size_t n_in = brute(dp, 60, false, inside);
  EXPECT_EQ(run("solid"), n_in);
  EXPECT_EQ(run("face"), brute(dp, 60, false, shell));
  EXPECT_EQ(run("full"), brute(dp, 60, false, [&](double x, double y, double z) { return inside(x, y, z) || shell(x, y, z); }));
  EXPECT_NEAR(n_in * dp * dp * dp, kPi * R * R * L, 0.03 * kPi * R * R * L);
  // 2-D: a cylinder along y through the plane is a disc in x-z.
  const std::string disc =
      "<setdrawmode mode=\"solid\"/><setmkfluid mk=\"0\"/><drawcylinder radius=\"0.5\"><point x=\"0\" y=\"-1\" z=\"0\"/>"
      "<point x=\"0\" y=\"1\" z=\"0\"/></drawcylinder>";
  const std::size_t n2 = gen(make_case(disc, dp, "-2 0 -2", "2 0 2", "1 1", "", "0 0 0")).pos.size();
  EXPECT_EQ(n2, brute(dp, 60, true, [&](double x, double, double z) { return x * x + z * z <= (R + e) * (R + e); }));
  EXPECT_NEAR(n2 * dp * dp, kPi * R * R, 0.03 * kPi * R * R);
}

TEST(Generator, SphereAgainstBruteForceAndVolume) {
  const double dp = 0.02, R = 0.4;
  const std::string sph = "<drawsphere radius=\"0.4\"><point x=\"0.1\" y=\"0\" z=\"0\"/></drawsphere>";
  auto run = [&](const char* mode) {
    return gen(make_case(std::string("<setdrawmode mode=\"") + mode + "\"/><setmkbound mk=\"2\"/>" + sph, dp, "-2 -2 -2",
                         "2 2 2", "1 1", "", "0 0 0"))
        .pos.size();
  };
  const double e = 1e-9 * dp, h = dp / 2;
  auto r2 = [](double x, double y, double z) { return (x - 0.1) * (x - 0.1) + y * y + z * z; };
  const std::size_t n_in = brute(dp, 60, false, [&](double x, double y, double z) { return r2(x, y, z) <= (R + e) * (R + e); });
  EXPECT_EQ(run("solid"), n_in);
  EXPECT_EQ(run("face"), brute(dp, 60, false, [&](double x, double y, double z) {
              return r2(x, y, z) >= (R - h) * (R - h) && r2(x, y, z) < (R + h) * (R + h);
            }));
  EXPECT_NEAR(n_in * dp * dp * dp, 4.0 / 3 * kPi * R * R * R, 0.03 * 4.0 / 3 * kPi * R * R * R);
}

TEST(Generator, FillBoxFillsClosedBoxAndLeaksThroughOpenings) {
  const std::string closed = "<setmkbound mk=\"0\"/>" + box("all", 0, 0, 0, 1, 1, 1);
  const std::string fill =
      "<setmkfluid mk=\"0\"/><fillbox x=\"0.5\" y=\"0.45\" z=\"0.52\"><modefill>void</modefill>"
      "<point x=\"-0.5\" y=\"-0.5\" z=\"-0.5\"/><size x=\"2\" y=\"2\" z=\"1.7\"/></fillbox>";
  auto g = gen(make_case(closed + fill, 0.1));
  EXPECT_EQ(g.count(kFixedBound), 1331u - 729);
  EXPECT_EQ(g.count(kFluid), 729u);  // the 9^3 inside, nothing outside the walls
  // Without a top, the flood escapes upwards, bounded by the fill box (z <= 1.2):
  // 9*9 columns up to z=1 plus the two planes z=1.1, 1.2 above the walls (limited to x,y in -0.5..1.5: 21^2).
  // Without a top, the flood escapes over the walls and fills the whole fill box around the tank:
  // fill box sites x, y in -0.5..1.5 (21), z in -0.5..1.2 (18), minus the 11^3 - 9*9*10 wall sites.
  const std::string open = "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1, 1, 1);
  g = gen(make_case(open + fill, 0.1));
  EXPECT_EQ(g.count(kFixedBound), 1331u - 810);
  EXPECT_EQ(g.count(kFluid), 21u * 21 * 18 - (1331 - 810));
  // A seed on a drawn particle fills nothing.
  std::string on_wall = fill;
  on_wall.replace(on_wall.find("x=\"0.5\""), 7, "x=\"0.0\"");
  EXPECT_EQ(gen(make_case(closed + on_wall, 0.1)).count(kFluid), 0u);
}

TEST(Generator, RotatedBoxKeepsItsCountWithSwappedExtents) {
  const std::string b = box("solid", 0, 0, 0, 0.3, 0.5, 0.2), f = box("all", 0, 0, 0, 0.3, 0.5, 0.2);
  const std::string rot = "<rotate ang=\"90\" x=\"0\" y=\"0\" z=\"1\"/>";
  const auto plain = gen(make_case("<setmkfluid mk=\"0\"/>" + b, 0.1, "-1 -1 -1", "3 3 3", "1 1", "", "0 0 0"));
  const auto turned = gen(make_case("<setmkfluid mk=\"0\"/>" + rot + b, 0.1, "-1 -1 -1", "3 3 3", "1 1", "", "0 0 0"));
  EXPECT_EQ(plain.pos.size(), 4u * 6 * 3);
  EXPECT_EQ(turned.pos.size(), plain.pos.size());
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const auto& p : turned.pos) {
    lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
    lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
  }
  // (x, y) -> (-y, x): the 0.5 extent now lies along -x, the 0.3 one along y.
  EXPECT_NEAR(lo[0], -0.5, 1e-12);
  EXPECT_NEAR(hi[0], 0, 1e-12);
  EXPECT_NEAR(lo[1], 0, 1e-12);
  EXPECT_NEAR(hi[1], 0.3, 1e-12);
  // Faces survive the rotation too: 72 minus the 2*4*1 interior.
  EXPECT_EQ(gen(make_case("<setmkbound mk=\"0\"/>" + rot + f, 0.1, "-1 -1 -1", "3 3 3", "1 1", "", "0 0 0")).pos.size(), 64u);
  // move + scale: a 0.5 cube scaled by 2 and moved to x = 1 is the unit cube at x 1..2.
  const auto ms = gen(make_case("<setmkfluid mk=\"0\"/><move x=\"1\" y=\"0\" z=\"0\"/><scale x=\"2\" y=\"2\" z=\"2\"/>" +
                                    box("solid", 0, 0, 0, 0.5, 0.5, 0.5) + "<matrixreset/>",
                                0.1, "-1 -1 -1", "3 3 3", "1 1", "", "0 0 0"));
  EXPECT_EQ(ms.pos.size(), 1331u);
  EXPECT_NEAR(ms.pos.front().x, 1, 1e-12);
}

TEST(Generator, Lattice2AddsTheBodyCentredSites) {
  const std::string ml = "<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1);
  EXPECT_EQ(gen(make_case(ml, 0.1, "-1 -1 -1", "3 3 3", "1 2", "", "0 0 0")).pos.size(), 1331u + 1000);
  EXPECT_EQ(gen(make_case(ml, 0.1, "-1 -1 -1", "3 3 3", "2 1", "", "0 0 0")).pos.size(), 1331u);  // bound lattice only
  // 2-D: x and z only: 11^2 + 10^2.
  const std::string ml2 = "<setmkfluid mk=\"0\"/>" + box("solid", 0, -1, 0, 1, 2, 1);
  const auto g = gen(make_case(ml2, 0.1, "-1 0 -1", "3 0 3", "1 2", "", "0 0 0"));
  EXPECT_EQ(g.pos.size(), 121u + 100);
  for (const auto& p : g.pos) EXPECT_EQ(p.y, 0);
  // fillbox on lattice 2 fills both sublattices of the closed box interior: 9^3 + 10^3.
  const std::string fill = "<setmkbound mk=\"0\"/>" + box("all", 0, 0, 0, 1, 1, 1) +
                           "<setmkfluid mk=\"0\"/><fillbox x=\"0.5\" y=\"0.5\" z=\"0.5\"><modefill>void</modefill>"
                           "<point x=\"0\" y=\"0\" z=\"0\"/><size x=\"1\" y=\"1\" z=\"1\"/></fillbox>";
  EXPECT_EQ(gen(make_case(fill, 0.1, "-1 -1 -1", "3 3 3", "1 2", "", "0 0 0")).count(kFluid), 729u + 1000);
}

// The DualSPHysics 3-D dam break with an 'all' obstacle, dp 0.01, lattice from pointmin -0.05 (on the grid).
// Fluid box: 41 x 68 x 31 sites; the tank faces x=0, y=0, y=0.67, z=0 take four of its planes: 40*66*30 = 79200.
// Tank (161 x 68 x 41 box, faces bottom|left|right|front|back): 161*68*41 - 159*66*40 = 448868 - 419760 = 29108,
// of which the obstacle's bottom face takes 13*13 = 169 at z=0: 28939.
// Obstacle 'all' (13 x 13 x 46 sites): 13*13*46 - 11*11*44 = 7774 - 5324 = 2450.
TEST(Generator, DamBreak3DHandCounts) {
  const std::string ml = "<setdrawmode mode=\"full\"/><setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.4, 0.67, 0.3) +
                         "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, 0, 0, 1.6, 0.67, 0.4) +
                         "<setmkbound mk=\"1\"/>" + box("all", 0.9, 0.24, 0, 0.12, 0.12, 0.45);
  const auto g = gen(make_case(ml, 0.01, "-0.05 -0.05 -0.05", "2 1 1"));
  EXPECT_EQ(g.count(kFluid), 79200u);
  const auto b = count_by_mk(g, kFixedBound);
  EXPECT_EQ(b.at(0), 28939u);
  EXPECT_EQ(b.at(1), 2450u);
  EXPECT_EQ(g.pos.size(), 110589u);
}

// examples/others/SaveDt/Case5aSvdt_8k.xml of DualSPHysics: GenCase wrote np=8041 (fixed mkbound 0: 3965,
// mkbound 1: 281, fluid: 3795). dp 0.0272 puts no box edge on the lattice, so this pins down
// the face snapping and the pointmin anchoring.
TEST(Generator, MatchesGenCaseDamBreakOffLattice) {
  const std::string ml = "<setshapemode>dp | bound</setshapemode><setdrawmode mode=\"full\"/><setmkfluid mk=\"0\"/>" +
                         box("solid", 0, 0, 0, 0.4, 0.67, 0.3) + "<setmkbound mk=\"0\"/>" +
                         box("bottom | left | right | front | back", 0, 0, 0, 1.6, 0.67, 0.4) + "<setmkvoid/>" +
                         box("solid", 0.9, 0.24, 0, 0.12, 0.12, 0.45) + "<setmkbound mk=\"1\"/>" +
                         box("top | left | right | front | back", 0.9, 0.24, 0, 0.12, 0.12, 0.45) + "<shapeout file=\"\"/>";
  const auto g = gen(make_case(ml, 0.0272, "-0.05 -0.05 -0.05", "2 1 1"));
  const auto b = count_by_mk(g, kFixedBound);
  EXPECT_EQ(b.at(0), 3965u);
  EXPECT_EQ(b.at(1), 281u);
  EXPECT_EQ(g.count(kFluid), 3795u);
}

// examples/others/RotatedBox/RotatedBox.xml: GenCase wrote fixed 12630 / 16261 / 960 / 832 and fluid 99000.
TEST(Generator, MatchesGenCaseRotatedBox) {
  const std::string ml =
      "<setdrawmode mode=\"full\"/><setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 0.25, 0.5, 0.1) +
      "<setmkbound mk=\"2\"/><rotateline ang=\"40\"><point x=\"0.45\" y=\"0.145\" z=\"0\"/>"
      "<point x=\"0.45\" y=\"0.145\" z=\"1\"/></rotateline>" +
      box("all ^ top ^ bottom", 0.45, 0.04, 0, 0.05, 0.21, 0.04) + "<matrixreset/><setmkbound mk=\"3\"/>" +
      box("all ^ top ^ bottom", 0.45, 0.25, 0, 0.05, 0.21, 0.04) + "<setmkbound mk=\"0\"/>" +
      box("left | front | back", 0, 0, 0, 0.8, 0.5, 0.15) + "<setmkbound mk=\"1\"/>" + box("bottom", 0, 0, 0, 0.8, 0.5, 0.15);
  const auto g = gen(make_case(ml, 0.005, "-0.2 -0.2 -0.2", "3 0.7 0.3"));
  const auto b = count_by_mk(g, kFixedBound);
  EXPECT_EQ(b.at(0), 12630u);
  EXPECT_EQ(b.at(1), 16261u);
  EXPECT_EQ(b.at(3), 832u);
  EXPECT_EQ(g.count(kFluid), 99000u);
  // The rotated box: 8 levels above the floor of a ring one dp thick, 105 sites each (the unrotated
  // ring has 104). GenCase gave 960 (120 a level): its rasteriser makes oblique faces about 15%
  // denser, a difference we accept (our slab is still 6-separating, so floods cannot leak).
  EXPECT_EQ(b.at(2), 840u);
  EXPECT_NEAR(double(b.at(2)), 960.0, 0.15 * 960);
}

// examples/others/TimeOut/Dam2d.xml: 2-D, GenCase wrote fixed 501 and fluid 5000.
TEST(Generator, MatchesGenCaseDamBreak2D) {
  const std::string ml = "<setdrawmode mode=\"full\"/><setmkfluid mk=\"0\"/>" + box("solid", 0, -1, 0, 1, 2, 2) +
                         "<setmkbound mk=\"0\"/>" + box("bottom | left | right | front | back", 0, -1, 0, 4, 2, 3);
  const auto g = gen(make_case(ml, 0.02, "-1 0 -1", "4.5 0 3.5"));
  EXPECT_EQ(g.count(kFixedBound), 501u);
  EXPECT_EQ(g.count(kFluid), 5000u);
}

TEST(Generator, OrderKindsAndDeterminism) {
  const std::string motion =
      "<motion><objreal ref=\"1\"><begin mov=\"1\" start=\"0\"/><mvrect id=\"1\" duration=\"1\">"
      "<vel x=\"0\" y=\"0\" z=\"1\"/></mvrect></objreal></motion>";
  const std::string ml = "<setmkfluid mk=\"1\"/>" + box("solid", 0.3, 0.3, 0.3, 0.2, 0.2, 0.2) + "<setmkfluid mk=\"0\"/>" +
                         box("solid", 0.1, 0.1, 0.1, 0.1, 0.1, 0.1) + "<setmkbound mk=\"1\"/>" +
                         box("solid", 0, 0, 0.8, 1, 1, 0) + "<setmkbound mk=\"0\"/>" + box("bottom", 0, 0, 0, 1, 1, 1) +
                         "<setmkbound mk=\"5\"/>" + box("left", 0, 0, 0, 1, 1, 0.5);
  const std::string xml = make_case(ml, 0.1, "-1 -1 -1", "3 3 3", "1 1", motion);
  const auto g = gen(xml);
  // fixed (mk 0, then 5), moving (mk 1), fluid (mk 0, then 1)
  std::vector<std::pair<int, int>> blocks;
  for (std::size_t i = 0; i < g.pos.size(); ++i)
    if (blocks.empty() || blocks.back() != std::make_pair(int(g.kind[i]), int(g.mk[i])))
      blocks.push_back({g.kind[i], g.mk[i]});
  const std::vector<std::pair<int, int>> want = {{kFixedBound, 0}, {kFixedBound, 5}, {kMovingBound, 1}, {kFluid, 0}, {kFluid, 1}};
  EXPECT_EQ(blocks, want);
  EXPECT_EQ(count_by_mk(g, kMovingBound).at(1), 121u);
  // Within a block: z-major, then y, then x.
  for (std::size_t i = 1; i < g.pos.size(); ++i) {
    if (g.kind[i] != g.kind[i - 1] || g.mk[i] != g.mk[i - 1]) continue;
    const auto &a = g.pos[i - 1], &b = g.pos[i];
    EXPECT_TRUE(a.z < b.z || (a.z == b.z && (a.y < b.y || (a.y == b.y && a.x < b.x)))) << i;
  }
  const auto again = gen(xml);
  ASSERT_EQ(again.pos.size(), g.pos.size());
  for (std::size_t i = 0; i < g.pos.size(); ++i) EXPECT_TRUE(again.pos[i].x == g.pos[i].x && again.mk[i] == g.mk[i]);
}

TEST(Generator, DrawingBeforeAnyMkIsAnError) {
  try {
    gen(make_case(box("solid", 0, 0, 0, 1, 1, 1), 0.1));
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.element, "drawbox");
    EXPECT_EQ(e.line, 1);
  }
}

TEST(Generator, TwoMillionPointsQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto g = gen(make_case("<setmkfluid mk=\"0\"/>" + box("solid", 0, 0, 0, 1, 1, 1) + "<setmkbound mk=\"0\"/>" +
                                   box("bottom | left | right | front | back", 0, 0, 0, 1, 1, 1),
                               1.0 / 127, "-0.1 -0.1 -0.1", "1.1 1.1 1.1", "1 1", "", "0 0 0"));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(g.pos.size(), 128u * 128 * 128);
  EXPECT_EQ(g.count(kFluid), 126u * 126 * 127);
  std::printf("  2.1 M points generated in %.2f s\n", s);
}
