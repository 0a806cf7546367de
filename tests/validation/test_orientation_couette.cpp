// SPH orientation in simple shear against the point solver (issue: within 1 % over 20 strain
// units). xml_cases/couette_fibres2d_Def.xml: plane Couette flow, L_xz = G = 10 1/s, started
// from the exact linear profile, 2 s = 20 strain units; every fibre particle's tensor is
// compared with `fibersph-orient` run for the same constant L, aspect ratio, C_I and closure.
// Error measure: max over components |a_sph - a_ref| divided by max |a_ref| (1 % of the
// largest component, about 0.008 at steady state). The same tensor under the transposed
// gradient L_zx is checked to be far off, so the comparison sees the convention L_ij = dv_i/dx_j.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/sym_tensor.h"
#include "particles/particle_view.h"
#include "run_case.h"

using namespace fsph;

namespace {

constexpr double kG = 10.0, kDp = 0.0005, kZc = 7.5 * kDp;  // the case: shear rate, spacing, centre

// fibersph-orient for constant L with L(row, col) = G, at time t (its last CSV row).
Sym3<double> point_solver(int row, int col, double t) {
  if (t <= 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3, 0, 0, 0};  // the isotropic start
  double l[9] = {};
  l[3 * row + col] = kG;
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << FIBERSPH_BIN_DIR "/fibersph-orient --L \"";
  for (int k = 0; k < 9; ++k) cmd << (k ? " " : "") << l[k];
  cmd << "\" --aspect 20 --ci 0.01 --closure ibof --init iso --tmax " << t << " --dt-out " << t;
  FILE* p = popen(cmd.str().c_str(), "r");
  Sym3<double> a{};
  int rows = 0;
  char line[512];
  while (p && std::fgets(line, sizeof line, p)) {
    double tt, a11, a12, a13, a22, a23, a33;
    if (std::sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &tt, &a11, &a12, &a13, &a22, &a23, &a33) != 7) continue;
    a = {a11, a22, a33, a12, a13, a23};
    ++rows;
  }
  EXPECT_TRUE(p && pclose(p) == 0 && rows > 0) << cmd.str();
  return a;
}

struct Worst {
  double err = 0, err_transposed = 1e9, fluid_speed = 0;
  int fibres = 0, snaps = 0;
};

Worst compare(const test::CaseRun& r) {
  Worst w;
  for (const Snapshot& s : r.snaps) {
    const Sym3<double> ref = point_solver(0, 2, s.time), wrong = point_solver(2, 0, s.time);
    ++w.snaps;
    const auto *o = s.find("orient"), *has = s.find("has_orient"), *pos = s.find("pos"), *vel = s.find("vel"),
               *kind = s.find("kind");
    double worst_wrong = 0;
    for (std::size_t i = 0; i < s.np; ++i) {
      if (kind->get(i) != kKindFluid) continue;
      // The flow stays the linear shear it started as (fraction of the fastest fluid row).
      w.fluid_speed = std::max(w.fluid_speed, std::fabs(vel->get(i, 0) - kG * (pos->get(i, 2) - kZc)) / (kG * kZc));
      if (has->get(i) == 0) continue;
      const Sym3<double> ai{o->get(i, 0), o->get(i, 1), o->get(i, 2), o->get(i, 3), o->get(i, 4), o->get(i, 5)};
      w.err = std::max(w.err, max_abs(ai - ref) / max_abs(ref));
      worst_wrong = std::max(worst_wrong, max_abs(ai - wrong) / max_abs(wrong));
      if (&s == &r.snaps.back()) ++w.fibres;
    }
    if (s.time > 0.45) w.err_transposed = std::min(w.err_transposed, worst_wrong);
  }
  return w;
}

// The case, or (corrected = false) a copy without the kernel-gradient correction.
std::string case_file(bool corrected) {
  if (corrected) return std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/couette_fibres2d_Def.xml";
  return test::edited_case("couette_fibres2d_Def.xml", "key=\"VelocityGradientCorrection\" value=\"1\"",
                           "key=\"VelocityGradientCorrection\" value=\"0\"", "couette_plain");
}

// tol: largest allowed error. Corrected, the SPH gradient of the linear field is exact and
// what remains is time integration (observed 1e-5); plain, the kernel sums of the sliding
// particle rows make it vary by a few tenths of a percent (observed 0.42 %).
void run_and_check(bool double_precision, bool corrected, double tol) {
  // The reference has moved far from isotropic, near its flow-aligned steady state.
  EXPECT_GT(point_solver(0, 2, 2.0).xx, 0.6);
  const std::string tag = std::string("couette_") + (double_precision ? "d" : "s") + (corrected ? "c" : "p");
  const test::CaseRun r = test::run_case(case_file(corrected), {}, tag, double_precision);
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  ASSERT_EQ(r.snaps.size(), 21u);
  const Worst w = compare(r);
  EXPECT_EQ(w.snaps, 21);
  EXPECT_EQ(w.fibres, 128);  // 8 rows of 16 at the end: none lost
  std::printf("[couette %s, %s gradient] worst tensor error %.3g %% of max |a|, transposed-L error >= %.3g %%, "
              "velocity off the linear profile <= %.3g %% of the fastest row\n",
              double_precision ? "double" : "single", corrected ? "corrected" : "plain", 100 * w.err, 100 * w.err_transposed, 100 * w.fluid_speed);
  EXPECT_LT(w.err, tol);
  EXPECT_GT(w.err_transposed, 0.1);
  EXPECT_LT(w.fluid_speed, 0.05);
}

}  // namespace

TEST(Validation, CouetteFibreOrientationMatchesPointSolverDouble) { run_and_check(true, true, 1e-3); }
TEST(Validation, CouetteFibreOrientationMatchesPointSolverSingle) { run_and_check(false, true, 1e-3); }
TEST(Validation, CouetteFibreOrientationPlainGradientWithinOnePercent) { run_and_check(true, false, 0.01); }
