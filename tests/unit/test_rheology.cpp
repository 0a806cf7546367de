// The Bingham-Papanastasiou law and the Ghanbari & Karihaloo fibre factor (PHYSICS.md section 2).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/rheology.h"

using namespace fsph;

TEST(Rheology, SimpleShearStressToRoundOff) {
  // tau_xy(G) = mu_app(G) G must equal mu_pl G + tau_y (1 - exp(-m G)) for G over 18 decades.
  const HbpLaw<double> law{1.5, 1.0, 440.0, 100.0, 0.0};
  for (double G = 1e-12; G <= 1e6; G *= 1.7) {
    const double tau = law.apparent_viscosity(G) * G;
    const double ref = 1.5 * G + 440.0 * (-std::expm1(-100.0 * G));
    EXPECT_NEAR(tau, ref, 4e-16 * std::abs(ref) + 1e-300) << "G=" << G;
  }
}

TEST(Rheology, Limits) {
  // No yield stress: Newtonian mu_pl at every shear rate.
  const HbpLaw<double> newt{2.0, 1.0, 0.0, 50.0, 0.0};
  for (double G : {0.0, 1e-9, 1.0, 1e5}) EXPECT_DOUBLE_EQ(newt.apparent_viscosity(G), 2.0);
  // G -> 0: mu_pl + tau_y m, finite, exactly at G = 0 and continuously near it.
  const HbpLaw<double> b{1.5, 1.0, 440.0, 100.0, 0.0};
  EXPECT_DOUBLE_EQ(b.apparent_viscosity(0.0), 1.5 + 440.0 * 100.0);
  EXPECT_NEAR(b.apparent_viscosity(1e-10), 1.5 + 44000.0 * (1 - 0.5e-8), 1e-9);  // first-order term of the series
  // Large G: the yield stress term fades as tau_y / G.
  EXPECT_NEAR(b.apparent_viscosity(1e6), 1.5 + 440.0 / 1e6, 1e-12);
  // The series branch and the expm1 branch meet smoothly at x = 1e-4.
  EXPECT_NEAR(one_minus_exp_over_x(1e-4 * (1 - 1e-12)), one_minus_exp_over_x(1e-4 * (1 + 1e-12)), 1e-15);
  // Single precision gives the same law to float accuracy.
  const HbpLaw<float> bf{1.5f, 1.f, 440.f, 100.f, 0.f};
  for (double G : {0.0, 1e-6, 1e-2, 1.0, 1e3}) EXPECT_NEAR(bf.apparent_viscosity(float(G)), b.apparent_viscosity(G), 2e-6 * b.apparent_viscosity(G));
}

TEST(Rheology, HerschelBulkleyAndCap) {
  const HbpLaw<double> hb{3.0, 0.5, 10.0, 1000.0, 0.0};
  const double G = 4.0;
  EXPECT_NEAR(hb.apparent_viscosity(G) * G, 3.0 * std::sqrt(G) + 10.0 * (-std::expm1(-4000.0)), 1e-12);
  const HbpLaw<double> capped{1.5, 1.0, 440.0, 100.0, 1000.0};
  EXPECT_DOUBLE_EQ(capped.apparent_viscosity(0.0), 1000.0);
  EXPECT_DOUBLE_EQ(capped.apparent_viscosity(1e3), 1.5 + 440.0 / 1e3 * (-std::expm1(-1e5)));
}

TEST(Rheology, FibreFactorAgainstHandValues) {
  // c = 0: no change.
  EXPECT_DOUBLE_EQ(fibre_viscosity_factor(0.0, 50.0), 1.0);
  // c = 0.5 %, re = 50: 0.995 + pi 0.005 2500 / (3 ln 100) = 0.995 + 39.27/13.8155 = 3.83746...
  EXPECT_NEAR(fibre_viscosity_factor(0.005, 50.0), 0.995 + 39.269908169872416 / 13.815510557964274, 1e-12);
  EXPECT_NEAR(fibre_viscosity_factor(0.005, 50.0), 3.83745, 1e-4);
  // c = 1 %, re = 80: 0.99 + pi 0.01 6400 / (3 ln 160) = 0.99 + 201.0619/15.2257 = 14.1954
  EXPECT_NEAR(fibre_viscosity_factor(0.01, 80.0), 14.1954, 1e-3);
}
