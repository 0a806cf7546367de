// The time loop shared by both engines: snapshots every TimeOut, progress line, run.json,
// and a clear stop (with every snapshot kept) when a run diverges or is interrupted.
#pragma once
#include <string>

#include "solver/engine.h"
#include "solver/resume.h"
#include "solver/sim_setup.h"

namespace fsph {

struct RunContext {
  std::string outdir;
  std::string precision;  // "single" | "double"
  int threads = 0;
  bool quiet = false;
  const ResumePoint* resume = nullptr;  // --resume: the run goes on from this snapshot (solver/resume.h)
};

struct RunOutcome {
  std::string status;  // "completed" or the reason it stopped
  bool ok = false;
  std::uint64_t steps = 0;
  double time = 0;
  double wall_s = 0;
};

RunOutcome run_simulation(const SimSetup& s, Engine& e, const RunContext& ctx);

}  // namespace fsph
