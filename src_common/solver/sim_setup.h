// From a parsed case and its generated particles to everything a run starts from:
// derived constants (h, B, c0, masses, hswl: PHYSICS.md section 1), initial state, domain.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "case/case_def.h"
#include "case/generated_particles.h"
#include "core/sym_tensor.h"
#include "physics/particle_checks.h"
#include "physics/sph_params.h"

namespace fsph {

struct RunOverrides {
  double dp = 0;         // --dp
  double tmax = -1;      // --tmax
  double tout = -1;      // --tout
  long long max_steps = -1;
};

// The rheology of one fluid mk in SI units (dynamic viscosities), from nnphases and fibres.
struct PhaseLawSetup {
  int mkfluid = 0;
  double k = 0, n = 1, tau_y = 0, m = 0, mu_max = 0;  // HbpLaw: consistency, index, yield stress, exponent, cap
  double fibre_factor = 1;                            // Ghanbari & Karihaloo factor already in k
  int line = 0;                                       // the phase (or fibres) element, for refusals
};

// The fibre suspension of one fluid mk (execution/special/fibres): what the orientation needs.
struct FibreSetup {
  int mkfluid = 0;
  double aspectratio = 1, interaction = 0;
  int closure = 0;  // Closure (physics/closures.h)
  Sym3<double> initial{};
};

struct SimSetup {
  std::string case_name, case_file;
  int dim = 3;
  double dp = 0, h = 0, b = 0, c0 = 0, rho0 = 1000, gamma = 7, cfl = 0.2;
  double hswl = 0, speedsystem = 0, massfluid = 0, massbound = 0;
  Vec3d gravity{0, 0, 0};
  double dt_ini = 0, dt_min = 0;
  double time_max = 1, time_out = 0.01;
  long long max_steps = -1;
  Parameters params;
  int visco_kind = 1;  // ViscoKind actually run: ViscoTreatment, or 4/5 with non-Newtonian phases
  std::vector<PhaseLawSetup> phases;
  // Fibre orientation (PHYSICS.md section 3); all empty for a case without fibres.
  std::vector<FibreSetup> fibres;
  int orient_closure = -1;         // the closure all fibre mks share, or -1 when they differ
  std::size_t orient_particles = 0;  // fluid particles that carry an orientation tensor
  bool has_fibres() const { return !fibres.empty(); }
  // SymplecticSorts 1: how far a particle may leave its cell before the next predictor must sort
  // (0: it always sorts: shifting and implicit viscosity move particles past the bound the stepper
  // checks). A half step moves a particle by dt/2 |v| <= cfl h |v| / (2 c0): 0.1 cfl h holds every
  // speed up to 0.2 c0, twice weak compressibility's 0.1 c0.
  double cell_skin() const {
    const bool kept = params.step_algorithm == 2 && params.symplectic_sorts == 1 && params.shifting == 0 &&
                      params.visco_implicit == 0;
    return kept ? 0.1 * cfl * h : 0.0;
  }
  // NNViscousFirstMoment applies to the laminar non-Newtonian form only (physics/first_moment.h).
  bool first_moment_correction() const { return visco_kind == kViscoNnLaminar && params.nn_viscous_first_moment != 0; }
  // ViscoBoundPlasticSlipLength: the wall factor of the plastic part of a Bingham wall stress; -1: none
  // (the whole stress takes ViscoBoundFactor, physics/viscous_operator.h wall_viscosity).
  double wall_plastic_factor = -1;
  DomainBox domain{};
  std::vector<MotionObject> motions;
  // Initial state, boundary particles first.
  std::vector<Vec3d> pos, vel;
  std::vector<double> rho;
  std::vector<std::uint16_t> mk;
  std::vector<std::uint8_t> kind;
  std::vector<std::uint32_t> idp;
  std::vector<Sym3<double>> orient;  // runs with fibres: a per particle (zero where its mk has none)
  // --resume (solver/resume.h): the steps done before, and the dt the next Symplectic step starts from.
  struct Resumed {
    bool on = false;
    std::uint64_t step = 0;
    double dt = 0;
  } resumed;
  std::size_t count(std::uint8_t k) const;
};

SimSetup make_setup(const CaseDef& c, const GeneratedParticles& g, const RunOverrides& o);
// Human-readable summary of the derived constants (printed at start).
std::string describe(const SimSetup& s);

}  // namespace fsph
