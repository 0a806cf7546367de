#include "solver/sim_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/format.h"
#include "physics/closures.h"
#include "physics/eos.h"
#include "physics/orientation.h"
#include "physics/rheology.h"
#include "physics/sph_params.h"
#include "physics/wall_slip.h"
#include "neighbours/cell_grid.h"
#include "particles/particle_view.h"

namespace fsph {

std::size_t SimSetup::count(std::uint8_t k) const { return std::size_t(std::count(kind.begin(), kind.end(), k)); }

namespace {

int param_line(const Parameters& p, const std::string& key) {
  auto it = p.raw.find(key);
  return it == p.raw.end() ? 0 : it->second.second;
}

int constant_line(const Constants& k, const std::string& name) {  // 0: not in constantsdef (its default)
  auto it = k.lines.find(name);
  return it == k.lines.end() ? 0 : it->second;
}

double bound_value(const DomainBound& b, double def, double extent) {
  switch (b.mode) {
    case DomainBound::Mode::absolute: return b.value;
    case DomainBound::Mode::default_percent: return def + b.value / 100.0 * extent;
    default: return def + b.value;
  }
}

// Hydrostatic density below the free surface: rho(P = rho0 |g| depth) from the Tait EOS.
void hydrostatic_densities(SimSetup& s, int mode) {
  const double g = std::sqrt(norm2(s.gravity));
  const TaitEos<double> eos{s.rho0, s.b, s.gamma};
  std::map<std::pair<long long, long long>, double> column_top;  // (ix, iy) -> highest fluid z
  double top = -1e300;
  auto key = [&](const Vec3d& p) { return std::make_pair(std::llround(p.x / s.dp), std::llround(p.y / s.dp)); };
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    if (s.kind[i] != kKindFluid) continue;
    top = std::max(top, s.pos[i].z);
    auto k = key(s.pos[i]);
    auto it = column_top.find(k);
    if (it == column_top.end() || it->second < s.pos[i].z) column_top[k] = s.pos[i].z;
  }
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    double ztop = top;
    if (mode == 2) {
      auto it = column_top.find(key(s.pos[i]));
      if (it == column_top.end()) continue;  // no fluid above: rho0
      ztop = it->second;
    }
    const double depth = std::max(0.0, ztop - s.pos[i].z);
    s.rho[i] = eos.density(s.rho0 * g * depth);
  }
}

// ViscoBoundPlasticSlipLength b: the plastic part mu_pl of a Bingham fluid's wall stress gets the
// Navier slip length b (factor 1.15 dp / (1.15 dp + b), physics/wall_slip.h), the yield part keeps
// ViscoBoundFactor. A fixed factor on the whole stress stiffens the plastic part as 1/dp
// (bench/results/lbox_resolution.md, session 8); this keeps both parts the same at every dp.
void setup_plastic_wall(const CaseDef& c, SimSetup& s) {
  const Parameters& p = c.params;
  const int line = param_line(p, "ViscoBoundPlasticSlipLength");
  if (s.visco_kind != kViscoNnLaminar)
    throw CaseError(c.file, line, "parameter", "key",
                    "ViscoBoundPlasticSlipLength splits a Bingham wall stress in the laminar form, but " +
                        std::string(s.visco_kind == kViscoNnStress ? "NNViscousForm is stress" : "the case has no nnphases"),
                    "nnphases with NNViscousForm laminar; ViscoBoundSlipLength for a Newtonian fluid");
  for (const auto& l : s.phases)
    if (l.n != 1)
      throw CaseError(c.file, l.line, "HBP_n", "value",
                      "ViscoBoundPlasticSlipLength (line " + std::to_string(line) + ") needs a Bingham law, whose plastic "
                      "part is a viscosity; phase of mkfluid " + std::to_string(l.mkfluid) + " has HBP_n " + std::to_string(l.n),
                      "HBP_n 1, or ViscoBoundFactor alone");
  s.wall_plastic_factor = wall_factor_for_slip_length(s.dp, p.visco_bound_plastic_slip_length);
}

// Non-Newtonian phases and fibre-dependent viscosity (PHYSICS.md section 2): one law per fluid mk.
void setup_rheology(const CaseDef& c, SimSetup& s) {
  const Parameters& p = c.params;
  bool fibre_visc = false;
  for (const auto& f : c.fibres) fibre_visc |= f.viscosity == "ghanbari-karihaloo" && f.volumefraction > 0;
  s.visco_kind = p.visco_treatment;
  if (c.nnphases.empty() && !fibre_visc) return;
  s.visco_kind = p.nn_viscous_form == "stress" ? kViscoNnStress : kViscoNnLaminar;
  auto fibre_factor = [&](int mk, int& line) {
    for (const auto& f : c.fibres)
      if (f.mkfluid == mk && f.viscosity == "ghanbari-karihaloo") {
        line = f.line;
        return fibre_viscosity_factor(f.volumefraction, f.aspectratio);
      }
    return 1.0;
  };
  for (const auto& ph : c.nnphases) {
    if (std::abs(ph.rhop - s.rho0) > 1e-9 * s.rho0)
      throw CaseError(c.file, ph.line, "rhop", "value",
                      "a phase density other than rhop0 (" + std::to_string(s.rho0) + ") is not supported yet",
                      "the value of constantsdef/rhop0");
    int line = 0;
    PhaseLawSetup l;
    l.mkfluid = ph.mkfluid;
    l.line = ph.line;
    l.fibre_factor = fibre_factor(ph.mkfluid, line);
    l.k = ph.visco * ph.rhop * l.fibre_factor;
    l.n = ph.hbp_n;
    l.tau_y = ph.tau_yield * ph.rhop;
    l.m = ph.hbp_m;
    l.mu_max = ph.visco_max * ph.rhop;
    s.phases.push_back(l);
  }
  for (const auto& f : c.fibres) {  // fibres in a Newtonian fluid: laminar viscosity times the factor
    bool has_phase = false;
    for (const auto& ph : c.nnphases) has_phase |= ph.mkfluid == f.mkfluid;
    if (has_phase || f.viscosity != "ghanbari-karihaloo") continue;
    if (p.visco_treatment == kViscoArtificial)
      throw CaseError(c.file, f.line, "viscosity", "value",
                      "the fibre viscosity factor needs a physical viscosity, but ViscoTreatment is 1 (artificial)",
                      "an nnphases phase for mkfluid " + std::to_string(f.mkfluid) + ", ViscoTreatment 3, or viscosity none");
    int line = 0;
    PhaseLawSetup l;
    l.mkfluid = f.mkfluid;
    l.line = f.line;
    l.fibre_factor = fibre_factor(f.mkfluid, line);
    l.k = p.visco * s.rho0 * l.fibre_factor;
    s.phases.push_back(l);
  }
  if (p.visco_treatment == kViscoArtificial)
    for (std::size_t i = 0; i < s.kind.size(); ++i) {
      if (s.kind[i] != kKindFluid) continue;
      bool found = false;
      for (const auto& l : s.phases) found |= l.mkfluid == s.mk[i];
      if (!found)
        throw CaseError(c.file, param_line(p, "ViscoTreatment"), "parameter", "value",
                        "fluid mk " + std::to_string(s.mk[i]) + " has no nnphases phase, and artificial viscosity "
                        "cannot be mixed with non-Newtonian phases", "a phase for every fluid mk, or ViscoTreatment 3");
    }
  if (s.phases.size() > std::size_t(kMaxPhases))
    throw CaseError(c.file, s.phases[kMaxPhases].line, "phase", "", "more than " + std::to_string(kMaxPhases) + " fluid rheologies",
                    "at most " + std::to_string(kMaxPhases) + " fluid mks with a phase or a fibres element");
  for (const auto& l : s.phases)
    if (l.mkfluid < 0 || l.mkfluid >= kMaxPhaseMk)
      throw CaseError(c.file, l.line, "phase", "mkfluid", "mkfluid " + std::to_string(l.mkfluid) + " is out of range",
                      "0 .. " + std::to_string(kMaxPhaseMk - 1));
}

// Fibre orientation (PHYSICS.md section 3): one suspension per fibres element, the initial
// tensor of every fluid particle of its mk (zero elsewhere). Nothing at all without fibres.
void setup_fibres(const CaseDef& c, SimSetup& s) {
  if (c.fibres.empty()) return;
  if (c.fibres.size() > std::size_t(kMaxPhases))
    throw CaseError(c.file, c.fibres[kMaxPhases].line, "fibres", "",
                    "more than " + std::to_string(kMaxPhases) + " fibre suspensions", "at most " + std::to_string(kMaxPhases) + " <fibres> elements");
  for (const auto& f : c.fibres) {
    if (f.mkfluid < 0 || f.mkfluid >= kMaxPhaseMk)
      throw CaseError(c.file, f.line, "fibres", "mkfluid", "mkfluid " + std::to_string(f.mkfluid) + " is too large",
                      "0 .. " + std::to_string(kMaxPhaseMk - 1));
    FibreSetup fs;
    fs.mkfluid = f.mkfluid;
    fs.aspectratio = f.aspectratio;
    fs.interaction = f.interaction;
    Closure cl = Closure::ibof;
    if (!closure_from_name(f.closure.c_str(), cl))
      throw CaseError(c.file, f.line, "closure", "value", "unknown closure '" + f.closure + "'", "ibof, hybrid, quadratic, linear");
    fs.closure = int(cl);
    fs.initial = f.isotropic ? sym3_isotropic<double>() : load_sym3(f.initial);
    restore_orientation(fs.initial);  // the reader accepts trace 1 to 1e-6: start from an exact state
    s.fibres.push_back(fs);
  }
  s.orient_closure = s.fibres[0].closure;
  for (const auto& f : s.fibres)
    if (f.closure != s.orient_closure) s.orient_closure = -1;
  s.orient.assign(s.pos.size(), Sym3<double>{0, 0, 0, 0, 0, 0});
  for (std::size_t i = 0; i < s.pos.size(); ++i) {
    if (s.kind[i] != kKindFluid) continue;
    for (const auto& f : s.fibres)
      if (f.mkfluid == s.mk[i]) {
        s.orient[i] = f.initial;
        ++s.orient_particles;
      }
  }
}

// The fluid with the largest kinematic viscosity of the run (times ViscoBoundFactor), and where
// the case sets it, for the viscous time-step limit and the messages about it.
struct ViscositySource {
  double nu = 0;  // m^2/s
  std::string what, element;
  int line = 0;
};

ViscositySource largest_viscosity(const CaseDef& c, const SimSetup& s) {
  const Parameters& p = c.params;
  ViscositySource v;
  if (p.visco_treatment != kViscoArtificial && p.visco > 0)
    v = {p.visco, "the laminar viscosity Visco = " + num_text(p.visco) + " m^2/s", "parameter", param_line(p, "Visco")};
  for (const auto& l : s.phases) {
    const double mu0 = l.n == 1 ? l.k + l.tau_y * l.m : 0.0;  // HB with n < 1: unbounded unless capped
    const bool capped = l.mu_max > 0 && (mu0 == 0 || l.mu_max < mu0);
    const double nu = (capped ? l.mu_max : mu0) / s.rho0;
    if (!(nu > v.nu)) continue;
    const std::string mk = "mkfluid " + std::to_string(l.mkfluid);
    v.nu = nu;
    if (capped)
      v.what = "the viscosity cap visco_max of " + mk + " (" + num_text(l.mu_max) + " Pa s)";
    else if (l.tau_y > 0)
      v.what = "the zero-shear viscosity of " + mk + ", mu_pl + tau_y m = " + num_text(l.k) + " + " + num_text(l.tau_y) +
               " x " + num_text(l.m) + " = " + num_text(mu0) + " Pa s";
    else
      v.what = "the viscosity of " + mk + ", " + num_text(mu0) + " Pa s";
    if (!capped && l.fibre_factor != 1) v.what += " (with the fibre factor " + num_text(l.fibre_factor) + ")";
    v.element = "fibres";
    for (const auto& f : c.fibres)
      if (f.mkfluid == l.mkfluid) v.line = f.line;
    for (const auto& ph : c.nnphases)
      if (ph.mkfluid == l.mkfluid) v.element = "phase", v.line = ph.line;
  }
  v.nu *= std::max(1.0, p.visco_bound_factor);
  return v;
}

// Verlet's v+ = v- + 2 dt a (and rho+ = rho- + 2 dt drho/dt) is, for a diffusion term, Richardson's
// scheme: unstable at any dt, only restarted by the Euler step every VerletSteps steps. For a mode
// with x = lambda dt, an Euler step leaves the growing root -(x + sqrt(1 + x^2)) an amplitude that it
// multiplies VerletSteps - 1 times per cycle: the gain per cycle, refused above kVerletGainMax.
double verlet_cycle_gain(double x, int n) {
  const double r = std::sqrt(1 + x * x), z1 = r - x, z2 = x + r;
  return (z1 - (1 - x)) / (z1 + z2) * std::pow(z2, n - 1);
}
constexpr double kVerletGainMax = 0.5;
int verlet_steps_that_fit(double x, int n) {
  int ok = 1;
  while (ok < n && verlet_cycle_gain(x, ok + 1) <= kVerletGainMax) ++ok;
  return ok;
}

// The longest step a run can take: DtFixed, else the acoustic (and explicit viscous) limit at
// rest, never below DtMin.
double largest_step(const Parameters& p, const SimSetup& s, double dt_visc) {
  return std::max(p.dt_fixed > 0 ? p.dt_fixed : std::min(s.cfl * s.h / s.c0, dt_visc), s.dt_min);
}

// Runs the explicit viscous step cannot make, refused before they start rather than found as a
// blow-up. dt_visc = C_visc h^2 / nu_max is what a particle at rest (zero-shear viscosity) needs.
void check_viscous_step(const CaseDef& c, const SimSetup& s, const ViscositySource& v, double dt_visc) {
  const Parameters& p = c.params;
  const std::string limit = "the explicit viscous time step " + num_text(dt_visc) + " s (" + num_text(p.visc_dt_coef) +
                            " h^2 / nu, h = " + num_text(s.h) + " m, nu = " + num_text(v.nu) + " m^2/s) that " + v.what + " sets";
  // A DtMin or DtFixed above dt_visc forces steps the explicit viscous term cannot take (seen: a
  // 0.25 m Bingham column at DtMin = 4 dt_visc reached 38 m/s in 300 steps and reported "completed").
  const std::pair<const char*, double> given[2] = {{"DtMin", p.dt_min}, {"DtFixed", p.dt_fixed}};
  for (const auto& g : given)
    if (g.second > dt_visc)
      throw CaseError(c.file, param_line(p, g.first), "parameter", "value",
                      std::string(g.first) + " = " + num_text(g.second) + " s exceeds " + limit +
                          ": steps that long make the explicit viscous term unstable and the velocities grow without bound",
                      std::string(g.first) + " <= " + num_text(dt_visc) + " s, or 0 (automatic)");
  // Verlet (see verlet_cycle_gain) for the stiffest viscous mode, taken as x = lambda dt =
  // 8 nu dt / h^2 (x = 1 at the Morris limit, half of explicit Euler's x = 2). Dam break at dp 0.01
  // and VerletSteps 40: cycle gain 0.12 ran smooth, 1.3 marginal, 22 noisy, 9e3 reached 20-500 m/s
  // with status "completed"; fibre_shear2d at VerletSteps 10 (gain 0.40) stays within 2 % of the series.
  if (p.step_algorithm == 1) {
    const double dt = largest_step(p, s, dt_visc);
    const double x = 8 * v.nu * dt / (s.h * s.h);
    auto gain = [&](int n) { return verlet_cycle_gain(x, n); };
    if (gain(p.verlet_steps) > kVerletGainMax) {
      const int ok = verlet_steps_that_fit(x, p.verlet_steps);
      throw CaseError(c.file, param_line(p, "StepAlgorithm"), "parameter", "value",
                      "StepAlgorithm 1 (Verlet) with VerletSteps = " + std::to_string(p.verlet_steps) +
                          " and steps up to " + num_text(dt) + " s: its leapfrog update v+ = v- + 2 dt a is unstable for "
                          "a viscous term and only its Euler step restarts it; with nu = " + num_text(v.nu) + " m^2/s (" +
                          v.what + ") the unstable mode grows by " + num_text(gain(p.verlet_steps)) +
                          " per Euler cycle (limit 0.5), so the velocities grow without bound",
                      ok > 1 ? "StepAlgorithm 2 (Symplectic), or VerletSteps <= " + std::to_string(ok)
                             : std::string("StepAlgorithm 2 (Symplectic)"));
    }
  }
  // More than 1e9 steps: over a day even at a GPU's per-step floor (~100 us for sort, reductions
  // and launches), months on a CPU; no result would come back. --max-steps bounds a run itself.
  constexpr double kMaxSteps = 1e9;
  const double steps = s.time_max / dt_visc;
  if (steps > kMaxSteps && !(s.max_steps >= 0 && double(s.max_steps) <= kMaxSteps)) {
    const double mu_ok = p.visc_dt_coef * s.h * s.h * kMaxSteps / s.time_max * s.rho0 / std::max(1.0, p.visco_bound_factor);
    throw CaseError(c.file, v.line, v.element, "",
                    "TimeMax = " + num_text(s.time_max) + " s would take " + num_text(steps) + " steps of " + limit +
                        ", more than the " + num_text(kMaxSteps) + " steps an explicit run can be given (over a day even on a GPU)",
                    "a largest viscosity up to " + num_text(mu_ok) + " Pa s at this dp and TimeMax: lower HBP_m, tau_yield or "
                    "visco, cap it with visco_max (an approximation, reported in run.json), or shorten TimeMax");
  }
}

// Steps beyond h/c0, the acoustic step at cflnumber 1 (the largest the reader accepts), or a
// cflnumber whose steps all fall below DtMin: refused rather than found as a blow-up or a silent
// clamp. 2-D column (tank_at_rest2d, 0.3 m wide): DtIni = 1 s took the whole run in one Symplectic
// step and lost 279 of 375 fluid particles with status "completed"; DtMin = 1.3 h/c0 reached 63 m/s
// in 40 steps; cflnumber 1e-4 ran every step at DtMin, an effective cflnumber of 0.05.
void check_step_limits(const CaseDef& c, const SimSetup& s, double dt_visc) {
  const Parameters& p = c.params;
  const double dt_ac = s.h / s.c0;
  const std::string acoustic = "h/c0 = " + num_text(dt_ac) + " s, the acoustic step at cflnumber 1 (h = " + num_text(s.h) +
                               " m, c0 = " + num_text(s.c0) + " m/s)";
  if (p.step_algorithm == 2 && p.dt_ini > std::min(dt_ac, dt_visc))  // Verlet does not use DtIni
    throw CaseError(c.file, param_line(p, "DtIni"), "parameter", "value",
                    "DtIni = " + num_text(p.dt_ini) + " s exceeds " +
                        (dt_visc < dt_ac ? "the explicit viscous time step " + num_text(dt_visc) + " s" : acoustic) +
                        ": the Symplectic scheme takes its first step that long, and an unstable first step throws "
                        "particles out of the fluid",
                    "DtIni <= " + num_text(std::min(dt_ac, dt_visc)) + " s, or 0 (automatic)");
  if (s.dt_min > dt_ac) {
    const bool given = p.dt_min > 0;
    throw CaseError(c.file, param_line(p, given ? "DtMin" : "CoefDtMin"), "parameter", "value",
                    std::string(given ? "DtMin" : "CoefDtMin x h/c0 = DtMin") + " = " + num_text(s.dt_min) + " s exceeds " +
                        acoustic + ": a step clamped up to DtMin is acoustically unstable and the velocities grow without bound",
                    given ? "DtMin <= " + num_text(dt_ac) + " s, or 0 (automatic: CoefDtMin h/c0)" : std::string("CoefDtMin <= 1"));
  }
  const double dt_cfl = std::min(s.cfl * dt_ac, dt_visc);
  const int dt_min_line = param_line(p, p.dt_min > 0 ? "DtMin" : "CoefDtMin");  // constants carry no line
  if (p.dt_fixed <= 0 && dt_cfl < s.dt_min * (1 - 1e-12))
    throw CaseError(c.file, dt_min_line, dt_min_line ? "parameter" : "cflnumber", "value",
                    "cflnumber = " + num_text(s.cfl) + " limits every step to " + num_text(dt_cfl) + " s, below DtMin = " +
                        num_text(s.dt_min) + " s: every step would be clamped up to DtMin, a run at an effective cflnumber of " +
                        num_text(s.dt_min / dt_ac) + " instead of the one asked for",
                    "cflnumber >= " + num_text(s.dt_min / dt_ac) + " with this DtMin, or a smaller DtMin or CoefDtMin");
}

// Explicit diffusion terms that the acoustic step does not limit, each as x = lambda_max dt of its
// fastest lattice mode. Monaghan's artificial viscosity acts as nu = alpha h c0 / (2 (dim + 2))
// (times ViscoBoundFactor at walls), taken with the viscous convention above, x = 8 nu dt / h^2; the
// density diffusion as the diffusivity delta h c0, with x = 6 delta c0 dt / h (the SPH Laplacian's
// largest eigenvalue on the particle lattice is 5.5-7 kappa / h^2 for both kernels, 2-D and 3-D).
// Symplectic is refused above x = 1 (viscosity) and 2 (density: explicit Euler's limit), Verlet by
// the cycle gain. Calibrated on the 2-D column (0.3 x 0.5 m, dp 0.02, 600-8000 steps): Symplectic
// alpha CFL 1 ran, 2 lost half the fluid; delta CFL 0.3 ran, 0.4 lost 40 %; Verlet alpha CFL 0.1
// (gain 0.12) ran, 0.2 (22) lost 10 %; Verlet delta 0.1 at CFL 0.2 (gain 0.38) ran 6700 steps,
// delta 0.11 (0.73) lost 5 %, 0.15 (8.5) a third, each with status "completed".
void check_explicit_diffusion(const CaseDef& c, const SimSetup& s, double dt_visc) {
  const Parameters& p = c.params;
  const double dt = largest_step(p, s, dt_visc), cfl = dt * s.c0 / s.h;
  struct Term {
    const char *key, *switch_key;  // the value's parameter, and the one that turns the term on
    double value, x_per_value, x_max;
    std::string what;
  };
  std::vector<Term> terms;
  if (s.visco_kind == kViscoArtificial && p.visco > 0) {
    const double wall = std::max(1.0, p.visco_bound_factor);
    terms.push_back({"Visco", "ViscoTreatment", p.visco, 4 * wall * cfl / (s.dim + 2), 1.0,
                     "the artificial viscosity Visco = " + num_text(p.visco) +
                         (wall > 1 ? " (x ViscoBoundFactor " + num_text(wall) + " at walls)" : std::string()) +
                         ", a kinematic viscosity alpha h c0 / " + std::to_string(2 * (s.dim + 2)) + " = " +
                         num_text(p.visco * wall * s.h * s.c0 / (2 * (s.dim + 2))) + " m^2/s,"});
  }
  if (p.density_dt != 0 && p.density_dt_value > 0)
    terms.push_back({"DensityDTvalue", "DensityDT", p.density_dt_value, 6 * cfl, 2.0,
                     "the density diffusion DensityDTvalue = " + num_text(p.density_dt_value) + ", a diffusivity delta h c0 = " +
                         num_text(p.density_dt_value * s.h * s.c0) + " m^2/s,"});
  for (const Term& t : terms) {
    const double x = t.value * t.x_per_value;
    const int line = param_line(p, t.key) ? param_line(p, t.key) : param_line(p, t.switch_key);
    const std::string step = "steps up to " + num_text(dt) + " s (" + num_text(cfl) + " h/c0)";
    if (p.step_algorithm == 2 && x > t.x_max * (1 + 1e-9))  // at the limit itself: accepted
      throw CaseError(c.file, line, "parameter", "value",
                      std::string(t.key) + " = " + num_text(t.value) + " with " + step + ": " + t.what +
                          " is explicit and its fastest mode grows once lambda dt > " + num_text(t.x_max) + " (here " + num_text(x) +
                          "), so the densities or velocities grow without bound",
                      std::string(t.key) + " <= " + num_text(t.value * t.x_max / x) + " at this step, or a smaller cflnumber");
    if (p.step_algorithm == 1 && verlet_cycle_gain(x, p.verlet_steps) > kVerletGainMax) {
      double lo = 0, hi = x;  // the largest x whose cycle gain fits, by bisection
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (verlet_cycle_gain(mid, p.verlet_steps) > kVerletGainMax) hi = mid;
        else lo = mid;
      }
      const int ok = verlet_steps_that_fit(x, p.verlet_steps);
      throw CaseError(c.file, line, "parameter", "value",
                      std::string(t.key) + " = " + num_text(t.value) + " with StepAlgorithm 1 (Verlet), VerletSteps = " +
                          std::to_string(p.verlet_steps) + " and " + step + ": " + t.what +
                          " is a diffusion that the leapfrog update makes unstable, restarted only by its Euler step; "
                          "its fastest mode (lambda dt = " + num_text(x) + ") grows by " + num_text(verlet_cycle_gain(x, p.verlet_steps)) +
                          " per Euler cycle (limit 0.5)",
                      std::string(t.key) + " <= " + num_text(lo / t.x_per_value) + ", StepAlgorithm 2 (Symplectic)" +
                          (ok > 1 ? ", or VerletSteps <= " + std::to_string(ok) : std::string()) + ", or a smaller cflnumber");
    }
  }
}

// Fluid that starts outside [RhopOutMin, RhopOutMax] is excluded at the first step (DualSPHysics
// refuses it too): rhop0 = 1 with the default 700 .. 1300 lost every particle at step 1, and so does
// a deep hydrostatic column with a small coefsound (coefsound 1: 1339 kg/m^3 at the bottom).
void check_density_limits(const CaseDef& c, const SimSetup& s) {
  const Parameters& p = c.params;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < s.rho.size(); ++i)
    if (s.kind[i] == kKindFluid) lo = std::min(lo, s.rho[i]), hi = std::max(hi, s.rho[i]);
  if (lo >= p.rhop_out_min && hi <= p.rhop_out_max) return;
  const bool hydrostatic = hi > lo;
  const char* key = lo < p.rhop_out_min ? "RhopOutMin" : "RhopOutMax";
  throw CaseError(c.file, param_line(p, key), param_line(p, key) ? "parameter" : "rhop0", "value",
                  // six digits: a density just outside a limit must read as outside
                  (hydrostatic ? "the initial fluid densities " + num_text(lo, 6) + " .. " + num_text(hi, 6) + " kg/m^3 (rhop0 = " + num_text(s.rho0, 6) +
                                     ", hydrostatic, rhopgradient " + std::to_string(c.constants.rhopgradient) + ")"
                               : "rhop0 = " + num_text(s.rho0, 6) + " kg/m^3") +
                      " lie outside [RhopOutMin, RhopOutMax] = [" + num_text(p.rhop_out_min, 6) + ", " + num_text(p.rhop_out_max, 6) +
                      "]: those fluid particles would be excluded at the first step",
                  "RhopOutMin <= " + num_text(lo, 6) + " and RhopOutMax >= " + num_text(hi, 6) + " (e.g. 0.7 and 1.3 rhop0)" +
                      (hydrostatic ? std::string(", or a larger coefsound (a smaller hydrostatic compression)") : std::string()));
}

// ViscoImplicit applies to the laminar forms of a physical viscosity (the operator of
// physics/viscous_operator.h, symmetric for conjugate gradients); anything else is refused here.
void check_implicit(const CaseDef& c, const SimSetup& s) {
  const Parameters& p = c.params;
  if (!p.visco_implicit) return;
  const int line = param_line(p, "ViscoImplicit");
  if (s.visco_kind == kViscoArtificial)
    throw CaseError(c.file, line, "parameter", "value",
                    "ViscoImplicit = 1 needs a physical viscosity, but ViscoTreatment is 1 (artificial viscosity, "
                    "which stays explicit)",
                    "ViscoImplicit 0, or ViscoTreatment 3 (laminar) or nnphases for every fluid mk");
  if (s.visco_kind == kViscoNnStress)
    throw CaseError(c.file, param_line(p, "NNViscousForm"), "parameter", "value",
                    "ViscoImplicit = 1 is implemented for the laminar viscous form only, but NNViscousForm is stress "
                    "(the stress-divergence operator is not symmetric and has no implicit solver yet)",
                    "NNViscousForm laminar, or ViscoImplicit 0 (parameter ViscoImplicit at line " + std::to_string(line) + ")");
}

}  // namespace

SimSetup make_setup(const CaseDef& c, const GeneratedParticles& g, const RunOverrides& o) {
  SimSetup s;
  s.case_name = c.name;
  s.case_file = c.file;
  s.params = c.params;
  s.dim = c.two_d ? 2 : 3;
  s.dp = o.dp > 0 ? o.dp : c.dp;
  const Constants& k = c.constants;
  s.gravity = k.gravity;
  s.rho0 = k.rhop0;
  s.gamma = k.gamma;
  s.cfl = k.cflnumber;
  s.motions = c.motions;
  const Parameters& p = c.params;

  if (p.visco_treatment == 2)
    throw CaseError(c.file, param_line(p, "ViscoTreatment"), "parameter", "value",
                    "ViscoTreatment 2 (laminar+SPS) is not implemented yet", "1 artificial, 3 laminar");

  // Initial state from the generator (boundary first, as generated).
  const std::size_t n = g.pos.size();
  if (n > kMaxNeighbourIndex)  // particle indices are unsigned (neighbours/cell_grid.h)
    throw RunError(c.file + ": the case generates " + std::to_string(n) + " particles; at most " +
                   std::to_string(kMaxNeighbourIndex) + " are supported: raise dp");
  s.pos = g.pos;
  s.mk = g.mk;
  s.kind = g.kind;
  s.vel.assign(n, Vec3d{0, 0, 0});
  s.rho.assign(n, s.rho0);
  s.idp.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.idp[i] = std::uint32_t(i);
  for (const auto& iv : c.initials)
    for (std::size_t i = 0; i < n; ++i)
      if (s.kind[i] == kKindFluid && s.mk[i] == iv.mkfluid) s.vel[i] = iv.vel;

  // Derived constants (DualSPHysics conventions).
  double zmin = 1e300, zmax = -1e300;
  std::size_t nfluid = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (s.kind[i] == kKindFluid) {
      zmin = std::min(zmin, s.pos[i].z);
      zmax = std::max(zmax, s.pos[i].z);
      ++nfluid;
    }
  if (nfluid == 0) throw CaseError(c.file, 0, "casedef", "", "the case has no fluid particles", "");
  const double gabs = std::sqrt(norm2(s.gravity));
  // Auto: the height the fluid particles fill (their span plus one dp of their own volume).
  s.hswl = k.hswl.automatic ? zmax - zmin + s.dp : k.hswl.value;
  s.speedsystem = k.speedsystem.automatic ? std::sqrt(gabs * s.hswl) : k.speedsystem.value;
  if (!k.b.automatic && k.speedsound.automatic) {
    s.b = k.b.value;
    s.c0 = std::sqrt(s.b * s.gamma / s.rho0);
  } else {
    s.c0 = k.speedsound.automatic ? k.coefsound * s.speedsystem : k.speedsound.value;
    s.b = k.b.automatic ? s.c0 * s.c0 * s.rho0 / s.gamma : k.b.value;
  }
  if (!(s.c0 > 0))
    throw CaseError(c.file, constant_line(k, "speedsound"), "speedsound", "value",
                    "the speed of sound is zero (no gravity or no water depth): give it explicitly",
                    "value > 0 with auto=\"false\"");
  if (!k.h.automatic) s.h = k.h.value;
  else if (k.hdp > 0) s.h = k.hdp * s.dp;
  else s.h = k.coefh * std::sqrt(double(s.dim) * s.dp * s.dp);
  // Below h = dp the kernel sum over the lattice is off by more than 4 % (25 % at 0.7 dp) and below
  // dp/2 no neighbour is in reach: coefh 0.3 (2-D column) fell freely through the floor, "completed".
  const char* h_from = !k.h.automatic ? "h" : (k.hdp > 0 ? "hdp" : "coefh");
  if (s.h < 0.999 * s.dp)
    throw CaseError(c.file, constant_line(k, h_from), h_from, "value",
                    "h = " + num_text(s.h) + " m is below dp = " + num_text(s.dp) + " m: the kernel support 2h reaches only the " +
                        "nearest particles or none, so pressure cannot hold particles apart and they pass through walls",
                    "h >= dp: coefh >= " + num_text(std::ceil(1000 / std::sqrt(double(s.dim))) / 1000) +
                        " in " + std::to_string(s.dim) + "-D, hdp >= 1 (DualSPHysics cases: coefh 1 to 1.5)");
  const double cell_volume = s.dim == 2 ? s.dp * s.dp : s.dp * s.dp * s.dp;
  s.massfluid = k.massfluid.automatic ? s.rho0 * cell_volume / (k.lattice_fluid == 2 ? 2 : 1) : k.massfluid.value;
  s.massbound = k.massbound.automatic ? s.rho0 * cell_volume / (k.lattice_bound == 2 ? 2 : 1) : k.massbound.value;
  // DualSPHysics' automatic DtIni = h/c0 and DtMin = CoefDtMin h/c0 assume the acoustic limit
  // dominates; with a physical viscosity neither may exceed the viscous limit.
  s.dt_ini = p.dt_ini > 0 ? p.dt_ini : s.h / s.c0;
  s.dt_min = p.dt_min > 0 ? p.dt_min : p.coef_dt_min * s.h / s.c0;
  s.time_max = o.tmax > 0 ? o.tmax : p.time_max;
  s.time_out = o.tout > 0 ? o.tout : p.time_out;
  s.max_steps = o.max_steps;

  if (k.rhopgradient == 2 || k.rhopgradient == 3) hydrostatic_densities(s, k.rhopgradient);
  setup_rheology(c, s);
  if (p.visco_bound_slip_length > 0) {  // a Navier slip length, the same wall at every dp
    if (s.visco_kind == kViscoArtificial)
      throw CaseError(c.file, param_line(p, "ViscoBoundSlipLength"), "parameter", "value",
                      "ViscoBoundSlipLength needs a physical viscosity, but ViscoTreatment is 1 (artificial)",
                      "ViscoTreatment 3 (laminar) or nnphases, or ViscoBoundFactor instead");
    s.params.visco_bound_factor = wall_factor_for_slip_length(s.dp, p.visco_bound_slip_length);
  }
  if (p.visco_bound_plastic_slip_length > 0) setup_plastic_wall(c, s);
  setup_fibres(c, s);
  check_implicit(c, s);
  // The largest physical viscosity the run can see; DtIni and the automatic DtMin must not exceed
  // the viscous limit it sets (DualSPHysics' h/c0 assumes the acoustic limit dominates). An
  // implicit viscous term has no such limit.
  const ViscositySource vs = largest_viscosity(c, s);
  double dt_visc = 1e300;  // no explicit viscous limit
  if (vs.nu > 0 && !p.visco_implicit) {
    dt_visc = p.visc_dt_coef * s.h * s.h / vs.nu;
    if (!(p.dt_ini > 0)) s.dt_ini = std::min(s.dt_ini, dt_visc);
    if (!(p.dt_min > 0)) s.dt_min = std::min(s.dt_min, p.coef_dt_min * dt_visc);
    check_viscous_step(c, s, vs, dt_visc);
  }
  check_step_limits(c, s, dt_visc);
  check_explicit_diffusion(c, s, dt_visc);
  check_density_limits(c, s);

  // Simulation domain: particle bounding box, modified by simulationdomain.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& q : s.pos) {
    const double x[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], x[a]);
      hi[a] = std::max(hi[a], x[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    const double ext = hi[a] - lo[a];
    s.domain.periodic[a] = p.periodic[a] ? 1 : 0;
    if (p.periodic[a]) {
      s.domain.min[a] = lo[a] - 0.5 * s.dp;
      s.domain.max[a] = hi[a] + 0.5 * s.dp;
    } else {
      s.domain.min[a] = bound_value(p.posmin[a], lo[a], ext);
      s.domain.max[a] = bound_value(p.posmax[a], hi[a], ext);
    }
  }
  if (s.dim == 2) {  // particles stay on their plane; a y-extent of one dp keeps them inside
    s.domain.min[1] = lo[1] - s.dp;
    s.domain.max[1] = hi[1] + s.dp;
    s.domain.periodic[1] = 0;
  }
  for (int a = 0; a < 3; ++a)
    if (!(s.domain.max[a] > s.domain.min[a]) && !(s.dim == 2 && a == 1))
      throw CaseError(c.file, p.domain_line, "simulationdomain", "posmax", "the simulation domain is empty along axis " + std::string(1, "xyz"[a]), "posmax > posmin");
  for (std::size_t i = 0; i < n; ++i) {
    const double x[3] = {s.pos[i].x, s.pos[i].y, s.pos[i].z};
    for (int a = 0; a < 3; ++a)
      if (x[a] < s.domain.min[a] || x[a] > s.domain.max[a])
        throw CaseError(c.file, p.domain_line, "simulationdomain", "posmin/posmax",
                        "particles were generated outside the simulation domain", "a domain that contains every particle");
  }
  return s;
}

std::string describe(const SimSetup& s) {
  std::ostringstream o;
  o << "case " << s.case_name << " (" << s.dim << "-D): " << s.pos.size() << " particles ("
    << s.count(kKindFluid) << " fluid, " << s.count(kKindFixedBound) << " fixed boundary, "
    << s.count(kKindMovingBound) << " moving boundary)\n"
    << "  dp=" << s.dp << " h=" << s.h << " hswl=" << s.hswl << " speedsystem=" << s.speedsystem
    << " c0=" << s.c0 << " B=" << s.b << " massfluid=" << s.massfluid << " massbound=" << s.massbound
    << " DtIni=" << s.dt_ini << " DtMin=" << s.dt_min << "\n"
    << "  domain [" << s.domain.min[0] << ", " << s.domain.min[1] << ", " << s.domain.min[2] << "] - ["
    << s.domain.max[0] << ", " << s.domain.max[1] << ", " << s.domain.max[2] << "]";
  if (s.params.visco_implicit) {
    const Parameters& p = s.params;
    o << "\n  implicit viscosity: CG, " << p.visco_implicit_precond;
    if (p.visco_implicit_precond == "chebyshev") o << " degree " << p.visco_implicit_precond_degree;
    o << ", tolerance " << p.visco_implicit_tol << ", at most " << p.visco_implicit_max_iter << " iterations, "
      << (p.visco_implicit_picard ? "Picard updates " + std::to_string(p.visco_implicit_picard) : std::string("viscosity lagged"));
  }
  if (s.has_fibres()) {
    o << "\n  fibre orientation: " << s.orient_particles << " fluid particles in " << s.fibres.size() << " mk(s), closure ";
    for (std::size_t k = 0; k < s.fibres.size(); ++k)
      o << (k ? ", " : "") << closure_name(Closure(s.fibres[k].closure)) << " (mk " << s.fibres[k].mkfluid << ")";
  }
  return o.str();
}

}  // namespace fsph
