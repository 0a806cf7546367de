// The identity the first-moment correction (physics/first_moment.h) relies on: on a jittered
// block with walls, for a linear velocity field and one viscosity, the laminar operator equals
// -L_a m_a at every fluid particle (L_a the corrected gradient, exact here), so operator +
// correction vanishes; without the correction it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "implicit_block.h"
#include "physics/first_moment.h"

using namespace fsph;
using test::ViscousBlock;

TEST(FirstMoment, CancelsTheOperatorOnALinearField) {
  using K = WendlandKernel<double>;
  ViscousBlock b(14, 14, 7, [](double, double) { return 2.0; });
  b.p.nn.phase_of_mk[0] = 0;
  for (int m = 1; m < kMaxPhaseMk; ++m) b.p.nn.phase_of_mk[m] = -1;
  b.p.nn.vgrad_correction = 1;
  b.p.nn.two_d = 1;
  b.p.nn.pair_mean = kPairMeanHarmonic;
  for (std::size_t i = 0; i < b.pos.size(); ++i) {  // u = L0 x, walls included (their Dirichlet values)
    const Vec3d& x = b.pos[i];
    b.vel[i] = {3.0 * x.x + 20.0 * x.z, 0.0, -7.0 * x.x - 3.0 * x.z};
  }
  b.pack();  // vel into the packed velrho the view reads
  const auto v = b.vview();
  double err = 0, raw = 0, corr = 0;
  for (unsigned i = 0; i < b.pos.size(); ++i) {
    if (b.kind[i] != kKindFluid) continue;
    const Vec3<double> a = viscous_operator<double, K, kViscoNnLaminar>(i, v, b.vel.data(), b.grid, &b.begin, &b.end, b.p, b.k);
    const Vec3<double> c = laminar_first_moment_acc<double, K>(i, v, b.grid, &b.begin, &b.end, b.p, b.k);
    err = std::max(err, std::sqrt(norm2(a + c)));
    raw = std::max(raw, std::sqrt(norm2(a)));
    corr = std::max(corr, std::sqrt(norm2(c)));
  }
  EXPECT_GT(raw, 1.0);  // the jitter makes the plain operator wrong on a linear field (exact: 0)
  EXPECT_LT(err, 1e-9 * corr);
}

// Off for Newtonian and non-Newtonian-stress runs: only the laminar non-Newtonian form has it.
TEST(FirstMoment, OnlyOnNonNewtonianParticles) {
  using K = WendlandKernel<double>;
  ViscousBlock b(6, 6, 3, [](double, double) { return 2.0; });
  for (int m = 0; m < kMaxPhaseMk; ++m) b.p.nn.phase_of_mk[m] = -1;
  b.p.nn.vgrad_correction = 1;
  b.p.nn.two_d = 1;
  for (std::size_t i = 0; i < b.pos.size(); ++i) b.vel[i] = {20.0 * b.pos[i].z, 0.0, 0.0};
  b.pack();
  const auto v = b.vview();
  for (unsigned i = 0; i < b.pos.size(); ++i) {
    const Vec3<double> c = laminar_first_moment_acc<double, K>(i, v, b.grid, &b.begin, &b.end, b.p, b.k);
    EXPECT_EQ(norm2(c), 0.0);
  }
}
