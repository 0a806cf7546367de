// The implicit viscous solve in single precision: its Krylov vectors are double (KrylovReal), so on a
// Bingham plug (viscosity contrast 2500) it reaches the 1e-6 relative residual that float vectors
// cannot hold (their true residual stalled at 3e-4: bench/results/gpu_parity.md, session 28), and
// its velocities stay within the tolerance's bound of double's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../unit/snapshot_gap.h"
#include "run_case.h"

using namespace fsph;

namespace {
nlohmann::json run_json(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("fibersph_valid_" + tag + "_" + std::to_string(::getpid()));
  std::ifstream f(dir / "run.json");
  return nlohmann::json::parse(f);
}

bool says_residual_floor(const nlohmann::json& j) {
  for (const auto& a : j["approximations"])
    if (a.get<std::string>().rfind("implicit viscosity: relative residual", 0) == 0) return true;
  return false;
}
}  // namespace

TEST(Validation, ImplicitSinglePrecisionSolvesAsDouble) {
  RunOverrides ov;
  ov.tmax = 0.02;
  const test::CaseRun d = test::run_case("bingham_poiseuille2d_implicit_Def.xml", ov, "implicit_single_d", true);
  const test::CaseRun s = test::run_case("bingham_poiseuille2d_implicit_Def.xml", ov, "implicit_single_s", false);
  ASSERT_TRUE(d.outcome.ok && s.outcome.ok) << d.outcome.status << " / " << s.outcome.status;
  const nlohmann::json jd = run_json("implicit_single_d"), js = run_json("implicit_single_s");
  const auto& xd = jd["implicit_viscosity"];
  const auto& xs = js["implicit_viscosity"];
  const double tol = xd["tolerance"];
  const double rd = xd["residual_reached"]["max"], rs = xs["residual_reached"]["max"];
  const double itd = xd["iterations_per_step"]["mean"], its = xs["iterations_per_step"]["mean"];
  std::printf("residual reached: double %.3g, single %.3g (tolerance %.3g); CG iterations per step %.2f, %.2f\n", rd, rs,
              tol, itd, its);
  EXPECT_LE(rd, tol * (1 + 1e-6));
  EXPECT_LE(rs, tol * (1 + 1e-6));
  EXPECT_FALSE(says_residual_floor(jd)) << jd["approximations"].dump();
  EXPECT_FALSE(says_residual_floor(js)) << js["approximations"].dump();
  // The same particles in the same order (no resort differs at this size); compare the fluid's x-velocity.
  const Snapshot &a = d.snaps.back(), &b = s.snaps.back();
  ASSERT_EQ(a.np, b.np);
  const auto *va = a.find("vel"), *vb = b.find("vel"), *ia = a.find("idp"), *ib = b.find("idp");
  double umax = 0, diff = 0;
  for (std::size_t i = 0; i < a.np; ++i) {
    ASSERT_EQ(ia->get(i), ib->get(i));
    umax = std::max(umax, std::abs(va->get(i, 0)));
    diff = std::max(diff, std::abs(va->get(i, 0) - vb->get(i, 0)));
  }
  std::printf("single against double: max |du| %.3g of max |u| %.3g\n", diff, umax);
  EXPECT_LT(diff, 2 * tol * umax);
}

namespace {
// The implicit Poiseuille with one parameter edited, and n steps with no snapshot between.
std::string poiseuille_with(const std::string& key, const std::string& from, const std::string& to) {
  return test::edited_case("bingham_poiseuille2d_implicit_Def.xml", "key=\"" + key + "\" value=\"" + from + "\"",
                           "key=\"" + key + "\" value=\"" + to + "\"", "implicit_" + key);
}
RunOverrides steps(long long n) {
  RunOverrides ov;
  ov.max_steps = n;
  ov.tout = 1e9;
  return ov;
}
}  // namespace

// Once the solves are tight, the neighbour traversal (cell reach 3 against the CPU's 2, as the GPU scans)
// moves single precision's answer less than single precision itself does (the parity criterion of
// bench/parity.py). At the case's 1e-6 it moved it by 6 times that (1.9e-6 dp in 300 steps): each solve's
// stop leaves an error in the smooth mode that the next initial guess carries (gpu_parity.md, session 28).
// With float Krylov vectors 1e-10 was out of reach (the true residual stalled at 3e-4).
TEST(Validation, ImplicitSinglePrecisionIndependentOfCellReachAtTightTolerance) {
  const std::string c = poiseuille_with("ViscoImplicitTolerance", "1e-6", "1e-10");
  const RunOverrides ov = steps(300);
  const test::CaseRun d = test::run_case(c, ov, "implicit_reach_d", true);
  const test::CaseRun s2 = test::run_case(c, ov, "implicit_reach_s2", false);
  const test::CaseRun s3 = [&] {
    struct Reach3 {  // unset again however the run ends
      Reach3() { setenv("FIBERSPH_CELL_REACH", "3", 1); }
      ~Reach3() { unsetenv("FIBERSPH_CELL_REACH"); }
    } reach3;
    return test::run_case(c, ov, "implicit_reach_s3", false);
  }();
  ASSERT_TRUE(d.outcome.ok && s2.outcome.ok && s3.outcome.ok) << s3.outcome.status;
  ASSERT_EQ(run_json("implicit_reach_s2")["cell_reach"], 2);
  ASSERT_EQ(run_json("implicit_reach_s3")["cell_reach"], 3);  // no smaller reach taken in its place
  const double dp = d.setup.dp;
  const Snapshot &sd = d.snaps.back(), &ss2 = s2.snaps.back(), &ss3 = s3.snaps.back();
  const double pos_sd = test::gap_by_id(sd, ss2, "pos").diff, pos_r = test::gap_by_id(ss3, ss2, "pos").diff;
  const test::Gap vel = test::gap_by_id(sd, ss2, "vel");
  const double vel_sd = vel.diff, vmax = vel.scale, vel_r = test::gap_by_id(ss3, ss2, "vel").diff;
  std::printf("single vs double: %.3g dp, %.3g vmax; reach 3 vs 2 (single): %.3g dp, %.3g vmax\n", pos_sd / dp,
              vel_sd / vmax, pos_r / dp, vel_r / vmax);
  EXPECT_GT(pos_sd, 0.0);
  EXPECT_GT(pos_r, 0.0);  // the reaches sum in other orders
  EXPECT_LE(pos_r, 2 * pos_sd);
  EXPECT_LE(vel_r, 2 * vel_sd);
}

// Picard updates end once a re-solve starts converged. The re-solve starts from the last solution in
// double (kv.x): rebuilt from a_v in float, single precision started every re-solve 1e-4 off and ran
// 15 % more updates than double (1997 against 1734 in 100 steps, 10 allowed a solve).
TEST(Validation, ImplicitPicardUpdatesInSinglePrecisionEndAsInDouble) {
  const std::string c = poiseuille_with("ViscoImplicitPicard", "0", "10");
  const RunOverrides ov = steps(100);
  const test::CaseRun d = test::run_case(c, ov, "implicit_picard_d", true);
  const test::CaseRun s = test::run_case(c, ov, "implicit_picard_s", false);
  ASSERT_TRUE(d.outcome.ok && s.outcome.ok) << s.outcome.status;
  const nlohmann::json xd = run_json("implicit_picard_d")["implicit_viscosity"];
  const nlohmann::json xs = run_json("implicit_picard_s")["implicit_viscosity"];
  const double ud = xd["picard_updates"], us = xs["picard_updates"], solves = xd["solves"];
  std::printf("Picard updates in %g solves: double %g, single %g\n", solves, ud, us);
  EXPECT_LT(ud, 10 * solves);  // some re-solves started converged
  EXPECT_NEAR(us, ud, 0.05 * ud);
}
