// SymplecticSorts 1 (the default: one cell sort a step, before the corrector; the predictor keeps
// its cells within a skin, so it sees the very pairs a sort would give) against two (as
// DualSPHysics sorts), on the 2-D dam break: the same flow, and, with a density range that the
// impact leaves, the same exclusions (a step with exclusions pending sorts before the predictor).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "run_case.h"

using namespace fsph;

namespace {
constexpr double kDp = 0.04;

// extra: parameters put before RhopOutMax's, after the case's own DtFixed and Shifting (the later wins).
test::CaseRun run_dam(int sorts, bool double_precision, double tmax, const char* rho_max, const char* tag,
                      const std::string& extra = "", const std::string& base = "dambreak2d_koshizuka_Def.xml") {
  std::string file = test::edited_case(base, R"(<parameter key="RhopOutMax" value="1300")",
                                       extra + R"(<parameter key="RhopOutMax" value=")" + rho_max + "\"", tag);
  // Named either way: neither run rests on the default.
  const std::string sorted = test::edited_case(
      file, R"(<parameter key="StepAlgorithm" value="2")",
      R"(<parameter key="SymplecticSorts" value=")" + std::to_string(sorts) + R"(" /><parameter key="StepAlgorithm" value="2")",
      std::string(tag) + "_sorts");
  std::remove(file.c_str());
  file = sorted;
  RunOverrides ov;
  ov.dp = kDp;
  ov.tmax = tmax;
  test::CaseRun r = test::run_case(file, ov, tag, double_precision);
  std::remove(file.c_str());
  return r;
}

// Largest difference over the particles both final snapshots hold: positions over dp,
// velocities over the largest speed, densities over rho0 = 1000.
double difference(const Snapshot& a, const Snapshot& b) {
  std::map<double, std::size_t> at;
  const auto* ib = b.find("idp");
  for (std::size_t i = 0; i < b.np; ++i) at[ib->get(i)] = i;
  const auto *ia = a.find("idp"), *pa = a.find("pos"), *pb = b.find("pos"), *va = a.find("vel"), *vb = b.find("vel");
  const auto *ra = a.find("rho"), *rb = b.find("rho");
  double vmax = 0;
  for (std::size_t i = 0; i < a.np; ++i)
    for (int c = 0; c < 3; ++c) vmax = std::max(vmax, std::abs(va->get(i, c)));
  double d = 0;
  for (std::size_t i = 0; i < a.np; ++i) {
    const auto it = at.find(ia->get(i));
    if (it == at.end()) continue;
    const std::size_t j = it->second;
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(pa->get(i, c) - pb->get(j, c)) / kDp);
      d = std::max(d, std::abs(va->get(i, c) - vb->get(j, c)) / vmax);
    }
    d = std::max(d, std::abs(ra->get(i) - rb->get(j)) / 1000.0);
  }
  return d;
}
}  // namespace

// At 0.2 s, while single against double still measures rounding: from about 0.15 s the flow
// amplifies any rounding change some 3x every 0.05 s (E_sd 0.6-1.3e-4 at 0.2 s, 0.74-1.15e-3 at
// 0.3 s for builds that differ only in the last bits: bench/results/gpu_register_cap.md, sessions 21-22).
TEST(Validation, SymplecticOneSortAgreesWithTwoSorts) {
  const test::CaseRun two = run_dam(2, true, 0.2, "1300", "sorts2_double"), once = run_dam(1, true, 0.2, "1300", "sorts1_double");
  const test::CaseRun two_single = run_dam(2, false, 0.2, "1300", "sorts2_single");
  const test::CaseRun once_single = run_dam(1, false, 0.2, "1300", "sorts1_single");
  for (const test::CaseRun* r : {&two, &once, &two_single, &once_single}) {
    ASSERT_TRUE(r->outcome.ok) << r->outcome.status;
    ASSERT_FALSE(r->snaps.empty());
  }
  // In double, one sort a step only reorders the sums: far below what single precision changes. In
  // single, the positions relative to the kept cells round differently: within the precision's own
  // error (single against double). Nearly every predictor kept its cells (the flow stays far below
  // 0.2 c0, which the skin holds), or the path went untested.
  for (const test::CaseRun* r : {&once, &once_single}) {
    EXPECT_GT(r->counters.cells_kept, 0.9 * double(r->outcome.steps));
    EXPECT_LT(r->counters.skin_sorts, 0.01 * double(r->outcome.steps) + 1);
  }
  EXPECT_EQ(two.counters.cells_kept, 0u);
  const double e_sd = difference(two_single.snaps.back(), two.snaps.back());
  const double d_double = difference(once.snaps.back(), two.snaps.back());
  const double d_single = difference(once_single.snaps.back(), two.snaps.back());
  std::printf("E_sd %.3g; one sort against two: double %.3g, single against double %.3g\n", e_sd, d_double, d_single);
  EXPECT_LT(e_sd, 1e-3);  // still rounding, not the flow's chaos
  EXPECT_LT(d_double, 1e-3 * e_sd);
  EXPECT_LT(d_single, 2 * e_sd);
}

// RhopOutMax 1020: the impact on the far wall (0.4-0.8 s) excludes particles every few steps.
TEST(Validation, SymplecticOneSortExcludesLikeTwoSorts) {
  const test::CaseRun two = run_dam(2, true, 0.8, "1020", "sorts2_excl"), once = run_dam(1, true, 0.8, "1020", "sorts1_excl");
  for (const test::CaseRun* r : {&two, &once}) {
    ASSERT_TRUE(r->outcome.ok) << r->outcome.status;
    ASSERT_FALSE(r->snaps.empty());
  }
  const double n0 = double(two.snaps.front().np), n2 = double(two.snaps.back().np), n1 = double(once.snaps.back().np);
  std::printf("particles at 0.8 s: %.0f with two sorts, %.0f with one (of %.0f)\n", n2, n1, n0);
  EXPECT_LT(n2, n0 - 10);  // exclusions happened, or the path went untested
  EXPECT_NEAR(n0 - n1, n0 - n2, 0.2 * (n0 - n2));
}

// cflnumber 0.02 makes the skin 0.1 CFL h = 0.002 h, and a fixed step of about CFL 0.3 moves a
// particle further than that once it runs faster than 0.9 m/s: from then on the corrector's bound
// exceeds the skin and the next predictor sorts; slower steps keep the cells. Either way the
// double run follows the two-sort one to rounding.
TEST(Validation, SymplecticOneSortSortsWhereTheSkinCannotHold) {
  const std::string cfl = test::edited_case("dambreak2d_koshizuka_Def.xml", R"(<cflnumber value="0.2" />)",
                                            R"(<cflnumber value="0.02" />)", "skin_cfl");
  const std::string dt = R"(<parameter key="DtFixed" value="0.00025" />)";
  const test::CaseRun two = run_dam(2, true, 0.3, "1300", "skin2", dt, cfl);
  const test::CaseRun once = run_dam(1, true, 0.3, "1300", "skin1", dt, cfl);
  std::remove(cfl.c_str());
  for (const test::CaseRun* r : {&two, &once}) {
    ASSERT_TRUE(r->outcome.ok) << r->outcome.status;
    ASSERT_FALSE(r->snaps.empty());
  }
  std::printf("steps %llu: kept cells %llu, sorted for the skin %llu\n", (unsigned long long)once.outcome.steps,
              (unsigned long long)once.counters.cells_kept, (unsigned long long)once.counters.skin_sorts);
  EXPECT_GT(once.counters.skin_sorts, 0u);
  EXPECT_GT(once.counters.cells_kept, 0u);
  EXPECT_EQ(once.counters.skin_sorts + once.counters.cells_kept + 1, once.outcome.steps);  // the first step sorts
  EXPECT_LT(difference(once.snaps.back(), two.snaps.back()), 1e-9);
}

// Shifting moves particles past what the corrector bounds: no skin, every predictor sorts.
TEST(Validation, SymplecticOneSortWithShiftingSortsEveryStep) {
  const test::CaseRun r = run_dam(1, true, 0.05, "1300", "skin_shift", R"(<parameter key="Shifting" value="1" />)");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  EXPECT_EQ(r.setup.cell_skin(), 0.0);
  EXPECT_EQ(r.counters.cells_kept, 0u);
  EXPECT_GT(r.outcome.steps, 20u);
}
