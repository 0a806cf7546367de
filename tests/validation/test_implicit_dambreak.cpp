// Implicit viscosity at 100x the explicit viscous step: the Bingham dam break
// (xml_cases/bingham_dambreak2d_implicit_Def.xml, m = 100 s) at dp = 0.01 runs at the acoustic step,
// 130x the explicit limit 0.125 h^2 rho / (mu_pl + tau_y m), and stays finite and bounded (the
// criteria of test_bingham_extremes.cpp: no particle excluded, no DtMin clamp, the viscosity in the
// law's range, no speed above 1.5 x 2 sqrt(g H)), every solve converged; Symplectic and Verlet
// agree on the front. One thread each, about 25 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "extremes_run.h"
#include "particles/particle_view.h"

using namespace fsph;

namespace {

constexpr double kG = 9.81, kH = 0.25, kMuPl = 1.5, kTauY = 440, kM = 100, kRho = 1000;

struct Result {
  double front = 0, vmax = 0, dt_ratio = 0;
};

Result run(const std::string& tag, double tmax, const std::vector<std::pair<std::string, std::string>>& edits) {
  const std::string src = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/bingham_dambreak2d_implicit_Def.xml";
  RunOverrides ov;
  ov.dp = 0.01;
  ov.tmax = tmax;
  ov.tout = 0.05;
  const test::ExtremeRun r = test::run_file(test::write_case(test::edit(test::read_text(src), edits), tag), ov);
  Result out;
  EXPECT_TRUE(r.outcome.ok) << r.outcome.status;
  const auto& j = r.json;
  EXPECT_EQ(j.at("excluded").at("total").get<int>(), 0);
  EXPECT_EQ(j.at("dt").at("clamped_to_dtmin").get<int>(), 0);
  EXPECT_EQ(j.at("dt").at("limited_by").at("viscous").get<int>(), 0);
  const double dt_visc = 0.125 * r.setup.h * r.setup.h * kRho / (kMuPl + kTauY * kM);
  out.dt_ratio = j.at("dt").at("min").get<double>() / dt_visc;
  const auto& x = j.at("implicit_viscosity");
  EXPECT_EQ(x.at("failure").get<std::string>(), "");
  EXPECT_LE(x.at("residual_reached").at("max").get<double>(), 1.01e-6);
  const auto& mu = j.at("rheology").at("apparent_viscosity_seen_pa_s");
  EXPECT_GE(mu.at("min").get<double>(), kMuPl);
  EXPECT_LE(mu.at("max").get<double>(), kMuPl + kTauY * kM);
  for (const Snapshot& s : r.snaps) {
    const auto *pos = s.find("pos"), *vel = s.find("vel"), *kind = s.find("kind");
    for (std::size_t i = 0; i < s.np; ++i) {
      if (kind->get(i) != kKindFluid) continue;
      const double v = std::hypot(vel->get(i, 0), vel->get(i, 2));
      EXPECT_TRUE(std::isfinite(v) && std::isfinite(pos->get(i, 0)));
      out.vmax = std::max(out.vmax, v);
      out.front = std::max(out.front, pos->get(i, 0));
    }
  }
  std::printf("%s: %llu steps to %.2f s, dt >= %.0f x the explicit viscous limit %.2e s, %.1f CG iterations per step "
              "(max %d), front %.4f m, fastest %.3f m/s\n",
              tag.c_str(), (unsigned long long)r.outcome.steps, r.outcome.time, out.dt_ratio, dt_visc,
              x.at("iterations_per_step").at("mean").get<double>(), x.at("iterations_per_step").at("max").get<int>(),
              out.front, out.vmax);
  return out;
}

}  // namespace

TEST(Validation, BinghamDambreakImplicitStableAt100xViscousStep) {
  const Result sym = run("dambreak_implicit_symplectic", 0.2, {});
  const Result ver = run("dambreak_implicit_verlet", 0.2,
                         {{R"(<parameter key="StepAlgorithm" value="2")", R"(<parameter key="StepAlgorithm" value="1")"}});
  for (const Result& r : {sym, ver}) {
    EXPECT_GE(r.dt_ratio, 100.0);
    EXPECT_LT(r.vmax, 1.5 * 2 * std::sqrt(kG * kH));
    EXPECT_GT(r.front, 0.30);  // the column has collapsed (0.25 m at rest, 0.34 m at 0.2 s) ...
    EXPECT_LT(r.front, 0.45);  // ... and not sprayed
  }
  EXPECT_NEAR(ver.front, sym.front, 0.01 * sym.front);
}
