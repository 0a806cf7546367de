// One time step (Verlet or Symplectic, PHYSICS.md section 1) as a sequence of loop bodies,
// written once for both engines. The Backend owns the arrays and provides:
//   StateArrays<Real> arrays();            current pointers and count
//   void sort_cells(bool carry_start);     sort by cell, drop excluded particles, rebuild ranges;
//                                          it may move and clobber pc, press, ace, arho and viscdt (the
//                                          GPU keeps them in its sort's scratch): write them after a sort
//                                          before reading them, and fetch arrays() again; carry_start
//                                          false leaves the Symplectic start-of-step arrays (velpre,
//                                          rhopre, orientpre) unsorted, for SaveStart rewrites them
//   std::size_t pending_excluded();        particles flagged since the last sort
//   CellGrid grid(); const unsigned* cell_begin(); const unsigned* cell_end();
//   template <class F> void for_each(unsigned n, const F& body);   body(i) for i < n, in parallel
//   template <class F> double max_over(unsigned n, const F& f);      max(0, f(0) .. f(n-1))
//   template <class F> MaxTerms<double> max_terms_over(unsigned n, const F& f);  the same for each
//                                                                    member of f's MaxTerms, in one pass
//   std::uint64_t sum_of(const std::uint32_t* x, unsigned n);        sum of x[0..n) (runs with fibres)
//   template <class F> double sum_over(unsigned n, const F& f);      f(0) + .. + f(n-1) in double (implicit viscosity)
//   KrylovArrays<Real> krylov();                                     the solver's vectors (implicit viscosity)
// With ViscoImplicit the interaction leaves out the viscous term and every velocity update is
// followed by a backward-Euler viscous solve over its span (solver/implicit_solver.h).
// Runs with fibres also integrate the orientation tensor with the same scheme; a run without
// them executes none of that code (one `if (orient_)` outside the loops).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/dispatch.h"
#include "physics/time_step.h"
#include "solver/engine.h"
#include "solver/implicit_solver.h"
#include "solver/motion.h"
#include "solver/sph_params_from_setup.h"
#include "solver/step_bodies.h"

namespace fsph {

template <class Real, class Backend> class Stepper {
 public:
  Stepper(const SimSetup& s, Backend& b)
      : s_(s), b_(b), motion_(s.motions), p_(sph_params_from_setup<Real>(s)), max_nu_(max_kinematic_viscosity(s)),
        dt_pre_(s.resumed.on && s.resumed.dt > 0 ? s.resumed.dt : s.dt_ini), euler_first_(s.resumed.on), orient_(s.has_fibres()), implicit_(s.params.visco_implicit != 0),
        imp_(implicit_settings(s.params)) {}

  bool symplectic() const { return s_.params.step_algorithm == 2; }
  double next_dt() const { return dt_pre_; }
  // Positions wait for their periodic wrap until the next sort (SymplecticSorts 1): snapshots
  // wrap them on the way out. Null: they are wrapped already.
  const DomainBox* snapshot_wrap() const { return wrap_deferred() ? &s_.domain : nullptr; }
  StepInfo step(double t) { return symplectic() ? step_symplectic(t) : step_verlet(t); }
  // dt statistics (the backend adds the exclusion counts).
  const EngineCounters& dt_counters() const { return c_; }
  const SphParams<Real>& params() const { return p_; }
  // Speed of the fastest fluid particle (a divergence check of the driver).
  double max_fluid_speed() {
    const StateArrays<Real> a = b_.arrays();
    return std::sqrt(b_.max_over(a.n, FluidSpeed2<Real>{a}));
  }
  // Kinetic energy of the fluid (the driver's stop-when-at-rest criterion); summed in double.
  double fluid_kinetic_energy() {
    const StateArrays<Real> a = b_.arrays();
    return 0.5 * s_.massfluid * b_.sum_over(a.n, FluidSpeed2Sum<Real>{a});
  }

 private:
  // The rates of one interaction pass; with want_dt also the maxima that pick the time step
  // (a Symplectic predictor's are never read: the corrector's pick the next step), and with
  // move_dt > 0 the bound on the corrector's moves over move_dt (SymplecticSorts 1, in the same pass).
  void rates(double& max_ace, double& max_viscdt, bool want_dt = true, double move_dt = 0) {
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, PressureBody<Real>{a, p_.eos});
    dispatch_physics<Real>(s_.params.kernel, s_.visco_kind, s_.params.density_dt,
                           [&](auto ktag, auto vtag, auto dtag) {
      using K = typename decltype(ktag)::type;
      constexpr int V = decltype(vtag)::value;
      const Neighbours<Real, K> nb{scan_grid(), b_.cell_begin(), b_.cell_end(), p_, K::make(s_.h, s_.dim)};
      if constexpr (V == kViscoNnLaminar || V == kViscoNnStress) {
        b_.for_each(a.n, ViscosityBody<Real, K, V == kViscoNnStress>{a, nb});
        if (want_dt)
          max_nu_ = b_.max_over(a.n, FiniteValue<Real>{a.nu}) * std::max(1.0, s_.params.visco_bound_factor);
      }
      auto interact = [&](auto vi) {
        constexpr int VI = decltype(vi)::value;
        if (orient_) b_.for_each(a.n, InteractionBody<Real, K, VI, decltype(dtag)::value, true>{a, nb});
        else b_.for_each(a.n, InteractionBody<Real, K, VI, decltype(dtag)::value, false>{a, nb});
      };
      if constexpr (kImplicitForm<V>) {
        if (implicit_) interact(IntTag<kViscoNone>{});
        else interact(vtag);
      } else {
        interact(vtag);
      }
      if (s_.params.shifting != 0)
        b_.for_each(a.n, ShiftSumsBody<Real, K>{a, nb, s_.params.shifting});
    });
    if (orient_) orient_rates();
    if (!want_dt) return;
    const MaxTerms<double> m = b_.max_terms_over(a.n, DtRateTerms<Real>{a, move_dt});
    max_ace = std::sqrt(m.a);
    max_viscdt = m.b;
    // The corrector moves a particle by dt/2 |v_n+1| (symplectic_correct), with room for the
    // rounding of positions.
    if (move_dt > 0) moved_ = 0.5 * move_dt * std::sqrt(m.c) * (1 + 1e-4);
  }

  // da/dt of the fibre particles at the state of this interaction pass.
  void orient_rates() {
    const StateArrays<Real> a = b_.arrays();
    dispatch_closure(s_.orient_closure, [&](auto ctag) {
      b_.for_each(a.n, OrientRateBody<Real, decltype(ctag)::value>{a, p_.orient});
    });
  }

  void count_orient_corrections() {
    const StateArrays<Real> a = b_.arrays();
    c_.orient_corrections += b_.sum_of(a.orient_fix, a.n);
    ++c_.orient_updates;
  }

  StepInfo pick_dt(double max_ace, double max_viscdt) {
    StepInfo si;
    if (s_.params.dt_fixed > 0) {
      si = {s_.params.dt_fixed, kDtFixed};
    } else {
      // The implicit viscous term has no stability limit: only the acoustic and force limits stay.
      const DtChoice d = choose_dt(s_.h, s_.cfl, s_.c0, max_ace, max_viscdt, implicit_ ? 0.0 : max_nu_,
                                   s_.params.visc_dt_coef);
      si = {d.dt, d.limit};
      if (!(si.dt >= s_.dt_min)) {  // also catches NaN
        si.dt = s_.dt_min;
        ++c_.dt_clamped;
        ++c_.dt_limit[si.limit];  // counted under the limit it overrode,
        si.limit = kDtMinClamp;   // but a divergence after this step names DtMin
        return si;
      }
    }
    ++c_.dt_limit[si.limit];
    return si;
  }

  void move_boundaries(double t, double dt) {
    if (motion_.empty()) return;
    const StateArrays<Real> a = b_.arrays();
    for (const ObjectMove& m : motion_.advance(t, dt)) b_.for_each(a.n, MotionBody<Real>{a, m.mk, m.disp, vcast<Real>(m.vel)});
  }

  // Shifting from the sums of the last interaction pass, after the position update.
  void shift(double dt) {
    if (s_.params.shifting == 0) return;
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, ShiftApplyBody<Real>{a, p_.h, Real(s_.params.shift_coef), Real(s_.params.shift_tfs), dt});
  }

  CheckBody<Real> check_body(const StateArrays<Real>& a) const {
    return {a, s_.domain, Real(s_.params.rhop_out_min), Real(s_.params.rhop_out_max), !wrap_deferred()};
  }
  void check() {
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, check_body(a));
  }
  // The step's last update, with the check in the same pass unless shifting moves particles
  // between them; true: checked.
  template <class U> bool update_and_check(const StateArrays<Real>& a, const U& u) {
    if (s_.params.shifting != 0) {
      b_.for_each(a.n, u);
      return false;
    }
    b_.for_each(a.n, UpdateAndCheck<U, Real>{u, check_body(a)});
    return true;
  }

  // SymplecticSorts 1: one sort a step, before the corrector (DualSPHysics sorts before the
  // predictor as well); the next predictor keeps those cells while no particle has left its cell
  // by more than the grid's skin, whose cells then still hold every pair (cell_grid_setup.h): the
  // same pairs as a sort would give. Beyond the skin, or without one (SimSetup::cell_skin), it sorts.
  bool sort_once() const { return symplectic() && s_.params.symplectic_sorts == 1; }
  // The grid as this pass scans it: kept cells reach a skin further.
  CellGrid scan_grid() const {
    CellGrid g = b_.grid();
    g.pad = cells_kept_ ? float(g.skin) : 0.f;
    return g;
  }
  // The periodic wrap then waits for the next sort; without a periodic axis there is none to wait.
  bool wrap_deferred() const {
    const int* p = s_.domain.periodic;
    return sort_once() && (p[0] || p[1] || p[2]);
  }

  // Sort into cells; single precision then rebuilds the cell-relative positions. A sort at the
  // start of a Symplectic step (step_start) leaves the start-of-step arrays behind: SaveStart
  // overwrites them before anything reads them (a quarter of the gathered bytes).
  void sort(bool step_start = false) {
    if (wrap_deferred()) {  // the periodic wrap that check() left for now
      const StateArrays<Real> a = b_.arrays();
      b_.for_each(a.n, WrapBody<Real>{a, s_.domain});
    }
    b_.sort_cells(!step_start);
    sorted_ = true;
    cells_kept_ = false;
    moved_ = INFINITY;  // until the corrector bounds its move: keeping needs that bound
    if constexpr (sizeof(Real) == sizeof(float)) {
      const StateArrays<Real> a = b_.arrays();
      b_.for_each(a.n, CellPosBody<Real>{a, b_.grid()});
    }
  }

  // SymplecticSorts 1 before the predictor: the last sort's cells, the positions of now, while the
  // corrector moved no particle further than the skin. A step with particles flagged for exclusion
  // sorts instead: they must leave before they interact.
  void sort_or_keep_cells() {
    if (!sort_once() || !sorted_ || b_.pending_excluded() != 0) return sort(true);
    if (!(moved_ <= b_.grid().skin)) {  // also a NaN speed, and a grid without a skin
      if (b_.grid().skin > 0) ++c_.skin_sorts;
      return sort(true);
    }
    if constexpr (sizeof(Real) == sizeof(float)) {
      const StateArrays<Real> a = b_.arrays();
      b_.for_each(a.n, CellKeepBody<Real>{a, b_.grid()});
    }
    cells_kept_ = true;
    ++c_.cells_kept;
  }
  // The corrector's step, over which its rates pass bounds its moves, where kept cells need it.
  double move_bound_dt(double dt) const { return sort_once() && b_.grid().skin > 0 ? dt : 0.0; }

  StepInfo step_verlet(double t) {
    sort();
    double ma, mv;
    rates(ma, mv);
    const StepInfo si = pick_dt(ma, mv);
    move_boundaries(t, si.dt);
    // A resumed run has no previous velocities: its first step is an Euler step, and later ones fall
    // where the whole run's do (its step numbers that VerletSteps divides).
    const bool euler = euler_first_ || ++verlet_count_ >= s_.params.verlet_steps;
    if (euler_first_) {
      euler_first_ = false;
      const int vs = s_.params.verlet_steps;
      verlet_count_ = vs > 0 ? int((s_.resumed.step + 1) % std::uint64_t(vs)) : 0;
    } else if (euler) {
      verlet_count_ = 0;
    }
    const StateArrays<Real> a = b_.arrays();
    bool checked = false;  // the orientation's update neither reads nor moves what the check reads
    if (implicit_) {
      b_.for_each(a.n, ImplicitVerletKick<Real>{a, b_.krylov(), si.dt, euler});
      if (!solve_viscous(euler ? si.dt : 2 * si.dt, t)) return end_implicit_step(si);
      checked = update_and_check(a, ImplicitVerletFinish<Real>{a, b_.krylov(), si.dt, euler, p_.eos.rho0});
    } else {
      checked = update_and_check(a, VerletBody<Real>{a, si.dt, euler, p_.eos.rho0});
    }
    if (orient_) {
      b_.for_each(a.n, OrientVerletBody<Real>{a, si.dt, euler, p_.orient});
      count_orient_corrections();
    }
    shift(si.dt);
    if (!checked) check();
    return end_implicit_step(si);
  }

  StepInfo step_symplectic(double t) {
    sort_or_keep_cells();
    StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, SaveStartBody<Real>{a});
    if (orient_) b_.for_each(a.n, OrientSaveStartBody<Real>{a});
    double ma, mv;
    rates(ma, mv, false);
    StepInfo si{dt_pre_, last_limit_};
    if (s_.params.dt_fixed > 0) si = {s_.params.dt_fixed, kDtFixed};
    move_boundaries(t, si.dt);
    if (implicit_) {
      b_.for_each(a.n, ImplicitSymplecticKick<Real>{a, b_.krylov(), 0.5 * si.dt});
      if (!solve_viscous(0.5 * si.dt, t)) return end_implicit_step(si);
      b_.for_each(a.n, SymplecticPredictBody<Real>{a, si.dt, p_.eos.rho0, true});
    } else {
      b_.for_each(a.n, SymplecticPredictBody<Real>{a, si.dt, p_.eos.rho0});
    }
    if (orient_) {
      b_.for_each(a.n, OrientSymplecticBody<Real>{a, 0.5 * si.dt, p_.orient});
      count_orient_corrections();
    }
    // Re-sort so the corrector sees exact neighbour lists at the predicted positions.
    sort();
    rates(ma, mv, true, move_bound_dt(si.dt));
    a = b_.arrays();
    bool checked = false;
    if (implicit_) {
      b_.for_each(a.n, ImplicitSymplecticKick<Real>{a, b_.krylov(), si.dt});
      if (!solve_viscous(si.dt, t)) return end_implicit_step(si);
      checked = update_and_check(a, SymplecticCorrectBody<Real>{a, si.dt, p_.eos.rho0, true});
    } else {
      checked = update_and_check(a, SymplecticCorrectBody<Real>{a, si.dt, p_.eos.rho0});
    }
    if (orient_) {
      b_.for_each(a.n, OrientSymplecticBody<Real>{a, si.dt, p_.orient});
      count_orient_corrections();
    }
    shift(si.dt);
    if (!checked) check();
    const StepInfo next = pick_dt(ma, mv);
    dt_pre_ = next.dt;
    last_limit_ = next.limit;
    return end_implicit_step(si);
  }

  // --- implicit viscosity ---
  template <int V> static constexpr bool kImplicitForm = V == kViscoLaminar || V == kViscoNnLaminar;

  static ImplicitSettings implicit_settings(const Parameters& p) {
    ImplicitSettings x;
    x.tol = p.visco_implicit_tol;
    x.max_iter = p.visco_implicit_max_iter;
    x.picard = p.visco_implicit_picard;
    x.chebyshev = p.visco_implicit_precond == "chebyshev";
    x.degree = p.visco_implicit_precond_degree;
    return x;
  }

  // (I - theta A) v = v* on the velocities after a kick; Picard updates re-evaluate the viscosity
  // from the iterate and solve again until a solve starts converged. False: a solve failed.
  bool solve_viscous(double theta, double t) {
    bool ok = true;
    dispatch_physics<Real>(s_.params.kernel, s_.visco_kind, kDdtNone, [&](auto ktag, auto vtag, auto) {
      using K = typename decltype(ktag)::type;
      constexpr int V = decltype(vtag)::value;
      if constexpr (kImplicitForm<V>) {
        const Neighbours<Real, K> nb{scan_grid(), b_.cell_begin(), b_.cell_end(), p_, K::make(s_.h, s_.dim)};
        for (int k = 0;; ++k) {
          const ImplicitSolveResult r = imp_.template solve<K, V>(b_, nb, theta, k > 0);
          ok = record_solve(r, theta, t);
          if (!ok || V != kViscoNnLaminar || k >= imp_.settings().picard || (k > 0 && r.iterations == 0)) break;
          const StateArrays<Real> a = b_.arrays();
          b_.for_each(a.n, ViscosityBody<Real, K, false>{a, nb});
          ++c_.implicit.picard_updates;
        }
      }
    });
    return ok;
  }

  bool record_solve(const ImplicitSolveResult& r, double theta, double t) {
    ImplicitStats& x = c_.implicit;
    ++x.solves;
    x.iterations += r.iterations;
    x.applications += r.applications;
    x.max_iter_solve = std::max<std::uint64_t>(x.max_iter_solve, r.iterations);
    x.max_residual = std::max(x.max_residual, r.residual);
    x.last_residual = r.residual;
    step_iterations_ += r.iterations;
    if (r.converged) return true;
    char b[512];
    const ImplicitSettings& cfg = imp_.settings();
    if (!std::isfinite(r.residual))
      std::snprintf(b, sizeof b, "the implicit viscous solve at t=%.6g s (theta=%.3g s) has a residual that is not "
                    "finite after %u iterations: a velocity, density or viscosity is NaN or infinite", t, theta, r.iterations);
    else
      std::snprintf(b, sizeof b, "the implicit viscous solve at t=%.6g s (theta=%.3g s) did not converge: %u iterations "
                    "(ViscoImplicitMaxIter) left the relative residual at %.3g > ViscoImplicitTolerance %.3g; raise "
                    "ViscoImplicitMaxIter, try ViscoImplicitPrecond chebyshev, or shorten the step (DtFixed, cflnumber)",
                    t, theta, r.iterations, r.residual, cfg.tol);
    x.failure = b;
    return false;
  }

  StepInfo end_implicit_step(StepInfo si) {
    if (!implicit_) return si;
    ImplicitStats& x = c_.implicit;
    ++x.steps;
    x.max_iter_step = std::max(x.max_iter_step, step_iterations_);
    step_iterations_ = 0;
    si.solve_failed = !x.failure.empty();
    return si;
  }

  const SimSetup& s_;
  Backend& b_;
  MotionSet motion_;
  SphParams<Real> p_;
  double max_nu_;
  double dt_pre_;
  int last_limit_ = kDtCourant;
  int verlet_count_ = 0;
  bool euler_first_;
  bool sorted_ = false;  // a sort has run (SymplecticSorts 1 keeps its cells)
  bool cells_kept_ = false;  // this pass scans the last sort's cells at moved positions
  double moved_ = INFINITY;  // bound on any particle's move since the last sort, m (none: infinite)
  bool orient_;  // the case has fibres: integrate the orientation tensor
  bool implicit_;  // ViscoImplicit: backward-Euler viscous term
  ImplicitSolver<Real, Backend> imp_;
  std::uint64_t step_iterations_ = 0;
  EngineCounters c_;
};

}  // namespace fsph
