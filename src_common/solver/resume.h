// Resuming a run from one of its snapshots (as DualSPHysics's -partbegin): the case is read and
// generated as for a new run, then the snapshot's particles replace the generated state. Symplectic
// runs continue bit for bit (the snapshot carries the next step's dt); a Verlet run restarts its
// leapfrog with an Euler step (SimSetup::resumed), an implicit one starts its solver from no guess.
#pragma once
#include <cstdint>
#include <string>

#include "solver/sim_setup.h"

namespace fsph {

struct ResumePoint {
  std::string snapshot;            // the file resumed from
  double time = 0;                 // s
  std::uint64_t step = 0;          // steps before it
  std::uint64_t next_number = 0;   // number of the next snapshot file
  double ke_peak = 0, ke_peak_t = 0;  // fluid kinetic energy peak so far (StopKineticRatio)
  std::size_t fluid_initial = 0;   // fluid particles the run started with (PartsOutMax)
  std::uint64_t excluded_domain = 0, excluded_rho = 0, excluded_nonfinite = 0;  // before the snapshot
};

// Replaces the state of s (a setup of the same case and dp) by the snapshot's, in the snapshot's
// particle order; particles missing from it (excluded before it) leave the run. Throws RunError
// naming the file and what does not match.
ResumePoint apply_resume(const std::string& path, SimSetup& s);

}  // namespace fsph
