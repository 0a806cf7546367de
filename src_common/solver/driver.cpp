#include "solver/driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "core/format.h"
#include "io/atomic_file.h"
#include "particles/particle_view.h"
#include "physics/closures.h"
#include "physics/orientation.h"
#include "physics/sph_params.h"
#include "physics/time_step.h"

namespace fsph {
namespace {

constexpr std::uint64_t kSpeedCheckEvery = 10;  // steps between divergence checks of the speed
constexpr double kCflAccurateMax = 0.8;

const char* dt_limit_name(int l) {
  switch (l) {
    case kDtForce: return "force";
    case kDtCourant: return "Courant";
    case kDtViscous: return "viscous";
    case kDtFixed: return "DtFixed";
    default: return "DtMin";
  }
}

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_signal(int) { g_interrupted = 1; }

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--:--";
  const long t = long(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

struct RunStats {
  std::uint64_t steps = 0;
  double t = 0, wall = 0, step_wall = 0, dt_min_seen = 1e300, dt_max_seen = 0;
  std::uint64_t particle_steps = 0;  // sum over steps of active particles
  int snapshots = 0;
  double visc_min = 1e300, visc_max = -1;  // apparent viscosity of fluid particles seen in snapshots
  // Fluid kinetic energy, J: sampled every kSpeedCheckEvery steps and at every snapshot.
  double ke_peak = 0, ke_peak_t = 0, ke_last = 0, ke_last_t = 0;
  std::vector<std::pair<double, double>> ke_snapshots;  // (t, E) at each snapshot
  void sample_ke(double t, double e) {
    ke_last = e, ke_last_t = t;
    if (e > ke_peak) ke_peak = e, ke_peak_t = t;
  }
};

// Range of the apparent viscosity over the fluid particles of a snapshot (non-Newtonian runs).
void track_viscosity(const Snapshot& sn, RunStats& st) {
  const SnapshotField* v = sn.find("visc");
  const SnapshotField* k = sn.find("kind");
  if (!v || !k || sn.step == 0) return;  // the initial state has no viscosity computed yet
  for (std::size_t i = 0; i < sn.np; ++i)
    if (k->get(i) == kKindFluid) {
      st.visc_min = std::min(st.visc_min, v->get(i));
      st.visc_max = std::max(st.visc_max, v->get(i));
    }
}

// The engine's counters, with the exclusions before the snapshot a run resumed from.
EngineCounters run_counters(const Engine& e, const ResumePoint* rp) {
  EngineCounters c = e.counters();
  if (rp) {
    c.excluded_domain += rp->excluded_domain;
    c.excluded_rho += rp->excluded_rho;
    c.excluded_nonfinite += rp->excluded_nonfinite;
  }
  return c;
}

void write_run_json(const SimSetup& s, const Engine& e, const RunContext& ctx, const RunStats& st,
                    const std::string& status) {
  const EngineCounters c = run_counters(e, ctx.resume);
  nlohmann::json j;
  j["format"] = "fibersph-run";
  j["version"] = 1;
  j["case"] = s.case_name;
  j["case_file"] = s.case_file;
  j["engine"] = e.name();
  j["device"] = e.device();
  j["precision"] = ctx.precision;
  j["threads"] = ctx.threads;
  j["dimension"] = s.dim;
  // The whole run's start, a resumed one's too (its setup holds what the snapshot kept): excluded.total
  // counts from there, so fluid - excluded.total is the fluid at the end.
  const std::size_t fluid = s.count(kKindFluid), fluid0 = ctx.resume ? ctx.resume->fluid_initial : fluid;
  j["particles"] = {{"total", s.pos.size() - fluid + fluid0},
                    {"fluid", fluid0},
                    {"fixed_boundary", s.count(kKindFixedBound)},
                    {"moving_boundary", s.count(kKindMovingBound)},
                    {"active_at_end", e.active_particles()}};
  j["constants"] = {{"dp", s.dp}, {"h", s.h}, {"c0", s.c0}, {"B", s.b}, {"rho0", s.rho0}, {"gamma", s.gamma},
                    {"hswl", s.hswl}, {"massfluid", s.massfluid}, {"massbound", s.massbound}, {"cfl", s.cfl},
                    {"dt_min", s.dt_min}, {"dt_ini", s.dt_ini}};
  j["steps"] = st.steps;
  j["simulated_time"] = st.t;
  j["time_max"] = s.time_max;
  j["wall_seconds"] = st.wall;
  j["step_seconds"] = st.step_wall;  // wall time in time steps, without start-up and snapshot output
  j["ns_per_particle_step"] = st.particle_steps ? st.step_wall * 1e9 / double(st.particle_steps) : 0.0;
  j["bytes_per_particle"] = e.bytes_per_particle();
  j["cell_reach"] = e.cell_reach();
  j["snapshots"] = st.snapshots;
  const std::vector<ProfileEntry> prof = e.profile();
  if (!prof.empty()) {
    nlohmann::json pj = nlohmann::json::array();
    for (const auto& x : prof)
      pj.push_back({{"what", x.name}, {"seconds", x.seconds}, {"calls", x.calls},
                    {"share_of_steps", st.step_wall > 0 ? x.seconds / st.step_wall : 0.0}});
    j["profile"] = pj;
  }
  j["dt"] = {{"min", st.steps ? st.dt_min_seen : 0.0}, {"max", st.dt_max_seen}, {"clamped_to_dtmin", c.dt_clamped},
             {"limited_by", {{"force", c.dt_limit[kDtForce]}, {"courant", c.dt_limit[kDtCourant]},
                             {"viscous", c.dt_limit[kDtViscous]}, {"fixed", c.dt_limit[kDtFixed]}}}};
  nlohmann::json approx = nlohmann::json::array();  // active approximations, said where a user looks
  // Stable up to 1, but the 2-D dam break's front error jumps 40-fold from 0.8 to 0.9
  // (docs/speed-accuracy.md, CFL study): accepted, and said.
  if (s.cfl > kCflAccurateMax)
    approx.push_back("cflnumber " + num_text(s.cfl) + " above " + num_text(kCflAccurateMax) +
                     ": stable, but the time-step error grows fast there (dam break: 40 times the front error of 0.8 at 0.9)");
  if (s.params.step_algorithm == 2 && s.params.symplectic_sorts == 1)
    j["symplectic_sorts"] = {{"setting", 1}, {"skin_m", e.cell_skin()}, {"predictors_with_kept_cells", c.cells_kept},
                             {"sorted_for_the_skin", c.skin_sorts}};
  if (s.params.visco_implicit) {
    const Parameters& p = s.params;
    const ImplicitStats& x = c.implicit;
    auto mean = [](std::uint64_t a, std::uint64_t b) { return b ? double(a) / double(b) : 0.0; };
    j["implicit_viscosity"] = {
        {"solver", "conjugate gradients"},
        {"preconditioner", p.visco_implicit_precond == "chebyshev"
                               ? "chebyshev degree " + std::to_string(p.visco_implicit_precond_degree)
                               : std::string("jacobi")},
        {"tolerance", p.visco_implicit_tol},
        {"max_iterations", p.visco_implicit_max_iter},
        {"viscosity", p.visco_implicit_picard ? "picard, up to " + std::to_string(p.visco_implicit_picard) + " updates"
                                              : std::string("lagged")},
        {"solves", x.solves},
        {"picard_updates", x.picard_updates},
        {"iterations_per_step", {{"mean", mean(x.iterations, x.steps)}, {"max", x.max_iter_step}}},
        {"iterations_per_solve", {{"mean", mean(x.iterations, x.solves)}, {"max", x.max_iter_solve}}},
        {"operator_applications", x.applications},
        {"residual_reached", {{"max", x.max_residual}, {"last", x.last_residual}}},
        {"failure", x.failure}};
    // CG stops on its recursive residual; the true one, recomputed from the solution, can stay
    // above a tolerance near the floor of the Krylov vectors' double precision (1e-15 and below).
    if (x.max_residual > 2 * p.visco_implicit_tol)
      approx.push_back("implicit viscosity: relative residual up to " + num_text(x.max_residual) +
                       " against ViscoImplicitTolerance " + num_text(p.visco_implicit_tol) +
                       " (below what the solve's double vectors reach): it bounds the velocity error only to that "
                       "relative size");
  }
  {
    nlohmann::json hist = nlohmann::json::array();
    for (const auto& [t, ke] : st.ke_snapshots) hist.push_back({t, ke});
    j["kinetic_energy"] = {{"peak_j", st.ke_peak}, {"peak_time_s", st.ke_peak_t}, {"last_j", st.ke_last},
                           {"last_time_s", st.ke_last_t},
                           {"last_to_peak", st.ke_peak > 0 ? st.ke_last / st.ke_peak : 0.0},
                           {"stop_ratio", s.params.stop_kinetic_ratio}, {"stop_after_s", s.params.stop_kinetic_after},
                           {"at_snapshots", hist}};
  }
  j["excluded"] = {{"total", c.excluded()}, {"out_of_domain", c.excluded_domain},
                   {"density_out_of_range", c.excluded_rho}, {"not_finite", c.excluded_nonfinite}};
  if (!s.phases.empty()) {
    nlohmann::json ph = nlohmann::json::array();
    for (const auto& l : s.phases) {
      ph.push_back({{"mkfluid", l.mkfluid}, {"consistency_pa_s", l.k}, {"flow_index", l.n}, {"yield_stress_pa", l.tau_y},
                    {"papanastasiou_m_s", l.m}, {"fibre_factor", l.fibre_factor}, {"viscosity_cap_pa_s", l.mu_max}});
      if (l.mu_max > 0)
        approx.push_back("apparent viscosity of mkfluid " + std::to_string(l.mkfluid) + " capped at " +
                         std::to_string(l.mu_max) + " Pa s (visco_max): faster, less accurate near yield");
    }
    j["rheology"] = {{"viscous_form", s.visco_kind == kViscoNnStress ? "stress" : "laminar"},
                     {"velocity_gradient_correction", s.params.velocity_gradient_correction != 0},
                     {"first_moment_correction", s.first_moment_correction()},
                     {"phases", ph},
                     {"apparent_viscosity_seen_pa_s", {{"min", st.visc_max >= 0 ? st.visc_min : 0.0}, {"max", std::max(st.visc_max, 0.0)}}}};
  }
  if (s.visco_kind != kViscoArtificial)  // the walls' share of the viscous stress (physics/wall_slip.h)
    j["wall_viscosity"] = {{"visco_bound_factor", s.params.visco_bound_factor},
                           {"slip_length_m", s.params.visco_bound_slip_length > 0
                                                 ? nlohmann::json(s.params.visco_bound_slip_length) : nlohmann::json(nullptr)},
                           {"plastic_factor", s.wall_plastic_factor >= 0 ? nlohmann::json(s.wall_plastic_factor) : nlohmann::json(nullptr)},
                           {"plastic_slip_length_m", s.params.visco_bound_plastic_slip_length > 0
                                                         ? nlohmann::json(s.params.visco_bound_plastic_slip_length)
                                                         : nlohmann::json(nullptr)}};
  j["approximations"] = approx;
  if (s.has_fibres()) {
    nlohmann::json mks = nlohmann::json::array();
    for (const auto& f : s.fibres)
      mks.push_back({{"mkfluid", f.mkfluid}, {"closure", closure_name(Closure(f.closure))},
                     {"aspectratio", f.aspectratio}, {"lambda", FolgarTuckerParams<double>::make(f.aspectratio, f.interaction).lambda},
                     {"interaction", f.interaction},
                     {"initial", {f.initial.xx, f.initial.yy, f.initial.zz, f.initial.xy, f.initial.xz, f.initial.yz}}});
    // corrections: restore_orientation() calls that changed a state by more than round-off,
    // summed over every update (Symplectic: predictor and corrector) of every fibre particle.
    j["orientation"] = {{"corrections", c.orient_corrections},
                        {"particles", s.orient_particles},
                        {"updates", c.orient_updates},
                        {"closure", s.orient_closure >= 0 ? closure_name(Closure(s.orient_closure)) : "per-mk"},
                        {"closure_dispatch", s.orient_closure >= 0 ? "compile-time" : "run-time (per mk)"},
                        {"velocity_gradient_correction", s.params.velocity_gradient_correction != 0},
                        {"mks", mks}};
  }
  if (ctx.resume)
    // steps, dt and kinetic_energy.at_snapshots are this run's; snapshots counts the whole run's files.
    j["resumed_from"] = {{"snapshot", ctx.resume->snapshot}, {"time", ctx.resume->time}, {"step", ctx.resume->step},
                         {"snapshots_before", ctx.resume->next_number}, {"fluid_initial", ctx.resume->fluid_initial}};
  j["status"] = status;
  write_file_atomic(ctx.outdir + "/run.json", j.dump(2) + "\n");
}

std::string excluded_text(const EngineCounters& c, std::size_t nfluid0, double t) {
  return std::to_string(c.excluded()) + " of " + std::to_string(nfluid0) + " fluid particles excluded by t=" +
         std::to_string(t) + " s (" + std::to_string(c.excluded_domain) + " left the domain, " +
         std::to_string(c.excluded_rho) + " density out of [RhopOutMin, RhopOutMax], " +
         std::to_string(c.excluded_nonfinite) + " not finite)";
}

}  // namespace

RunOutcome run_simulation(const SimSetup& s, Engine& e, const RunContext& ctx) {
  namespace fs = std::filesystem;
  fs::create_directories(ctx.outdir);
  g_interrupted = 0;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  RunStats st;
  const ResumePoint* rp = ctx.resume;
  // A resumed run counts its exclusions against the fluid the run started with, those before the snapshot included.
  const std::size_t nfluid0 = rp ? rp->fluid_initial : s.count(kKindFluid);
  const std::uint64_t step0 = rp ? rp->step : 0;
  if (rp) {
    st.t = rp->time;
    st.snapshots = int(rp->next_number);
    st.ke_peak = rp->ke_peak, st.ke_peak_t = rp->ke_peak_t;
  }
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  auto save = [&](double t) {
    char name[64];
    std::snprintf(name, sizeof name, "/part_%04d.fsph", st.snapshots);
    Snapshot sn = e.snapshot(t, step0 + st.steps);
    track_viscosity(sn, st);
    st.sample_ke(t, e.fluid_kinetic_energy());
    st.ke_snapshots.emplace_back(t, st.ke_last);
    // What --resume needs beyond the fields, written to round-trip.
    sn.attributes["dp_m"] = num_text(s.dp, 17);
    sn.attributes["dt_next"] = num_text(e.next_dt(), 17);
    sn.attributes["ke_peak_j"] = num_text(st.ke_peak, 17);
    sn.attributes["ke_peak_t"] = num_text(st.ke_peak_t, 17);
    sn.attributes["fluid_initial"] = std::to_string(nfluid0);
    const EngineCounters c = run_counters(e, rp);
    sn.attributes["excluded_domain"] = std::to_string(c.excluded_domain);
    sn.attributes["excluded_rho"] = std::to_string(c.excluded_rho);
    sn.attributes["excluded_nonfinite"] = std::to_string(c.excluded_nonfinite);
    sn.attributes["case"] = s.case_name;
    sn.attributes["engine"] = e.name();
    sn.attributes["precision"] = ctx.precision;
    sn.attributes["dim"] = std::to_string(s.dim);
    sn.attributes["dp"] = std::to_string(s.dp);
    sn.attributes["h"] = std::to_string(s.h);
    write_snapshot(ctx.outdir + name, sn);
    ++st.snapshots;
    st.wall = wall();
    write_run_json(s, e, ctx, st, "running");
  };

  std::string status = "completed";
  bool ok = true;
  const double eps = 1e-9 * s.time_max;
  double next_out = s.time_out;
  double last_saved = st.t, last_print = 0.0;
  if (rp)  // the same additions as the run that wrote the snapshot: the same output times
    while (next_out <= st.t + eps) next_out += s.time_out;
  else
    save(0.0);
  while (st.t < s.time_max - eps) {
    if (g_interrupted) { status = "interrupted by signal"; ok = false; break; }
    if (s.max_steps >= 0 && st.steps >= std::uint64_t(s.max_steps)) { status = "completed: reached --max-steps"; break; }
    const std::size_t nact = e.active_particles();
    const auto ts = clock::now();
    const StepInfo si = e.step(st.t);
    st.step_wall += std::chrono::duration<double>(clock::now() - ts).count();
    if (si.solve_failed) {  // never continue on an unconverged viscous solve
      status = "diverged: " + e.counters().implicit.failure;
      ok = false;
      break;
    }
    if (!std::isfinite(si.dt) || si.dt <= 0) {
      status = "diverged: time step became " + std::to_string(si.dt) + " at t=" + std::to_string(st.t);
      ok = false;
      break;
    }
    st.t += si.dt;
    ++st.steps;
    st.particle_steps += nact;
    st.dt_min_seen = std::min(st.dt_min_seen, si.dt);
    st.dt_max_seen = std::max(st.dt_max_seen, si.dt);
    // A fluid faster than sound is no longer weakly compressible: the run is unstable (e.g. a
    // time step beyond a stability limit), whatever its particles still look like.
    if ((step0 + st.steps) % kSpeedCheckEvery == 0) {  // at the same steps after a resume
      const double vmax = e.max_fluid_speed();
      if (!(vmax <= s.c0)) {
        status = "diverged: the fastest fluid particle moves at " + std::to_string(vmax) +
                 " m/s at t=" + std::to_string(st.t) + " s, faster than the speed of sound c0=" + std::to_string(s.c0) +
                 " m/s (weak compressibility needs |v| << c0); the last step's dt=" + std::to_string(si.dt) +
                 " s was decided by the " + dt_limit_name(si.limit) + " limit";
        ok = false;
        break;
      }
      st.sample_ke(st.t, e.fluid_kinetic_energy());
      const double r = s.params.stop_kinetic_ratio;
      if (r > 0 && st.t >= s.params.stop_kinetic_after && st.ke_peak > 0 && st.ke_last < r * st.ke_peak) {
        char b[320];
        std::snprintf(b, sizeof b,
                      "completed: the flow stopped: fluid kinetic energy %.4g J at t=%.6g s is below StopKineticRatio "
                      "%.3g of its peak %.4g J (t=%.6g s)",
                      st.ke_last, st.t, r, st.ke_peak, st.ke_peak_t);
        status = b;
        save(st.t);
        last_saved = st.t;
        break;
      }
    }
    const EngineCounters c = run_counters(e, rp);
    if (double(c.excluded()) > s.params.parts_out_max * double(nfluid0) || e.fluid_particles() == 0) {
      status = "diverged: " + excluded_text(c, nfluid0, st.t) + "; PartsOutMax=" + std::to_string(s.params.parts_out_max);
      ok = false;
      break;
    }
    if (st.t >= next_out - eps) {
      save(st.t);
      last_saved = st.t;
      while (next_out <= st.t + eps) next_out += s.time_out;
    }
    const double w = wall();
    if (!ctx.quiet && w - last_print >= 2.0) {
      last_print = w;
      const double rate = st.steps / w;
      const double done = st.t - (rp ? rp->time : 0.0);  // simulated in this run
      const double eta = done > 0 ? w * (s.time_max - st.t) / done : -1;
      std::fprintf(stderr, "  t=%.4f/%.4f s  step %llu  dt=%.3g s  %.1f steps/s  %lu particles  ETA %s\n", st.t,
                   s.time_max, (unsigned long long)st.steps, si.dt, rate, (unsigned long)nact, hms(eta).c_str());
    }
  }
  // More than 1 % of the fluid excluded (where DualSPHysics warns, PartsOutWrn) is said in the
  // status whatever PartsOutMax allows: a column at cflnumber 1 without density diffusion lost 327
  // of 375 particles, unstable, and said only "completed".
  if (const EngineCounters c = run_counters(e, rp); ok && double(c.excluded()) > 0.01 * double(nfluid0))
    status += "; but " + excluded_text(c, nfluid0, st.t) + ": more than 1 % of the fluid";
  st.wall = wall();
  if (ok && st.t > last_saved + eps) save(st.t);
  if (!ok && st.steps > 0 && st.t > last_saved + eps && status.rfind("interrupted", 0) == 0) save(st.t);
  st.wall = wall();
  write_run_json(s, e, ctx, st, status);
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  return {status, ok, st.steps, st.t, st.wall};
}

}  // namespace fsph
