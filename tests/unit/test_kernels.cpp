// Kernel normalisation, derivative consistency and the discrete gradient identities.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/eos.h"
#include "physics/kernels.h"

using namespace fsph;

namespace {

template <class K> double integral(const K& k, int dim, double h, int per_h) {
  // Midpoint rule on a fine grid covering the support.
  const double d = h / per_h;
  const int m = 2 * per_h + 1;
  double sum = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int l = (dim == 3 ? -m : 0); l <= (dim == 3 ? m : 0); ++l) {
        const double x = (i + 0.5) * d, y = (j + 0.5) * d, z = dim == 3 ? (l + 0.5) * d : 0.0;
        sum += k.w(std::sqrt(x * x + y * y + z * z));
      }
  return sum * (dim == 3 ? d * d * d : d * d);
}

// On a regular lattice of spacing dp: sum_b V_b gradW_ab = 0, and the SPH gradient of f = x,
// sum_b V_b (x_b - x_a) (x) grad_a W_ab, is I up to the kernel's discretisation error.
template <class K> void lattice_identities(const K& k, int dim, double dp, double h, double tol_first) {
  const int m = int(std::ceil(2 * h / dp)) + 1;
  double g[3] = {0, 0, 0}, mtx[3][3] = {};
  const double vol = dim == 3 ? dp * dp * dp : dp * dp;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int l = (dim == 3 ? -m : 0); l <= (dim == 3 ? m : 0); ++l) {
        if (i == 0 && j == 0 && l == 0) continue;
        const double xb[3] = {i * dp, j * dp, l * dp};  // x_b - x_a
        const double r = std::sqrt(xb[0] * xb[0] + xb[1] * xb[1] + xb[2] * xb[2]);
        const double fac = k.fac(r);
        for (int a = 0; a < 3; ++a) {
          const double grad = fac * (-xb[a]);  // gradW_ab = fac r_ab, r_ab = x_a - x_b
          g[a] += vol * grad;
          for (int c = 0; c < 3; ++c) mtx[c][a] += vol * xb[c] * grad;
        }
      }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(g[a], 0.0, 1e-10 / h);
  for (int a = 0; a < dim; ++a) EXPECT_NEAR(mtx[a][a], 1.0, tol_first);  // 2-D lattice lies in x-y here
  EXPECT_NEAR(mtx[0][1], 0.0, 1e-12);
}

}  // namespace

TEST(Kernels, CubicNormalisedIn2DAnd3D) {
  const double h = 0.013;
  EXPECT_NEAR(integral(CubicKernel<double>::make(h, 2), 2, h, 60), 1.0, 2e-4);
  EXPECT_NEAR(integral(CubicKernel<double>::make(h, 3), 3, h, 30), 1.0, 2e-4);
}

TEST(Kernels, WendlandNormalisedIn2DAnd3D) {
  const double h = 0.7;
  EXPECT_NEAR(integral(WendlandKernel<double>::make(h, 2), 2, h, 60), 1.0, 2e-4);
  EXPECT_NEAR(integral(WendlandKernel<double>::make(h, 3), 3, h, 30), 1.0, 2e-4);
}

TEST(Kernels, CompactSupportAndContinuity) {
  for (int dim : {2, 3}) {
    const auto c = CubicKernel<double>::make(1.0, dim);
    const auto w = WendlandKernel<double>::make(1.0, dim);
    EXPECT_EQ(c.w(2.0), 0.0);
    EXPECT_EQ(w.w(2.0), 0.0);
    EXPECT_EQ(c.fac(2.5), 0.0);
    EXPECT_EQ(w.fac(2.5), 0.0);
    EXPECT_NEAR(c.w(1.0 - 1e-12), c.w(1.0 + 1e-12), 1e-10);  // cubic pieces meet at q = 1
    EXPECT_GT(c.w(0.0), c.w(0.5));
    EXPECT_GT(w.w(0.0), w.w(0.5));
  }
}

TEST(Kernels, GradientFactorIsDerivativeOverR) {
  for (int dim : {2, 3}) {
    const auto c = CubicKernel<double>::make(0.3, dim);
    const auto w = WendlandKernel<double>::make(0.3, dim);
    for (double r = 0.01; r < 0.6; r += 0.037) {
      const double e = 1e-7;
      EXPECT_NEAR(c.fac(r) * r, (c.w(r + e) - c.w(r - e)) / (2 * e), 1e-5 * std::abs(c.a / 0.3));
      EXPECT_NEAR(w.fac(r) * r, (w.w(r + e) - w.w(r - e)) / (2 * e), 1e-5 * std::abs(w.a / 0.3));
    }
  }
}

TEST(Kernels, LatticeGradientIdentities) {
  const double dp = 0.01;
  // h = coefh sqrt(dim) dp with coefh = 1 (3-D) and 1.2 (2-D), as DualSPHysics cases use.
  lattice_identities(WendlandKernel<double>::make(std::sqrt(3.0) * dp, 3), 3, dp, std::sqrt(3.0) * dp, 4e-3);
  lattice_identities(CubicKernel<double>::make(std::sqrt(3.0) * dp, 3), 3, dp, std::sqrt(3.0) * dp, 4e-3);
  lattice_identities(WendlandKernel<double>::make(1.2 * std::sqrt(2.0) * dp, 2), 2, dp, 1.2 * std::sqrt(2.0) * dp, 1e-2);
  lattice_identities(CubicKernel<double>::make(1.2 * std::sqrt(2.0) * dp, 2), 2, dp, 1.2 * std::sqrt(2.0) * dp, 1e-2);
}

TEST(Kernels, SinglePrecisionMatchesDouble) {
  const auto wd = WendlandKernel<double>::make(0.02, 3);
  const auto wf = WendlandKernel<float>::make(0.02, 3);
  for (double r = 0; r < 0.04; r += 0.0013) {
    EXPECT_NEAR(wf.w(float(r)), wd.w(r), 1e-5 * wd.w(0));
    EXPECT_NEAR(wf.fac(float(r)), wd.fac(r), 1e-5 * std::abs(wd.fac(0)));
  }
}

TEST(Eos, TaitRoundTripAndReference) {
  const double c0 = 30, rho0 = 1000, gamma = 7;
  const TaitEos<double> e{rho0, c0 * c0 * rho0 / gamma, gamma};
  EXPECT_EQ(e.pressure(rho0), 0.0);
  for (double rho = 950; rho <= 1100; rho += 7.3) EXPECT_NEAR(e.density(e.pressure(rho)), rho, 1e-9 * rho);
  // dP/drho at rho0 is c0^2.
  const double d = 1e-4;
  EXPECT_NEAR((e.pressure(rho0 + d) - e.pressure(rho0 - d)) / (2 * d), c0 * c0, 1e-4 * c0 * c0);
  EXPECT_NEAR(e.sound_speed2(rho0), c0 * c0, 1e-9);
  const TaitEos<float> ef{1000.f, float(e.b), 7.f};
  EXPECT_NEAR(ef.pressure(1010.f), e.pressure(1010.0), 1e-4 * e.pressure(1010.0));
}

// The hydrostatic density term of Fourtakas diffusion, rho0 ((1 + x)^(1/gamma) - 1): the float
// series is as accurate as float allows (better than powf(1 + x) - 1, which loses the digits of
// x to 1 + x), and double is pow itself.
TEST(Eos, HydrostaticRootSeriesMatchesPow) {
  for (double a : {1.0 / 7, 1.0 / 3, 1.0 / 1.4}) {
    double worst_series = 0, worst_pow = 0;
    for (double x = -0.05; x <= 0.05; x += 1.3e-4) {
      const double exact = std::expm1(a * std::log1p(x));
      if (x == 0) continue;
      const double e = std::abs(double(Pow1pm1<float>::make(float(a))(float(x))) - exact) / std::abs(exact);
      double& worst = std::abs(x) < 1e-2 ? worst_series : worst_pow;
      worst = std::max(worst, e);
      EXPECT_EQ(Pow1pm1<double>::make(a)(x), std::pow(1 + x, a) - 1);
    }
    EXPECT_LT(worst_series, 4e-7) << "a = " << a;  // a few float ulps of the result
    EXPECT_LT(worst_pow, 5e-5) << "a = " << a;     // powf(1 + x) - 1 cancels: 6e-8 / (a x)
  }
}
