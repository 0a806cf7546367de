// One time step (Verlet or Symplectic, PHYSICS.md section 1) as a sequence of loop bodies,
// written once for both engines. The Backend owns the arrays and provides:
//   StateArrays<Real> arrays();            current pointers and count
//   void sort_cells();                     sort by cell, drop excluded particles, rebuild ranges
//   CellGrid grid(); const unsigned* cell_begin(); const unsigned* cell_end();
//   template <class F> void for_each(unsigned n, const F& body);   body(i) for i < n, in parallel
//   template <class F> double max_over(unsigned n, const F& f);      max(0, f(0) .. f(n-1))
//   std::uint64_t sum_of(const std::uint32_t* x, unsigned n);        sum of x[0..n) (runs with fibres)
// Runs with fibres also integrate the orientation tensor with the same scheme; a run without
// them executes none of that code (one `if (orient_)` outside the loops).
#pragma once
#include <cmath>

#include "physics/dispatch.h"
#include "physics/time_step.h"
#include "solver/engine.h"
#include "solver/motion.h"
#include "solver/sph_params_from_setup.h"
#include "solver/step_bodies.h"

namespace fsph {

template <class Real, class Backend> class Stepper {
 public:
  Stepper(const SimSetup& s, Backend& b)
      : s_(s), b_(b), motion_(s.motions), p_(sph_params_from_setup<Real>(s)), max_nu_(max_kinematic_viscosity(s)),
        dt_pre_(s.dt_ini), orient_(s.has_fibres()) {}

  bool symplectic() const { return s_.params.step_algorithm == 2; }
  StepInfo step(double t) { return symplectic() ? step_symplectic(t) : step_verlet(t); }
  // dt statistics (the backend adds the exclusion counts).
  const EngineCounters& dt_counters() const { return c_; }
  const SphParams<Real>& params() const { return p_; }
  // Speed of the fastest fluid particle (a divergence check of the driver).
  double max_fluid_speed() {
    const StateArrays<Real> a = b_.arrays();
    return std::sqrt(b_.max_over(a.n, FluidSpeed2<Real>{a}));
  }

 private:
  void rates(double& max_ace, double& max_viscdt) {
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, PressureBody<Real>{a, p_.eos});
    dispatch_physics<Real>(s_.params.kernel, s_.visco_kind, s_.params.density_dt,
                           [&](auto ktag, auto vtag, auto dtag) {
      using K = typename decltype(ktag)::type;
      constexpr int V = decltype(vtag)::value;
      const Neighbours<Real, K> nb{b_.grid(), b_.cell_begin(), b_.cell_end(), p_, K::make(s_.h, s_.dim)};
      if constexpr (V == kViscoNnLaminar || V == kViscoNnStress) {
        b_.for_each(a.n, ViscosityBody<Real, K, V == kViscoNnStress>{a, nb});
        max_nu_ = b_.max_over(a.n, FiniteValue<Real>{a.nu}) * std::max(1.0, s_.params.visco_bound_factor);
      }
      if (orient_) b_.for_each(a.n, InteractionBody<Real, K, V, decltype(dtag)::value, true>{a, nb});
      else b_.for_each(a.n, InteractionBody<Real, K, V, decltype(dtag)::value, false>{a, nb});
      if (s_.params.shifting != 0)
        b_.for_each(a.n, ShiftSumsBody<Real, K>{a, nb, s_.params.shifting});
    });
    if (orient_) orient_rates();
    max_ace = std::sqrt(b_.max_over(a.n, FluidAce2<Real>{a}));
    max_viscdt = b_.max_over(a.n, FiniteValue<Real>{a.viscdt});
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
      const DtChoice d = choose_dt(s_.h, s_.cfl, s_.c0, max_ace, max_viscdt, max_nu_, s_.params.visc_dt_coef);
      si = {d.dt, d.limit};
      if (!(si.dt >= s_.dt_min)) {  // also catches NaN
        si.dt = s_.dt_min;
        ++c_.dt_clamped;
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

  void check() {
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, CheckBody<Real>{a, s_.domain, Real(s_.params.rhop_out_min), Real(s_.params.rhop_out_max)});
  }

  // Sort into cells; single precision then rebuilds the cell-relative positions.
  void sort() {
    b_.sort_cells();
    if constexpr (sizeof(Real) == sizeof(float)) {
      const StateArrays<Real> a = b_.arrays();
      b_.for_each(a.n, CellPosBody<Real>{a, b_.grid()});
    }
  }

  StepInfo step_verlet(double t) {
    sort();
    double ma, mv;
    rates(ma, mv);
    const StepInfo si = pick_dt(ma, mv);
    move_boundaries(t, si.dt);
    const bool euler = ++verlet_count_ >= s_.params.verlet_steps;
    if (euler) verlet_count_ = 0;
    const StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, VerletBody<Real>{a, si.dt, euler, p_.eos.rho0});
    if (orient_) {
      b_.for_each(a.n, OrientVerletBody<Real>{a, si.dt, euler, p_.orient});
      count_orient_corrections();
    }
    shift(si.dt);
    check();
    return si;
  }

  StepInfo step_symplectic(double t) {
    sort();
    StateArrays<Real> a = b_.arrays();
    b_.for_each(a.n, SaveStartBody<Real>{a});
    if (orient_) b_.for_each(a.n, OrientSaveStartBody<Real>{a});
    double ma, mv;
    rates(ma, mv);
    StepInfo si{dt_pre_, last_limit_};
    if (s_.params.dt_fixed > 0) si = {s_.params.dt_fixed, kDtFixed};
    move_boundaries(t, si.dt);
    b_.for_each(a.n, SymplecticPredictBody<Real>{a, si.dt, p_.eos.rho0});
    if (orient_) {
      b_.for_each(a.n, OrientSymplecticBody<Real>{a, 0.5 * si.dt, p_.orient});
      count_orient_corrections();
    }
    // Re-sort so the corrector sees exact neighbour lists at the predicted positions.
    sort();
    rates(ma, mv);
    a = b_.arrays();
    b_.for_each(a.n, SymplecticCorrectBody<Real>{a, si.dt, p_.eos.rho0});
    if (orient_) {
      b_.for_each(a.n, OrientSymplecticBody<Real>{a, si.dt, p_.orient});
      count_orient_corrections();
    }
    shift(si.dt);
    check();
    const StepInfo next = pick_dt(ma, mv);
    dt_pre_ = next.dt;
    last_limit_ = next.limit;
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
  bool orient_;  // the case has fibres: integrate the orientation tensor
  EngineCounters c_;
};

}  // namespace fsph
