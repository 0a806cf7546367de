// Case reader: good cases (inline XML and the shipped xml_cases/) and broken ones, each of
// which must give its own CaseError naming file, line, element, attribute and allowed values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "case_test_helpers.h"

using namespace fsph;
using fsph::test::expect_error;
using fsph::test::line_of;
using fsph::test::replace_once;
using fsph::test::slurp;
namespace fs = std::filesystem;

namespace {

const char* kGood = R"XML(<?xml version="1.0" encoding="UTF-8" ?>
<case app="test">
    <casedef>
        <constantsdef>
            <lattice bound="1" fluid="2" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1.0e3" comment="x" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="2.5" auto="false" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="0.866025" />
            <_hdp value="2" comment="commented out" />
            <cflnumber value=".2" />
            <h value="0" auto="true" />
            <massfluid value="0.125" auto="false" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="10" />
        <geometry>
            <definition dp="0.01" units_comment="metres (m)">
                <pointref x="0" y="0" z="0" />
                <pointmin x="-0.05" y="-0.05" z="-0.05" />
                <pointmax x="2" y="1" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.4" y="0.67" z="0.3" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <_drawbox><boxfill>nonsense</boxfill></_drawbox>
                    <drawbox>
                        <boxfill>all ^ top ^ bottom</boxfill>
                        <point x="0" y="0" z="0" />
                        <endpoint x="1.6" y="0.67" z="0.4" />
                    </drawbox>
                    <move x="1" y="0" z="0" />
                    <rotate ang="90" x="0" y="0" z="1" />
                    <scale x="1" y="1" z="2" />
                    <drawcylinder radius="0.05"><point x="0" y="0" z="0" /><point x="0" y="0" z="0.2" /></drawcylinder>
                    <matrixreset />
                    <drawsphere radius="0.1"><point x="1" y="0.5" z="0.5" /></drawsphere>
                    <fillbox x="0.5" y="0.3" z="0.2">
                        <modefill>void</modefill>
                        <point x="0" y="0" z="0" />
                        <size x="1" y="1" z="1" />
                    </fillbox>
                    <setmkvoid />
                    <shapeout file="Box" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0.1" finish="2" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0" y="0" z="1" units_comment="m/s" />
                </mvrect>
                <wait id="2" duration="0.25" next="3" />
                <mvrectace id="3" duration="1" next="4">
                    <velini x="1" y="0" z="0" />
                    <ace x="0.5" y="0" z="-1" />
                </mvrectace>
                <mvrectace id="4" duration="-1">
                    <ace x="-0.5" y="0" z="0" />
                </mvrectace>
            </objreal>
        </motion>
        <initials>
            <velocity mkfluid="0" x="0.5" y="0" z="-1e-1" />
        </initials>
    </casedef>
    <execution>
        <special>
            <nnphases><phase mkfluid="0"><rhop value="1000"/><visco value="0.05"/></phase></nnphases>
            <fibres mkfluid="0"><volumefraction value="0.01"/><aspectratio value="50"/></fibres>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Symplectic" />
            <parameter key="VerletSteps" value="30" />
            <parameter key="Kernel" value="1" />
            <parameter key="ViscoTreatment" value="3" />
            <parameter key="Visco" value="1e-6" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.2" />
            <parameter key="#Shifting" value="nonsense" />
            <parameter key="Shifting" value="3" />
            <parameter key="ShiftCoef" value="-2.5" />
            <parameter key="ShiftTFS" value="1.5" />
            <parameter key="CoefDtMin" value="0.04" />
            <parameter key="DtIni" value="1e-5" />
            <parameter key="DtMin" value="1e-7" />
            <parameter key="DtFixed" value="0" />
            <parameter key="TimeMax" value="1.5" />
            <parameter key="TimeOut" value="0.01" />
            <parameter key="PartsOutMax" value="0.5" />
            <parameter key="StopKineticRatio" value="1e-6" />
            <parameter key="StopKineticAfter" value="1.2" />
            <parameter key="RhopOutMin" value="500" />
            <parameter key="RhopOutMax" value="2000" />
            <parameter key="XPeriodicIncZ" value="0.0" />
            <parameter key="Engine" value="GPU" />
            <parameter key="RheologyTreatment" value="2" />
            <parameter key="VelocityGradientType" value="1" />
            <parameter key="ViscoImplicit" value="1" />
            <parameter key="ViscoImplicitTolerance" value="1e-8" />
            <parameter key="ViscoImplicitMaxIter" value="200" />
            <parameter key="ViscoImplicitPicard" value="2" />
            <parameter key="ViscoImplicitPrecond" value="Chebyshev" />
            <parameter key="ViscoImplicitPrecondDegree" value="3" />
            <parameter key="Precision" value="double" />
            <simulationdomain>
                <posmin x="0.5" y="default - 0.1" z="default" />
                <posmax x="default" y="default + 10%" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
)XML";



}  // namespace

TEST(CaseReader, ReadsEverySection) {
  const CaseDef c = read_case_string(kGood, "cases/Demo_Def.xml");
  EXPECT_EQ(c.name, "Demo");
  EXPECT_EQ(c.file, "cases/Demo_Def.xml");
  EXPECT_EQ(c.constants.lattice_bound, 1);
  EXPECT_EQ(c.constants.lattice_fluid, 2);
  EXPECT_DOUBLE_EQ(c.constants.gravity.z, -9.81);
  EXPECT_DOUBLE_EQ(c.constants.rhop0, 1000);
  EXPECT_EQ(c.constants.rhopgradient, 2);
  EXPECT_TRUE(c.constants.hswl.automatic);
  EXPECT_FALSE(c.constants.speedsystem.automatic);
  EXPECT_DOUBLE_EQ(c.constants.speedsystem.value, 2.5);
  EXPECT_DOUBLE_EQ(c.constants.coefsound, 20);
  EXPECT_DOUBLE_EQ(c.constants.coefh, 0.866025);
  EXPECT_EQ(c.constants.hdp, 0);  // <_hdp> is commented out
  EXPECT_DOUBLE_EQ(c.constants.cflnumber, 0.2);
  EXPECT_TRUE(c.constants.h.automatic);
  EXPECT_FALSE(c.constants.massfluid.automatic);
  EXPECT_DOUBLE_EQ(c.constants.massfluid.value, 0.125);
  EXPECT_DOUBLE_EQ(c.dp, 0.01);
  EXPECT_DOUBLE_EQ(c.pointmin.x, -0.05);
  EXPECT_DOUBLE_EQ(c.pointmax.x, 2);
  EXPECT_DOUBLE_EQ(c.pointref.x, 0);
  EXPECT_FALSE(c.two_d);

  using Op = DrawCommand::Op;
  std::vector<Op> ops;
  for (const auto& d : c.commands) ops.push_back(d.op);
  const std::vector<Op> want = {Op::setdrawmode, Op::setmkfluid, Op::drawbox, Op::setmkbound, Op::drawbox, Op::move,
                                Op::rotate, Op::scale, Op::drawcylinder, Op::matrixreset, Op::drawsphere,
                                Op::fillbox, Op::setmkvoid};
  EXPECT_EQ(ops, want);
  EXPECT_EQ(c.commands[2].boxfill, std::vector<std::string>{"solid"});
  EXPECT_DOUBLE_EQ(c.commands[2].size.y, 0.67);
  // "all ^ top ^ bottom" keeps the four sides; endpoint becomes size.
  EXPECT_EQ(c.commands[4].boxfill, (std::vector<std::string>{"left", "right", "front", "back"}));
  EXPECT_DOUBLE_EQ(c.commands[4].size.x, 1.6);
  EXPECT_DOUBLE_EQ(c.commands[6].angle, 90);
  EXPECT_DOUBLE_EQ(c.commands[6].vec.z, 1);
  EXPECT_DOUBLE_EQ(c.commands[7].size.z, 2);
  EXPECT_EQ(c.commands[8].points.size(), 2u);
  EXPECT_DOUBLE_EQ(c.commands[8].radius, 0.05);
  EXPECT_EQ(c.commands[11].mode, "void");
  EXPECT_DOUBLE_EQ(c.commands[11].seed.y, 0.3);
  EXPECT_EQ(c.commands[2].line, line_of(kGood, "<drawbox>"));

  ASSERT_EQ(c.motions.size(), 1u);
  const auto& m = c.motions[0];
  EXPECT_EQ(m.ref_mk, 1);
  EXPECT_EQ(m.begin_mov, 1);
  EXPECT_DOUBLE_EQ(m.start, 0.1);
  EXPECT_DOUBLE_EQ(m.finish, 2);
  ASSERT_EQ(m.segments.size(), 4u);
  EXPECT_EQ(m.segments[0].kind, MotionSegment::Kind::mvrect);
  EXPECT_EQ(m.segments[0].next, 2);
  EXPECT_DOUBLE_EQ(m.segments[0].vel.z, 1);
  EXPECT_EQ(m.segments[1].kind, MotionSegment::Kind::wait);
  EXPECT_EQ(m.segments[2].kind, MotionSegment::Kind::mvrectace);
  EXPECT_FALSE(m.segments[2].velprev);
  EXPECT_DOUBLE_EQ(m.segments[2].vel.x, 1);
  EXPECT_DOUBLE_EQ(m.segments[2].ace.z, -1);
  EXPECT_TRUE(m.segments[3].velprev);  // no velini: continues from the previous velocity
  EXPECT_EQ(m.segments[3].next, -1);
  EXPECT_LT(m.segments[3].duration, 0);

  ASSERT_EQ(c.initials.size(), 1u);
  EXPECT_EQ(c.initials[0].mkfluid, 0);
  EXPECT_DOUBLE_EQ(c.initials[0].vel.z, -0.1);

  const Parameters& p = c.params;
  EXPECT_EQ(p.step_algorithm, 2);
  EXPECT_EQ(p.verlet_steps, 30);
  EXPECT_EQ(p.symplectic_sorts, 1);  // the default: one sort, before the corrector (kept cells within a skin)
  EXPECT_EQ(p.kernel, 1);
  EXPECT_EQ(p.visco_treatment, 3);
  EXPECT_DOUBLE_EQ(p.visco, 1e-6);
  EXPECT_DOUBLE_EQ(p.visco_bound_factor, 0);
  EXPECT_EQ(p.density_dt, 2);
  EXPECT_DOUBLE_EQ(p.density_dt_value, 0.2);
  EXPECT_EQ(p.shifting, 3);
  EXPECT_DOUBLE_EQ(p.shift_coef, -2.5);
  EXPECT_DOUBLE_EQ(p.shift_tfs, 1.5);
  EXPECT_DOUBLE_EQ(p.coef_dt_min, 0.04);
  EXPECT_DOUBLE_EQ(p.dt_ini, 1e-5);
  EXPECT_DOUBLE_EQ(p.dt_min, 1e-7);
  EXPECT_DOUBLE_EQ(p.time_max, 1.5);
  EXPECT_DOUBLE_EQ(p.time_out, 0.01);
  EXPECT_DOUBLE_EQ(p.parts_out_max, 0.5);
  EXPECT_DOUBLE_EQ(p.stop_kinetic_ratio, 1e-6);
  EXPECT_DOUBLE_EQ(p.stop_kinetic_after, 1.2);
  EXPECT_DOUBLE_EQ(p.rhop_out_min, 500);
  EXPECT_DOUBLE_EQ(p.rhop_out_max, 2000);
  EXPECT_TRUE(p.periodic[0]);
  EXPECT_FALSE(p.periodic[1]);
  EXPECT_FALSE(p.periodic[2]);
  EXPECT_EQ(p.engine, "gpu");
  EXPECT_EQ(p.posmin[0].mode, DomainBound::Mode::absolute);
  EXPECT_DOUBLE_EQ(p.posmin[0].value, 0.5);
  EXPECT_EQ(p.posmin[1].mode, DomainBound::Mode::default_offset);
  EXPECT_DOUBLE_EQ(p.posmin[1].value, -0.1);
  EXPECT_EQ(p.posmin[2].mode, DomainBound::Mode::default_offset);
  EXPECT_DOUBLE_EQ(p.posmin[2].value, 0);
  EXPECT_EQ(p.posmax[1].mode, DomainBound::Mode::default_percent);
  EXPECT_DOUBLE_EQ(p.posmax[1].value, 10);
  EXPECT_DOUBLE_EQ(p.posmax[2].value, 50);
  EXPECT_EQ(p.visco_implicit, 1);
  EXPECT_DOUBLE_EQ(p.visco_implicit_tol, 1e-8);
  EXPECT_EQ(p.visco_implicit_max_iter, 200);
  EXPECT_EQ(p.visco_implicit_picard, 2);
  EXPECT_EQ(p.visco_implicit_precond, "chebyshev");
  EXPECT_EQ(p.visco_implicit_precond_degree, 3);
  // Every parameter is kept as written; '#' ones are commented out.
  ASSERT_TRUE(p.raw.count("ViscoImplicitTolerance"));
  EXPECT_EQ(p.raw.at("ViscoImplicitTolerance").first, "1e-8");
  EXPECT_EQ(p.raw.at("StepAlgorithm").second, line_of(kGood, "key=\"StepAlgorithm\""));
  EXPECT_EQ(p.raw.count("#Shifting"), 0u);
  EXPECT_EQ(p.raw.at("Precision").first, "double");
  // Keys for later features, special/ and documentation attributes raise no warning.
  for (const auto& w : c.warnings) ADD_FAILURE() << "unexpected warning: " << w;
}

TEST(CaseReader, DefaultsFollowDualSPHysics) {
  const std::string xml = R"(<case><casedef><geometry>
      <definition dp="0.1"><pointmin x="0" y="0" z="0"/><pointmax x="1" y="0" z="1"/></definition>
      <commands><mainlist><setmkfluid mk="0"/><drawbox><point x="0" y="0" z="0"/><size x="1" y="1" z="1"/></drawbox></mainlist></commands>
    </geometry></casedef></case>)";
  const CaseDef c = read_case_string(xml, "Mini.xml");
  EXPECT_EQ(c.name, "Mini");
  EXPECT_TRUE(c.two_d);
  EXPECT_DOUBLE_EQ(c.pointref.x, c.pointmin.x);  // no pointref: the lattice starts at pointmin
  const Parameters d;
  EXPECT_EQ(c.params.step_algorithm, d.step_algorithm);
  EXPECT_EQ(c.params.kernel, d.kernel);
  EXPECT_DOUBLE_EQ(c.params.time_max, d.time_max);
  EXPECT_EQ(c.params.engine, "auto");
  EXPECT_EQ(c.params.visco_implicit, 0);  // explicit viscosity unless asked
  EXPECT_EQ(c.mk_boundcount, 240);
  EXPECT_EQ(c.commands.back().boxfill, std::vector<std::string>{"solid"});  // boxfill defaults to solid
  EXPECT_TRUE(c.warnings.empty());
}

TEST(CaseReader, WarnsOnUnknownAndIneffectiveKeys) {
  std::string xml = replace_once(kGood, R"(<parameter key="Kernel" value="1" />)",
                                 R"(<parameter key="Kernel" value="1" />
            <parameter key="FooBar" value="3" />
            <parameter key="SavePosDouble" value="0" />
            <parameter key="RigidAlgorithm" value="1" />)");
  const CaseDef c = read_case_string(xml, "W_Def.xml");
  const int line = line_of(xml, "FooBar");
  ASSERT_EQ(c.warnings.size(), 3u);
  EXPECT_NE(c.warnings[0].find("FooBar"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find(":" + std::to_string(line) + ":"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[1].find("SavePosDouble"), std::string::npos);
  EXPECT_NE(c.warnings[1].find("has no effect here"), std::string::npos);
  EXPECT_NE(c.warnings[2].find("RigidAlgorithm"), std::string::npos);
  EXPECT_EQ(c.params.raw.at("FooBar").first, "3");
}

TEST(CaseReader, PeriodicAndDeprecatedKeys) {
  auto with = [](const std::string& params) {
    return replace_once(kGood, R"(<parameter key="XPeriodicIncZ" value="0.0" />)", params);
  };
  CaseDef c = read_case_string(with(R"(<parameter key="YPeriodicIncX" value="0.25" />)"), "P.xml");
  EXPECT_FALSE(c.params.periodic[0]);
  EXPECT_TRUE(c.params.periodic[1]);
  EXPECT_DOUBLE_EQ(c.params.periodic_inc[1][0], 0.25);
  c = read_case_string(with(R"(<parameter key="XZPeriodic" value="0" />)"), "P.xml");
  EXPECT_TRUE(c.params.periodic[0] && !c.params.periodic[1] && c.params.periodic[2]);

  // IncZ is the old spelling of posmax z = default + X*100 %, and cannot be mixed with a domain.
  std::string xml = replace_once(with(R"(<parameter key="IncZ" value="0.5" />)"),
                                 R"(<posmin x="0.5" y="default - 0.1" z="default" />)", "");
  xml = replace_once(xml, R"(<posmax x="default" y="default + 10%" z="default + 50%" />)", "");
  c = read_case_string(xml, "P.xml");
  EXPECT_EQ(c.params.posmax[2].mode, DomainBound::Mode::default_percent);
  EXPECT_DOUBLE_EQ(c.params.posmax[2].value, 50);
  EXPECT_THROW(read_case_string(with(R"(<parameter key="IncZ" value="0.5" />)"), "P.xml"), CaseError);

  // DeltaSPH (v4) means DensityDT=1 with that value, but not together with DensityDT.
  xml = replace_once(kGood, R"(<parameter key="DensityDT" value="2" />)", R"(<parameter key="DeltaSPH" value="0.1" />)");
  xml = replace_once(xml, R"(<parameter key="DensityDTvalue" value="0.2" />)", "");
  c = read_case_string(xml, "P.xml");
  EXPECT_EQ(c.params.density_dt, 1);
  EXPECT_DOUBLE_EQ(c.params.density_dt_value, 0.1);
  EXPECT_THROW(read_case_string(with(R"(<parameter key="DeltaSPH" value="0.1" />)"), "P.xml"), CaseError);
}

TEST(CaseReader, ReadsFileAndStripsName) {
  const fs::path dir = fs::temp_directory_path() / ("fsph_case_reader_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path f = dir / "CaseDemo_Def.xml";
  std::ofstream(f) << kGood;
  const CaseDef c = read_case(f.string());
  EXPECT_EQ(c.name, "CaseDemo");
  EXPECT_EQ(c.file, f.string());
  try {
    read_case((dir / "missing_Def.xml").string());
    ADD_FAILURE() << "no error for a missing file";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("missing_Def.xml"), std::string::npos);
  }
  fs::remove_all(dir);
}

// The broken files in tests/data/bad_cases: each names its problem in a first-line comment.
struct BadCase {
  const char* file;
  const char* marker;  // text on the line that the error must name
  const char* element;
  const char* attribute;
  const char* allowed;  // part of the allowed values
};

TEST(CaseReader, BadCaseFilesGiveSpecificErrors) {
  const std::string dir = std::string(FIBERSPH_SOURCE_DIR) + "/tests/data/bad_cases/";
  const BadCase cases[] = {
      {"bad_number.xml", "1000abc", "rhop0", "value", "decimal number"},
      {"missing_dp.xml", "<definition>", "definition", "dp", "number > 0"},
      {"unknown_command.xml", "drawpyramid", "drawpyramid", "", "drawbox"},
      {"step_algorithm.xml", "StepAlgorithm", "parameter", "value", "1 (Verlet), 2 (Symplectic)"},
      {"bad_engine.xml", "fpga", "parameter", "value", "cpu, gpu, auto"},
      {"bad_boxfill.xml", "lefft", "boxfill", "", "bottom, top, left, right, front, back"},
      {"bad_domain.xml", "default * 2", "posmax", "z", "default + X%"},
      {"malformed.xml", "</constantsdef>", "xml", "", ""},
  };
  for (const auto& b : cases) {
    SCOPED_TRACE(b.file);
    const std::string path = dir + b.file;
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << path;
    const int line = line_of(text, b.marker);
    try {
      read_case(path);
      ADD_FAILURE() << "no CaseError";
    } catch (const CaseError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.file, path);
      EXPECT_EQ(e.line, line) << msg;
      EXPECT_EQ(e.element, b.element) << msg;
      EXPECT_EQ(e.attribute, b.attribute) << msg;
      EXPECT_NE(msg.find(b.file), std::string::npos) << msg;
      EXPECT_NE(msg.find(":" + std::to_string(line) + ":"), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string("<") + b.element + ">"), std::string::npos) << msg;
      EXPECT_NE(e.allowed.find(b.allowed), std::string::npos) << msg;
      if (std::string(b.file) == "malformed.xml") {
        EXPECT_NE(msg.find("malformed XML"), std::string::npos) << msg;
      }
    }
  }
}

// Further broken variants of the good case: each must fail on its own line and element.
TEST(CaseReader, InlineBrokenVariants) {
  struct V {
    const char* from;
    const char* to;
    const char* element;
    const char* attribute;
    const char* allowed;
  };
  const V vs[] = {
      {R"(key="Kernel" value="1")", R"(key="Kernel" value="3")", "parameter", "value", "Wendland"},
      {R"(key="ViscoTreatment" value="3")", R"(key="ViscoTreatment" value="0")", "parameter", "value", "laminar"},
      {R"(key="DensityDT" value="2")", R"(key="DensityDT" value="4")", "parameter", "value", "Fourtakas"},
      {R"(key="Shifting" value="3")", R"(key="Shifting" value="-1")", "parameter", "value", "full"},
      {R"(key="TimeMax" value="1.5")", R"(key="TimeMax" value="0")", "parameter", "value", "> 0"},
      {R"(key="TimeOut" value="0.01")", R"(key="TimeOut" value="-1")", "parameter", "value", "> 0"},
      {R"(key="VerletSteps" value="30")", R"(key="VerletSteps" value="0")", "parameter", "value", ">= 1"},
      {R"(key="VerletSteps" value="30")", R"(key="SymplecticSorts" value="3")", "parameter", "value", "1 (one cell sort a step"},
      {R"(key="Visco" value="1e-6")", R"(key="Visco" value="-1e-6")", "parameter", "value", ">= 0"},
      {R"(key="Visco" value="1e-6")", R"(key="Visco" value="1e-6x")", "parameter", "value", "decimal"},
      {R"(key="ViscoImplicit" value="1")", R"(key="ViscoImplicit" value="2")", "parameter", "value", "1 (implicit"},
      {R"(key="ViscoImplicitTolerance" value="1e-8")", R"(key="ViscoImplicitTolerance" value="0")", "parameter", "value", "0 < tol < 1"},
      {R"(key="StopKineticRatio" value="1e-6")", R"(key="StopKineticRatio" value="1")", "parameter", "value", "0 <= r < 1"},
      {R"(key="StopKineticAfter" value="1.2")", R"(key="StopKineticAfter" value="-1")", "parameter", "value", ">= 0"},
      {R"(key="ViscoImplicitTolerance" value="1e-8")", R"(key="ViscoImplicitTolerance" value="1")", "parameter", "value", "0 < tol < 1"},
      {R"(key="ViscoImplicitMaxIter" value="200")", R"(key="ViscoImplicitMaxIter" value="0")", "parameter", "value", "1 .. 1000000"},
      {R"(key="ViscoImplicitMaxIter" value="200")", R"(key="ViscoImplicitMaxIter" value="2.5")", "parameter", "value", "integer"},
      {R"(key="ViscoImplicitPicard" value="2")", R"(key="ViscoImplicitPicard" value="-1")", "parameter", "value", "lagged"},
      {R"(key="ViscoImplicitPrecond" value="Chebyshev")", R"(key="ViscoImplicitPrecond" value="ilu")", "parameter", "value", "jacobi, chebyshev"},
      {R"(key="ViscoImplicitPrecondDegree" value="3")", R"(value="0" key="ViscoImplicitPrecondDegree")", "parameter", "value", "1 .. 32"},
      {R"(key="RhopOutMin" value="500")", R"(key="RhopOutMin" value="2500")", "parameter", "value", "RhopOutMin < RhopOutMax"},
      {R"(<lattice bound="1" fluid="2" />)", R"(<lattice bound="3" fluid="2" />)", "lattice", "bound", "body-centred"},
      {R"(<cflnumber value=".2" />)", R"(<cflnumber value="1.5" />)", "cflnumber", "value", "<= 1"},
      {R"(<gamma value="7" />)", R"(<gamma value="0" />)", "gamma", "value", "> 0"},
      {R"(<coefsound value="20" />)", R"(<coefsound value="nan" />)", "coefsound", "value", "decimal"},
      {R"(<rhop0 value="1.0e3" comment="x" />)", R"(<rhop0 value="-1" />)", "rhop0", "value", "> 0"},
      {R"(<pointmax x="2" y="1" z="1" />)", R"(<pointmax x="2" y="1" z="-1" />)", "pointmax", "z", "pointmax >= pointmin"},
      {R"X(<definition dp="0.01" units_comment="metres (m)">)X", R"(<definition dp="0" >)", "definition", "dp", "> 0"},
      {R"(<setmkfluid mk="0" />)", R"(<setmkfluid mk="10" />)", "setmkfluid", "mk", "0 .. 9"},
      {R"(<setdrawmode mode="full" />)", R"(<setdrawmode mode="wire" />)", "setdrawmode", "mode", "full, solid, face"},
      {R"(<modefill>void</modefill>)", R"(<modefill>border</modefill>)", "modefill", "", "void"},
      {R"(<wait id="2" duration="0.25" next="3" />)", R"(<wait id="2" duration="0.25" next="7" />)", "wait", "next", "id"},
      {R"(<wait id="2" duration="0.25" next="3" />)", R"(<mvrot id="2" duration="0.25" next="3" />)", "mvrot", "", "mvrect"},
      {R"(<initials>)", R"(<floatings><floating mkbound="1" rhopbody="500"/></floatings><initials>)", "floatings", "", "geometry"},
      {R"(<size x="0.4" y="0.67" z="0.3" />)", R"(<size x="0.4" y="0.67" z="0.3" /><layers vdp="1"/>)", "layers", "", "boxfill"},
  };
  for (const auto& v : vs) {
    SCOPED_TRACE(v.to);
    const std::string xml = replace_once(kGood, v.from, v.to);
    // The error is on the changed line (first line after the leading one that contains 'to').
    int line = -1;
    {
      std::istringstream in(xml);
      std::string l;
      const std::string probe = std::string(v.to).substr(0, 24);
      for (int n = 1; std::getline(in, l); ++n)
        if (l.find(probe) != std::string::npos) { line = n; break; }
    }
    if (std::string(v.element) == "parameter" && std::string(v.allowed).find("RhopOutMin") != std::string::npos)
      line = line_of(xml, "RhopOutMax");  // the pair is checked once both are read
    const CaseError e = expect_error(xml, "Variant_Def.xml");
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_EQ(e.element, v.element) << e.what();
    EXPECT_EQ(e.attribute, v.attribute) << e.what();
    EXPECT_NE(e.allowed.find(v.allowed), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Variant_Def.xml:" + std::to_string(line)), std::string::npos) << e.what();
  }
}

// The shipped cases must read cleanly and generate particles (at a coarser dp to stay fast).
TEST(CaseReader, ShippedXmlCases) {
  const fs::path dir = fs::path(FIBERSPH_SOURCE_DIR) / "xml_cases";
  if (!fs::exists(dir)) GTEST_SKIP() << "no xml_cases/ yet";
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".xml") continue;
    SCOPED_TRACE(e.path().string());
    ++n;
    CaseDef c;
    ASSERT_NO_THROW(c = read_case(e.path().string()));
    for (const auto& w : c.warnings) std::printf("  [warning] %s\n", w.c_str());
    GeneratedParticles g;
    ASSERT_NO_THROW(g = generate_particles(c, 4 * c.dp));
    EXPECT_GT(g.count(kFluid), 0u);
  }
  if (n == 0) GTEST_SKIP() << "xml_cases/ holds no .xml yet";
}

// ViscoImplicit* keys are real parameters now: a misspelt one is an unknown key, not kept silently.
TEST(CaseReader, MisspeltViscoImplicitKeyWarns) {
  const std::string xml = replace_once(kGood, R"(<parameter key="ViscoImplicitPicard" value="2" />)",
                                       R"(<parameter key="ViscoImplicitPicards" value="2" />)");
  const CaseDef c = read_case_string(xml, "W.xml");
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("unknown parameter ViscoImplicitPicards"), std::string::npos) << c.warnings[0];
  EXPECT_EQ(c.params.visco_implicit_picard, 0);
}

// NNViscosityMean: the three pair means are read, case-insensitively; anything else names them.
TEST(CaseReader, PairViscosityMeans) {
  const std::string at = R"(<parameter key="ViscoImplicitPicard" value="2" />)";
  for (const char* m : {"arithmetic", "Harmonic", "GEOMETRIC"}) {
    const CaseDef c = read_case_string(
        replace_once(kGood, at, at + std::string(R"(<parameter key="NNViscosityMean" value=")") + m + "\" />"), "M.xml");
    std::string lower = m;
    for (char& ch : lower) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    EXPECT_EQ(c.params.nn_viscosity_mean, lower);
  }
  try {
    read_case_string(replace_once(kGood, at, at + std::string(R"(<parameter key="NNViscosityMean" value="median" />)")), "M.xml");
    ADD_FAILURE() << "median accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("arithmetic, harmonic, geometric"), std::string::npos) << e.what();
  }
}
