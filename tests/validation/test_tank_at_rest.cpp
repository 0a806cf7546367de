// Tank at rest (2-D, 0.5 m of water): after 1 s the pressure is hydrostatic and the water still.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "run_case.h"

using namespace fsph;

TEST(Validation, TankAtRestIsHydrostaticAndStill) {
  const test::CaseRun r = test::run_case("tank_at_rest2d_Def.xml", {}, "tank");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const Snapshot& s = r.snaps.back();
  ASSERT_NEAR(s.time, 1.0, 1e-3);
  const auto *pos = s.find("pos"), *vel = s.find("vel"), *press = s.find("press"), *kind = s.find("kind");
  const double g = 9.81, rho0 = 1000, dp = r.setup.dp, H = 0.5;
  // Free surface per column: top particle plus half a spacing (its own volume).
  std::map<long, double> top;
  double vmax = 0;
  for (std::size_t i = 0; i < s.np; ++i) {
    if (kind->get(i) != 2) continue;
    const long col = std::lround(pos->get(i, 0) / dp);
    top[col] = std::max(top.count(col) ? top[col] : -1e9, pos->get(i, 2) + 0.5 * dp);
    vmax = std::max(vmax, std::sqrt(std::pow(vel->get(i, 0), 2) + std::pow(vel->get(i, 2), 2)));
  }
  EXPECT_LT(vmax, 0.01 * std::sqrt(g * H)) << "fastest particle after 1 s";
  // Pressure against rho0 g depth below the top layers (depth > 4 dp, beyond the kernel support of
  // the surface). The hydrostatic pressure of each horizontal layer (mean over its particles) must
  // be within 2 %; single particles carry WCSPH pressure noise and are held to 2 % RMS, 3 % worst.
  std::map<long, std::pair<double, int>> layers;  // z index -> (sum of relative errors, count)
  double worst = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.np; ++i) {
    if (kind->get(i) != 2) continue;
    const double depth = top[std::lround(pos->get(i, 0) / dp)] - pos->get(i, 2);
    if (depth < 4 * dp) continue;
    const double ref = rho0 * g * depth;
    const double err = (press->get(i) - ref) / ref;
    auto& l = layers[std::lround(pos->get(i, 2) / dp)];
    l.first += err;
    ++l.second;
    worst = std::max(worst, std::abs(err));
    sum2 += err * err;
    ++n;
  }
  ASSERT_GT(n, 100);
  double worst_layer = 0;
  for (const auto& [k, l] : layers) worst_layer = std::max(worst_layer, std::abs(l.first / l.second));
  std::printf("tank at rest: vmax=%.4g m/s (limit %.4g); pressure error: worst layer %.3f %%, particles rms %.3f %%, "
              "worst %.3f %% over %d particles\n",
              vmax, 0.01 * std::sqrt(g * H), 100 * worst_layer, 100 * std::sqrt(sum2 / n), 100 * worst, n);
  EXPECT_LT(worst_layer, 0.02);
  EXPECT_LT(std::sqrt(sum2 / n), 0.02);
  EXPECT_LT(worst, 0.03);
}
