// The SPH velocity gradient: exact for linear fields with the kernel-gradient correction,
// also where the support is truncated; close to exact without it in the interior only.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "physics/kernels.h"
#include "physics/velocity_gradient.h"
#include "particle_block.h"

using namespace fsph;

namespace {
using Lattice = test::ParticleBlock;

// An n^dim lattice of spacing dp in one cell, with v = G x.
Lattice make_lattice(int n, int dim, double dp, const double G[3][3]) {
  Lattice l;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < (dim == 3 ? n : 1); ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3d x{i * dp, dim == 3 ? j * dp : 0.0, k * dp};
        l.pos.push_back(x);
        const double xs[3] = {x.x, x.y, x.z};
        Vec3<double> v{0, 0, 0};
        double* vs[3] = {&v.x, &v.y, &v.z};
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) *vs[a] += G[a][c] * xs[c];
        l.vel.push_back(v);
      }
  l.fill_fluid();
  l.p.support2 = 1e300;  // set by the caller
  l.p.massfluid = 1000.0 * (dim == 3 ? dp * dp * dp : dp * dp);
  return l;
}

double max_error(const Mat3<double>& L, const double G[3][3], int dim) {
  double e = 0;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      if (dim == 3 || (a != 1 && c != 1)) e = std::max(e, std::abs(L.m[a][c] - G[a][c]));
  return e;
}
}  // namespace

TEST(VelocityGradient, LinearFieldExactWithCorrection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int dim : {2, 3}) {
    double G[3][3];
    for (auto& row : G)
      for (double& g : row) g = u(rng);
    if (dim == 2) G[0][1] = G[1][0] = G[1][1] = G[1][2] = G[2][1] = 0;
    const double dp = 0.01, h = (dim == 3 ? std::sqrt(3.0) : 1.2 * std::sqrt(2.0)) * dp;
    const int n = 9;
    Lattice l = make_lattice(n, dim, dp, G);
    l.p.support2 = 4 * h * h;
    const auto k = WendlandKernel<double>::make(h, dim);
    const ParticleView<double> v = l.view();
    const unsigned centre = unsigned((n / 2) * (dim == 3 ? n * n : n) + (dim == 3 ? (n / 2) * n : 0) + n / 2);
    const unsigned corner_top = unsigned(l.pos.size() - 1);  // truncated support: a corner of the block
    const double gmax = 1.0;
    // Interior: close without correction (kernel discretisation), exact with it.
    EXPECT_LT(max_error(velocity_gradient(centre, v, l.grid, &l.begin, &l.end, l.p, k, false, dim == 2), G, dim), 1e-2 * gmax);
    EXPECT_LT(max_error(velocity_gradient(centre, v, l.grid, &l.begin, &l.end, l.p, k, true, dim == 2), G, dim), 1e-12);
    // Corner: badly wrong without correction, exact with it.
    EXPECT_GT(max_error(velocity_gradient(corner_top, v, l.grid, &l.begin, &l.end, l.p, k, false, dim == 2), G, dim), 0.1 * 0.3);
    EXPECT_LT(max_error(velocity_gradient(corner_top, v, l.grid, &l.begin, &l.end, l.p, k, true, dim == 2), G, dim), 1e-12);
  }
}

TEST(VelocityGradient, SimpleShearRate) {
  // v = (G z, 0, 0) in the x-z plane: L_xz = G, and gdot = sqrt(2 Ds:Ds) = G (PHYSICS.md section 2).
  const double G[3][3] = {{0, 0, 3.0}, {0, 0, 0}, {0, 0, 0}};
  const double dp = 0.01, h = 1.2 * std::sqrt(2.0) * dp;
  Lattice l = make_lattice(9, 2, dp, G);
  l.p.support2 = 4 * h * h;
  const auto k = CubicKernel<double>::make(h, 2);
  const ParticleView<double> v = l.view();
  const Mat3<double> L = velocity_gradient(40u, v, l.grid, &l.begin, &l.end, l.p, k, true, true);
  double ds2 = 0;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      const double d = 0.5 * (L.m[a][c] + L.m[c][a]) - (a == c ? (L.m[0][0] + L.m[1][1] + L.m[2][2]) / 3 : 0.0);
      ds2 += d * d;
    }
  EXPECT_NEAR(std::sqrt(2 * ds2), 3.0, 1e-12);
}
