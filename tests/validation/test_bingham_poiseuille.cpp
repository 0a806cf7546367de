// Bingham plane Poiseuille flow at steady state against the analytic solution (PHYSICS.md
// section 4), and against the regularised (Papanastasiou) 1-D solution of the same m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "layer_profile.h"
#include "run_case.h"

using namespace fsph;
using fsph::test::layer_profile;

namespace {
// Case constants (xml_cases/bingham_poiseuille2d_*_Def.xml).
constexpr double kG = 1000 * 10.0, kH = 0.005, kMu = 1.0, kTauY = 25.0, kM = 100.0;  // m of the cases the tests run

double bingham(double y) {
  const double y0 = kTauY / kG, a = std::abs(y);
  if (a < y0) return kG * (kH - y0) * (kH - y0) / (2 * kMu);
  return kG * (kH * kH - a * a) / (2 * kMu) - kTauY * (kH - a) / kMu;
}

// Steady regularised profile: shear stress G|y| = mu gdot + tau_y (1 - exp(-m gdot)), integrated from the wall.
struct Regularised {
  std::vector<double> y, u;
  explicit Regularised(double m) {
    const int n = 20000;
    y.resize(n + 1);
    u.assign(n + 1, 0.0);
    for (int i = 0; i <= n; ++i) y[i] = kH * i / n;
    for (int i = n - 1; i >= 0; --i) {
      const double tau = kG * 0.5 * (y[i] + y[i + 1]);
      double g = std::max(tau - kTauY, 0.0) / kMu + 1e-30;
      for (int it = 0; it < 200; ++it) {  // Newton on a monotone function
        const double e = std::exp(-m * g);
        double g2 = g - (kMu * g + kTauY * (1 - e) - tau) / (kMu + kTauY * m * e);
        if (g2 <= 0) g2 = 0.5 * g;
        if (std::abs(g2 - g) <= 1e-15 * g) break;
        g = g2;
      }
      u[i] = u[i + 1] + g * (y[i + 1] - y[i]);
    }
  }
  double at(double yy) const {
    const double a = std::min(std::abs(yy), kH) / kH * (y.size() - 1);
    const std::size_t k = std::min<std::size_t>(std::size_t(a), y.size() - 2);
    return u[k] + (a - k) * (u[k + 1] - u[k]);
  }
};

// Plug velocity: the mean of the centre layers (|y| < y0 / 2).
double plug_velocity(const std::map<long, double>& prof, double dp) {
  double uc = 0;
  int nc = 0;
  for (const auto& [k, u] : prof)
    if (std::abs(k * dp - kH) < 0.5 * kTauY / kG) uc += u, ++nc;
  return uc / nc;
}
}  // namespace

// Plug edge of a layer profile: the sheared profile is u = a + b|y| + c y^2 (exact for Bingham); fit
// it on the layers between the plug and the wall, and find where du/d|y| = b + 2 c |y| vanishes.
double plug_edge(const std::map<long, double>& prof, double dp) {
  const double y0 = kTauY / kG;
  double S[3][3] = {}, R[3] = {};
  for (const auto& [k, u] : prof) {
    const double a = std::abs(k * dp - kH);
    if (a > 1.3 * y0 && a < kH - 1.5 * dp) {
      const double f[3] = {1, a, a * a};
      for (int p = 0; p < 3; ++p) {
        R[p] += f[p] * u;
        for (int q = 0; q < 3; ++q) S[p][q] += f[p] * f[q];
      }
    }
  }
  auto det3 = [](double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  double coef[3];
  for (int c = 0; c < 3; ++c) {  // Cramer on the normal equations
    double m[3][3];
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) m[p][q] = q == c ? R[p] : S[p][q];
    coef[c] = det3(m) / det3(S);
  }
  return -coef[1] / (2 * coef[2]);
}

// xml_cases/bingham_poiseuille2d_fine_Def.xml: implicit viscosity, m = 100 s, dp = H/40, the
// corrected velocity gradient, the harmonic pair viscosity and NNViscousFirstMoment
// (bench/results/bingham_poiseuille_study.md: with the arithmetic mean the plug is 24-45 % slow,
// coarser resolutions smear the yield surface: half-width -34 % at H/10, -4 % at H/20). The velocity
// is steady from t ~ 0.05 s, but the particle rows keep sliding; without the first-moment correction
// the fitted half-width swings with their configuration (-1.7 % at 0.055 s, +1.2 % at 0.085 s), so
// every profile of 0.06-0.12 s is checked, and their mean. Issue 7: plug velocity and half-width
// within 1 %. ~5 min on one core.
TEST(Validation, BinghamPoiseuilleMatchesAnalyticPlug) {
  RunOverrides ov;
  ov.tmax = 0.12;
  ov.tout = 0.005;
  const test::CaseRun r = test::run_case("bingham_poiseuille2d_fine_Def.xml", ov, "bingham_poiseuille");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const double dp = r.setup.dp, up = bingham(0), y0 = kTauY / kG;
  std::map<long, double> mean;
  int n = 0;
  double edge_min = 1e30, edge_max = -1e30;
  for (const Snapshot& s : r.snaps) {
    if (s.time < 0.06 - 1e-6) continue;
    const std::map<long, double> prof = layer_profile(s, dp);
    for (const auto& [k, u] : prof) mean[k] += u;
    const double e = plug_edge(prof, dp);
    edge_min = std::min(edge_min, e);
    edge_max = std::max(edge_max, e);
    ++n;
  }
  ASSERT_GE(n, 12);
  for (auto& [k, u] : mean) u /= n;
  const Regularised reg(kM);
  double e2 = 0, e2reg = 0;
  for (const auto& [k, u] : mean) {
    e2 += std::pow(u - bingham(k * dp - kH), 2);
    e2reg += std::pow(u - reg.at(k * dp - kH), 2);
  }
  const double uc = plug_velocity(mean, dp), y0_sph = plug_edge(mean, dp);
  const double rms = std::sqrt(e2 / mean.size()) / up, rms_reg = std::sqrt(e2reg / mean.size()) / up;
  std::printf("bingham poiseuille, mean of %d profiles over t=0.06-%.3f s: plug velocity %.5f m/s (analytic %.5f, "
              "%+.2f %%), plug half-width %.4f mm (analytic %.4f, %+.2f %%; single profiles %+.2f to %+.2f %%), RMS "
              "error %.2f %% of u_p against Bingham, %.2f %% against the regularised 1-D solution (m=%g s)\n",
              n, r.snaps.back().time, uc, up, 100 * (uc / up - 1), 1e3 * y0_sph, 1e3 * y0, 100 * (y0_sph / y0 - 1),
              100 * (edge_min / y0 - 1), 100 * (edge_max / y0 - 1), 100 * rms, 100 * rms_reg, kM);
  EXPECT_NEAR(uc, up, 0.01 * up);
  EXPECT_NEAR(y0_sph, y0, 0.01 * y0);
  EXPECT_LT(rms, 0.01);
  EXPECT_GT(edge_min, 0.99 * y0);  // each profile, not only their mean
  EXPECT_LT(edge_max, 1.01 * y0);
}

// Implicit viscosity at m = 100 s (xml_cases/bingham_poiseuille2d_implicit_Def.xml) against the
// explicit run of the same case, recorded in tests/data/bingham_poiseuille2d_m100_explicit.csv
// (2.37e6 steps, 44 minutes; bench/implicit_poiseuille.sh reruns it): plug velocity and RMS profile
// within 0.5 % of the explicit plug velocity at t = 0.06 s, in at least 50x fewer steps. The
// analytic comparison is printed only (with the arithmetic mean the SPH plug is ~30 % slow: the
// disabled test above).
TEST(Validation, BinghamPoiseuilleImplicitMatchesExplicit) {
  // The recorded explicit run used the arithmetic pair viscosity (the default then): so does this one.
  const std::string arithmetic =
      test::edited_case("bingham_poiseuille2d_implicit_Def.xml", R"(<parameter key="DtFixed" value="0" />)",
                        R"(<parameter key="DtFixed" value="0" /><parameter key="NNViscosityMean" value="arithmetic" />)",
                        "bingham_poiseuille_implicit");
  const test::CaseRun r = test::run_case(arithmetic, {}, "bingham_poiseuille_implicit");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const Snapshot& s = r.snaps.back();
  const double dp = r.setup.dp;
  ASSERT_NEAR(s.time, 0.06, 2e-4);
  const std::map<long, double> prof = layer_profile(s, dp);
  std::ifstream in(std::string(FIBERSPH_SOURCE_DIR) + "/tests/data/bingham_poiseuille2d_m100_explicit.csv");
  std::map<long, double> ref;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'y') continue;
    std::istringstream l(line);
    double y = 0, u = 0;
    char comma = 0;
    l >> y >> comma >> u;
    ref[std::lround((y + kH) / dp)] = u;
  }
  ASSERT_EQ(ref.size(), prof.size());
  const double up = plug_velocity(prof, dp), up_ref = plug_velocity(ref, dp), up_an = bingham(0);
  double e2 = 0;
  for (const auto& [k, u] : prof) e2 += std::pow(u - ref.at(k), 2);
  const double rms = std::sqrt(e2 / prof.size()) / up_ref;
  const Regularised reg(kM);
  double e2an = 0;
  for (const auto& [k, u] : prof) e2an += std::pow(u - reg.at(k * dp - kH), 2);
  std::printf("bingham poiseuille implicit, m=100 s: %llu steps (explicit 2366131), plug %.4f mm/s, explicit %.4f "
              "(%+.3f %%), RMS profile difference %.3f %% of the explicit plug; against Bingham: plug %.4f mm/s (%+.1f %%), "
              "RMS %.1f %% against the regularised 1-D solution\n",
              (unsigned long long)r.outcome.steps, 1e3 * up, 1e3 * up_ref, 100 * (up / up_ref - 1), 100 * rms, 1e3 * up_an,
              100 * (up / up_an - 1), 100 * std::sqrt(e2an / prof.size()) / up_an);
  EXPECT_NEAR(up, up_ref, 0.005 * up_ref);
  EXPECT_LT(rms, 0.005);
  EXPECT_LT(r.outcome.steps * 50, 2366131u);
}
