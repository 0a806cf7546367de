// Slump flow (xml_cases/slump3d_Def.xml): an Abrams cone of a yield-stress concrete lifted off a
// plate spreads and stops. Checked: the run ends because the flow stopped (kinetic energy below
// 1e-6 of its peak, StopKineticRatio) well before TimeMax; no particle is lost; the spread is round;
// it does not recoil; its radius at rest against Roussel & Coussot's thin-layer stoppage relation
// tau_y = 225 rho g Omega^2 / (128 pi^2 R^5). The radius is the layer's edge (fibersph-measure
// spread: where the concrete thins below one full layer of particles): the outermost particle per
// sector, which the test also prints, is set at fine dp by a few fingers of particles ahead of the
// rim (bench/results/slump_study.md).
// FIBERSPH_SLUMP_DP sets dp (default 0.02: about 8 minutes on one thread). At dp 0.02 the final
// layer (3.6 cm) is under two particles thick and the edge comes out 19.5 % short, resolution-
// limited: the bound there is 25 %; the 10 % is asserted for dp <= 0.0075 (GPU runs: +3.1 % at
// 0.007, +4.1 % at 0.005, converging to about +4.5 to +7 %). FIBERSPH_SLUMP_RUN=OUTDIR checks a run made elsewhere instead (the case at fine dp on the
// GPU: bench/slump_validation_device.sh), its dp from run.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "extremes_run.h"
#include "fibersph_measure.h"

using namespace fsph;

namespace {

// A finished run of the case read back from OUTDIR: its setup rebuilt from the repository's case at
// the run's dp, which has to give the run's case name, particle mass, TimeMax and particle counts.
test::ExtremeRun read_run(const std::string& src, const std::string& out) {
  test::ExtremeRun r;
  r.json = nlohmann::json::parse(test::read_text(out + "/run.json"));
  RunOverrides ov;
  ov.dp = r.json.at("constants").at("dp").get<double>();
  r.setup = test::setup_of(src, ov);
  const double m = r.json.at("constants").at("massfluid").get<double>();
  const auto& n = r.json.at("particles");
  if (r.json.at("case").get<std::string>() != r.setup.case_name || std::fabs(m / r.setup.massfluid - 1) > 1e-12 ||
      r.json.at("time_max").get<double>() != r.setup.time_max || n.at("fluid").get<std::size_t>() != r.setup.count(kKindFluid) ||
      n.at("fixed_boundary").get<std::size_t>() != r.setup.count(kKindFixedBound) ||
      n.at("moving_boundary").get<std::size_t>() != r.setup.count(kKindMovingBound))
    throw std::runtime_error(out + " is not a run of " + src + " (case name, particle mass, TimeMax or counts differ)");
  r.outcome.status = r.json.at("status").get<std::string>();
  r.outcome.ok = r.outcome.status.rfind("completed", 0) == 0;
  r.outcome.steps = r.json.at("steps").get<std::uint64_t>();  // this run's, and those before a resume
  if (r.json.contains("resumed_from")) r.outcome.steps += r.json.at("resumed_from").at("step").get<std::uint64_t>();
  r.outcome.time = r.json.at("simulated_time").get<double>();
  for (const auto& f : list_snapshots(out)) r.snaps.push_back(read_snapshot(f));
  return r;
}

}  // namespace

TEST(Validation, SlumpFlowStopsNearRousselCoussotRadius) {
  const char* env = std::getenv("FIBERSPH_SLUMP_DP");
  const char* run_dir = std::getenv("FIBERSPH_SLUMP_RUN");
  RunOverrides ov;
  ov.dp = env ? std::atof(env) : 0.02;
  const std::string src = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/slump3d_Def.xml";
  const test::ExtremeRun r =
      run_dir ? read_run(src, run_dir) : test::run_file(test::write_case(test::read_text(src), "slump"), ov);
  const auto& j = r.json;
  const double dp = r.setup.dp;
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  EXPECT_EQ(r.outcome.status.rfind("completed: the flow stopped", 0), 0u) << r.outcome.status;
  EXPECT_LT(r.outcome.time, 0.9 * r.setup.time_max);
  const auto& ke = j.at("kinetic_energy");
  EXPECT_LT(ke.at("last_to_peak").get<double>(), 1e-6);
  const std::size_t fluid = j.at("particles").at("fluid").get<std::size_t>();  // at the start, resumed or not
  const std::size_t lost = j.at("excluded").at("total").get<std::size_t>();
  EXPECT_LE(double(lost), 0.005 * double(fluid));

  const auto& ph = j.at("rheology").at("phases").at(0);
  const double tau_y = ph.at("yield_stress_pa").get<double>(), rho = r.setup.rho0, g = 9.81, pi = std::acos(-1.0);
  ASSERT_FALSE(r.snaps.empty());
  const Snapshot& last = r.snaps.back();
  const tools::SpreadOptions so{0.0, 0.0, 8, 3, 1.5 * dp, dp};
  const tools::SpreadStats s = tools::spread_stats(last, so);
  // Any lattice; what fell off or stays on the lifted mould is not on the plate.
  const double omega = double(fluid - lost - s.on_mould) * r.setup.massfluid / rho;
  const double r_rc = std::pow(225 * rho * g * omega * omega / (128 * pi * pi * tau_y), 0.2);
  const double h0 = std::sqrt(2 * tau_y * r_rc / (rho * g));  // the thin layer's centre height
  const double err = s.edge_radius / r_rc - 1;
  std::printf("slump dp=%.4f (%s %s): stopped at t=%.3f s after %llu steps (kinetic energy peak %.3g J at %.3f s); "
              "layer edge %.4f m (sectors %.4f-%.4f); outermost per sector %.4f m (%.4f-%.4f), diameters "
              "%.4f/%.4f m, height %.4f m; Roussel & Coussot: R %.4f m, h0 %.4f m; error %+.2f %% (outermost %+.2f %%); "
              "%zu fluid particles on the mould\n",
              dp, j.at("engine").get<std::string>().c_str(), j.at("precision").get<std::string>().c_str(),
              r.outcome.time, (unsigned long long)r.outcome.steps, ke.at("peak_j").get<double>(),
              ke.at("peak_time_s").get<double>(), s.edge_radius, s.edge_min, s.edge_max,
              s.radius_mean, s.radius_min, s.radius_max, s.diameter_x, s.diameter_y, s.height, r_rc, h0, 100 * err,
              100 * (s.radius_mean / r_rc - 1), s.on_mould);
  EXPECT_LT((s.edge_max - s.edge_min) / s.edge_radius, 0.05);  // round: the lattice shows, nothing else
  // The spread only grows once the flow has left the mould (no recoil): radius at 1 s <= at rest.
  const Snapshot* at1 = nullptr;
  for (const Snapshot& sn : r.snaps)
    if (sn.time >= 1.0 - 1e-6) {  // the output at 1 s may fall a round-off short of it
      at1 = &sn;
      break;
    }
  ASSERT_TRUE(at1 && at1 != &last) << "no snapshot between 1 s and the end";
  EXPECT_LE(tools::spread_stats(*at1, so).edge_radius, s.edge_radius + 0.25 * dp) << "t=" << at1->time;
  const double tol = dp <= 0.0075 ? 0.10 : 0.25;
  EXPECT_LT(std::fabs(err), tol);
}
