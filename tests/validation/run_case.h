// Runs a case in-process on the CPU engine into a fresh folder and returns its snapshots.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "cpu_engine.h"
#include "io/snapshot.h"
#include "solver/driver.h"

namespace fsph::test {

struct CaseRun {
  SimSetup setup;
  RunOutcome outcome;
  std::vector<Snapshot> snaps;
  EngineCounters counters;  // the engine's at the end
};

// A copy of xml_cases/<case_rel> (or of an absolute path) with `from` (which must occur) replaced by `to`, written to a
// per-process temporary file; returns its absolute path.
inline std::string edited_case(const std::string& case_rel, const std::string& from, const std::string& to,
                               const std::string& tag) {
  std::ifstream in(case_rel[0] == '/' ? case_rel : std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/" + case_rel);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / ("fibersph_" + tag + "_" + std::to_string(::getpid()) + "_Def.xml");
  std::ofstream(path) << s;
  return path.string();
}

inline CaseRun run_case(const std::string& case_rel, const RunOverrides& ov, const std::string& tag,
                        bool double_precision = true) {
  // A case of xml_cases/, or any case file by absolute path.
  const std::string file = case_rel[0] == '/' ? case_rel : std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/" + case_rel;
  // One folder per process: CTest may run validation tests in parallel.
  const std::string out =
      (std::filesystem::temp_directory_path() / ("fibersph_valid_" + tag + "_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(out);
  const CaseDef c = read_case(file);
  const GeneratedParticles g = generate_particles(c, ov.dp);
  CaseRun r;
  r.setup = make_setup(c, g, ov);
  EngineOptions eo;
  eo.double_precision = double_precision;
  eo.threads = 1;  // CTest runs tests in parallel: one thread each, or they oversubscribe the cores
  auto e = make_cpu_engine(r.setup, eo);
  RunContext ctx{out, double_precision ? "double" : "single", 0, true};
  r.outcome = run_simulation(r.setup, *e, ctx);
  r.counters = e->counters();
  for (const auto& f : list_snapshots(out)) r.snaps.push_back(read_snapshot(f));
  return r;
}

}  // namespace fsph::test
