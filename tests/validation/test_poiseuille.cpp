// Newtonian plane Poiseuille flow against the series solution (Morris, Fox & Zhu 1997).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run_case.h"

using namespace fsph;

namespace {
// Start-up flow between plates at z = 0 and z = L, body force F along x, from rest.
double poiseuille_series(double z, double t, double F, double nu, double L) {
  double u = F / (2 * nu) * z * (L - z);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * std::pow(kPi, 3) * k * k * k) * std::sin(kPi * z * k / L) *
         std::exp(-k * k * kPi * kPi * nu * t / (L * L));
  }
  return u;
}

void expect_series(const test::CaseRun& r, const char* label) {
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const double F = 1e-4, nu = 1e-6, L = 1e-3, umax = F * L * L / (8 * nu);
  ASSERT_GE(r.snaps.size(), 5u);
  for (const Snapshot& s : r.snaps) {
    if (s.time < 0.02) continue;
    const auto *pos = s.find("pos"), *vel = s.find("vel"), *kind = s.find("kind");
    double sum2 = 0, worst = 0, vz = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.np; ++i) {
      if (kind->get(i) != 2) continue;
      const double err = vel->get(i, 0) - poiseuille_series(pos->get(i, 2), s.time, F, nu, L);
      sum2 += err * err;
      worst = std::max(worst, std::abs(err));
      vz = std::max(vz, std::abs(vel->get(i, 2)));
      ++n;
    }
    const double rms = std::sqrt(sum2 / n) / umax;
    std::printf("%s t=%.4f s: rms error %.3f %% of peak, max %.3f %%\n", label, s.time, 100 * rms, 100 * worst / umax);
    EXPECT_LT(rms, 0.01) << "at t=" << s.time;
    EXPECT_LT(vz, 0.01 * umax) << "cross-flow velocity at t=" << s.time;
  }
}

// The case with `extra` parameters added.
test::CaseRun run_with(const std::string& extra, const std::string& tag) {
  const std::string at = R"(<parameter key="XPeriodicIncZ" value="0" />)";
  const std::string file = test::edited_case("poiseuille2d_Def.xml", at, at + extra, tag);
  test::CaseRun r = test::run_case(file, {}, tag);
  std::remove(file.c_str());
  return r;
}

}  // namespace

TEST(Validation, PoiseuilleMatchesSeriesSolution) {
  expect_series(test::run_case("poiseuille2d_Def.xml", {}, "poiseuille"), "poiseuille");
}

// The Newtonian laminar term solved implicitly (mu = rho nu in the same operator): the Courant
// step, 90x the explicit viscous one (218 steps instead of 2e4), stays within 0.5 % of the series.
TEST(Validation, PoiseuilleImplicitMatchesSeriesSolution) {
  const test::CaseRun r = run_with(R"(<parameter key="ViscoImplicit" value="1" />)", "poiseuille_implicit");
  EXPECT_LT(r.outcome.steps, 300u);
  expect_series(r, "poiseuille implicit");
}

// SymplecticSorts 1: the predictor keeps the last sort's cells, so the periodic wrap waits for
// the next sort; the fastest particles cross the 16-dp period twice, and snapshots hold wrapped positions.
TEST(Validation, PoiseuilleSymplecticOneSortMatchesSeriesSolution) {
  const test::CaseRun r = run_with(R"(<parameter key="SymplecticSorts" value="1" />)", "poiseuille_sort1");
  expect_series(r, "poiseuille one sort");
  EXPECT_GT(r.counters.cells_kept, 0.9 * double(r.outcome.steps));
  const DomainBox& d = r.setup.domain;
  ASSERT_TRUE(d.periodic[0]);
  for (const Snapshot& s : r.snaps) {
    const auto* pos = s.find("pos");
    for (std::size_t i = 0; i < s.np; ++i) {
      ASSERT_GE(pos->get(i, 0), d.min[0]) << "t=" << s.time;
      ASSERT_LT(pos->get(i, 0), d.max[0]) << "t=" << s.time;
    }
  }
}
