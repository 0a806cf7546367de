// Slump flow (xml_cases/slump3d_Def.xml): an Abrams cone of a yield-stress concrete lifted off a
// plate spreads and stops. Checked: the run ends because the flow stopped (kinetic energy below
// 1e-6 of its peak, StopKineticRatio) well before TimeMax; no particle is lost; the spread is round;
// the radius at rest against Roussel & Coussot's thin-layer stoppage relation
// tau_y = 225 rho g Omega^2 / (128 pi^2 R^5). FIBERSPH_SLUMP_DP sets dp (default 0.02: about 4
// minutes on one thread). At dp 0.02 the 3.7 cm final layer is under two smoothing lengths thick
// and R is 13 % short: the bound there is 15 %. The 10 % is asserted for dp <= 0.0075,
// which does not pass yet: finer runs spread four-fold along the lattice (bench/results/slump_study.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "extremes_run.h"
#include "fibersph_measure.h"

using namespace fsph;

TEST(Validation, SlumpFlowStopsNearRousselCoussotRadius) {
  const char* env = std::getenv("FIBERSPH_SLUMP_DP");
  RunOverrides ov;
  ov.dp = env ? std::atof(env) : 0.02;
  const std::string src = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/slump3d_Def.xml";
  const test::ExtremeRun r = test::run_file(test::write_case(test::read_text(src), "slump"), ov);
  const auto& j = r.json;
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  EXPECT_EQ(r.outcome.status.rfind("completed: the flow stopped", 0), 0u) << r.outcome.status;
  EXPECT_LT(r.outcome.time, 0.9 * r.setup.time_max);
  const auto& ke = j.at("kinetic_energy");
  EXPECT_LT(ke.at("last_to_peak").get<double>(), 1e-6);
  const std::size_t fluid = j.at("particles").at("fluid").get<std::size_t>();
  const std::size_t lost = j.at("excluded").at("total").get<std::size_t>();
  EXPECT_LE(double(lost), 0.005 * double(fluid));

  const auto& ph = j.at("rheology").at("phases").at(0);
  const double tau_y = ph.at("yield_stress_pa").get<double>(), rho = r.setup.rho0, g = 9.81, pi = std::acos(-1.0);
  ASSERT_FALSE(r.snaps.empty());
  const Snapshot& last = r.snaps.back();
  const tools::SpreadStats s =
      tools::spread_stats(last, {0.0, 0.0, 8, 3, 1.5 * r.setup.dp, r.setup.dp});
  // Any lattice; what fell off or stays on the lifted mould is not on the plate.
  const double omega = double(fluid - lost - s.on_mould) * r.setup.massfluid / rho;
  const double r_rc = std::pow(225 * rho * g * omega * omega / (128 * pi * pi * tau_y), 0.2);
  const double h0 = std::sqrt(2 * tau_y * r_rc / (rho * g));  // the thin layer's centre height
  const double err = s.radius_mean / r_rc - 1;
  std::printf("slump dp=%.4f: stopped at t=%.3f s after %llu steps (kinetic energy peak %.3g J at %.3f s); spread "
              "radius %.4f m (sectors %.4f-%.4f, diameters %.4f/%.4f m), height %.4f m; Roussel & Coussot: R %.4f m, "
              "h0 %.4f m; error %+.2f %%; %zu fluid particles on the mould\n",
              r.setup.dp, r.outcome.time, (unsigned long long)r.outcome.steps, ke.at("peak_j").get<double>(),
              ke.at("peak_time_s").get<double>(), s.radius_mean, s.radius_min, s.radius_max, s.diameter_x,
              s.diameter_y, s.height, r_rc, h0, 100 * err, s.on_mould);
  EXPECT_LT((s.radius_max - s.radius_min) / s.radius_mean, 0.05);  // round: the lattice shows, nothing else
  // The spread only grows once the flow has left the mould (no recoil): radius at 1 s <= at rest.
  for (const Snapshot& sn : r.snaps)
    if (sn.time >= 1.0) {
      const tools::SpreadStats e = tools::spread_stats(sn, {0.0, 0.0, 8, 3, 1.5 * r.setup.dp, r.setup.dp});
      EXPECT_LE(e.radius_mean, s.radius_mean + 0.25 * r.setup.dp) << "t=" << sn.time;
      break;
    }
  const double tol = r.setup.dp <= 0.0075 ? 0.10 : 0.15;
  EXPECT_LT(std::fabs(err), tol);
}
