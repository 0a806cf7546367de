// Up-front refusals at the Bingham extremes (Bingham issue: tau_y 0-10 kPa, m 0-1e4 s, plastic
// viscosity 1e-3-1e3 Pa s, fibre fraction 0-5 %: finite and bounded, or refused up front with a
// message naming the limit and why). Setup only, no run: the runs of accepted values are in
// tests/validation/test_bingham_extremes.cpp. Case: xml_cases/bingham_dambreak2d_Def.xml at
// dp = 0.01 (h = 0.017 m, TimeMax 1.5 s). The limits:
//   - tau_y > 0 with m = 0: infinite viscosity at rest (case reader);
//   - TimeMax / dt_visc > 1e9 steps, dt_visc = 0.125 h^2 rho / (mu_pl + tau_y m) (make_setup);
//   - a given DtMin or DtFixed above dt_visc: an unstable explicit viscous step (make_setup);
//   - c r_e > 5.4: denser than rigid fibres can be packed at random (case reader);
//   - Verlet whose leapfrog viscous mode would grow by more than 0.5 per Euler cycle (make_setup).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "physics/rheology.h"
#include "solver/sim_setup.h"
#include "case_test_helpers.h"

using namespace fsph;
using fsph::test::replace_once;

namespace {

constexpr double kRho = 1000, kDp = 0.01, kTimeMax = 1.5;

struct Gel {
  double mu_pl = 1.5, tau_y = 440, m = 1;  // Pa s, Pa, s
  double fraction = -1, aspect = 80;       // fibres of mk 0 (fraction < 0: none)
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string gel_case(const Gel& g, const std::string& extra_parameter = "") {
  std::string t = test::slurp(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/bingham_dambreak2d_Def.xml");
  t = replace_once(t, R"(<visco value="0.0015")", "<visco value=\"" + num(g.mu_pl / kRho) + "\"");
  t = replace_once(t, R"(<tau_yield value="0.44")", "<tau_yield value=\"" + num(g.tau_y / kRho) + "\"");
  t = replace_once(t, R"(<HBP_m value="1")", "<HBP_m value=\"" + num(g.m) + "\"");
  if (g.fraction >= 0)
    t = replace_once(t, "</nnphases>", "</nnphases><fibres mkfluid=\"0\"><volumefraction value=\"" + num(g.fraction) +
                                           "\" /><aspectratio value=\"" + num(g.aspect) + "\" /></fibres>");
  if (!extra_parameter.empty()) t = replace_once(t, "</parameters>", extra_parameter + "</parameters>");
  return t;
}

SimSetup setup(const std::string& xml, long long max_steps = -1) {
  const CaseDef c = read_case_string(xml, "Gel_Def.xml");
  RunOverrides o;
  o.dp = kDp;
  o.max_steps = max_steps;
  return make_setup(c, generate_particles(c, kDp), o);
}

// The CaseError that reading or setting up the case must throw ("" and a failure if none).
std::string refusal(const std::string& xml, long long max_steps = -1) {
  try {
    setup(xml, max_steps);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted without a refusal";
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

double h_of_case() { return 1.2 * std::sqrt(2.0) * kDp; }  // coefh 1.2, 2-D

}  // namespace

// Every combination of the issue's ranges: accepted exactly when the rules above allow it, with
// the viscous limit honoured by DtIni and DtMin; otherwise refused with the message of its rule.
TEST(BinghamExtremes, GridAcceptedOrRefusedByTheDocumentedRules) {
  const double h = h_of_case();
  int accepted = 0, refused_m = 0, refused_steps = 0;
  for (double tau : {0.0, 1.0, 440.0, 1e4})
    for (double m : {0.0, 1e-3, 1.0, 100.0, 1e4})
      for (double mu : {1e-3, 1.0, 1e3})
        for (double c : {-1.0, 0.0, 0.005, 0.05}) {
          const Gel g{mu, tau, m, c, 80};
          SCOPED_TRACE("mu_pl=" + num(mu) + " tau_y=" + num(tau) + " m=" + num(m) + " c=" + num(c));
          const std::string xml = gel_case(g);
          if (tau > 0 && m == 0) {
            const std::string msg = refusal(xml);
            EXPECT_TRUE(has(msg, "HBP_m") && has(msg, "infinite viscosity at rest")) << msg;
            ++refused_m;
            continue;
          }
          const double mu_pl = mu * (c > 0 ? fibre_viscosity_factor(c, 80) : 1.0), mu0 = mu_pl + tau * m;
          const double dt_visc = 0.125 * h * h * kRho / mu0;
          if (kTimeMax / dt_visc > 1e9) {
            const std::string msg = refusal(xml);
            EXPECT_TRUE(has(msg, "<phase>") && has(msg, "TimeMax = 1.5 s would take") && has(msg, "more than the 1e+09 steps") &&
                        has(msg, "zero-shear viscosity of mkfluid 0") && has(msg, "lower HBP_m, tau_yield or visco"))
                << msg;
            EXPECT_NO_THROW(setup(xml, 1000)) << "--max-steps bounds the run itself";
            ++refused_steps;
            continue;
          }
          const SimSetup s = setup(xml);
          ++accepted;
          ASSERT_EQ(s.phases.size(), 1u);
          EXPECT_NEAR(s.phases[0].k, mu_pl, 1e-9 * mu_pl);
          EXPECT_LE(s.dt_ini, dt_visc * (1 + 1e-12));
          EXPECT_LE(s.dt_min, 0.05 * dt_visc * (1 + 1e-12));
          EXPECT_GT(s.dt_min, 0);
        }
  std::printf("[bingham extremes] %d combinations accepted, %d refused (m = 0 with a yield stress), %d refused "
              "(more than 1e9 viscous steps)\n", accepted, refused_m, refused_steps);
  EXPECT_GT(refused_steps, 0);
}

// The step limit sits where the message says: its "largest viscosity up to X Pa s" is exact.
TEST(BinghamExtremes, StepLimitMessageGivesTheViscosityThatFits) {
  const double h = h_of_case(), mu_ok = 0.125 * h * h * kRho * 1e9 / kTimeMax;
  const std::string msg = refusal(gel_case({1.5, 1e4, 1e4}));
  char want[64];
  std::snprintf(want, sizeof want, "largest viscosity up to %.3g Pa s", mu_ok);
  EXPECT_TRUE(has(msg, want)) << msg << "\nwanted: " << want;
  EXPECT_TRUE(has(msg, "1e+08 Pa s")) << msg;  // mu_pl + tau_y m as computed
  EXPECT_NO_THROW(setup(gel_case({0, 1e4, 0.99 * mu_ok / 1e4})));
  EXPECT_FALSE(refusal(gel_case({0, 1e4, 1.01 * mu_ok / 1e4})).empty());
  // A shorter TimeMax fits the same gel.
  const std::string shorter = replace_once(gel_case({1.5, 1e4, 1e4}), R"(key="TimeMax" value="1.5")", R"(key="TimeMax" value="0.01")");
  EXPECT_NO_THROW(setup(shorter));
}

// DtMin or DtFixed above the viscous limit of the zero-shear viscosity: refused (a run at
// DtMin = 4 dt_visc reached 38 m/s in 300 steps and said "completed"); at half of it, accepted.
TEST(BinghamExtremes, DtMinAndDtFixedAboveTheViscousLimitAreRefused) {
  const double h = h_of_case(), dt_visc = 0.125 * h * h * kRho / (1e3 + 440);
  for (const char* key : {"DtMin", "DtFixed"}) {
    SCOPED_TRACE(key);
    auto with = [&](double v) {
      std::string t = gel_case({1e3, 440, 1});
      return replace_once(t, std::string("key=\"") + key + "\" value=\"0\"", std::string("key=\"") + key + "\" value=\"" + num(v) + "\"");
    };
    const std::string msg = refusal(with(4 * dt_visc));
    EXPECT_TRUE(has(msg, std::string(key) + " = ") && has(msg, "exceeds the explicit viscous time step") &&
                has(msg, "unstable") && has(msg, "1.44e+03 Pa s"))
        << msg;
    EXPECT_NO_THROW(setup(with(0.5 * dt_visc)));
  }
}

// Fibres: 0-5 % at the aspect ratios of fibre concrete is accepted (factor up to 67 at r_e = 80);
// denser than random packing of rigid fibres (c r_e > 5.4) is refused, naming both values.
TEST(BinghamExtremes, FibreFractionUpToRandomPackingOfRigidFibres) {
  const SimSetup s = setup(gel_case({1.5, 440, 1, 0.05, 80}));
  EXPECT_NEAR(s.phases[0].fibre_factor, fibre_viscosity_factor(0.05, 80), 1e-12);
  EXPECT_GT(s.phases[0].fibre_factor, 60);
  EXPECT_NO_THROW(setup(gel_case({1.5, 440, 1, 0.05, 108})));  // c r_e = 5.4
  const std::string msg = refusal(gel_case({1.5, 440, 1, 0.05, 1000}));
  EXPECT_TRUE(has(msg, "<volumefraction> attribute 'value'") && has(msg, "c r_e = 50") && has(msg, "random packing") &&
              has(msg, "volumefraction <= 5.4 / aspectratio = 0.0054"))
      << msg;
  EXPECT_FALSE(refusal(gel_case({1.5, 440, 1, 0.05, 109})).empty());
  // Aspect ratio 1 is no fibre; the message says why the factor needs r_e > 1.
  const std::string one = refusal(gel_case({1.5, 440, 1, 0.01, 1}));
  EXPECT_TRUE(has(one, "aspectratio = 1 is out of range") && has(one, "ln(2 r_e)")) << one;
}

// Verlet with the gel's viscous step: its unstable leapfrog mode is refused, naming the largest
// VerletSteps that would do; water-like viscosity, or that VerletSteps, is accepted.
TEST(BinghamExtremes, VerletWithAViscousStepIsRefused) {
  auto verlet = [](const Gel& g, int steps) {
    std::string t = replace_once(gel_case(g), R"(key="StepAlgorithm" value="2")", R"(key="StepAlgorithm" value="1")");
    return replace_once(t, R"(key="VerletSteps" value="40")", "key=\"VerletSteps\" value=\"" + std::to_string(steps) + "\"");
  };
  const std::string msg = refusal(verlet({1.5, 440, 1}, 40));
  EXPECT_TRUE(has(msg, "StepAlgorithm 1 (Verlet) with VerletSteps = 40") && has(msg, "per Euler cycle (limit 0.5)") &&
              has(msg, "442 Pa s") && has(msg, "StepAlgorithm 2 (Symplectic), or VerletSteps <= 2"))
      << msg;
  EXPECT_NO_THROW(setup(verlet({1.5, 440, 1}, 2)));
  EXPECT_NO_THROW(setup(verlet({1e-3, 0, 1}, 40)));
  EXPECT_FALSE(refusal(verlet({1e3, 0, 1}, 4)).empty());  // blew up at 17 m/s in 1500 steps
}
