// The interaction body against PHYSICS.md section 1 written out term by term (each quotient its
// own division, the kernels' derivatives from their formulas): the pair loop's one shared
// division and its folded products must give the same sums, for fluid and wall particles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "physics/interaction.h"
#include "physics/kernels.h"
#include "particle_block.h"

using namespace fsph;

namespace {

constexpr double kRho0 = 1000, kGamma = 7, kC0 = 20, kAlpha = 0.1, kWall = 0.7, kDelta = 0.1, kG = -9.81;

// dW/dr of the kernels, from PHYSICS.md section 1 (3-D normalisation).
double dwdr_cubic(double r, double h) {
  const double q = r / h, a = 1 / (kPi * h * h * h);
  if (q >= 2) return 0;
  return q < 1 ? a / h * (-3 * q + 2.25 * q * q) : a / h * (-0.75 * (2 - q) * (2 - q));
}
double dwdr_wendland(double r, double h) {
  const double q = r / h, a = 21 / (16 * kPi * h * h * h);
  return q >= 2 ? 0 : a / h * (-5 * q * std::pow(1 - q / 2, 3));
}

struct Sums {
  Vec3<double> ace{0, 0, 0};
  double arho = 0, viscdt = 0;
};

// Artificial viscosity or the laminar form (Lo & Shao), Fourtakas density diffusion.
Sums reference(const test::ParticleBlock& b, unsigned a, double h, bool cubic, bool laminar) {
  const double B = kC0 * kC0 * kRho0 / kGamma, eta2 = 0.01 * h * h;
  Sums s;
  double ddt = 0;
  const bool fa = b.kind[a] == kKindFluid;
  for (unsigned j = 0; j < b.pos.size(); ++j) {
    const bool fb = b.kind[j] == kKindFluid;
    if (j == a || (!fa && !fb)) continue;
    const Vec3<double> x{b.pos[a].x - b.pos[j].x, b.pos[a].y - b.pos[j].y, b.pos[a].z - b.pos[j].z};
    const double r = std::sqrt(dot(x, x));
    if (r >= 2 * h) continue;
    const double dw = cubic ? dwdr_cubic(r, h) : dwdr_wendland(r, h);
    const Vec3<double> gw = (dw / r) * x;
    const double m = fb ? b.p.massfluid : b.p.massbound;
    const Vec3<double> v = b.vel[a] - b.vel[j];
    const double vr = dot(v, x), ra = b.rho[a], rb = b.rho[j];
    s.arho += m * dot(v, gw);
    s.viscdt = std::max(s.viscdt, h * std::abs(vr) / (r * r + eta2));
    if (!fa) continue;
    s.ace += (-m * (b.press[a] + b.press[j]) / (ra * rb)) * gw;
    const double alpha = fb ? kAlpha : kAlpha * kWall;  // visco_bound: visco times ViscoBoundFactor
    if (laminar) {
      s.ace += (m * 4 * alpha * dot(x, gw) / ((ra + rb) * (r * r + eta2))) * v;
    } else if (vr < 0) {
      const double mu = h * vr / (r * r + eta2), pi = -alpha * kC0 * mu / (0.5 * (ra + rb));
      s.ace += (-m * pi) * gw;
    }
    if (fb) {
      const double rho_h = kRho0 * (std::pow(1 + kRho0 * kG * x.z / B, 1 / kGamma) - 1);
      ddt += (ra - rb - rho_h) * dot(x, gw) / (r * r + eta2) * (m / rb);
    }
  }
  s.arho += 2 * kDelta * h * kC0 * ddt;
  return s;
}

// Random fluid with a layer of wall particles below it, Tait pressures from random densities.
test::ParticleBlock cloud(double h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  test::ParticleBlock b;
  const double dp = h / std::sqrt(3.0), side = 5 * dp, B = kC0 * kC0 * kRho0 / kGamma;
  for (int k = 0; k < 150; ++k) {
    const bool wall = k < 30;
    b.pos.push_back({side * u(rng), side * u(rng), wall ? -dp * u(rng) : side * u(rng)});
    b.vel.push_back(wall ? Vec3<double>{0, 0, 0} : Vec3<double>{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
  }
  b.fill_fluid();
  for (std::size_t k = 0; k < b.pos.size(); ++k) {
    if (k < 30) b.kind[k] = kKindFixedBound;
    b.rho[k] = kRho0 * (0.99 + 0.02 * u(rng));
    b.press[k] = B * (std::pow(b.rho[k] / kRho0, kGamma) - 1);
  }
  b.pack();
  SphParams<double>& p = b.p;
  p.h = h, p.support2 = 4 * h * h, p.eta2 = 0.01 * h * h, p.c0 = kC0;
  p.eos = {kRho0, B, kGamma};
  p.massfluid = p.massbound = kRho0 * dp * dp * dp;
  p.visco = kAlpha, p.visco_bound = kAlpha * kWall;
  p.ddt_coef = 2 * kDelta * h * kC0;
  p.ddt_g = {0, 0, kRho0 * kG / B};
  p.ddt_root = Pow1pm1<double>::make(1 / kGamma);
  return b;
}

template <class K, int Visco> void expect_matches(bool cubic) {
  for (const double h : {0.012, 3e-5, 2.0}) {  // a lab case, a microscale one and a coastal one
    const test::ParticleBlock b = cloud(h, 5);
    const K k = K::make(h, 3);
    double worst_ace = 0, worst_arho = 0, worst_dt = 0, ace_scale = 0, arho_scale = 0;
    for (unsigned a = 0; a < b.pos.size(); ++a) {
      const Sums s = reference(b, a, h, cubic, Visco == kViscoLaminar);
      ace_scale = std::max(ace_scale, std::sqrt(dot(s.ace, s.ace)));
      arho_scale = std::max(arho_scale, std::abs(s.arho));
      const InteractionResult<double> r =
          interaction_forces<double, K, Visco, kDdtFourtakas>(a, b.view(), b.grid, &b.begin, &b.end, b.p, k);
      const Vec3<double> d = r.ace - s.ace;
      worst_ace = std::max(worst_ace, std::sqrt(dot(d, d)));
      worst_arho = std::max(worst_arho, std::abs(r.arho - s.arho));
      worst_dt = std::max(worst_dt, s.viscdt > 0 ? std::abs(r.viscdt - s.viscdt) / s.viscdt : std::abs(r.viscdt));
    }
    ASSERT_GT(ace_scale, 0);
    EXPECT_LT(worst_ace, 1e-12 * ace_scale) << "h " << h;
    EXPECT_LT(worst_arho, 1e-12 * arho_scale) << "h " << h;
    EXPECT_LT(worst_dt, 1e-13) << "h " << h;
  }
}

}  // namespace

TEST(InteractionReference, ArtificialViscosityCubic) { expect_matches<CubicKernel<double>, kViscoArtificial>(true); }
TEST(InteractionReference, ArtificialViscosityWendland) { expect_matches<WendlandKernel<double>, kViscoArtificial>(false); }
TEST(InteractionReference, LaminarCubic) { expect_matches<CubicKernel<double>, kViscoLaminar>(true); }
TEST(InteractionReference, LaminarWendland) { expect_matches<WendlandKernel<double>, kViscoLaminar>(false); }

// A wall particle's continuity reads no density: a neighbour whose density went non-finite (before
// the check excludes it) leaves the walls' rates finite, also through the pair's shared division.
TEST(InteractionReference, WallRatesIgnoreANeighboursDensity) {
  const double h = 0.012;
  test::ParticleBlock b = cloud(h, 5);
  for (std::size_t k = 30; k < b.pos.size(); k += 4) b.rho[k] = k % 8 == 2 ? NAN : INFINITY;
  b.pack();
  const auto k = CubicKernel<double>::make(h, 3);
  int walls_reached = 0;
  for (unsigned a = 0; a < 30; ++a) {
    const InteractionResult<double> r =
        interaction_forces<double, CubicKernel<double>, kViscoArtificial, kDdtFourtakas>(a, b.view(), b.grid, &b.begin, &b.end, b.p, k);
    EXPECT_TRUE(std::isfinite(r.arho) && std::isfinite(r.viscdt)) << "wall " << a;
    walls_reached += r.arho != 0;
  }
  EXPECT_GT(walls_reached, 10);  // the walls do have fluid neighbours
}
