// ViscoImplicit at setup and in a run: refused up front where it does not apply (artificial
// viscosity, the stress-divergence form) with the parameter's line and the allowed values; with it
// on, the explicit viscous limits no longer refuse a step; a solve that does not converge stops
// the run as diverged with the solver's numbers, and run.json reports the solver.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "cpu_engine.h"
#include "solver/driver.h"
#include "solver/sim_setup.h"
#include "case_test_helpers.h"

using namespace fsph;
using fsph::test::line_of;
using fsph::test::replace_once;

namespace {

const std::string kCase = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/bingham_poiseuille2d_Def.xml";

std::string with_params(const std::string& params, const std::string& base = kCase) {
  return replace_once(test::slurp(base), "</parameters>", params + "\n</parameters>");
}

SimSetup setup(const std::string& xml) {
  const CaseDef c = read_case_string(xml, "Imp_Def.xml");
  return make_setup(c, generate_particles(c, 0), RunOverrides{});
}

CaseError setup_error(const std::string& xml) {
  try {
    setup(xml);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no CaseError";
  return CaseError("", -1, "", "", "none");
}

}  // namespace

TEST(ImplicitSetup, RefusesArtificialViscosity) {
  const std::string base = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/dambreak2d_koshizuka_Def.xml";
  const std::string xml = with_params(R"(<parameter key="ViscoImplicit" value="1" />)", base);
  const CaseError e = setup_error(xml);
  EXPECT_EQ(e.line, line_of(xml, R"(key="ViscoImplicit")")) << e.what();
  EXPECT_EQ(e.element, "parameter");
  EXPECT_NE(std::string(e.what()).find("artificial"), std::string::npos) << e.what();
  EXPECT_NE(e.allowed.find("ViscoTreatment 3"), std::string::npos) << e.what();
}

TEST(ImplicitSetup, RefusesStressForm) {
  const std::string xml = with_params(R"(<parameter key="ViscoImplicit" value="1" />
<parameter key="NNViscousForm" value="stress" />)");
  const CaseError e = setup_error(xml);
  EXPECT_EQ(e.line, line_of(xml, R"(key="NNViscousForm")")) << e.what();
  EXPECT_NE(e.allowed.find("NNViscousForm laminar"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("ViscoImplicit"), std::string::npos) << e.what();
}

// DtFixed at the acoustic step is 5600x the explicit viscous limit of m = 100 s: refused
// explicit, accepted implicit; DtIni keeps DualSPHysics' h/c0.
TEST(ImplicitSetup, LiftsTheViscousStepLimit) {
  std::string xml = replace_once(test::slurp(kCase), R"(<HBP_m value="20")", R"(<HBP_m value="100")");
  xml = replace_once(xml, R"(<parameter key="DtFixed" value="0" />)", R"(<parameter key="DtFixed" value="1.4e-4" />)");
  EXPECT_THROW(setup(xml), CaseError);
  const std::string imp = replace_once(xml, "</parameters>", R"(<parameter key="ViscoImplicit" value="1" /></parameters>)");
  const SimSetup s = setup(imp);
  EXPECT_DOUBLE_EQ(s.dt_ini, s.h / s.c0);
  EXPECT_NE(describe(s).find("implicit viscosity: CG, jacobi"), std::string::npos) << describe(s);
}

TEST(ImplicitSetup, UnconvergedSolveStopsTheRun) {
  std::string xml = replace_once(test::slurp(kCase), R"(<HBP_m value="20")", R"(<HBP_m value="100")");
  xml = replace_once(xml, "</parameters>", R"(<parameter key="ViscoImplicit" value="1" />
<parameter key="ViscoImplicitMaxIter" value="2" /></parameters>)");
  const test::TempDir dir("fsph_implicit");
  const CaseDef c = read_case_string(xml, dir / "Imp_Def.xml");
  RunOverrides o;
  o.max_steps = 20;
  const SimSetup s = make_setup(c, generate_particles(c, 0), o);
  EngineOptions eo;
  eo.threads = 1;
  auto e = make_cpu_engine(s, eo);
  const RunOutcome r = run_simulation(s, *e, RunContext{dir / "out", "double", 1, true});
  EXPECT_FALSE(r.ok);
  EXPECT_LT(r.steps, 20u);
  EXPECT_EQ(r.status.rfind("diverged: the implicit viscous solve at t=", 0), 0u) << r.status;
  EXPECT_NE(r.status.find("did not converge: 2 iterations (ViscoImplicitMaxIter)"), std::string::npos) << r.status;
  const auto j = nlohmann::json::parse(test::slurp(dir / "out/run.json"));
  EXPECT_EQ(j.at("status").get<std::string>(), r.status);
  EXPECT_EQ(j.at("implicit_viscosity").at("failure").get<std::string>() , r.status.substr(10));
  EXPECT_EQ(j.at("implicit_viscosity").at("iterations_per_solve").at("max").get<int>(), 2);
}

TEST(ImplicitSetup, RunJsonReportsTheSolver) {
  std::string xml = replace_once(test::slurp(kCase), R"(<HBP_m value="20")", R"(<HBP_m value="100")");
  xml = replace_once(xml, "</parameters>", R"(<parameter key="ViscoImplicit" value="1" /></parameters>)");
  const test::TempDir dir("fsph_implicit");
  const CaseDef c = read_case_string(xml, dir / "Imp_Def.xml");
  RunOverrides o;
  o.max_steps = 10;
  const SimSetup s = make_setup(c, generate_particles(c, 0), o);
  EngineOptions eo;
  eo.threads = 1;
  auto e = make_cpu_engine(s, eo);
  const RunOutcome r = run_simulation(s, *e, RunContext{dir / "out", "double", 1, true});
  ASSERT_TRUE(r.ok) << r.status;
  const auto j = nlohmann::json::parse(test::slurp(dir / "out/run.json"));
  const auto& x = j.at("implicit_viscosity");
  EXPECT_EQ(x.at("solves").get<int>(), 20);  // Symplectic: predictor and corrector
  EXPECT_GT(x.at("iterations_per_step").at("mean").get<double>(), 2.0);
  EXPECT_GE(x.at("iterations_per_step").at("max").get<int>(), x.at("iterations_per_solve").at("max").get<int>());
  EXPECT_LE(x.at("residual_reached").at("max").get<double>(), 1e-6);
  EXPECT_EQ(x.at("failure").get<std::string>(), "");
  EXPECT_EQ(j.at("dt").at("limited_by").at("viscous").get<int>(), 0);
}
