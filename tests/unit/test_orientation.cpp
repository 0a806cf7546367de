// Fibre orientation (PHYSICS.md section 3): closure identities and exact states, Folgar-Tucker
// invariants, Jeffery orbits, the shear sign, closure accuracy against exact affine solutions,
// the correction, and the fibersph-orient point solver.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

#include "core/eigen_sym3.h"
#include "core/sym_tensor.h"
#include "physics/closures.h"
#include "physics/ode_rk45.h"
#include "physics/orientation.h"

using namespace fsph;
using S = Sym3<double>;
using M = Mat3<double>;

namespace {

const Closure kAll[4] = {Closure::ibof, Closure::hybrid, Closure::quadratic, Closure::linear};

M rotation(std::mt19937& g) {  // uniform random rotation from a unit quaternion
  std::normal_distribution<double> n;
  double q[4], s = 0;
  for (double& x : q) { x = n(g); s += x * x; }
  for (double& x : q) x /= std::sqrt(s);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
M transpose(const M& a) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}
M mmul(const M& a, const M& b) {
  M r;
  mat3_mul(a.m, b.m, r.m);
  return r;
}
M rotate(const M& q, const M& a) { return mmul(mmul(q, a), transpose(q)); }
S rotate(const M& q, const S& a) {
  M am;
  sym3_to_array(a, am.m);
  return sym_part(rotate(q, am).m);
}
Mat3<float> to_float(const M& a) {
  Mat3<float> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = float(a.m[i][j]);
  return r;
}

// A random valid orientation tensor: eigenvalues >= 0 summing to 1, random axes.
S random_orientation(std::mt19937& g) {
  std::uniform_real_distribution<double> u(0, 1);
  double w[3] = {u(g), u(g), u(g)};
  const double s = w[0] + w[1] + w[2];
  const M q = rotation(g);
  S a = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) a = a + (w[k] / s) * sym3_outer(q.m[0][k], q.m[1][k], q.m[2][k]);
  return a;
}
M random_gradient(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  M l;
  for (auto& row : l.m)
    for (double& x : row) x = u(g);
  return l;
}
S random_sym(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1, 1);
  return {u(g), u(g), u(g), u(g), u(g), u(g)};
}

A4Basis<double> basis(Closure c, const S& a) {
  switch (c) {
    case Closure::ibof: return closure_basis<Closure::ibof>(a);
    case Closure::hybrid: return closure_basis<Closure::hybrid>(a);
    case Closure::quadratic: return closure_basis<Closure::quadratic>(a);
    default: return closure_basis<Closure::linear>(a);
  }
}
// Largest |a4_ijkl - exact_ijkl| over all components.
template <class Exact> double a4_error(Closure c, const S& a, Exact exact) {
  const A4Basis<double> b = basis(c, a);
  double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) e = std::fmax(e, std::fabs(a4_component(b, a, i, j, k, l) - exact(i, j, k, l)));
  return e;
}
double kd(int i, int j) { return i == j ? 1.0 : 0.0; }
double iso4(int i, int j, int k, int l) { return (kd(i, j) * kd(k, l) + kd(i, k) * kd(j, l) + kd(i, l) * kd(j, k)) / 15.0; }

std::array<double, 6> st(const S& a) { return {a.xx, a.yy, a.zz, a.xy, a.xz, a.yz}; }
S integrate(Closure c, const S& a0, const M& l, FolgarTuckerParams<double> p, double t1, double tol = 1e-12) {
  Rk45Options o;
  o.rtol = o.atol = tol;
  const auto r = rk45_integrate<6>(
      [&](double, const std::array<double, 6>& y) { return st(folgar_tucker_rhs(c, load_sym3(y.data()), l, p)); }, 0.0,
      st(a0), t1, o);
  EXPECT_TRUE(r.ok);
  return load_sym3(r.y.data());
}

// Exact orientation for lambda = 1, C_I = 0 from the isotropic state: p = F p0/|F p0| with
// F = exp(L t) (Jeffery's equation for infinitely long fibres is affine), averaged over a
// uniform p0 (midpoint in cos(theta), periodic trapezoid in phi; converged to ~1e-5 here).
S affine_average(const M& f) {
  const int n = 800, m = 256;
  S acc = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double mu = -1 + (i + 0.5) * 2.0 / n, s = std::sqrt(1 - mu * mu);
    for (int j = 0; j < m; ++j) {
      const double ph = 2 * kPi * (j + 0.5) / m, p[3] = {s * std::cos(ph), s * std::sin(ph), mu};
      double q[3];
      for (int k = 0; k < 3; ++k) q[k] = f.m[k][0] * p[0] + f.m[k][1] * p[1] + f.m[k][2] * p[2];
      acc = acc + (1.0 / (q[0] * q[0] + q[1] * q[1] + q[2] * q[2])) * sym3_outer(q[0], q[1], q[2]);
    }
  }
  return (1.0 / (n * m)) * acc;
}

const M kShear = {{{0, 1, 0}, {0, 0, 0}, {0, 0, 0}}};  // v = (G y, 0, 0), G = 1

}  // namespace

TEST(OrientTensor, StorageOrderAndEigenDecomposition) {
  const double p[6] = {0.5, 0.3, 0.2, 0.1, -0.05, 0.02};  // a11 a22 a33 a12 a13 a23
  const S a = load_sym3(p);
  EXPECT_EQ(a(0, 0), 0.5); EXPECT_EQ(a(1, 1), 0.3); EXPECT_EQ(a(2, 2), 0.2);
  EXPECT_EQ(a(0, 1), 0.1); EXPECT_EQ(a(1, 0), 0.1); EXPECT_EQ(a(2, 0), -0.05); EXPECT_EQ(a(2, 1), 0.02);
  double q[6];
  store_sym3(a, q);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(q[k], p[k]);
  std::mt19937 g(1);
  std::vector<S> cases = {sym3_isotropic<double>(), sym3_outer(0.0, 0.0, 1.0), {0.5, 0.5, 0, 0, 0, 0}, {2, 2, 1, 1e-9, 0, 0}};
  for (int n = 0; n < 200; ++n) cases.push_back(n % 2 ? random_sym(g) : random_orientation(g));
  for (const S& s : cases) {
    const EigenSym3 e = eigen_sym3(s);
    EXPECT_GE(e.w[0], e.w[1]);
    EXPECT_GE(e.w[1], e.w[2]);
    EXPECT_LT(max_abs(sym3_from_eigen(e) - s), 1e-14);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(dot(e.v[i], e.v[j]), kd(i, j), 1e-14);
    const Vec3d c = {e.v[0].y * e.v[1].z - e.v[0].z * e.v[1].y, e.v[0].z * e.v[1].x - e.v[0].x * e.v[1].z,
                     e.v[0].x * e.v[1].y - e.v[0].y * e.v[1].x};
    EXPECT_GT(dot(c, e.v[2]), 0.999);
  }
  const EigenSym3 e = eigen_sym3(sym3_outer(0.6, 0.8, 0.0));  // principal direction of one fibre
  EXPECT_NEAR(e.w[0], 1.0, 1e-15);
  EXPECT_NEAR(std::fabs(e.v[0].x), 0.6, 1e-15);
  EXPECT_NEAR(std::fabs(e.v[0].y), 0.8, 1e-15);
}

TEST(OrientClosure, ContractionWithIdentityGivesA) {
  std::mt19937 g(2);
  for (int n = 0; n < 200; ++n) {
    const S a = random_orientation(g);
    for (Closure c : kAll)
      EXPECT_LT(max_abs(closure_a4_dot(c, a, sym3_identity<double>()) - a), 1e-12) << closure_name(c);
  }
}

// b1, b2, b5 must make a4:I = a whatever b3, b4, b6 the fit gives: checks the normalisation
// formulas independently of the coefficient table.
TEST(OrientClosure, IbofNormalisationHoldsForAnyFittedBetas) {
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int n = 0; n < 100; ++n) {
    const S a = random_orientation(g);
    const A4Basis<double> b = ibof_normalised(u(g), u(g), u(g), invariant2(a), det(a));
    EXPECT_LT(max_abs(a4_contract<true>(b, a, sym3_identity<double>()) - a), 1e-12);
  }
}

TEST(OrientClosure, ComponentsSymmetricAndMatchFastContraction) {
  std::mt19937 g(4);
  for (int n = 0; n < 20; ++n) {
    const S a = random_orientation(g), d = random_sym(g);
    for (Closure c : kAll) {
      const A4Basis<double> b = basis(c, a);
      double ref[6] = {0, 0, 0, 0, 0, 0}, asym = 0, full_asym = 0;
      const int ii[6] = {0, 1, 2, 0, 0, 1}, jj[6] = {0, 1, 2, 1, 2, 2};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l) {
              const double v = a4_component(b, a, i, j, k, l);
              asym = std::fmax(asym, std::fabs(v - a4_component(b, a, j, i, k, l)));
              asym = std::fmax(asym, std::fabs(v - a4_component(b, a, i, j, l, k)));
              asym = std::fmax(asym, std::fabs(v - a4_component(b, a, k, l, i, j)));
              full_asym = std::fmax(full_asym, std::fabs(v - a4_component(b, a, i, k, j, l)));
              for (int r = 0; r < 6; ++r)
                if (i == ii[r] && j == jj[r]) ref[r] += v * d(k, l);
            }
      EXPECT_LT(asym, 1e-12) << closure_name(c);
      if (c == Closure::ibof || c == Closure::linear) {
        EXPECT_LT(full_asym, 1e-12) << closure_name(c);
      }
      double fast[6];
      store_sym3(closure_a4_dot(c, a, d), fast);
      for (int r = 0; r < 6; ++r) EXPECT_NEAR(fast[r], ref[r], 1e-12) << closure_name(c) << " component " << r;
    }
  }
}

TEST(OrientClosure, ExactStates) {
  const S iso = sym3_isotropic<double>();
  EXPECT_LT(a4_error(Closure::linear, iso, iso4), 1e-15);
  EXPECT_LT(a4_error(Closure::hybrid, iso, iso4), 1e-15);
  EXPECT_LT(a4_error(Closure::ibof, iso, iso4), 1e-12);
  EXPECT_GT(a4_error(Closure::quadratic, iso, iso4), 0.02);  // the test can fail
  std::mt19937 g(5);
  for (int n = 0; n < 10; ++n) {  // a = p (x) p along random directions: a4 = p p p p
    const M q = rotation(g);
    const double p[3] = {q.m[0][0], q.m[1][0], q.m[2][0]};
    const S a = sym3_outer(p[0], p[1], p[2]);
    auto uni = [&](int i, int j, int k, int l) { return p[i] * p[j] * p[k] * p[l]; };
    EXPECT_LT(a4_error(Closure::quadratic, a, uni), 1e-15);
    EXPECT_LT(a4_error(Closure::hybrid, a, uni), 1e-14);
    EXPECT_LT(a4_error(Closure::ibof, a, uni), 1e-3);  // fitting accuracy (3.1e-4 seen)
    EXPECT_GT(a4_error(Closure::linear, a, uni), 0.05);  // the test can fail
  }
  // Planar random a = (e1 e1 + e2 e2)/2: <p1^4> = 3/8, <p1^2 p2^2> = 1/8; IBOF to its fit.
  auto planar = [](int i, int j, int k, int l) {
    if (i == 2 || j == 2 || k == 2 || l == 2) return 0.0;
    return (kd(i, j) * kd(k, l) + kd(i, k) * kd(j, l) + kd(i, l) * kd(j, k)) / 8.0;
  };
  EXPECT_LT(a4_error(Closure::ibof, {0.5, 0.5, 0, 0, 0, 0}, planar), 1e-4);
}

TEST(OrientFolgarTucker, IsotropicAtRestStaysIsotropic) {
  const M zero = {};
  const auto p = FolgarTuckerParams<double>::make(20.0, 0.1);
  for (Closure c : kAll) {
    EXPECT_EQ(max_abs(folgar_tucker_rhs(c, sym3_isotropic<double>(), zero, p)), 0.0) << closure_name(c);
    EXPECT_LT(max_abs(integrate(c, sym3_isotropic<double>(), zero, p, 10.0) - sym3_isotropic<double>()), 1e-15);
  }
}

TEST(OrientFolgarTucker, TracePreservedAndFrameIndifferent) {
  std::mt19937 g(6);
  for (int n = 0; n < 100; ++n) {
    const S a = random_orientation(g);
    const M l = random_gradient(g), q = rotation(g);  // tr L != 0: weakly compressible flow
    const auto p = FolgarTuckerParams<double>::make(1.0 + 20.0 * (n % 7) / 7.0, 0.01 * (n % 3));
    for (Closure c : kAll) {
      const S r = folgar_tucker_rhs(c, a, l, p);
      EXPECT_LT(std::fabs(trace(r)), 1e-12) << closure_name(c);
      // Closures depend on invariants only, so the model is objective: rotating a and L rotates da/dt.
      EXPECT_LT(max_abs(folgar_tucker_rhs(c, rotate(q, a), rotate(q, l), p) - rotate(q, r)), 1e-11) << closure_name(c);
    }
  }
}

// Float engines: same result to float accuracy (IBOF is evaluated in double inside).
TEST(OrientFolgarTucker, FloatMatchesDouble) {
  std::mt19937 g(8);
  for (int n = 0; n < 50; ++n) {
    const S a = random_orientation(g);
    const M l = random_gradient(g);
    const auto p = FolgarTuckerParams<double>::make(15.0, 0.02);
    for (Closure c : kAll) {
      const S r = folgar_tucker_rhs(c, a, l, p);
      const S rf = scast<double>(folgar_tucker_rhs(c, scast<float>(a), to_float(l), FolgarTuckerParams<float>::make(15.0, 0.02)));
      EXPECT_LT(max_abs(rf - r), 2e-5 * (1 + max_abs(r))) << closure_name(c);
    }
  }
}

// v = (G y, 0, 0), a = e2 (x) e2: W12 = G/2, D12 = G/2, a4:D = 0 for an exact closure, so
// da12/dt = (W.a - a.W)_12 + lambda (D.a + a.D)_12 = G/2 + lambda G/2 > 0: the fibre tilts to +x.
TEST(OrientFolgarTucker, ShearSignFibreAlongYTiltsTowardPlusX) {
  const auto p = FolgarTuckerParams<double>::make(5.0, 0.0);
  const S a = sym3_outer(0.0, 1.0, 0.0);
  for (Closure c : {Closure::quadratic, Closure::hybrid}) {
    const S r = folgar_tucker_rhs(c, a, kShear, p);
    EXPECT_NEAR(r.xy, 0.5 * (1 + p.lambda), 1e-15) << closure_name(c);
    EXPECT_NEAR(max_abs(r - S{0, 0, 0, r.xy, 0, 0}), 0.0, 1e-15) << closure_name(c);
  }
  for (Closure c : kAll) EXPECT_GT(folgar_tucker_rhs(c, a, kShear, p).xy, 0.4) << closure_name(c);
  const S later = integrate(Closure::quadratic, a, kShear, p, 0.5);
  EXPECT_GT(later.xy, 0.1);
  EXPECT_GT(later.xx, 0.0);
}

// Rigid rotation v = Omega (-y, x, 0): D = 0, a fibre along x turns counter-clockwise exactly.
TEST(OrientFolgarTucker, RigidRotationTurnsTheTensor) {
  const double om = 0.7, t = 1.3;
  const M l = {{{0, -om, 0}, {om, 0, 0}, {0, 0, 0}}};
  const S ex = sym3_outer(std::cos(om * t), std::sin(om * t), 0.0);
  for (Closure c : kAll)
    EXPECT_LT(max_abs(integrate(c, sym3_outer(1.0, 0.0, 0.0), l, FolgarTuckerParams<double>::make(10, 0.05), t) - ex), 1e-9)
        << closure_name(c);
}

TEST(OrientFolgarTucker, JefferyOrbitPeriod) {
  const double re = 5.0, period = jeffery_period(re, 1.0);
  EXPECT_NEAR(period, 2 * kPi * 5.2, 1e-12);
  const auto p = FolgarTuckerParams<double>::make(re, 0.0);
  const S a0 = sym3_outer(0.0, 1.0, 0.0);  // in the flow plane: a repeats every T/2
  const S quarter = integrate(Closure::quadratic, a0, kShear, p, period / 4);
  const S half = integrate(Closure::quadratic, a0, kShear, p, period / 2);
  EXPECT_LT(max_abs(half - a0), 1e-6);
  EXPECT_GT(max_abs(quarter - a0), 0.9);
  EXPECT_NEAR(quarter.xx, 1.0, 1e-6);  // Jeffery: tan(phi) = r_e tan(2 pi t/T + pi/2), aligned at T/4
  // Out of the flow plane: p -> (-p1, -p2, p3) after T/2, so a13, a23 flip; a repeats after T.
  const double c = std::cos(0.4), s = std::sin(0.4);
  const S b0 = sym3_outer(0.3 * s, std::sqrt(1 - 0.09) * s, c);
  const S bh = integrate(Closure::quadratic, b0, kShear, p, period / 2);
  const S bt = integrate(Closure::quadratic, b0, kShear, p, period);
  EXPECT_LT(max_abs(bh - S{b0.xx, b0.yy, b0.zz, b0.xy, -b0.xz, -b0.yz}), 1e-6);
  EXPECT_LT(max_abs(bt - b0), 1e-6);
}

// Infinitely long fibres (lambda = 1), C_I = 0, from isotropic: exact solutions in simple shear
// (quadrature of the affine map) and uniaxial elongation v = (e x, -e y/2, -e z/2), where
// a11 = k/(k-1) (1 - atan(sqrt(k-1))/sqrt(k-1)), k = exp(3 e t). IBOF must track them to its
// fitting accuracy and beat the hybrid closure; a wrong IBOF table entry fails this.
TEST(OrientFolgarTucker, ClosuresAgainstExactAffineSolutions) {
  const FolgarTuckerParams<double> p{1.0, 0.0};
  const S iso = sym3_isotropic<double>();
  for (double t : {1.0, 2.0, 4.0}) {
    const S ex = affine_average({{{1, t, 0}, {0, 1, 0}, {0, 0, 1}}});
    const double e_ibof = max_abs(integrate(Closure::ibof, iso, kShear, p, t) - ex);
    const double e_hyb = max_abs(integrate(Closure::hybrid, iso, kShear, p, t) - ex);
    EXPECT_LT(e_ibof, 2e-3) << "shear G t = " << t;
    EXPECT_GT(e_hyb, 5 * e_ibof) << "shear G t = " << t;
  }
  const M elong = {{{1, 0, 0}, {0, -0.5, 0}, {0, 0, -0.5}}};
  for (double t : {0.5, 1.0, 2.0, 4.0}) {
    const double k = std::exp(3 * t), a11 = k / (k - 1) * (1 - std::atan(std::sqrt(k - 1)) / std::sqrt(k - 1));
    const S a = integrate(Closure::ibof, iso, elong, p, t);
    EXPECT_NEAR(a.xx, a11, 2e-3) << "elongation e t = " << t;
    EXPECT_NEAR(a.yy, a.zz, 1e-12);
    EXPECT_LT(std::fabs(a.xy) + std::fabs(a.xz) + std::fabs(a.yz), 1e-12);
    EXPECT_GT(std::fabs(integrate(Closure::hybrid, iso, elong, p, t).xx - a11), std::fabs(a.xx - a11));
  }
  for (Closure c : {Closure::ibof, Closure::hybrid, Closure::quadratic})  // alignment a11 -> 1
    EXPECT_GT(integrate(c, iso, elong, FolgarTuckerParams<double>::make(1e4, 0.0), 8.0).xx, 0.999) << closure_name(c);
}

// Simple shear with C_I = 0.01: a steady state independent of the start; IBOF (a11 = 0.777 seen)
// below the hybrid closure (0.891), which is known to over-predict alignment (Advani & Tucker 1990).
TEST(OrientFolgarTucker, SteadySimpleShearWithInteraction) {
  const auto p = FolgarTuckerParams<double>::make(30.0, 0.01);
  S steady[2];
  for (int k = 0; k < 2; ++k) {
    const Closure c = k == 0 ? Closure::ibof : Closure::hybrid;
    const S a = integrate(c, sym3_isotropic<double>(), kShear, p, 2000.0);
    const S b = integrate(c, sym3_outer(0.0, 1.0, 0.0), kShear, p, 2000.0);
    EXPECT_LT(max_abs(a - b), 1e-8) << closure_name(c);
    EXPECT_LT(max_abs(folgar_tucker_rhs(c, a, kShear, p)), 1e-9) << closure_name(c);
    EXPECT_NEAR(trace(a), 1.0, 1e-12);
    EXPECT_GT(a.xy, 0.0);
    EXPECT_GT(a.xx, 0.6);
    EXPECT_GT(a.xx, std::fmax(a.yy, a.zz));
    EXPECT_EQ(a.xz, 0.0);
    EXPECT_EQ(a.yz, 0.0);
    steady[k] = a;
  }
  EXPECT_GT(steady[1].xx - steady[0].xx, 0.05);
  EXPECT_LT(steady[0].xx, 0.85);
}

TEST(OrientRestore, TraceAndEigenvaluesRestoredAndReported) {
  std::mt19937 g(7);
  for (int n = 0; n < 50; ++n) {  // valid states pass untouched
    S a = random_orientation(g);
    const S a0 = a;
    EXPECT_FALSE(restore_orientation(a));
    EXPECT_LT(max_abs(a - a0), 1e-15);
  }
  S big = 1.2 * random_orientation(g);
  EXPECT_TRUE(restore_orientation(big));
  EXPECT_NEAR(trace(big), 1.0, 1e-15);
  const M q = rotation(g);
  S neg = rotate(q, S{1.1, 0.05, -0.15, 0, 0, 0});  // trace 1, one negative eigenvalue
  EXPECT_TRUE(restore_orientation(neg));
  const EigenSym3 e = eigen_sym3(neg);
  EXPECT_NEAR(trace(neg), 1.0, 1e-14);
  EXPECT_NEAR(e.w[2], 0.0, 1e-14);
  EXPECT_NEAR(e.w[0], 1.1 / 1.15, 1e-14);
  EXPECT_NEAR(e.w[1], 0.05 / 1.15, 1e-14);
  EXPECT_NEAR(std::fabs(dot(e.v[0], Vec3d{q.m[0][0], q.m[1][0], q.m[2][0]})), 1.0, 1e-12);  // axes kept
  S roundoff = {0.5 + 1e-15, 0.5, -1e-17, 0, 0, 0};  // round-off is fixed but not counted
  EXPECT_FALSE(restore_orientation(roundoff));
  EXPECT_GE(eigen_sym3(roundoff).w[2], 0.0);
  S bad = {std::nan(""), 0, 0, 0, 0, 0};
  EXPECT_TRUE(restore_orientation(bad));
  EXPECT_EQ(max_abs(bad - sym3_isotropic<double>()), 0.0);
  Sym3<float> f = {0.7f, 0.4f, -0.1f, 0.f, 0.f, 0.f};
  EXPECT_TRUE(restore_orientation(f));
  EXPECT_NEAR(f.xx, 0.7f / 1.1f, 1e-6f);
  EXPECT_EQ(f.zz, 0.f);
}

namespace {
std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) { status = -1; return out; }
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int s = pclose(p);
  status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}
std::vector<std::vector<double>> parse_rows(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> r;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

TEST(OrientPointSolver, CsvHeaderToleranceAndModel) {
  const std::string exe = FIBERSPH_BIN_DIR "/fibersph-orient";
  if (!std::ifstream(exe).good()) GTEST_SKIP() << exe << " not built";
  const std::string base = "\"" + exe + "\" --L \"0 1 0 0 0 0 0 0 0.1\" --aspect 10 --ci 0.01 --closure ibof " +
                           "--init \"0.2 0.5 0.3 0.1 0.05 -0.05\" --tmax 20 --dt-out 0.5";
  int st1 = 0, st2 = 0;
  std::string h1, h2;
  const auto r1 = parse_rows(run(base, st1), h1);
  const auto r2 = parse_rows(run(base + " --tol 5e-10", st2), h2);
  ASSERT_EQ(st1, 0);
  ASSERT_EQ(st2, 0);
  EXPECT_EQ(h1, "t,a11,a12,a13,a22,a23,a33");
  ASSERT_EQ(r1.size(), 41u);
  ASSERT_EQ(r2.size(), r1.size());
  double diff = 0;
  for (std::size_t i = 0; i < r1.size(); ++i) {
    ASSERT_EQ(r1[i].size(), 7u);
    for (int c = 0; c < 7; ++c) diff = std::fmax(diff, std::fabs(r1[i][c] - r2[i][c]));
  }
  EXPECT_LT(diff, 1e-7);
  EXPECT_DOUBLE_EQ(r1.back()[0], 20.0);
  // The same model in process, mapped through the CSV column order.
  const M l = {{{0, 1, 0}, {0, 0, 0}, {0, 0, 0.1}}};
  const S a = integrate(Closure::ibof, {0.2, 0.5, 0.3, 0.1, 0.05, -0.05}, l, FolgarTuckerParams<double>::make(10, 0.01), 20);
  const double cols[6] = {a.xx, a.xy, a.xz, a.yy, a.yz, a.zz};
  for (int c = 0; c < 6; ++c) EXPECT_NEAR(r1.back()[c + 1], cols[c], 1e-7) << h1;
  int st = 0;
  run("\"" + exe + "\" --L \"0 1 0\" --aspect 10 --tmax 1 --dt-out 1 2>/dev/null", st);
  EXPECT_EQ(st, 2);
  run("\"" + exe + "\" --L \"0 1 0 0 0 0 0 0 0\" --aspect 10 --tmax 1 --dt-out 1 --closure cubic 2>/dev/null", st);
  EXPECT_EQ(st, 2);
  run("\"" + exe + "\" --L \"0 1 0 0 0 0 0 0 0\" --aspect 10 --tmax 1 --dt-out 1 --init \"1 1 0 0 0 0\" 2>/dev/null", st);
  EXPECT_EQ(st, 2);
}
