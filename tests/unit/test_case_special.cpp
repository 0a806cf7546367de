// Case reader, execution/special: non-Newtonian phases (nnphases) and fibres, and the parameters
// that go with them. A good case is read value by value; each broken variant must give its own
// CaseError naming file, line, element, attribute and allowed values.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "case/case_reader.h"
#include "core/error.h"
#include "case_test_helpers.h"

using namespace fsph;
using fsph::test::expect_error;
using fsph::test::line_of;
using fsph::test::replace_once;
using fsph::test::slurp;

namespace {

const char* kSpecial = R"XML(<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <coefh value="1.0" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="10" />
        <geometry>
            <definition dp="0.05">
                <pointmin x="-0.1" y="-0.1" z="-0.1" />
                <pointmax x="1.1" y="1.1" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkfluid mk="0" />
                    <drawbox><point x="0" y="0" z="0" /><size x="0.4" y="0.4" z="0.3" /></drawbox>
                    <setmkfluid mk="2" />
                    <drawbox><point x="0.5" y="0" z="0" /><size x="0.4" y="0.4" z="0.3" /></drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1" y="1" z="0.5" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <nnphases>
                <phase mkfluid="0" comment="Bingham">
                    <rhop value="1200" comment="Density of the phase" />
                    <visco value="0.05" units_comment="m2/s" />
                    <tau_yield value="0.001" />
                    <HBP_m value="10" />
                    <HBP_n value="1" />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                    <_tau_max value="50" comment="commented out" />
                </phase>
                <phase mkfluid="2" comment="Newtonian">
                    <rhop value="1000" />
                    <visco value="1e-6" />
                    <visco_max value="0.5" />
                </phase>
            </nnphases>
            <fibres mkfluid="0">
                <volumefraction value="0.005" />
                <aspectratio value="50" />
                <interaction value="0.001" />
                <closure value="hybrid" />
                <initial value="0.5, 0.3, 0.2, 0.1, 0, 0" />
                <viscosity value="none" />
            </fibres>
            <fibres mkfluid="2">
                <volumefraction value="0.01" />
                <aspectratio value="20" />
            </fibres>
        </special>
        <parameters>
            <parameter key="ViscoTreatment" value="3" />
            <parameter key="Visco" value="1e-6" />
            <parameter key="RheologyTreatment" value="2" />
            <parameter key="VelocityGradientType" value="2" />
            <parameter key="NNViscousForm" value="stress" />
            <parameter key="VelocityGradientCorrection" value="1" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
        </parameters>
    </execution>
</case>
)XML";


// 1-based line of the nth line (after the leading one) containing marker; -1 if none.

}  // namespace

TEST(CaseSpecial, ReadsPhasesFibresAndParameters) {
  const CaseDef c = read_case_string(kSpecial, "Special_Def.xml");
  for (const auto& w : c.warnings) ADD_FAILURE() << "unexpected warning: " << w;

  ASSERT_EQ(c.nnphases.size(), 2u);
  const NnPhase& b = c.nnphases[0];  // Bingham-Papanastasiou
  EXPECT_EQ(b.mkfluid, 0);
  EXPECT_EQ(b.line, line_of(kSpecial, "<phase mkfluid=\"0\""));
  EXPECT_DOUBLE_EQ(b.rhop, 1200);
  EXPECT_DOUBLE_EQ(b.visco, 0.05);
  EXPECT_DOUBLE_EQ(b.tau_yield, 0.001);
  EXPECT_DOUBLE_EQ(b.hbp_m, 10);
  EXPECT_DOUBLE_EQ(b.hbp_n, 1);
  EXPECT_DOUBLE_EQ(b.visco_max, 0);
  const NnPhase& n = c.nnphases[1];  // Newtonian: defaults for what is not given
  EXPECT_EQ(n.mkfluid, 2);
  EXPECT_EQ(n.line, line_of(kSpecial, "<phase mkfluid=\"2\""));
  EXPECT_DOUBLE_EQ(n.rhop, 1000);
  EXPECT_DOUBLE_EQ(n.visco, 1e-6);
  EXPECT_DOUBLE_EQ(n.tau_yield, 0);
  EXPECT_DOUBLE_EQ(n.hbp_m, 0);
  EXPECT_DOUBLE_EQ(n.hbp_n, 1);
  EXPECT_DOUBLE_EQ(n.visco_max, 0.5);

  ASSERT_EQ(c.fibres.size(), 2u);
  const FibreSpec& f = c.fibres[0];
  EXPECT_EQ(f.mkfluid, 0);
  EXPECT_EQ(f.line, line_of(kSpecial, "<fibres mkfluid=\"0\">"));
  EXPECT_DOUBLE_EQ(f.volumefraction, 0.005);
  EXPECT_DOUBLE_EQ(f.aspectratio, 50);
  EXPECT_DOUBLE_EQ(f.interaction, 0.001);
  EXPECT_EQ(f.closure, "hybrid");
  EXPECT_FALSE(f.isotropic);
  const double want[6] = {0.5, 0.3, 0.2, 0.1, 0, 0};
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(f.initial[k], want[k]) << k;
  EXPECT_EQ(f.viscosity, "none");
  const FibreSpec& g = c.fibres[1];  // defaults
  EXPECT_EQ(g.mkfluid, 2);
  EXPECT_DOUBLE_EQ(g.volumefraction, 0.01);
  EXPECT_DOUBLE_EQ(g.aspectratio, 20);
  EXPECT_DOUBLE_EQ(g.interaction, 0);
  EXPECT_EQ(g.closure, "ibof");
  EXPECT_TRUE(g.isotropic);
  for (int k = 0; k < 6; ++k) EXPECT_DOUBLE_EQ(g.initial[k], k < 3 ? 1.0 / 3 : 0) << k;
  EXPECT_EQ(g.viscosity, "ghanbari-karihaloo");

  EXPECT_EQ(c.params.nn_viscous_form, "stress");
  EXPECT_EQ(c.params.velocity_gradient_correction, 1);
  EXPECT_EQ(c.params.raw.at("RheologyTreatment").first, "2");
}

TEST(CaseSpecial, DefaultsAndAlternativeSpellings) {
  // No special section, no parameters: nothing carried, laminar form, no correction.
  std::string xml = replace_once(kSpecial, "<special>", "<_special>");
  xml = replace_once(xml, "</special>", "</_special>");
  xml = replace_once(xml, R"(<parameter key="NNViscousForm" value="stress" />)", "");
  xml = replace_once(xml, R"(<parameter key="VelocityGradientCorrection" value="1" />)", "");
  CaseDef c = read_case_string(xml, "D.xml");
  EXPECT_TRUE(c.nnphases.empty());
  EXPECT_TRUE(c.fibres.empty());
  EXPECT_EQ(c.params.nn_viscous_form, "laminar");
  EXPECT_EQ(c.params.velocity_gradient_correction, 0);

  // A tensor separated by spaces only; the isotropic keyword written explicitly; an unknown
  // <special> child is a warning; a Newtonian phase (tau_yield 0) needs no HBP_m.
  xml = replace_once(kSpecial, R"(<initial value="0.5, 0.3, 0.2, 0.1, 0, 0" />)",
                     R"(<initial value=" 0.2 0.2 0.6  0 0.1 -0.05 " />)");
  xml = replace_once(xml, R"(<aspectratio value="20" />)", R"(<aspectratio value="20" /><initial value="isotropic" />)");
  xml = replace_once(xml, "</nnphases>", "</nnphases><damping><dampingzone/></damping>");
  xml = replace_once(xml, R"(<visco_max value="0.5" />)", R"(<tau_yield value="0" /><visco_max value="0.5" />)");
  c = read_case_string(xml, "D.xml");
  ASSERT_EQ(c.fibres.size(), 2u);
  EXPECT_FALSE(c.fibres[0].isotropic);
  EXPECT_DOUBLE_EQ(c.fibres[0].initial[2], 0.6);
  EXPECT_DOUBLE_EQ(c.fibres[0].initial[5], -0.05);
  EXPECT_TRUE(c.fibres[1].isotropic);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("<damping>"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("D.xml:" + std::to_string(line_of(xml, "<damping>")) + ":"), std::string::npos)
      << c.warnings[0];

  // The DualSPHysics-NNewtonian keys with their other allowed values.
  xml = replace_once(kSpecial, R"(key="RheologyTreatment" value="2")", R"(key="RheologyTreatment" value="1")");
  xml = replace_once(xml, R"(key="VelocityGradientType" value="2")", R"(key="VelocityGradientType" value="1")");
  xml = replace_once(xml, R"(key="NNViscousForm" value="stress")", R"(key="NNViscousForm" value="laminar")");
  c = read_case_string(xml, "D.xml");
  EXPECT_EQ(c.params.nn_viscous_form, "laminar");
  EXPECT_TRUE(c.warnings.empty());
}

// Broken variants of the good case: each fails on its line, element and attribute, with the
// allowed values and a message that says what is wrong.
TEST(CaseSpecial, BrokenVariantsGiveSpecificErrors) {
  struct V {
    const char* from;
    const char* to;
    const char* marker;  // the error's line: the nth line containing marker
    int nth;
    const char* element;
    const char* attribute;
    const char* allowed;  // part of the allowed values
    const char* problem;  // part of the message
  };
  const char* kPhase0 = R"(<phase mkfluid="0" comment="Bingham">)";
  const char* kFib2 = R"(<fibres mkfluid="2">)";
  const V vs[] = {
      // One element per mkfluid; the message names both lines.
      {R"(<phase mkfluid="2" comment="Newtonian">)", R"(<phase mkfluid="0" comment="Newtonian">)",
       "<phase mkfluid=\"0\"", 2, "phase", "mkfluid", "one <phase> per mkfluid", "already has a <phase> at line"},
      {kFib2, R"(<fibres mkfluid="0">)", "<fibres mkfluid=\"0\">", 2, "fibres", "mkfluid", "one <fibres> per mkfluid",
       "already has a <fibres> at line"},
      // mkfluid must be drawn.
      {kPhase0, R"(<phase mkfluid="5">)", "<phase mkfluid=\"5\">", 1, "phase", "mkfluid", "drawn fluid mks: 0, 2",
       "not a fluid mk that the geometry draws"},
      {kFib2, R"(<fibres mkfluid="1">)", "<fibres mkfluid=\"1\">", 1, "fibres", "mkfluid", "drawn fluid mks: 0, 2",
       "not a fluid mk"},
      {kFib2, R"(<fibres>)", "<fibres>", 1, "fibres", "mkfluid", "integer", "missing required attribute"},
      // nnphases children.
      {R"(<_tau_max value="50")", R"(<tau_max value="50")", "<tau_max", 1, "tau_max", "", "visco_max",
       "not supported here"},
      {R"(<_tau_max value="50")", R"(<Bi_multi value="50")", "<Bi_multi", 1, "Bi_multi", "",
       "rhop, visco, tau_yield, HBP_m, HBP_n, visco_max, phasetype", "not supported inside <phase>"},
      {R"(<HBP_n value="1" />)", R"(<HBP_n value="1" /><HBP_n value="0.5" />)", "<HBP_n value=\"1\" />", 1, "HBP_n",
       "", "one <HBP_n>", "more than once"},
      {R"(<phase mkfluid="2" comment="Newtonian">)", R"(<fase mkfluid="2" /><phase mkfluid="2">)", "<fase", 1, "fase", "", "phase",
       "not supported inside <nnphases>"},
      {R"(<visco value="1e-6" />)", "", "<phase mkfluid=\"2\"", 1, "phase", "", "<visco value=",
       "missing required element <visco>"},
      {R"(<rhop value="1000" />)", "", "<phase mkfluid=\"2\"", 1, "phase", "", "<rhop value=",
       "missing required element <rhop>"},
      {R"(<rhop value="1200" comment="Density of the phase" />)", R"(<rhop value="0" />)", "<rhop value=\"0\"", 1,
       "rhop", "value", "> 0", "rhop = 0 is out of range"},
      {R"(<visco value="0.05" units_comment="m2/s" />)", R"(<visco value="-0.05" />)", "<visco value=\"-0.05\"", 1,
       "visco", "value", ">= 0", "out of range"},
      {R"(<tau_yield value="0.001" />)", R"(<tau_yield value="-1" />)", "<tau_yield", 1, "tau_yield", "value", ">= 0",
       "out of range"},
      {R"(<HBP_m value="10" />)", R"(<HBP_m value="-10" />)", "<HBP_m", 1, "HBP_m", "value", ">= 0", "out of range"},
      {R"(<HBP_n value="1" />)", R"(<HBP_n value="0" />)", "<HBP_n", 1, "HBP_n", "value", "> 0", "out of range"},
      {R"(<visco_max value="0.5" />)", R"(<visco_max value="-1" />)", "<visco_max", 1, "visco_max", "value", ">= 0",
       "out of range"},
      {R"(<visco value="1e-6" />)", R"(<visco value="1e-6x" />)", "<visco value=\"1e-6x\"", 1, "visco", "value",
       "decimal number", "not a number"},
      {R"(<phasetype value="0")", R"(<phasetype value="nonnewtonian")", "<phasetype", 1, "phasetype", "value",
       "decimal number", "not a number"},
      // Bingham without regularisation: on HBP_m if given, else on the phase.
      {R"(<HBP_m value="10" />)", R"(<HBP_m value="0" />)", "<HBP_m", 1, "HBP_m", "value", "HBP_m", "infinite viscosity at rest"},
      {R"(<HBP_m value="10" />)", "", kPhase0, 1, "phase", "", "HBP_m", "infinite viscosity at rest"},
      // fibres children.
      {R"(<aspectratio value="50" />)", "", R"(<fibres mkfluid="0">)", 1, "fibres", "", "aspectratio > 1",
       "missing required element <aspectratio>"},
      {R"(<volumefraction value="0.01" />)", "", kFib2, 1, "fibres", "", "volumefraction < 1",
       "missing required element <volumefraction>"},
      {R"(<volumefraction value="0.005" />)", R"(<volumefraction value="1" />)", "<volumefraction value=\"1\"", 1,
       "volumefraction", "value", "0 <= volumefraction < 1", "out of range"},
      {R"(<volumefraction value="0.005" />)", R"(<volumefraction value="-0.1" />)", "<volumefraction value=\"-0.1\"", 1,
       "volumefraction", "value", "0 <= volumefraction < 1", "out of range"},
      {R"(<aspectratio value="20" />)", R"(<aspectratio value="1" />)", "<aspectratio value=\"1\"", 1, "aspectratio",
       "value", "> 1", "out of range"},
      {R"(<interaction value="0.001" />)", R"(<interaction value="-0.001" />)", "<interaction", 1, "interaction",
       "value", ">= 0", "out of range"},
      {R"(<closure value="hybrid" />)", R"(<closure value="orthotropic" />)", "<closure", 1, "closure", "value",
       "ibof, hybrid, quadratic, linear", "unknown closure 'orthotropic'"},
      {R"(<closure value="hybrid" />)", R"(<closure />)", "<closure", 1, "closure", "value",
       "ibof, hybrid, quadratic, linear", "missing required attribute"},
      {R"(<viscosity value="none" />)", R"(<viscosity value="einstein" />)", "<viscosity value", 1, "viscosity",
       "value", "ghanbari-karihaloo, none", "unknown fibre viscosity model"},
      {R"(<interaction value="0.001" />)", R"(<interactions value="0.001" />)", "<interactions", 1, "interactions",
       "", "volumefraction, aspectratio, interaction, closure, initial, viscosity", "not supported inside <fibres>"},
      // The initial tensor.
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.5 0.3 0.1 0.1 0 0)", "<initial", 1, "initial", "value", "trace 1",
       "trace a11 + a22 + a33 = 0.9"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.7, 0.3, 0, 0, 0.2, 0)", "<initial", 1, "initial", "value",
       "eigenvalues in [0, 1]", "eigenvalues -0.05"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.5 0.5 0 0.6 0 0)", "<initial", 1, "initial", "value",
       "eigenvalues in [0, 1]", "eigenvalues -0.1"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.5, 0.3, 0.2, 0.1, 0)", "<initial", 1, "initial", "value", "isotropic",
       "(got 5 entries)"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.5, 0.3, 0.2,, 0.1, 0, 0)", "<initial", 1, "initial", "value", "isotropic",
       "empty entry"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(0.5, 0.3, 0.2, 0.1, 0, 0x)", "<initial", 1, "initial", "value",
       "decimal number", "initial component 6: '0x' is not a number"},
      {R"(0.5, 0.3, 0.2, 0.1, 0, 0)", R"(aligned)", "<initial", 1, "initial", "value", "isotropic", "(got 1 entries)"},
      // Parameters.
      {R"(key="NNViscousForm" value="stress")", R"(key="NNViscousForm" value="turbulent")", "NNViscousForm", 1,
       "parameter", "value", "laminar", "NNViscousForm = turbulent is not known"},
      {R"(key="VelocityGradientCorrection" value="1")", R"(key="VelocityGradientCorrection" value="2")",
       "VelocityGradientCorrection", 1, "parameter", "value", "0 (off), 1", "out of range"},
      {R"(key="RheologyTreatment" value="2")", R"(key="RheologyTreatment" value="3")", "RheologyTreatment", 1,
       "parameter", "value", "2 (single and multi-phase)", "out of range"},
      {R"(key="VelocityGradientType" value="2")", R"(key="VelocityGradientType" value="0")", "VelocityGradientType", 1,
       "parameter", "value", "1 (finite differences", "out of range"},
  };
  for (const auto& v : vs) {
    SCOPED_TRACE(std::string(v.to) + " [" + v.problem + "]");
    const std::string xml = replace_once(kSpecial, v.from, v.to);
    const int line = line_of(xml, v.marker, v.nth);
    ASSERT_GT(line, 0) << v.marker;
    const CaseError e = expect_error(xml, "Variant_Def.xml");
    const std::string msg = e.what();
    EXPECT_EQ(e.file, "Variant_Def.xml");
    EXPECT_EQ(e.line, line) << msg;
    EXPECT_EQ(e.element, v.element) << msg;
    EXPECT_EQ(e.attribute, v.attribute) << msg;
    EXPECT_NE(e.allowed.find(v.allowed), std::string::npos) << msg;
    EXPECT_NE(msg.find(v.problem), std::string::npos) << msg;
    EXPECT_NE(msg.find("Variant_Def.xml:" + std::to_string(line) + ": <" + v.element + ">"), std::string::npos)
        << msg;
    if (*v.attribute) {
      EXPECT_NE(msg.find(std::string("attribute '") + v.attribute + "'"), std::string::npos) << msg;
    }
    if (std::string(v.problem).find("already has") != std::string::npos) {  // both lines named
      EXPECT_NE(msg.find("at line " + std::to_string(line_of(xml, v.marker, 1))), std::string::npos) << msg;
      EXPECT_NE(msg.find("this one at line " + std::to_string(line)), std::string::npos) << msg;
    }
  }
}

TEST(CaseSpecial, NoFluidDrawn) {
  std::string xml = replace_once(kSpecial, R"(<setmkfluid mk="0" />)", R"(<setmkbound mk="3" />)");
  xml = replace_once(xml, R"(<setmkfluid mk="2" />)", R"(<setmkbound mk="4" />)");
  const CaseError e = expect_error(xml, "NoFluid.xml");
  EXPECT_EQ(e.element, "phase");
  EXPECT_EQ(e.attribute, "mkfluid");
  EXPECT_NE(e.allowed.find("draws no fluid"), std::string::npos) << e.what();
}

// The broken files in tests/data/bad_cases about special physics: first line says what is wrong.
TEST(CaseSpecial, BadCaseFilesGiveSpecificErrors) {
  struct BadCase {
    const char* file;
    const char* marker;
    int nth;
    const char* element;
    const char* attribute;
    const char* allowed;
    const char* problem;
  };
  const std::string dir = std::string(FIBERSPH_SOURCE_DIR) + "/tests/data/bad_cases/";
  const BadCase cases[] = {
      {"nn_tau_max.xml", "<tau_max", 1, "tau_max", "", "visco_max", "not supported here"},
      {"nn_duplicate_mkfluid.xml", "<phase mkfluid=\"0\">", 2, "phase", "mkfluid", "one <phase> per mkfluid",
       "already has a <phase> at line"},
      {"nn_bingham_no_m.xml", "<HBP_m", 1, "HBP_m", "value", "HBP_m", "infinite viscosity at rest"},
      {"nn_viscous_form.xml", "NNViscousForm", 1, "parameter", "value", "laminar", "turbulent"},
      {"fibres_closure.xml", "orthotropic", 1, "closure", "value", "ibof, hybrid, quadratic, linear", "orthotropic"},
      {"fibres_tensor.xml", "<initial", 1, "initial", "value", "eigenvalues in [0, 1]", "eigenvalues"},
      {"fibres_mkfluid.xml", "<fibres mkfluid=\"3\">", 1, "fibres", "mkfluid", "drawn fluid mks: 0", "mkfluid 3"},
  };
  for (const auto& b : cases) {
    SCOPED_TRACE(b.file);
    const std::string path = dir + b.file;
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << path;
    ASSERT_EQ(text.compare(0, 4, "<!--"), 0) << "the first line must say what is wrong";
    const int line = line_of(text, b.marker, b.nth);
    ASSERT_GT(line, 0);
    try {
      read_case(path);
      ADD_FAILURE() << "no CaseError";
    } catch (const CaseError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.file, path);
      EXPECT_EQ(e.line, line) << msg;
      EXPECT_EQ(e.element, b.element) << msg;
      EXPECT_EQ(e.attribute, b.attribute) << msg;
      EXPECT_NE(e.allowed.find(b.allowed), std::string::npos) << msg;
      EXPECT_NE(msg.find(b.problem), std::string::npos) << msg;
      EXPECT_NE(msg.find(":" + std::to_string(line) + ": <" + b.element + ">"), std::string::npos) << msg;
    }
  }
}
