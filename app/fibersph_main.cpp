// fibersph CASE_Def.xml OUTDIR [options]: generate the particles of a DualSPHysics case and run it.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "cpu_engine.h"
#include "gpu_entry.h"
#include "solver/driver.h"
#include "solver/resume.h"

namespace {

const char* kUsage =
    "usage: fibersph CASE_Def.xml OUTDIR [options]\n"
    "  -cpu                 run on the CPU (OpenMP) engine\n"
    "  -gpu[:id]            run on the CUDA engine, on GPU id (default 0)\n"
    "  --threads N          CPU threads (default: all cores)\n"
    "  --precision P        single | double (default: double on the CPU, single on the GPU)\n"
    "  --dp X               particle spacing, overriding the case's dp\n"
    "  --tmax T             simulated time, overriding TimeMax\n"
    "  --tout T             snapshot interval, overriding TimeOut\n"
    "  --max-steps N        stop after N steps\n"
    "  --quiet              no progress line\n"
    "  --resume SNAPSHOT    go on from a snapshot of this case (OUTDIR/part_NNNN.fsph of an earlier run),\n"
    "                       writing part_(NNNN+1)... to OUTDIR; give the same --dp, and --tmax to go further\n"
    "Output: OUTDIR/part_NNNN.fsph snapshots and OUTDIR/run.json; fibersph-vtk OUTDIR converts them.\n";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "fibersph: %s\n%s", msg.c_str(), kUsage);
  std::exit(2);
}

double number_arg(int& i, int argc, char** argv, const std::string& opt, bool positive = true) {
  if (i + 1 >= argc) usage_error(opt + " needs a value");
  const std::string v = argv[++i];
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(x == x)) usage_error(opt + " needs a number, got '" + v + "'");
  if (positive && !(x > 0)) usage_error(opt + " must be > 0, got '" + v + "'");
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fsph;
  std::string case_file, outdir, engine_cli, precision, resume;
  RunOverrides ov;
  EngineOptions eo;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") { std::printf("%s", kUsage); return 0; }
    else if (a == "-cpu") engine_cli = "cpu";
    else if (a == "-gpu" || a.rfind("-gpu:", 0) == 0) {
      engine_cli = "gpu";
      if (a.size() > 5) {
        char* end = nullptr;
        const long id = std::strtol(a.c_str() + 5, &end, 10);
        if (*end != '\0' || id < 0) usage_error("bad GPU id in '" + a + "'");
        eo.gpu_id = int(id);
      }
    } else if (a == "--threads") eo.threads = int(number_arg(i, argc, argv, a));
    else if (a == "--precision") {
      if (i + 1 >= argc) usage_error("--precision needs single or double");
      precision = argv[++i];
      if (precision != "single" && precision != "double") usage_error("--precision must be single or double");
    } else if (a == "--dp") ov.dp = number_arg(i, argc, argv, a);
    else if (a == "--tmax") ov.tmax = number_arg(i, argc, argv, a);
    else if (a == "--tout") ov.tout = number_arg(i, argc, argv, a);
    else if (a == "--max-steps") ov.max_steps = (long long)number_arg(i, argc, argv, a, false);
    else if (a == "--quiet") quiet = true;
    else if (a == "--resume") {
      if (i + 1 >= argc) usage_error("--resume needs a snapshot file");
      resume = argv[++i];
    }
    else if (!a.empty() && a[0] == '-') usage_error("unknown option '" + a + "'");
    else if (case_file.empty()) case_file = a;
    else if (outdir.empty()) outdir = a;
    else usage_error("unexpected argument '" + a + "'");
  }
  if (case_file.empty() || outdir.empty()) usage_error("a case file and an output folder are needed");
  try {
    CaseDef c = read_case(case_file);
    for (const auto& w : c.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::string engine = engine_cli.empty() ? c.params.engine : engine_cli;
    if (engine == "auto") engine = gpu_device_count() > 0 ? "gpu" : "cpu";
    if (precision.empty()) precision = engine == "gpu" ? "single" : "double";
    eo.double_precision = precision == "double";
    const GeneratedParticles g = generate_particles(c, ov.dp);
    SimSetup s = make_setup(c, g, ov);
    std::fprintf(stderr, "%s\n", describe(s).c_str());
    ResumePoint rp;
    if (!resume.empty()) {
      rp = apply_resume(resume, s);
      std::fprintf(stderr, "resuming from %s: t=%.6g s, step %llu, %zu particles\n", resume.c_str(), rp.time,
                   (unsigned long long)rp.step, s.pos.size());
    }
    std::unique_ptr<Engine> e = engine == "gpu" ? make_gpu_engine(s, eo) : make_cpu_engine(s, eo);
    std::fprintf(stderr, "engine %s on %s, %s precision\n", e->name().c_str(), e->device().c_str(), precision.c_str());
    RunContext ctx{outdir, precision, eo.threads, quiet, resume.empty() ? nullptr : &rp};
    const RunOutcome r = run_simulation(s, *e, ctx);
    std::fprintf(stderr, "%s: %llu steps, t=%.6g s, %.1f s wall; results in %s\n", r.status.c_str(),
                 (unsigned long long)r.steps, r.time, r.wall_s, outdir.c_str());
    return r.ok ? 0 : 3;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "case error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  }
}
