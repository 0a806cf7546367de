// What the time loop needs from an engine (CPU or GPU). Host-side interface: engines own
// memory and run loops; every formula they apply comes from src_common/physics.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "io/snapshot.h"
#include "solver/implicit_stats.h"
#include "solver/profile.h"
#include "solver/sim_setup.h"

namespace fsph {

struct EngineCounters {
  std::uint64_t excluded_domain = 0, excluded_rho = 0, excluded_nonfinite = 0;
  std::uint64_t dt_clamped = 0;     // steps whose dt was raised to DtMin
  std::uint64_t dt_limit[4] = {};  // how often each DtLimit decided the step
  std::uint64_t orient_corrections = 0;  // runs with fibres: restore_orientation() corrections, all updates
  std::uint64_t orient_updates = 0;      // orientation updates per particle (1 a step Verlet, 2 Symplectic)
  ImplicitStats implicit;                // ViscoImplicit runs: solver totals
  std::uint64_t cells_kept = 0;  // SymplecticSorts 1: predictors that kept the last sort's cells
  std::uint64_t skin_sorts = 0;  // and those that sorted because a particle could have left its skin
  std::uint64_t excluded() const { return excluded_domain + excluded_rho + excluded_nonfinite; }
};

struct StepInfo {
  double dt;
  int limit;  // DtLimit
  bool solve_failed = false;  // an implicit viscous solve did not converge (counters().implicit.failure says why)
};

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;    // "cpu" or "gpu"
  virtual std::string device() const = 0;  // processor / GPU model
  // Advance the state from time t by one step; the engine chooses dt.
  virtual StepInfo step(double t) = 0;
  // Current particle state as a snapshot (copied to the host).
  virtual Snapshot snapshot(double t, std::uint64_t step) const = 0;
  virtual std::size_t active_particles() const = 0;
  virtual std::size_t fluid_particles() const = 0;
  virtual EngineCounters counters() const = 0;
  virtual double max_fluid_speed() = 0;  // m/s, over the fluid particles kept
  virtual double fluid_kinetic_energy() = 0;  // J, over the fluid particles kept
  virtual double bytes_per_particle() const = 0;
  virtual int cell_reach() const = 0;  // cells scanned on each side (cells of 2h / reach)
  virtual double cell_skin() const = 0;  // the grid's skin (SymplecticSorts 1 keeps cells within it; 0: none)
  // The dt the next Symplectic step starts from (computed by the last one): a snapshot keeps it for
  // resuming bit for bit. Verlet picks each dt from its own step: then the case's DtIni.
  virtual double next_dt() const = 0;
  // Time per loop body and phase (empty unless FIBERSPH_PROFILE is set).
  virtual std::vector<ProfileEntry> profile() const = 0;
};

struct EngineOptions {
  int threads = 0;         // CPU threads, 0 = OpenMP default
  int gpu_id = 0;
  bool double_precision = true;
};

}  // namespace fsph
