// Numerical and physical parameters at and beyond the ends of their useful range (issue 8; the
// rheology and the fibre orientation have their own extremes files, see extremes_run.h). Each value
// runs finite and bounded, or is refused up front with a message naming the limit and why; where an
// accepted value still loses particles, the loss is counted (run.json `excluded`), never silent.
// Cases: xml_cases/tank_at_rest2d_Def.xml as it is (0.5 m of water at rest, 1.6 k particles) and
// cut to a dam-break column (fluid 0.3 x 0.5 m in the 1 m tank, 750 particles), 300 steps unless
// said, one thread. Bounded: every value finite, no fluid particle excluded, no step clamped to
// DtMin, the fastest particle below 1.5 x 2 sqrt(g H) (Ritter's dam-break front; 0.05 sqrt(g H) for
// the tank at rest), and |rho / rho0 - 1| below 10 g H / c0^2, twice the compression of the largest
// pressure rho (g H + v^2) with v = 2 sqrt(g H). The limits refused are explained in
// src_common/solver/sim_setup.cpp and src_common/case/case_parameters.cpp.
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/eigen_sym3.h"
#include "core/sym_tensor.h"
#include "extremes_run.h"

using namespace fsph;

namespace {

using Edits = std::vector<std::pair<std::string, std::string>>;
using Edit = std::pair<std::string, std::string>;
constexpr double kH = 0.5;  // water depth of both layouts, m

// <parameter key=K value=OLD> of the tank case set to V; a parameter it lacks; a constant.
Edit set(const std::string& key, const std::string& old, const std::string& v) {
  return {"key=\"" + key + "\" value=\"" + old + "\"", "key=\"" + key + "\" value=\"" + v + "\""};
}
Edit add(const std::string& key, const std::string& v) {
  return {"</parameters>", "<parameter key=\"" + key + "\" value=\"" + v + "\" /></parameters>"};
}
Edit constant(const std::string& name, const std::string& old, const std::string& v) {
  return {"<" + name + " value=\"" + old + "\"", "<" + name + " value=\"" + v + "\""};
}
Edit cfl(const std::string& v) { return {R"(<cflnumber value="0.2" />)", "<cflnumber value=\"" + v + "\" />"}; }
Edit gravity(const std::string& x, const std::string& z) {
  return {R"(<gravity x="0" y="0" z="-9.81")", "<gravity x=\"" + x + "\" y=\"0\" z=\"" + z + "\""};
}
const Edit kVerlet = set("StepAlgorithm", "2", "1"), kLaminar = set("ViscoTreatment", "1", "3");
const Edit kNoDdt = set("DensityDT", "2", "0");

enum Layout { kColumn, kTank };

std::string case_text(const Edits& e, Layout layout) {
  std::string t = test::read_text(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/tank_at_rest2d_Def.xml");
  if (layout == kColumn) t = test::edit(t, {{R"(<size x="1.0" y="0" z="0.5" />)", R"(<size x="0.3" y="0" z="0.5" />)"}});
  return test::edit(t, e);
}

std::string tag_of(const std::string& label) {
  std::string t;
  for (char c : label) t += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return "num_" + t.substr(0, 60);
}

struct Outcome {
  test::ExtremeRun run;
  test::FluidSeen seen;
  std::uint64_t excluded = 0;
  std::size_t fluid0 = 0;
};

Outcome run(const std::string& label, const Edits& e, long long steps = 300, Layout layout = kColumn, double dp = 0) {
  RunOverrides ov;
  ov.max_steps = steps;
  ov.dp = dp;
  const auto t0 = std::chrono::steady_clock::now();
  Outcome o;
  o.run = test::run_file(test::write_case(case_text(e, layout), tag_of(label)), ov);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.seen = test::fluid_seen(o.run);
  o.excluded = o.run.json.at("excluded").at("total");
  o.fluid0 = o.run.setup.count(kKindFluid);
  std::printf("[extremes] %s: %llu steps to t = %.3g s, max speed %.3g m/s, max |rho/rho0 - 1| %.3g, excluded %llu of "
              "%zu, %.1f s: %s\n",
              label.c_str(), (unsigned long long)o.run.outcome.steps, o.run.outcome.time, o.seen.vmax, o.seen.drho,
              (unsigned long long)o.excluded, o.fluid0, wall, o.run.outcome.status.c_str());
  return o;
}

// Finite and bounded (header); rho_slack widens the density bound where a row says why.
void expect_bounded(const Outcome& o, Layout layout = kColumn, double rho_slack = 1) {
  const SimSetup& s = o.run.setup;
  const double g = std::sqrt(norm2(s.gravity));
  EXPECT_TRUE(o.run.outcome.ok) << o.run.outcome.status;
  if (s.max_steps >= 0) {
    EXPECT_EQ(o.run.outcome.steps, std::uint64_t(s.max_steps)) << o.run.outcome.status;
  }
  EXPECT_TRUE(o.seen.finite);
  EXPECT_EQ(o.excluded, 0u);
  EXPECT_EQ(o.seen.fluid_at_end, o.fluid0);
  EXPECT_EQ(o.run.json.at("dt").at("clamped_to_dtmin").get<std::uint64_t>(), 0u);
  EXPECT_LE(o.seen.vmax, (layout == kColumn ? 3.0 : 0.05) * std::sqrt(g * kH));
  EXPECT_LE(o.seen.drho, rho_slack * 10 * g * kH / (s.c0 * s.c0));
}

// Accepted and unstable there, but every particle lost is counted: none vanishes silently.
void expect_counted(const Outcome& o) {
  EXPECT_TRUE(o.seen.finite);
  EXPECT_GT(o.excluded, 0u) << "no longer loses particles: the extremes table in docs/speed-accuracy.md is out of date";
  EXPECT_EQ(o.seen.fluid_at_end + o.excluded, o.fluid0);
  if (double(o.excluded) > 0.01 * double(o.fluid0)) {  // the driver's threshold for saying so
    EXPECT_NE(o.run.outcome.status.find("; but " + std::to_string(o.excluded) + " of " + std::to_string(o.fluid0) +
                                        " fluid particles excluded"), std::string::npos) << o.run.outcome.status;
  }
}

// The message of the up-front refusal; each of `parts` must be in it.
void expect_refused(const std::string& label, const Edits& e, const std::vector<std::string>& parts,
                    Layout layout = kColumn, double dp = 0) {
  RunOverrides ov;
  ov.dp = dp;
  const std::string msg = test::refusal_of(test::write_case(case_text(e, layout), tag_of(label)), ov);
  std::printf("[extremes] %s: refused: %s\n", label.c_str(), msg.c_str());
  ASSERT_FALSE(msg.empty()) << label << " was accepted";
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  EXPECT_EQ(msg.find("_Def.xml:0:"), std::string::npos) << "no line named: " << msg;
}

}  // namespace

// cflnumber: below CoefDtMin every step would be DtMin's; 1 is the edge (15 x the density error
// of 0.2, hence the wider density bound; without density diffusion it is unstable); above 1 refused.
TEST(Validation, ExtremesCflNumber) {
  expect_refused("cflnumber 1e-4", {cfl("1e-4")},
                 {"cflnumber = 0.0001 limits every step to", "every step would be clamped up to DtMin", "cflnumber >= 0.05"});
  const Outcome low = run("cflnumber 0.06 (just above CoefDtMin)", {cfl("0.06")});
  expect_bounded(low);
  const Outcome one = run("cflnumber 1", {cfl("1")});
  expect_bounded(one, kColumn, 2);
  // Accepted but less accurate above 0.8 (the CFL study): run.json says so, and only there.
  EXPECT_EQ(low.run.json.at("approximations").dump().find("cflnumber"), std::string::npos);
  EXPECT_NE(one.run.json.at("approximations").dump().find("cflnumber 1 above 0.8"), std::string::npos)
      << one.run.json.at("approximations").dump();
  expect_counted(run("cflnumber 1, DensityDT 0", {cfl("1"), kNoDdt}, 1500));
  expect_refused("cflnumber 1.01", {cfl("1.01")}, {"cflnumber is out of range", "0 < cflnumber <= 1"});
  // Verlet: with density diffusion refused above about 0.2 (ExtremesDensityDiffusion); without
  // it the acoustic limit lies between 0.5 (its density noise 6 %, 20 x Symplectic's) and 0.7.
  expect_bounded(run("Verlet, DensityDT 0, cflnumber 0.5", {kVerlet, kNoDdt, cfl("0.5")}, 1000), kColumn, 3);
  expect_counted(run("Verlet, DensityDT 0, cflnumber 0.7", {kVerlet, kNoDdt, cfl("0.7")}, 2000));
}

// h = coefh sqrt(2) dp: below dp the particles do not hold each other apart; coefh 3 only costs.
TEST(Validation, ExtremesSmoothingLength) {
  expect_refused("coefh 0.3", {constant("coefh", "1.2", "0.3")}, {"<coefh>", "is below dp", "coefh >= 0.708 in 2-D"});
  expect_refused("hdp 0.5", {{R"(<coefh value="1.2" comment="h = coefh sqrt(2 dp^2) in 2-D" />)", R"(<hdp value="0.5" />)"}},
                 {"<hdp>", "is below dp"});
  expect_bounded(run("coefh 0.708 (h = dp)", {constant("coefh", "1.2", "0.708")}));
  expect_bounded(run("coefh 3", {constant("coefh", "1.2", "3")}, 100));
}

// Speed of sound and gravity: c0 = coefsound sqrt(g hswl).
TEST(Validation, ExtremesSpeedOfSoundAndGravity) {
  expect_refused("coefsound 1", {constant("coefsound", "20", "1")},
                 {"initial fluid densities", "hydrostatic", "outside [RhopOutMin, RhopOutMax] = [700, 1300]", "larger coefsound"});
  expect_bounded(run("coefsound 3", {constant("coefsound", "20", "3")}));
  expect_bounded(run("coefsound 1000", {constant("coefsound", "20", "1000")}));
  expect_refused("gravity 0", {gravity("0", "0")}, {"<speedsound>", "the speed of sound is zero"});
  const Edit c20 = {R"(<speedsound value="0" auto="true" />)", R"(<speedsound value="20" auto="false" />)"};
  const Outcome still = run("gravity 0, speedsound 20", {gravity("0", "0"), c20}, 300, kTank);
  expect_bounded(still, kTank);
  EXPECT_EQ(still.seen.vmax, 0.0);  // nothing drives the water: it must not move at all
  expect_bounded(run("gravity 1000", {gravity("0", "-1000")}));
  expect_bounded(run("gravity along x (9.81)", {gravity("9.81", "0")}));
  expect_bounded(run("gamma 1", {constant("gamma", "7", "1")}));
}

// rhop0: the flow cannot depend on it (masses, B and pressure scale with it); RhopOut* must follow.
TEST(Validation, ExtremesReferenceDensity) {
  expect_refused("rhop0 1, RhopOut 700..1300", {constant("rhop0", "1000", "1")},
                 {"rhop0 = 1,", "outside [RhopOutMin, RhopOutMax] = [700, 1300]", "would be excluded at the first step"});
  const Outcome ref = run("rhop0 1000", {});
  for (const char* rho0 : {"1", "1e5"}) {
    const double r = std::stod(rho0);
    char lo[32], hi[32];
    std::snprintf(lo, sizeof lo, "%g", 0.7 * r);
    std::snprintf(hi, sizeof hi, "%g", 1.3 * r);
    const Outcome o = run(std::string("rhop0 ") + rho0 + ", RhopOut 0.7..1.3 rhop0",
                          {constant("rhop0", "1000", rho0), set("RhopOutMin", "700", lo), set("RhopOutMax", "1300", hi)});
    expect_bounded(o);
    EXPECT_NEAR(o.seen.vmax, ref.seen.vmax, 1e-9 * ref.seen.vmax) << rho0;
    EXPECT_NEAR(o.seen.drho, ref.seen.drho, 1e-9) << rho0;
  }
}

// Density diffusion: explicit, so refused once its fastest mode outgrows the step (sim_setup.cpp);
// with Verlet the limit depends on VerletSteps.
TEST(Validation, ExtremesDensityDiffusion) {
  expect_bounded(run("DensityDT 0", {set("DensityDT", "2", "0")}));
  expect_bounded(run("DensityDTvalue 0", {set("DensityDTvalue", "0.1", "0")}));
  expect_bounded(run("DensityDTvalue 1", {set("DensityDTvalue", "0.1", "1")}, 600));
  expect_refused("DensityDTvalue 2", {set("DensityDTvalue", "0.1", "2")},
                 {"DensityDTvalue = 2 with steps up to", "lambda dt > 2 (here 2.4)", "DensityDTvalue <= 1.67"});
  expect_refused("DensityDTvalue 2, DensityDT 1 (Molteni)", {set("DensityDTvalue", "0.1", "2"), set("DensityDT", "2", "1")},
                 {"density diffusion"});
  expect_bounded(run("Verlet, DensityDTvalue 0.1", {kVerlet}, 1000));
  expect_refused("Verlet, DensityDTvalue 0.15", {kVerlet, set("DensityDTvalue", "0.1", "0.15")},
                 {"StepAlgorithm 1 (Verlet), VerletSteps = 40", "per Euler cycle (limit 0.5)", "or VerletSteps <= "});
  expect_bounded(run("Verlet, DensityDTvalue 0.15, VerletSteps 20",
                     {kVerlet, set("DensityDTvalue", "0.1", "0.15"), set("VerletSteps", "40", "20")}, 1000));
  expect_refused("Verlet, DensityDTvalue 0.1, cflnumber 0.3", {kVerlet, cfl("0.3")}, {"DensityDTvalue = 0.1 with StepAlgorithm 1"});
}

// Monaghan's artificial viscosity alpha (Visco with ViscoTreatment 1) and its wall factor.
TEST(Validation, ExtremesArtificialViscosity) {
  expect_bounded(run("Visco (alpha) 0", {set("Visco", "0.1", "0")}));
  expect_bounded(run("Visco (alpha) 5", {set("Visco", "0.1", "5")}, 600));
  expect_refused("Visco (alpha) 10", {set("Visco", "0.1", "10")},
                 {"Visco = 10 with steps up to", "artificial viscosity", "grows once lambda dt > 1", "Visco <= 5"});
  expect_bounded(run("ViscoBoundFactor 0", {set("ViscoBoundFactor", "1", "0")}));
  expect_refused("ViscoBoundFactor 1000", {set("ViscoBoundFactor", "1", "1000")},
                 {"x ViscoBoundFactor 1e+03 at walls", "Visco <= 0.005"});
  expect_bounded(run("Verlet, Visco (alpha) 0.5", {kVerlet, set("Visco", "0.1", "0.5"), kNoDdt}, 1000));
  expect_refused("Verlet, Visco (alpha) 1", {kVerlet, set("Visco", "0.1", "1"), kNoDdt},
                 {"Visco = 1 with StepAlgorithm 1 (Verlet)", "VerletSteps <= "});
  expect_refused("VerletSteps 1e9", {kVerlet, set("VerletSteps", "40", "1000000000")}, {"VerletSteps = 1000000000"});
  expect_bounded(run("VerletSteps 1", {kVerlet, set("VerletSteps", "40", "1")}, 600));
  expect_bounded(run("Kernel 1 (cubic spline)", {set("Kernel", "2", "1")}));
}

// Laminar viscosity, explicit (its own time-step limit) and implicit.
TEST(Validation, ExtremesLaminarViscosity) {
  expect_bounded(run("ViscoTreatment 3, Visco 0", {kLaminar, set("Visco", "0.1", "0")}));
  const Outcome honey = run("ViscoTreatment 3, Visco 1e4 m^2/s", {kLaminar, set("Visco", "0.1", "1e4")});
  expect_bounded(honey);
  EXPECT_EQ(honey.run.json.at("dt").at("limited_by").at("viscous").get<std::uint64_t>(), 300u);
  expect_refused("ViscoTreatment 3, Visco 1e6 m^2/s", {kLaminar, set("Visco", "0.1", "1e6")},
                 {"TimeMax = 1 s would take", "more than the 1e+09 steps"});
  const Edit implicit = add("ViscoImplicit", "1");
  expect_bounded(run("Visco 1e4 m^2/s, ViscoImplicit 1", {kLaminar, set("Visco", "0.1", "1e4"), implicit}, 100));
}

// The implicit viscous solve at its extremes: never continues unconverged.
TEST(Validation, ExtremesImplicitSolver) {
  const Edits base = {kLaminar, set("Visco", "0.1", "1"), add("ViscoImplicit", "1")};
  auto with = [&](Edits more) {
    Edits e = base;
    e.insert(e.end(), more.begin(), more.end());
    return e;
  };
  const Outcome one = run("ViscoImplicitMaxIter 1", with({add("ViscoImplicitMaxIter", "1")}));
  EXPECT_FALSE(one.run.outcome.ok);
  EXPECT_EQ(one.run.outcome.steps, 0u);
  EXPECT_NE(one.run.outcome.status.find("did not converge: 1 iterations (ViscoImplicitMaxIter)"), std::string::npos)
      << one.run.outcome.status;
  const Outcome tight = run("ViscoImplicitTolerance 1e-15", with({add("ViscoImplicitTolerance", "1e-15")}), 50);
  expect_bounded(tight);
  // reached to round-off (run.json recomputes the residual from the solved velocities)
  EXPECT_LE(tight.run.json.at("implicit_viscosity").at("residual_reached").at("max").get<double>(), 2e-15);
  expect_bounded(run("ViscoImplicitTolerance 0.9", with({add("ViscoImplicitTolerance", "0.9")})));
  expect_bounded(run("ViscoImplicitPicard 100", with({add("ViscoImplicitPicard", "100")}), 50));
  expect_bounded(run("ViscoImplicitPrecond chebyshev, degree 32",
                     with({add("ViscoImplicitPrecond", "chebyshev"), add("ViscoImplicitPrecondDegree", "32")}), 50));
}

// DtIni, DtMin, CoefDtMin, DtFixed, TimeMax, TimeOut.
TEST(Validation, ExtremesTimeStepControls) {
  expect_refused("DtIni 1 s", {set("DtIni", "0", "1")}, {"DtIni = 1 s exceeds h/c0 = 0.000766 s", "DtIni <= 0.000766 s"});
  expect_bounded(run("DtIni 7.6e-4 s (h/c0)", {set("DtIni", "0", "7.6e-4")}));
  expect_refused("DtMin 1e-3 s", {set("DtMin", "0", "1e-3")}, {"DtMin = 0.001 s exceeds h/c0", "acoustically unstable"});
  expect_refused("CoefDtMin 10", {set("CoefDtMin", "0.05", "10")}, {"CoefDtMin x h/c0 = DtMin", "CoefDtMin <= 1"});
  expect_refused("CoefDtMin 1", {set("CoefDtMin", "0.05", "1")}, {"every step would be clamped up to DtMin"});
  // At the limits accepted (every step at h/c0) without density diffusion: unstable, and the
  // diagnosis names the DtMin clamp that set the step (it used to name the limit it overrode).
  const Outcome at_limit = run("CoefDtMin 1, cflnumber 1, DensityDT 0, Visco 0",
                               {set("CoefDtMin", "0.05", "1"), cfl("1"), kNoDdt, set("Visco", "0.1", "0")}, 1000);
  EXPECT_FALSE(at_limit.run.outcome.ok);
  EXPECT_NE(at_limit.run.outcome.status.find("faster than the speed of sound"), std::string::npos) << at_limit.run.outcome.status;
  EXPECT_NE(at_limit.run.outcome.status.find("decided by the DtMin limit"), std::string::npos) << at_limit.run.outcome.status;
  expect_bounded(run("DtFixed 1e-9 s", {set("DtFixed", "0", "1e-9")}));
  const Outcome once = run("TimeMax 1e-9 s", {set("TimeMax", "1.0", "1e-9")}, -1);
  EXPECT_TRUE(once.run.outcome.ok) << once.run.outcome.status;
  EXPECT_EQ(once.run.outcome.steps, 1u);  // one step, not zero: it ends past TimeMax (no step is cut short)
  EXPECT_EQ(once.run.snaps.size(), 2u);
  const Outcome every = run("TimeOut 1e-9 s", {set("TimeOut", "0.1", "1e-9")}, 50);
  expect_bounded(every);
  EXPECT_EQ(every.run.snaps.size(), 51u);  // a snapshot after every step
  const Outcome ends = run("TimeOut 100 s > TimeMax", {set("TimeOut", "0.1", "100")}, 50);
  expect_bounded(ends);
  EXPECT_EQ(ends.run.snaps.size(), 2u);  // the start and the last state
}

// dp against the domain: two particles across the column, and a lattice too large to allocate.
TEST(Validation, ExtremesParticleSpacing) {
  expect_refused("dp 1e-6 m", {}, {"<definition> attribute 'dp'", "more than 4e9 grid points"}, kTank, 1e-6);
  const Outcome one = run("dp 0.25 m (the column is 2 x 2 particles)", {}, 300, kColumn, 0.25);
  expect_bounded(one);
  EXPECT_LE(one.fluid0, 4u);
  expect_bounded(run("dp 0.1 m (tank, 45 fluid particles)", {}, 300, kTank, 0.1), kTank);
}

// Particle shifting dr = A h |v| dt gradC (Shifting 1 ignores the walls, 3 counts them).
TEST(Validation, ExtremesShifting) {
  const Edit on = set("Shifting", "0", "3");
  expect_refused("ShiftCoef 2", {on, add("ShiftCoef", "2")}, {"ShiftCoef = 2 is out of range", "into crowding"});
  expect_bounded(run("Shifting 3, ShiftCoef 0", {on, add("ShiftCoef", "0")}));
  expect_bounded(run("Shifting 3, ShiftCoef -100", {on, add("ShiftCoef", "-100")}, 600));
  expect_bounded(run("Shifting 3, ShiftTFS 1e9 (no particle shifted)", {on, add("ShiftTFS", "1e9")}));
  // Mode 1 does not see the walls: a large coefficient pushes particles through them, counted.
  expect_counted(run("Shifting 1, ShiftCoef -100", {set("Shifting", "0", "1"), add("ShiftCoef", "-100")}, 600));
}

// Fibres carried by the column (viscosity none: the flow stays Newtonian): the orientation stays a
// physical tensor (trace 1, eigenvalues in [0, 1]) from nearly-spheres to needles and at any C_I.
TEST(Validation, ExtremesFibreAspectRatioAndInteraction) {
  struct F {
    std::string aspect, fraction, ci, closure;
  };
  auto fibres = [](const F& f) {
    return Edit{"</execution>", "<special><fibres mkfluid=\"0\"><volumefraction value=\"" + f.fraction +
                                    "\" /><aspectratio value=\"" + f.aspect + "\" /><interaction value=\"" + f.ci +
                                    "\" /><closure value=\"" + f.closure +
                                    "\" /><viscosity value=\"none\" /></fibres></special></execution>"};
  };
  for (const F& f : {F{"1.0001", "0.01", "0.01", "ibof"}, F{"1e6", "1e-7", "0.01", "ibof"}, F{"20", "0.01", "0", "ibof"},
                     F{"20", "0.01", "1", "hybrid"}, F{"20", "0.01", "1e4", "linear"}}) {
    const std::string label = "fibres r_e " + f.aspect + ", C_I " + f.ci + ", " + f.closure;
    const Outcome o = run(label, {fibres(f)});
    expect_bounded(o);
    double off = 0;
    const Snapshot& s = o.run.snaps.back();
    const auto *a = s.find("orient"), *kind = s.find("kind");
    for (std::size_t i = 0; i < s.np; ++i) {
      if (kind->get(i) != kKindFluid) continue;
      const Sym3<double> t{a->get(i, 0), a->get(i, 1), a->get(i, 2), a->get(i, 3), a->get(i, 4), a->get(i, 5)};
      const EigenSym3 e = eigen_sym3(t);
      off = std::max({off, std::fabs(trace(t) - 1), -e.w[2], e.w[0] - 1});
    }
    std::printf("[extremes] %s: orientation off the physical set by %.2g, %llu corrections\n", label.c_str(), off,
                (unsigned long long)o.run.json.at("orientation").at("corrections").get<std::uint64_t>());
    EXPECT_LE(off, 1e-12) << label;
  }
  expect_refused("fibres C_I -0.1", {fibres({"20", "0.01", "-0.1", "ibof"})}, {"interaction = -0.1 is out of range", "a number >= 0"});
}

// StopKineticRatio, PartsOutMax and RhopOut*: the run's own stop rules at their ends.
TEST(Validation, ExtremesStopRules) {
  const Outcome stop = run("StopKineticRatio 0.999 (tank at rest)", {add("StopKineticRatio", "0.999")}, 300, kTank);
  EXPECT_TRUE(stop.run.outcome.ok);
  EXPECT_EQ(stop.run.outcome.status.rfind("completed: the flow stopped", 0), 0u) << stop.run.outcome.status;
  EXPECT_LT(stop.run.outcome.steps, 300u);
  EXPECT_DOUBLE_EQ(stop.run.snaps.back().time, stop.run.outcome.time);  // the state it stopped at is kept
  const Outcome later = run("StopKineticRatio 0.999, StopKineticAfter 1e9 s",
                            {add("StopKineticRatio", "0.999"), add("StopKineticAfter", "1e9")}, 100, kTank);
  expect_bounded(later, kTank);
  const Edit tight = set("RhopOutMin", "700", "999.9");
  expect_counted(run("RhopOutMin 999.9 (hydrostatic start 1000 .. 1002.5)", {tight}));
  const Outcome strict = run("RhopOutMin 999.9, PartsOutMax 0", {tight, set("PartsOutMax", "1", "0")});
  EXPECT_FALSE(strict.run.outcome.ok);
  EXPECT_NE(strict.run.outcome.status.find("fluid particles excluded by t="), std::string::npos) << strict.run.outcome.status;
  EXPECT_NE(strict.run.outcome.status.find("PartsOutMax=0"), std::string::npos) << strict.run.outcome.status;
}
