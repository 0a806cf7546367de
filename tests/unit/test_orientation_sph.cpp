// Fibre orientation carried by the SPH particles (PHYSICS.md section 3), in-process runs of
// xml_cases/fibre_shear2d_Def.xml on the CPU engine.
//
// Why this case: start-up plane Poiseuille flow between plates at z = 0 and z = H, driven from
// rest by a body force F. Its velocity gradient is known at every height and time from the
// series solution (Morris et al. 1997): L_xz(z, t) = du/dz, all other components zero; the
// particles keep their height (laminar flow). So the orientation of a particle at height z must
// equal the Folgar-Tucker ODE integrated (physics/ode_rk45.h, to 1e-10) along L(z, t) from the
// same initial state, with the same lambda, C_I and closure. The only differences are the SPH
// velocity field (20 dp across the gap: within 2 % of the series) and the time integration, so
// interior particles (at least 3 dp from the walls, outside the kernel support of the wall)
// agree to 3e-3 while the tensor itself moves by 0.45 over the run (accumulated strain 1.1 to
// 2.8 over the interior heights). The tolerance is 6e-3. Errors the test was checked to catch
// (each injected once): the transposed gradient dv_j/dx_i (off by 0.6; also checked in every
// run), the orientation not gathered in the cell sort (0.18), Verlet a- + dt instead of 2 dt
// (0.18), IBOF for every mk instead of the per-mk closure (0.11), C_I ignored (0.04).
// Second-order details (e.g. the predictor's dt/2) are below what a flow test can see; the
// point-solver tests of test_orientation.cpp cover the right-hand side itself.
// Three fluid layers: mk 0 (IBOF, C_I = 0.01, anisotropic start), mk 1 (no fibres: zeros and
// has_orient = 0), mk 2 (hybrid, C_I = 0, isotropic start); two closures in one run exercise
// the per-mk closure switch, the single-closure variants the compile-time closure.
#include <gtest/gtest.h>
#include <unistd.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/eigen_sym3.h"
#include "cpu_engine.h"
#include "io/snapshot.h"
#include "physics/closures.h"
#include "physics/ode_rk45.h"
#include "physics/orientation.h"
#include "solver/driver.h"
#include "test_files.h"

using namespace fsph;
namespace fs = std::filesystem;

namespace {

const std::string kCase = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/fibre_shear2d_Def.xml";
// The case's flow: body force, kinematic viscosity, gap, particle spacing.
constexpr double kF = 0.16, kNu = 1e-4, kH = 0.01, kDp = 0.0005;

using test::slurp;

// The case file with each edit (from -> to, each must occur once) applied.
std::string case_text(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string s = slurp(kCase);
  for (const auto& e : edits) {
    const auto p = s.find(e.first);
    EXPECT_NE(p, std::string::npos) << e.first;
    EXPECT_EQ(s.find(e.first, p + 1), std::string::npos) << e.first;
    if (p != std::string::npos) s.replace(p, e.first.size(), e.second);
  }
  return s;
}

struct SphRun {
  SimSetup setup;
  RunOutcome outcome;
  std::vector<Snapshot> snaps;
  nlohmann::json json;
  std::string outdir;
};

// Runs a case text on the CPU engine (one thread: these cases are a few hundred particles).
SphRun run_text(const std::string& xml, const std::string& tag, bool double_precision = true, RunOverrides ov = {}) {
  // One folder per process: CTest runs tests of this file in parallel processes.
  const fs::path dir = fs::temp_directory_path() / ("fibersph_orient_sph_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = (dir / "fibre_shear2d_Def.xml").string();
  std::ofstream(file) << xml;
  const CaseDef c = read_case(file);
  const GeneratedParticles g = generate_particles(c, ov.dp);
  SphRun r;
  r.setup = make_setup(c, g, ov);
  r.outdir = (dir / "out").string();
  const int threads = omp_get_max_threads();
  {
    EngineOptions eo;
    eo.double_precision = double_precision;
    eo.threads = 1;
    auto e = make_cpu_engine(r.setup, eo);
    RunContext ctx{r.outdir, double_precision ? "double" : "single", 1, true};
    r.outcome = run_simulation(r.setup, *e, ctx);
  }
  omp_set_num_threads(threads);
  for (const auto& f : list_snapshots(r.outdir)) r.snaps.push_back(read_snapshot(f));
  r.json = nlohmann::json::parse(slurp(r.outdir + "/run.json"));
  return r;
}

// du/dz of start-up Poiseuille flow between plates at z = 0 and H (derivative of the series).
double dudz(double z, double t) {
  double g = kF / (2 * kNu) * (kH - 2 * z);
  for (int n = 0; n < 400; ++n) {
    const double k = 2 * n + 1;
    const double decay = std::exp(-k * k * kPi * kPi * kNu * t / (kH * kH));
    if (decay < 1e-18) break;
    g -= 4 * kF * kH / (kNu * kPi * kPi * k * k) * std::cos(kPi * z * k / kH) * decay;
  }
  return g;
}

struct FibreRef {
  Closure closure;
  FolgarTuckerParams<double> ft;
  Sym3<double> a0;
};

// The Folgar-Tucker ODE at height z along L(z, t) from t = 0 to t1. transposed: L_zx instead
// of L_xz (the wrong convention dv_j/dx_i), to show that the comparison tells them apart.
Sym3<double> ode_orientation(const FibreRef& f, double z, double t1, bool transposed = false) {
  auto rhs = [&](double t, const std::array<double, 6>& y) {
    Mat3<double> l{};
    (transposed ? l.m[2][0] : l.m[0][2]) = dudz(z, t);
    const Sym3<double> r = folgar_tucker_rhs(f.closure, load_sym3(y.data()), l, f.ft);
    std::array<double, 6> out;
    store_sym3(r, out.data());
    return out;
  };
  std::array<double, 6> y0;
  store_sym3(f.a0, y0.data());
  Rk45Options o;
  o.rtol = o.atol = 1e-11;
  const auto res = rk45_integrate<6>(rhs, 0.0, y0, t1, o);
  EXPECT_TRUE(res.ok);
  return load_sym3(res.y.data());
}

FibreRef fibre_ref(const SimSetup& s, int mk) {
  for (const auto& f : s.fibres)
    if (f.mkfluid == mk) return {Closure(f.closure), FolgarTuckerParams<double>::make(f.aspectratio, f.interaction), f.initial};
  ADD_FAILURE() << "no fibres for mk " << mk;
  return {};
}

Sym3<double> orient_of(const Snapshot& s, std::size_t i) {
  const SnapshotField* o = s.find("orient");
  return {o->get(i, 0), o->get(i, 1), o->get(i, 2), o->get(i, 3), o->get(i, 4), o->get(i, 5)};
}

struct Comparison {
  double worst = 0;             // max over interior fibre particles and components of |a_sph - a_ode|
  double worst_transposed = 0;  // the same against the transposed-L solution (must be large)
  double moved = 0;             // max |a_ode(t) - a0|: how far the tensor has moved
  int particles = 0;
};

// Interior fibre particles (3 dp or more from both walls) of snapshot s against the ODE.
Comparison compare(const SphRun& r, const Snapshot& s) {
  Comparison c;
  const auto *pos = s.find("pos"), *kind = s.find("kind"), *mk = s.find("mk"), *has = s.find("has_orient");
  for (std::size_t i = 0; i < s.np; ++i) {
    if (kind->get(i) != kKindFluid || has->get(i) == 0) continue;
    const double z = pos->get(i, 2);
    if (z < 2.75 * kDp || z > kH - 2.75 * kDp) continue;
    const FibreRef f = fibre_ref(r.setup, int(mk->get(i)));
    const Sym3<double> a = orient_of(s, i), ref = ode_orientation(f, z, s.time),
                       wrong = ode_orientation(f, z, s.time, true);
    c.worst = std::max(c.worst, max_abs(a - ref));
    c.worst_transposed = std::max(c.worst_transposed, max_abs(a - wrong));
    c.moved = std::max(c.moved, max_abs(ref - f.a0));
    ++c.particles;
  }
  return c;
}

// Every fibre particle: trace 1, eigenvalues in [0, 1]; every other particle: zeros, has_orient 0.
void expect_physical(const SphRun& r, double tol) {
  for (const Snapshot& s : r.snaps) {
    const auto *kind = s.find("kind"), *mk = s.find("mk"), *has = s.find("has_orient");
    ASSERT_TRUE(s.find("orient") && has) << "t=" << s.time;
    EXPECT_EQ(s.find("orient")->ncomp, 6);
    for (std::size_t i = 0; i < s.np; ++i) {
      bool fibre = false;
      for (const auto& f : r.setup.fibres) fibre |= kind->get(i) == kKindFluid && mk->get(i) == f.mkfluid;
      ASSERT_EQ(has->get(i), fibre ? 1.0 : 0.0) << "particle " << i << " t=" << s.time;
      const Sym3<double> a = orient_of(s, i);
      if (!fibre) {
        EXPECT_EQ(max_abs(a), 0.0) << "particle " << i;
        continue;
      }
      EXPECT_NEAR(trace(a), 1.0, tol) << "particle " << i << " t=" << s.time;
      const EigenSym3 e = eigen_sym3(a);
      EXPECT_GE(e.w[2], -tol) << "particle " << i << " t=" << s.time;
      EXPECT_LE(e.w[0], 1.0 + tol) << "particle " << i << " t=" << s.time;
    }
  }
}

// Largest allowed |a_sph - a_ode| over the components of interior particles: 1.5 % of how far
// the tensor moves (0.4-0.45 by t = 0.6 s), the size the 1-2 % error of the SPH velocity field
// at 20 dp across the gap explains (observed: 3.0e-3 Symplectic, 2.0e-3 Verlet). A transposed L
// is off by 0.6, an orientation left behind by the cell sort by 3e-2 or more.
constexpr double kTol = 6e-3;

// The case as it is (Symplectic, two closures), run once for the tests that read it.
const SphRun& base_run() {
  static const SphRun r = run_text(case_text({}), "base");
  return r;
}

// Every snapshot after 0.05 s: interior fibre particles within kTol of the ODE, and (once the
// flow has moved the tensor) a comparison that tells L from its transpose.
void expect_matches_ode(const SphRun& r, const char* label) {
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  ASSERT_GE(r.snaps.size(), 6u);
  for (const Snapshot& s : r.snaps) {
    if (s.time < 0.05) continue;
    const Comparison c = compare(r, s);
    std::printf("%s t=%.3f s: %d interior fibre particles, max |a - a_ode| = %.2e (tensor moved %.3f; "
                "transposed L would be off by %.3f)\n", label, s.time, c.particles, c.worst, c.moved, c.worst_transposed);
    EXPECT_EQ(c.particles, 120);  // 5 interior layers of 12 in each fibre mk
    EXPECT_LT(c.worst, kTol) << "t=" << s.time;
    if (s.time > 0.25) {
      EXPECT_GT(c.moved, 20 * kTol) << "the flow must move the tensor well beyond the tolerance";
      EXPECT_GT(c.worst_transposed, 5 * kTol) << "the comparison must tell L from L^T";
    }
  }
}

}  // namespace

// (1) SPH orientation = the ODE along the analytic velocity gradient; Symplectic, uncorrected
// velocity gradient, two closures (run-time switch per mk).
TEST(OrientationSph, SymplecticMatchesPointSolverInPoiseuille) {
  const SphRun& r = base_run();
  expect_matches_ode(r, "symplectic");
  EXPECT_EQ(r.json["orientation"]["closure"], "per-mk");
  EXPECT_EQ(r.json["orientation"]["closure_dispatch"], "run-time (per mk)");
}

// (1) Verlet (Euler step every VerletSteps), corrected velocity gradient (fluid neighbours
// only), one closure for both mks (compile-time closure).
TEST(OrientationSph, VerletCorrectedGradientMatchesPointSolver) {
  // Leapfrog velocity is unstable for viscosity-dominated flow near the viscous time-step limit
  // (at the automatic dt and VerletSteps 40 the flow errs by more than its peak velocity here):
  // a fixed dt of a third of that limit and an Euler step every 10 steps keep the flow within
  // 2 % of the series.
  const SphRun r = run_text(case_text({{R"(key="StepAlgorithm" value="2")", R"(key="StepAlgorithm" value="1")"},
                                    {R"(key="VerletSteps" value="40")", R"(key="VerletSteps" value="10")"},
                                    {R"(key="DtFixed" value="0")", R"(key="DtFixed" value="0.0002")"},
                                    {R"(key="VelocityGradientCorrection" value="0")", R"(key="VelocityGradientCorrection" value="1")"},
                                    {R"(<closure value="hybrid" />)", R"(<closure value="ibof" />)"}}),
                         "verlet");
  expect_matches_ode(r, "verlet");
  EXPECT_EQ(r.json["orientation"]["closure"], "ibof");
  EXPECT_EQ(r.json["orientation"]["closure_dispatch"], "compile-time");
  EXPECT_EQ(r.json["orientation"]["velocity_gradient_correction"], true);
}

// (2) tr(a) = 1 and eigenvalues in [0, 1] for every fibre particle of every snapshot, zeros and
// has_orient = 0 elsewhere, and the correction count in run.json: none in this smooth flow.
TEST(OrientationSph, StaysPhysicalAndReportsCorrections) {
  const SphRun& r = base_run();
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  expect_physical(r, 1e-12);
  const auto& o = r.json.at("orientation");
  EXPECT_EQ(o.at("particles").get<std::size_t>(), r.setup.orient_particles);
  EXPECT_EQ(r.setup.orient_particles, 2u * 12u * 7u);  // mk 0 and mk 2: 7 layers of 12
  EXPECT_EQ(o.at("corrections").get<std::uint64_t>(), 0u);
  EXPECT_EQ(o.at("updates").get<std::uint64_t>(), 2 * r.json.at("steps").get<std::uint64_t>());  // predictor + corrector
  ASSERT_EQ(o.at("mks").size(), 2u);
  EXPECT_EQ(o["mks"][0]["closure"], "ibof");
  EXPECT_EQ(o["mks"][1]["closure"], "hybrid");
}

// (2) A state the closure cannot keep physical: the linear closure is exact only near the
// isotropic state, and on fibres all aligned along z in shear it drives the smallest eigenvalue
// below zero. Every such step is corrected (restore_orientation), counted, and the result stays
// an orientation tensor; also in single precision, where the correction threshold is 1e-5.
TEST(OrientationSph, CorrectionsAreAppliedAndCounted) {
  const std::vector<std::pair<std::string, std::string>> edits = {
      {R"(<closure value="ibof" />)", R"(<closure value="linear" />)"},
      {R"(<closure value="hybrid" />)", R"(<closure value="linear" />)"},
      {R"(<initial value="0.3 0.2 0.5 0 0.1 0" />)", R"(<initial value="0 0 1 0 0 0" />)"},
      {R"(<initial value="isotropic" />)", R"(<initial value="1 0 0 0 0 0" />)"},
      {R"(key="TimeMax" value="0.6")", R"(key="TimeMax" value="0.2")"}};
  // The point solver first: the linear closure does leave the physical set here.
  Sym3<double> a = sym3_outer(0.0, 0.0, 1.0);
  Mat3<double> l{};
  l.m[0][2] = 2.0;
  const auto ft = FolgarTuckerParams<double>::make(10, 0.01);
  double wmin = 1;
  for (int k = 0; k < 200; ++k) {
    a = a + 0.001 * folgar_tucker_rhs<Closure::linear>(a, l, ft);
    wmin = std::min(wmin, eigen_sym3(a).w[2]);
  }
  ASSERT_LT(wmin, -1e-4) << "the linear closure was expected to leave the physical set";

  for (bool dbl : {true, false}) {
    const SphRun r = run_text(case_text(edits), dbl ? "corrections" : "corrections_single", dbl);
    ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
    expect_physical(r, dbl ? 1e-12 : 2e-5);
    const auto& o = r.json.at("orientation");
    const auto n = o.at("corrections").get<std::uint64_t>();
    std::printf("linear closure, aligned start (%s): %llu corrections in %llu updates of %zu particles\n",
                dbl ? "double" : "single", (unsigned long long)n, (unsigned long long)o.at("updates").get<std::uint64_t>(),
                r.setup.orient_particles);
    EXPECT_GT(n, 0u);
    EXPECT_LE(n, o.at("updates").get<std::uint64_t>() * r.setup.orient_particles);
    EXPECT_EQ(o.at("closure"), "linear");
  }
}

// The converter's derived orientation columns on a real run: eigenvalues largest first summing
// to 1, alignment = the largest, zeros where has_orient = 0.
TEST(OrientationSph, CsvHasEigenColumns) {
  const SphRun r = run_text(case_text({{R"(key="TimeMax" value="0.6")", R"(key="TimeMax" value="0.1")"}}), "csv");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const std::string tool = std::string(FIBERSPH_BIN_DIR) + "/fibersph-vtk";
  ASSERT_TRUE(fs::exists(tool)) << tool;
  const std::string cmd = "'" + tool + "' '" + r.outdir + "' --csv --first 1 --last 1 > '" + r.outdir + "/tool.log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(r.outdir + "/tool.log");
  std::istringstream in(slurp(r.outdir + "/csv/part_0001.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::string cur;
    std::istringstream is(s);
    while (std::getline(is, cur, ',')) v.push_back(cur);
    return v;
  };
  const auto head = split(line);
  auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return int(k);
    ADD_FAILURE() << "no column " << name << " in " << line;
    return 0;
  };
  EXPECT_NE(line.find("a11,a22,a33,a12,a13,a23,a1,a2,a3,px,py,pz,alignment"), std::string::npos) << line;
  const int a1 = col("a1"), a2 = col("a2"), a3 = col("a3"), px = col("px"), al = col("alignment"), ho = col("has_orient");
  int rows = 0, fibre_rows = 0;
  while (std::getline(in, line)) {
    const auto v = split(line);
    ASSERT_EQ(v.size(), head.size());
    auto num = [&](int k) { return std::strtod(v[std::size_t(k)].c_str(), nullptr); };
    ++rows;
    if (num(ho) == 0) {
      for (int k = a1; k <= al; ++k) EXPECT_EQ(num(k), 0.0) << line;
      continue;
    }
    ++fibre_rows;
    EXPECT_GE(num(a1), num(a2));
    EXPECT_GE(num(a2), num(a3));
    EXPECT_NEAR(num(a1) + num(a2) + num(a3), 1.0, 1e-9);
    EXPECT_EQ(num(al), num(a1));
    const double p2 = num(px) * num(px) + num(px + 1) * num(px + 1) + num(px + 2) * num(px + 2);
    EXPECT_NEAR(p2, 1.0, 1e-9);
  }
  EXPECT_EQ(rows, 300);
  EXPECT_EQ(std::size_t(fibre_rows), r.setup.orient_particles);
}

// (3) A case without fibres: no orientation state, field or report.
TEST(OrientationSph, NoFibresNoOrientField) {
  RunOverrides ov;
  ov.max_steps = 3;
  const SphRun r = run_text(slurp(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/poiseuille2d_Def.xml"), "nofibres", true, ov);
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  EXPECT_FALSE(r.setup.has_fibres());
  EXPECT_TRUE(r.setup.orient.empty());
  ASSERT_GE(r.snaps.size(), 2u);
  for (const Snapshot& s : r.snaps) {
    EXPECT_EQ(s.find("orient"), nullptr);
    EXPECT_EQ(s.find("has_orient"), nullptr);
  }
  EXPECT_FALSE(r.json.contains("orientation"));
}
