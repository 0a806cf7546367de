// Preconditioned conjugate gradients for the implicit viscous step M v = v* (physics/implicit_viscosity.h),
// written once against the Backend of stepper.h, which must also provide
//   KrylovArrays<Real> krylov();                                   the Krylov vectors (solver/implicit_bodies.h)
//   template <class F> double sum_over(unsigned n, const F& f);    sum of f(0) .. f(n-1), in double
// Every vector update and reduction runs on the engine (device memory on the GPU); the host only
// sees the scalars of the recurrence. The vectors are double in both precisions (KrylovReal,
// solver/implicit_bodies.h): M's coefficients are the engine's, its products and sums are double, so
// the recursive residual stays the true one and single reaches any tolerance double does (float
// vectors stalled at 3e-4 on the Bingham Poiseuille). The iteration count still moves with the
// coefficients' rounding (lattice clusters split: 32 against 20 on its first solve).
// Initial guess v* + theta a_v, a_v the viscous acceleration of the previous solve: 3.5 instead of
// 12.6 iterations per solve on the Bingham dam break (m = 100 s, dp 0.01), 14 instead of 18 on
// Bingham Poiseuille.
// Convergence: |r| <= tol |v*| on the recursive residual, |v*| over every particle (wall velocities
// included). Since M >= I, |v - v_exact| <= |r|: tol bounds the velocity error relative to
// the velocities themselves (a residual relative to |r_0| = theta |A v*| would not: measured 7e-3
// velocity error at 7e-7 relative residual, contrast 1e6, tests/unit/test_implicit_viscosity.cpp).
// Preconditioners: Jacobi (D^-1, D = diag M), or Chebyshev: `degree` steps of the Chebyshev
// iteration on D^-1 M from zero, a fixed symmetric polynomial in D^-1 M (positive on its spectrum,
// which Gershgorin bounds by (0, 2): M is diagonally dominant), so CG stays valid; it trades
// reductions for operator applications, `degree` of them per CG iteration.
#pragma once
#include <cmath>

#include "solver/implicit_bodies.h"
#include "solver/implicit_stats.h"

namespace fsph {

struct ImplicitSolveResult {
  unsigned iterations = 0, applications = 0;
  double residual = 0;  // true relative residual at the end, recomputed from v
  bool converged = false;
};

// Interval of D^-1 M the Chebyshev polynomial is fitted on: [kChebHi / kChebRatio, kChebHi]. The
// spectrum lies in (0, 2); the low end is left to CG. Ratios 5-30 differ by under 15 % in operator
// applications, 100 and more cost up to 4.5x (bench/results/implicit_precond.md).
constexpr double kChebHi = 2.0, kChebRatio = 10.0;

template <class Real, class Backend> class ImplicitSolver {
 public:
  explicit ImplicitSolver(const ImplicitSettings& s) : s_(s) {}
  const ImplicitSettings& settings() const { return s_; }

  // Solves (I - theta A) v = v* for the fluid velocities, in place: a.velrho holds v* on entry (and
  // kv.rhs a copy of it), the wall velocities are the Dirichlet values; kv.x holds v while solved.
  // warm: start from kv.x, the last solve's solution (a Picard update's re-solve), not from a_v.
  template <class K, int V>
  ImplicitSolveResult solve(Backend& b, const Neighbours<Real, K>& nb, double theta, bool warm = false) const {
    const StateArrays<Real> a = b.arrays();
    const KrylovArrays<Real> kv = b.krylov();
    const unsigned n = a.n;
    const KrylovReal th = theta;
    ImplicitSolveResult res;
    if (!warm) b.for_each(n, ImplicitGuessBody<Real>{a, kv, th});
    b.for_each(n, ImplicitDiagBody<Real, K, V>{a, nb, kv, th});
    b.for_each(n, ImplicitResidualBody<Real, K, V>{a, nb, kv, th});
    res.applications = 1;
    const double scale2 = b.sum_over(n, VelocityScaleTerm<Real>{a, kv});
    double rr = b.sum_over(n, DotTerm<KrylovReal>{kv.r, kv.r});
    const double tol2 = s_.tol * s_.tol * scale2;
    res.converged = rr <= tol2;
    if (!res.converged && std::isfinite(rr)) {
      double rz = precondition<K, V>(b, a, nb, kv, th, res);
      b.for_each(n, direction(kv, -1));
      for (unsigned it = 1; it <= unsigned(s_.max_iter); ++it) {
        b.for_each(n, ImplicitApplyBody<Real, K, V>{a, nb, kv.p, kv.q, th});
        ++res.applications;
        const double pq = b.sum_over(n, DotTerm<KrylovReal>{kv.p, kv.q});
        b.for_each(n, CgStepBody<Real>{a, kv, rz / pq});
        rr = b.sum_over(n, DotTerm<KrylovReal>{kv.r, kv.r});
        res.iterations = it;
        if (!std::isfinite(rr)) break;
        if (rr <= tol2) {
          res.converged = true;
          break;
        }
        const double rz_new = precondition<K, V>(b, a, nb, kv, th, res);
        b.for_each(n, direction(kv, rz_new / rz));
        rz = rz_new;
      }
    }
    // The residual reached, from x itself (before a.velrho rounds it to Real).
    b.for_each(n, ImplicitResidualBody<Real, K, V>{a, nb, kv, th});
    ++res.applications;
    const double rt = b.sum_over(n, DotTerm<KrylovReal>{kv.r, kv.r});
    res.residual = scale2 > 0 ? std::sqrt(rt / scale2) : std::sqrt(rt);
    if (!std::isfinite(res.residual)) res.converged = false;
    b.for_each(n, ImplicitTakeSolutionBody<Real>{a, kv, Real(1.0 / theta)});
    return res;
  }

 private:
  CgDirectionBody<Real> direction(const KrylovArrays<Real>& kv, KrylovReal beta) const { return {kv, beta, !s_.chebyshev}; }

  // z = C r; returns r . z.
  template <class K, int V>
  double precondition(Backend& b, const StateArrays<Real>& a, const Neighbours<Real, K>& nb, const KrylovArrays<Real>& kv,
                      KrylovReal th, ImplicitSolveResult& res) const {
    const unsigned n = a.n;
    if (!s_.chebyshev) return b.sum_over(n, JacobiDotTerm<KrylovReal>{kv.r, kv.dinv});
    const double lo = kChebHi / kChebRatio, c = 0.5 * (kChebHi + lo), d = 0.5 * (kChebHi - lo), sigma = c / d;
    double rho_old = 1.0 / sigma;
    b.for_each(n, ChebStartBody<Real>{kv, 1.0 / c});
    for (int k = 1; k < s_.degree; ++k) {
      b.for_each(n, ImplicitApplyBody<Real, K, V>{a, nb, kv.cd, kv.q, th});
      ++res.applications;
      const double rho = 1.0 / (2 * sigma - rho_old);
      b.for_each(n, ChebStepBody<Real>{kv, rho * rho_old, 2 * rho / d});
      rho_old = rho;
    }
    return b.sum_over(n, DotTerm<KrylovReal>{kv.r, kv.z});
  }

  ImplicitSettings s_;
};

}  // namespace fsph
