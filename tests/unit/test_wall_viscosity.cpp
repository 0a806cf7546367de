// ViscoBoundFactor f scales the whole fluid-wall viscous term of the non-Newtonian laminar
// form (as Visco * f does in DualSPHysics' laminar form): 0 is a free-slip wall, 1 no slip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "physics/viscous_operator.h"

using namespace fsph;

TEST(WallViscosity, BoundFactorScalesTheWholeFluidWallTerm) {
  const Vec3d pos[2] = {{0, 0, 0}, {0, 0, -0.01}};
  const VelRho<double> vr[2] = {{{1, 0, 0}, 1000}, {{0, 0, 0}, 1010}};
  const PressInv<double> press[2] = {{0, 1}, {0, 1}};
  const double visc[2] = {5.0, 0.0};
  const std::uint8_t kind[2] = {kKindFluid, kKindFixedBound};
  const std::uint16_t mk[2] = {0, 0};
  const ParticleView<double> v{2, pos, vr, press, kind, mk, visc, nullptr};
  SphParams<double> p{};
  const double no_slip = 2 * 5.0 / (1000.0 * 1010.0);  // the wall takes the fluid's 5 Pa s
  for (double f : {0.0, 0.25, 1.0, 2.0}) {
    p.nn.visco_bound_factor = f;
    EXPECT_DOUBLE_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, false)), f * no_slip) << f;
  }
  // Fluid neighbours are untouched by f.
  const std::uint8_t both_fluid[2] = {kKindFluid, kKindFluid};
  const double visc2[2] = {5.0, 3.0};
  const ParticleView<double> w{2, pos, vr, press, both_fluid, mk, visc2, nullptr};
  p.nn.visco_bound_factor = 0;
  EXPECT_DOUBLE_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(w, p, 0, 1, true)), 8.0 / (1000.0 * 1010.0));
}

// ViscoBoundPlasticSlipLength: the wall's plastic part (the phase's consistency k) takes its own
// factor f_p, the yield part mu_i - k keeps f; a particle whose viscosity a cap holds below k is all
// plastic; off, or for a fluid of no phase, the whole term takes f.
TEST(WallViscosity, PlasticFactorScalesOnlyThePlasticPart) {
  const Vec3d pos[2] = {{0, 0, 0}, {0, 0, -0.01}};
  const VelRho<double> vr[2] = {{{1, 0, 0}, 1000}, {{0, 0, 0}, 1010}};
  const PressInv<double> press[2] = {{0, 1}, {0, 1}};
  const std::uint8_t kind[2] = {kKindFluid, kKindFixedBound};
  const std::uint16_t mk[2] = {3, 0};
  SphParams<double> p{};
  for (int m = 0; m < kMaxPhaseMk; ++m) p.nn.phase_of_mk[m] = -1;
  p.nn.phase_of_mk[3] = 0;
  p.nn.law[0] = HbpLaw<double>{1.5, 1, 440, 100, 0};  // k = 1.5 Pa s
  p.nn.visco_bound_factor = 0.1;
  const double rr = 1000.0 * 1010.0;
  const double visc[2] = {101.5, 0.0};  // yield part 100 Pa s
  const ParticleView<double> v{2, pos, vr, press, kind, mk, visc, nullptr};
  const double whole = 2 * 0.1 * 101.5 / rr;
  EXPECT_DOUBLE_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, false)), whole);  // off
  p.nn.plastic_wall = 1;
  p.nn.plastic_wall_factor = 0.1;  // the same factor: the same term
  EXPECT_NEAR((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, false)), whole, 1e-15 * whole);
  p.nn.plastic_wall_factor = 0.625;
  EXPECT_NEAR((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, false)), 2 * (0.1 * 100 + 0.625 * 1.5) / rr,
              1e-15 * whole);
  const double capped[2] = {1.2, 0.0};  // below k: all plastic
  const ParticleView<double> c{2, pos, vr, press, kind, mk, capped, nullptr};
  EXPECT_NEAR((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(c, p, 0, 1, false)), 2 * 0.625 * 1.2 / rr, 1e-15 * whole);
  const std::uint16_t no_phase[2] = {5, 0};
  const ParticleView<double> n{2, pos, vr, press, kind, no_phase, visc, nullptr};
  EXPECT_DOUBLE_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(n, p, 0, 1, false)), whole);
}

// NNViscosityMean: the harmonic pair viscosity 4 mu_a mu_b / (mu_a + mu_b) equals the arithmetic
// mu_a + mu_b for equal viscosities, and across a contrast is set by the smaller one (a sheared
// particle next to a plug shears at its own viscosity), as series conduction across a jump.
TEST(WallViscosity, HarmonicPairViscosity) {
  const Vec3d pos[2] = {{0, 0, 0}, {0, 0, -0.01}};
  const VelRho<double> vr[2] = {{{1, 0, 0}, 1000}, {{0, 0, 0}, 1000}};
  const PressInv<double> press[2] = {{0, 1}, {0, 1}};
  const std::uint8_t kind[2] = {kKindFluid, kKindFluid};
  const std::uint16_t mk[2] = {0, 0};
  SphParams<double> p{};
  p.nn.visco_bound_factor = 1;
  const double r2 = 1000.0 * 1000.0;
  for (double contrast : {1.0, 10.0, 1e4, 1e8}) {
    const double visc[2] = {2.0, 2.0 * contrast};
    const ParticleView<double> v{2, pos, vr, press, kind, mk, visc, nullptr};
    p.nn.pair_mean = kPairMeanArithmetic;
    EXPECT_DOUBLE_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, true)), 2.0 * (1 + contrast) / r2);
    p.nn.pair_mean = kPairMeanHarmonic;
    const double h = laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, true);
    EXPECT_NEAR(h, 16.0 * contrast / (2.0 * (1 + contrast)) / r2, 1e-15 * h);
    EXPECT_LE(h, 4.0 * 2.0 / r2 * (1 + 1e-12));  // never above twice the smaller viscosity
    p.nn.pair_mean = kPairMeanGeometric;
    const double gm = laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(v, p, 0, 1, true);
    EXPECT_NEAR(gm, 2.0 * 2.0 * std::sqrt(contrast) / r2, 1e-15 * gm);  // 2 sqrt(mu_a mu_b)
    EXPECT_LE(h, gm * (1 + 1e-12));  // harmonic <= geometric <= arithmetic
  }
  const double zero[2] = {0.0, 0.0};  // no viscosity at all: no NaN
  const ParticleView<double> z{2, pos, vr, press, kind, mk, zero, nullptr};
  EXPECT_EQ((laminar_mu_sum_over_rho2<double, kViscoNnLaminar>(z, p, 0, 1, true)), 0.0);
}
