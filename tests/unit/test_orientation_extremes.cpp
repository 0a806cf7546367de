// Fibre orientation at the extremes (fibre issue: aspect ratio 1-1000, C_I 0-0.1, shear rates
// 0-1e4 1/s with the flow's time step: a stays physical, nothing NaN), at a point, stepped exactly
// as the engines step it (stepper.h, step_bodies.h): advance_orientation() = restore(base + h
// folgar_tucker_rhs()), Symplectic (predictor dt/2 from a_n, corrector dt with the rate at the
// predicted state) and Verlet (a_n-1 + 2 dt rate; a_n + dt rate every 40th step).
// The flow's step: dt = CFL h / c0 with CFL 0.2, c0 ~ 10 U and U ~ G H / 2 across a gap of
// H = 4..40 h gives dt G = 1e-3..1e-2; 0.1 is a harsher step. Every path is also stepped without
// the correction (same updates, no restore) to show what the correction prevents.
// Known weak spots, each checked by name: the linear closure in elongation (eigenvalues reach
// -65 and 130 uncorrected); IBOF at C_I = 0 from aligned states (its fit is not exact at a = p p:
// a slow drift out of range, and a blow-up to NaN from a fibre along a compressed axis). The time
// step itself also leaves the range from a single-fibre state that rotates, for every closure
// (an explicit step off the boundary of the physical set): the grid test covers that case.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/eigen_sym3.h"
#include "core/sym_tensor.h"
#include "physics/closures.h"
#include "physics/orientation.h"

using namespace fsph;
using S = Sym3<double>;
using M = Mat3<double>;

namespace {

const Closure kClosures[4] = {Closure::ibof, Closure::hybrid, Closure::quadratic, Closure::linear};
const double kAspects[4] = {1, 2, 20, 1000};
const double kCi[4] = {0, 1e-4, 1e-2, 0.1};
const double kDtG[3] = {1e-3, 1e-2, 0.1};
constexpr double kTol = 1e-12;  // physical range in double (the correction's own tolerance)

enum Flow { kShear, kUniaxial, kPlanar, kMixed, kFlows };
const char* kFlowName[kFlows] = {"shear", "uniaxial", "planar", "shear+uniaxial"};
enum Start { kIso, kAlongX, kAlongY, kAlongZ, kNearX, kStarts };
const char* kStartName[kStarts] = {"isotropic", "along x", "along y", "along z", "near x"};
enum class Scheme { symplectic, verlet };

// Velocity gradient L_ij = dv_i/dx_j with gdot = sqrt(2 D:D) = g.
M gradient(Flow f, double g) {
  M l = {};
  if (f == kShear || f == kMixed) l.m[0][1] = 1;  // v = (y, 0, 0): x stretched, z the vorticity axis
  if (f == kUniaxial || f == kMixed) {
    const double e = f == kMixed ? 0.5 : 1.0;  // v = e (x, -y/2, -z/2): y and z compressed
    l.m[0][0] = e, l.m[1][1] = l.m[2][2] = -0.5 * e;
  }
  if (f == kPlanar) l.m[0][0] = 1, l.m[1][1] = -1;
  const S d = sym_part(l.m);
  const double s = g / std::sqrt(2 * ddot(d, d));
  for (auto& row : l.m)
    for (double& x : row) x *= s;
  return l;
}

S start_state(Start s) {
  switch (s) {
    case kAlongX: return sym3_outer(1.0, 0.0, 0.0);
    case kAlongY: return sym3_outer(0.0, 1.0, 0.0);
    case kAlongZ: return sym3_outer(0.0, 0.0, 1.0);
    case kNearX: return sym3_outer(std::cos(0.01), std::sin(0.01), 0.0);
    default: return sym3_isotropic<double>();
  }
}

// How far a lies outside the physical set (trace 1, eigenvalues in [0, 1]); 0 inside.
// Eigenvalues only where a principal minor is negative (else a is semi-definite, all in [0, tr a]).
template <class T> double outside(const Sym3<T>& at) {
  const S a = scast<double>(at);
  double d = std::fabs(trace(a) - 1);
  const bool psd = a.xx >= 0 && a.yy >= 0 && a.zz >= 0 && a.xx * a.yy - a.xy * a.xy >= 0 &&
                   a.xx * a.zz - a.xz * a.xz >= 0 && a.yy * a.zz - a.yz * a.yz >= 0 && det(a) >= 0;
  if (!psd) {
    const EigenSym3 e = eigen_sym3(a);
    d = std::fmax(d, std::fmax(-e.w[2], e.w[0] - 1));
  }
  return d;
}

struct Case {
  Closure closure = Closure::ibof;
  double aspect = 20, ci = 0;
  Flow flow = kShear;
  Start start = kIso;
  double g = 1e4, dtg = 1e-2, strain = 20;  // shear rate [1/s], dt g, total strain g t
  Scheme scheme = Scheme::symplectic;
};

struct Path {
  long corrections = 0, stages = 0;
  double worst = 0;       // corrected: largest outside() over every stage (predictors included)
  bool finite = true;
  double excursion = 0;   // uncorrected: largest outside(); infinite once it diverged
  double gap = 0;         // largest |corrected - uncorrected| while the latter is finite
  S end{};
};

// Steps one case both ways. Real = float runs the single-precision engines' arithmetic.
template <class Real = double> Path run_path(const Case& k) {
  using R = Sym3<Real>;
  const double dt = k.g > 0 ? k.dtg / k.g : 1e-4;
  const long steps = k.g > 0 ? long(k.strain / k.dtg + 0.5) : 1000;
  Mat3<Real> l;
  const M ld = gradient(k.flow, k.g);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l.m[i][j] = Real(ld.m[i][j]);
  const auto p = FolgarTuckerParams<Real>::make(k.aspect, k.ci);
  auto rate = [&](const R& a) { return folgar_tucker_rhs(k.closure, a, l, p); };
  Path r;
  R a = scast<Real>(start_state(k.start)), am1 = a, u = a, um1 = a;
  bool diverged = false;
  auto stage = [&](const R& base, const R& dadt, double h, R& out) {
    r.corrections += advance_orientation(base, dadt, h, out) ? 1 : 0;
    ++r.stages;
    r.finite = r.finite && std::isfinite(double(max_abs(out)));
    r.worst = std::fmax(r.worst, outside(out));
  };
  auto raw = [&](const R& x) {  // an uncorrected stage: watch it, stop once it diverged
    if (diverged) return;
    if (!std::isfinite(double(max_abs(x))) || max_abs(x) > Real(1e6)) {
      diverged = true;
      r.excursion = INFINITY;
      return;
    }
    r.excursion = std::fmax(r.excursion, outside(x));
  };
  int verlet_count = 0;
  for (long n = 0; n < steps; ++n) {
    if (k.scheme == Scheme::symplectic) {
      R half, next;
      stage(a, rate(a), 0.5 * dt, half);
      stage(a, rate(half), dt, next);
      a = next;
      if (!diverged) {
        const R uh = u + Real(0.5 * dt) * rate(u);
        raw(uh);
        if (!diverged) u = u + Real(dt) * rate(uh), raw(u);
      }
    } else {
      const bool euler = ++verlet_count >= 40;
      if (euler) verlet_count = 0;
      R next;
      if (euler) stage(a, rate(a), dt, next);
      else stage(am1, rate(a), 2 * dt, next);
      am1 = a, a = next;
      if (!diverged) {
        const R un = euler ? u + Real(dt) * rate(u) : um1 + Real(2 * dt) * rate(u);
        um1 = u, u = un;
        raw(u);
      }
    }
    if (!diverged) r.gap = std::fmax(r.gap, double(max_abs(a - u)));
  }
  r.end = scast<double>(a);
  return r;
}

std::string describe(const Case& k) {
  char b[200];
  std::snprintf(b, sizeof b, "%s %s from %s, r_e=%g C_I=%g G=%g dtG=%g %s", closure_name(k.closure),
                kFlowName[k.flow], kStartName[k.start], k.aspect, k.ci, k.g, k.dtg,
                k.scheme == Scheme::symplectic ? "symplectic" : "verlet");
  return b;
}

}  // namespace

// Every combination: a stays physical and finite at every stage; the correction fires exactly
// where the same updates without it would leave the physical set, and changes nothing elsewhere.
static void check_grid(Scheme sc) {
  const auto t0 = std::chrono::steady_clock::now();
  long paths = 0, corrected = 0, diverged = 0, corrections = 0;
  for (Closure c : kClosures)
    for (int f = 0; f < kFlows; ++f)
      for (int s = 0; s < kStarts; ++s)
        for (double ar : kAspects)
          for (double ci : kCi)
            for (double dtg : kDtG) {
              Case k{c, ar, ci, Flow(f), Start(s), 1e4, dtg, dtg < 5e-3 ? 2.0 : 20.0, sc};
              const Path p = run_path(k);
              SCOPED_TRACE(describe(k));
              ++paths;
              ASSERT_TRUE(p.finite);
              ASSERT_LE(p.worst, kTol);
              // Never without need (beyond the silent round-off band), always where needed; the
              // band between 1e-12 and 1e-10 is round-off drift the correction clips silently.
              if (p.corrections > 0) {
                EXPECT_GT(p.excursion, 0.5 * kTol);  // half: silent clips may shift the first excursion
              } else {
                EXPECT_LT(p.excursion, 1e-10);
                EXPECT_LT(p.gap, 1e-10);
              }
              corrected += p.corrections > 0;
              diverged += std::isinf(p.excursion);
              corrections += p.corrections;
            }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[orient extremes, %s] %ld paths: %ld corrected (%ld corrections), %ld diverge uncorrected; %.1f s\n",
              sc == Scheme::symplectic ? "symplectic" : "verlet", paths, corrected, corrections, diverged, wall);
  EXPECT_GT(corrected, 0);
  EXPECT_LT(corrected, paths);
}

TEST(OrientExtremes, SymplecticGridStaysPhysicalAndCorrectsExactlyWhereNeeded) { check_grid(Scheme::symplectic); }
TEST(OrientExtremes, VerletGridStaysPhysicalAndCorrectsExactlyWhereNeeded) { check_grid(Scheme::verlet); }

// Weak spot 1: the linear closure in elongation. Uncorrected, eigenvalues leave [0, 1] by more
// than 1 (the closure's a4 grows without bound); corrected, fibres align with the stretch.
TEST(OrientExtremes, LinearClosureInElongationIsCorrectedAndCounted) {
  for (Flow f : {kUniaxial, kPlanar})
    for (double ar : {2.0, 20.0, 1000.0})
      for (double ci : {0.0, 1e-4, 1e-2})
        for (Scheme sc : {Scheme::symplectic, Scheme::verlet}) {
          const Case k{Closure::linear, ar, ci, f, kIso, 1e4, 1e-2, 20, sc};
          SCOPED_TRACE(describe(k));
          const Path p = run_path(k);
          EXPECT_GT(p.corrections, 0);
          EXPECT_GT(p.excursion, 1.0);
          EXPECT_LE(p.worst, kTol);
          EXPECT_GT(p.end.xx, 0.9);
        }
  // Strong enough interaction keeps even the linear closure inside: nothing to correct.
  for (Flow f : {kUniaxial, kPlanar}) {
    const Case k{Closure::linear, 1000, 0.1, f, kIso};
    SCOPED_TRACE(describe(k));
    EXPECT_EQ(run_path(k).corrections, 0);
  }
}

// Weak spot 2: IBOF at C_I = 0 from aligned states, where its fit is not exact (a4 != p p p p).
TEST(OrientExtremes, IbofFromAlignedStatesAtZeroInteractionIsCorrectedAndCounted) {
  for (double ar : {2.0, 20.0, 1000.0})
    for (Scheme sc : {Scheme::symplectic, Scheme::verlet}) {
      // Log-rolling: a fibre along the vorticity axis stays there exactly; IBOF drifts off slightly.
      Case k{Closure::ibof, ar, 0.0, kShear, kAlongZ, 1e4, 1e-2, 20, sc};
      SCOPED_TRACE(describe(k));
      Path p = run_path(k);
      EXPECT_GT(p.corrections, 0);
      EXPECT_GT(p.excursion, 1e-5);
      EXPECT_LT(p.excursion, 1e-2);
      EXPECT_LT(max_abs(p.end - start_state(kAlongZ)), 1e-2);
      // A fibre along a compressed axis: an unstable equilibrium; uncorrected IBOF diverges.
      k.flow = kUniaxial, k.start = kAlongY;
      p = run_path(k);
      EXPECT_GT(p.corrections, 0);
      EXPECT_TRUE(std::isinf(p.excursion)) << "uncorrected excursion " << p.excursion;
      EXPECT_TRUE(p.finite);
      EXPECT_LE(p.worst, kTol);
      // Planar elongation from isotropic: towards the aligned state, IBOF slips slightly outside.
      k.flow = kPlanar, k.start = kIso;
      p = run_path(k);
      EXPECT_GT(p.corrections, 0);
      EXPECT_GT(p.excursion, 1e-5);
      EXPECT_LT(p.excursion, 1e-2);
      // The closures exact at a = p p keep both equilibria exactly, with nothing to correct.
      for (Closure c : {Closure::hybrid, Closure::quadratic})
        for (auto [f, s] : {std::pair{kShear, kAlongZ}, std::pair{kUniaxial, kAlongY}}) {
          const Case e{c, ar, 0.0, f, s, 1e4, 1e-2, 20, sc};
          const Path q = run_path(e);
          EXPECT_EQ(q.corrections, 0) << describe(e);
          EXPECT_LT(max_abs(q.end - start_state(s)), 1e-15) << describe(e);
        }
    }
}

// Typical starts (isotropic) with the accurate closures: nothing to correct anywhere but IBOF in
// planar elongation at C_I <= 1e-4 (weak spot 2 above).
TEST(OrientExtremes, IsotropicStartsNeedNoCorrection) {
  for (Closure c : {Closure::ibof, Closure::hybrid, Closure::quadratic})
    for (int f = 0; f < kFlows; ++f)
      for (double ar : kAspects)
        for (double ci : kCi) {
          if (c == Closure::ibof && f == kPlanar && ci <= 1e-4 && ar > 1) continue;
          const Case k{c, ar, ci, Flow(f), kIso, 1e4, 1e-2, 20};
          const Path p = run_path(k);
          EXPECT_EQ(p.corrections, 0) << describe(k);
          EXPECT_LT(p.excursion, kTol) << describe(k);
        }
}

// G = 0: at rest every state stays as it was, uncorrected.
TEST(OrientExtremes, ZeroShearRateLeavesEveryStateUnchanged) {
  for (Closure c : kClosures)
    for (int s = 0; s < kStarts; ++s)
      for (Scheme sc : {Scheme::symplectic, Scheme::verlet}) {
        const Case k{c, 1000, 0.1, kShear, Start(s), 0.0, 0, 0, sc};
        const Path p = run_path(k);
        EXPECT_EQ(p.corrections, 0) << describe(k);
        EXPECT_LT(max_abs(p.end - start_state(Start(s))), 1e-15) << describe(k);
      }
}

// Only dt G and the strain matter: G = 1 and G = 1e4 1/s at the same dt G give the same path.
TEST(OrientExtremes, ShearRateEntersOnlyThroughDtTimesG) {
  for (Closure c : kClosures)
    for (int f = 0; f < kFlows; ++f) {
      Case k{c, 20, 1e-4, Flow(f), kNearX, 1.0, 1e-2, 20};
      const Path slow = run_path(k);
      k.g = 1e4;
      const Path fast = run_path(k);
      EXPECT_LT(max_abs(slow.end - fast.end), 1e-9) << describe(k);
    }
}

// The engines' single precision (GPU default): the same weak spots stay physical to float accuracy.
TEST(OrientExtremes, SinglePrecisionStaysPhysical) {
  for (Closure c : kClosures)
    for (int f = 0; f < kFlows; ++f)
      for (Start s : {kIso, kAlongY, kAlongZ})
        for (double ci : {0.0, 0.1})
          for (double dtg : {1e-2, 0.1}) {
            const Case k{c, 1000, ci, Flow(f), s, 1e4, dtg, 20};
            const Path p = run_path<float>(k);
            EXPECT_TRUE(p.finite) << describe(k);
            EXPECT_LE(p.worst, 1e-6) << describe(k);
          }
}
