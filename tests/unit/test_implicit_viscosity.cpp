// The implicit viscous operator M = I - theta A and its CG solver (physics/implicit_viscosity.h,
// solver/implicit_solver.h) on a jittered particle block with walls, called directly: A is
// symmetric and negative definite on the fluid block, the Jacobi diagonal is A's own diagonal, CG
// reaches a manufactured solution with either preconditioner at viscosity contrasts of 1e4 and 1e6,
// and a solve cut short says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "implicit_block.h"

using namespace fsph;
using test::ViscousBlock;

namespace {

using K = WendlandKernel<double>;

// Viscosity mu_lo with a disc of mu_hi (radius 8 dp) in the block: a plug inside a sheared fluid.
auto disc(double mu_lo, double mu_hi) {
  return [=](double x, double z) { return (x - 15) * (x - 15) + (z - 14) * (z - 14) < 64 ? mu_hi : mu_lo; };
}

std::vector<Vec3<double>> random_field(const ViscousBlock& b, unsigned seed, bool walls_zero) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3<double>> f(b.pos.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = (walls_zero && b.kind[i] != kKindFluid) ? Vec3<double>{0, 0, 0} : Vec3<double>{u(rng), 0, u(rng)};
  return f;
}

template <int V> std::vector<Vec3<double>> apply_a(const ViscousBlock& b, const std::vector<Vec3<double>>& u) {
  std::vector<Vec3<double>> out(u.size());
  const auto v = b.vview();
  for (unsigned i = 0; i < u.size(); ++i) out[i] = viscous_operator<double, K, V>(i, v, u.data(), b.grid, &b.begin, &b.end, b.p, b.k);
  return out;
}

double dotv(const std::vector<Vec3<double>>& x, const std::vector<Vec3<double>>& y) {
  double s = 0;
  for (std::size_t i = 0; i < x.size(); ++i) s += dot(x[i], y[i]);
  return s;
}

template <int V> void check_symmetric(const ViscousBlock& b) {
  const auto u = random_field(b, 1, true), w = random_field(b, 2, true);
  const auto au = apply_a<V>(b, u), aw = apply_a<V>(b, w);
  const double uaw = dotv(u, aw), wau = dotv(w, au);
  EXPECT_NEAR(uaw, wau, 1e-13 * std::abs(uaw)) << "V=" << V;
  EXPECT_LT(dotv(u, au), 0.0);  // A is negative definite: viscosity dissipates
}

// Solves M v = M v_exact from v = rhs, walls at given velocities; err: |v - v_exact| / |v*|.
ImplicitSolveResult manufactured(ViscousBlock& b, double theta, const ImplicitSettings& cfg, double* err = nullptr) {
  const auto exact = random_field(b, 3, false);  // walls get velocities too: Dirichlet values
  for (std::size_t i = 0; i < exact.size(); ++i) b.velrho[i].vel = exact[i];
  std::vector<Vec3<double>> rhs(b.pos.size(), {0, 0, 0});
  const auto v = b.vview();
  for (unsigned i = 0; i < rhs.size(); ++i)
    rhs[i] = implicit_matrix_apply<double, K, kViscoNnLaminar>(i, v, exact.data(), b.grid, &b.begin, &b.end, b.p, b.k, theta);
  for (unsigned i = 0; i < rhs.size(); ++i)
    if (b.kind[i] == kKindFluid) b.velrho[i].vel = rhs[i];
  b.kv[0] = rhs;
  double v2 = 0;  // the solver's scale: |v*| over every particle
  for (const auto& x : b.velrho) v2 += norm2(x.vel);
  const ImplicitSolver<double, ViscousBlock> s(cfg);
  const ImplicitSolveResult r = s.solve<K, kViscoNnLaminar>(b, b.nb(), theta);
  double e2 = 0;
  for (std::size_t i = 0; i < rhs.size(); ++i) e2 += norm2(b.velrho[i].vel - exact[i]);
  if (err) *err = std::sqrt(e2 / v2);
  return r;
}

// theta with theta mu / (rho h^2) = x for the block's h.
double theta_for(const ViscousBlock& b, double mu, double x) { return x * 1000 * b.h * b.h / mu; }

}  // namespace

TEST(ImplicitViscosity, OperatorIsSymmetricOnTheFluidBlock) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> lmu(0, 4);
  const ViscousBlock b(12, 12, 11, [&](double, double) { return std::pow(10.0, lmu(rng)); });
  check_symmetric<kViscoNnLaminar>(b);
  check_symmetric<kViscoLaminar>(b);
}

TEST(ImplicitViscosity, JacobiDiagonalIsTheOperatorDiagonal) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> lmu(0, 4);
  const ViscousBlock b(10, 10, 12, [&](double, double) { return std::pow(10.0, lmu(rng)); });
  const auto v = b.vview();
  int fluid = 0;
  for (unsigned a = 0; a < b.pos.size(); ++a) {
    std::vector<Vec3<double>> e(b.pos.size(), {0, 0, 0});
    e[a] = {1, 0, 0};
    const double diag = viscous_operator_diagonal<double, K, kViscoNnLaminar>(a, v, b.grid, &b.begin, &b.end, b.p, b.k);
    const Vec3<double> col = viscous_operator<double, K, kViscoNnLaminar>(a, v, e.data(), b.grid, &b.begin, &b.end, b.p, b.k);
    EXPECT_EQ(diag, col.x) << a;  // the same pair sums in the same order
    if (b.kind[a] == kKindFluid) {
      EXPECT_LT(diag, 0.0);
      ++fluid;
    } else {
      EXPECT_EQ(diag, 0.0);
    }
  }
  EXPECT_EQ(fluid, 80);
}

TEST(ImplicitViscosity, CgReachesManufacturedSolution) {
  for (bool cheb : {false, true}) {
    ViscousBlock b(16, 16, 13, [](double x, double) { return 1.0 + x; });
    ImplicitSettings cfg;
    cfg.tol = 1e-10;
    cfg.chebyshev = cheb;
    double err = 0;
    const ImplicitSolveResult r = manufactured(b, theta_for(b, 16.0, 100), cfg, &err);
    EXPECT_TRUE(r.converged) << cheb;
    EXPECT_LE(r.residual, 1.01e-10) << cheb;
    EXPECT_LT(err, 1e-10) << cheb;  // |e| <= |r| since M >= I
    EXPECT_GT(r.iterations, 3u);
  }
}

TEST(ImplicitViscosity, UnconvergedSolveSaysSo) {
  ViscousBlock b(16, 16, 14, disc(1.0, 1e4));
  ImplicitSettings cfg;
  cfg.tol = 1e-12;
  cfg.max_iter = 3;
  const ImplicitSolveResult r = manufactured(b, theta_for(b, 1e4, 100), cfg);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3u);
  EXPECT_GT(r.residual, 1e-12);
}

// Iterations and operator applications at contrasts 1e4 and 1e6 (printed; recorded in
// bench/results/implicit_precond.md): every preconditioner must converge.
TEST(ImplicitViscosity, PreconditionersConvergeAtHighContrast) {
  for (double contrast : {1e4, 1e6}) {
    for (int degree : {1, 2, 4, 8}) {
      ViscousBlock b(30, 30, 15, disc(1.0, contrast));
      ImplicitSettings cfg;
      cfg.tol = 1e-6;
      cfg.max_iter = 5000;
      cfg.chebyshev = degree > 1;
      cfg.degree = degree;
      // theta mu_lo / (rho h^2) = 0.1: the fluid outside the plug is only mildly stiff.
      double err = 0;
      const ImplicitSolveResult r = manufactured(b, theta_for(b, 1.0, 0.1), cfg, &err);
      std::printf("contrast %.0e, %s: %u iterations, %u operator applications, residual %.2e, error %.2e\n", contrast,
                  degree == 1 ? "jacobi" : ("chebyshev " + std::to_string(degree)).c_str(), r.iterations,
                  r.applications, r.residual, err);
      EXPECT_TRUE(r.converged) << contrast << " " << degree;
      EXPECT_LT(err, 1e-6);
    }
  }
}
