// Particle shifting: no shift on a regular lattice, a crowded particle is pushed back, and the
// free surface (divergence of position below ShiftTFS) is left alone.
#include <gtest/gtest.h>

#include <vector>

#include "physics/kernels.h"
#include "physics/shifting.h"
#include "particle_block.h"

using namespace fsph;

namespace {
using Block = test::ParticleBlock;
// 2-D block of n x n particles in the x-z plane, spacing dp, all moving at 1 m/s along x.
Block block(int n, double dp) {
  Block b;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) b.pos.push_back({i * dp, 0, k * dp});
  b.vel.assign(b.pos.size(), Vec3<double>{1, 0, 0});
  b.fill_fluid();
  const double h = 1.2 * std::sqrt(2.0) * dp;
  b.p.support2 = 4 * h * h;
  b.p.massfluid = 1000 * dp * dp;
  b.p.h = h;
  return b;
}
}  // namespace

TEST(Shifting, LatticeCrowdingAndFreeSurface) {
  const double dp = 0.01, dt = 1e-3, coef = -2, tfs = 1.5;
  const int n = 11;
  Block b = block(n, dp);
  const auto k = WendlandKernel<double>::make(b.p.h, 2);
  const unsigned centre = unsigned((n / 2) * n + n / 2), surface = unsigned((n / 2) * n + n - 1);
  // Regular lattice: no concentration gradient in the interior.
  const ShiftSums<double> s0 = shifting_sums<double>(centre, b.view(), b.grid, &b.begin, &b.end, b.p, k, 1);
  EXPECT_LT(std::sqrt(norm2(s0.gradc)), 1e-10 / dp);
  EXPECT_NEAR(s0.divr, 2.0, 0.05);  // about the dimension inside the fluid
  const Vec3d d0 = shift_displacement(s0, b.vel[centre], b.p.h, coef, tfs, dt);
  EXPECT_LT(std::sqrt(norm2(d0)), 1e-12);
  // Free surface: divergence below the threshold, no shift although the gradient is large.
  const ShiftSums<double> ss = shifting_sums<double>(surface, b.view(), b.grid, &b.begin, &b.end, b.p, k, 1);
  EXPECT_LT(ss.divr, tfs);
  EXPECT_GT(std::sqrt(norm2(ss.gradc)), 1.0);
  EXPECT_EQ(norm2(shift_displacement(ss, b.vel[surface], b.p.h, coef, tfs, dt)), 0.0);
  // Crowding: move the centre particle 0.3 dp toward +x; the shift pushes it back (-x), by an
  // amount proportional to h |v| dt.
  b.pos[centre].x += 0.3 * dp;
  const ShiftSums<double> sc = shifting_sums<double>(centre, b.view(), b.grid, &b.begin, &b.end, b.p, k, 1);
  const Vec3d dc = shift_displacement(sc, b.vel[centre], b.p.h, coef, tfs, dt);
  EXPECT_LT(dc.x, 0.0);
  EXPECT_NEAR(dc.z, 0.0, 1e-12);
  const Vec3d dc2 = shift_displacement(sc, Vec3<double>{2, 0, 0}, b.p.h, coef, tfs, dt);
  EXPECT_NEAR(dc2.x, 2 * dc.x, 1e-15);
}
