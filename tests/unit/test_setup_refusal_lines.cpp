// Refusals made after the case is read (constants, the domain, the phases) still name the line of
// the element they are about, as the reader's own refusals do.
#include <gtest/gtest.h>

#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "solver/sim_setup.h"
#include "case_test_helpers.h"

using namespace fsph;
using fsph::test::line_of;
using fsph::test::replace_once;

namespace {

const std::string kBase = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/dambreak2d_koshizuka_Def.xml";

CaseError setup_error(const std::string& xml, double dp = 0) {
  try {
    const CaseDef c = read_case_string(xml, "Lines_Def.xml");
    make_setup(c, generate_particles(c, dp), RunOverrides{});
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no CaseError";
  return CaseError("", -1, "", "", "none");
}

std::string edited(const std::string& from, const std::string& to) { return replace_once(test::slurp(kBase), from, to); }

}  // namespace

TEST(SetupRefusalLines, SmoothingLengthBelowDpNamesCoefh) {
  const std::string xml = edited(R"(<coefh value="1.2")", R"(<coefh value="0.3")");
  const CaseError e = setup_error(xml);
  EXPECT_EQ(e.element, "coefh") << e.what();
  EXPECT_EQ(e.line, line_of(xml, "<coefh ")) << e.what();
}

TEST(SetupRefusalLines, ZeroSpeedOfSoundNamesSpeedsound) {
  const std::string xml = edited(R"(<gravity x="0" y="0" z="-9.81")", R"(<gravity x="0" y="0" z="0")");
  const CaseError e = setup_error(xml);
  EXPECT_EQ(e.element, "speedsound") << e.what();
  EXPECT_EQ(e.line, line_of(xml, "<speedsound ")) << e.what();
}

TEST(SetupRefusalLines, EmptyDomainNamesSimulationdomain) {
  const std::string xml = edited(R"(<posmax x="default" y="default" z="default + 50%" />)",
                                 R"(<posmax x="default" y="default" z="-100" />)");
  const CaseError e = setup_error(xml);
  EXPECT_EQ(e.element, "simulationdomain") << e.what();
  EXPECT_EQ(e.line, line_of(xml, "<simulationdomain>")) << e.what();
}

TEST(SetupRefusalLines, DomainFixedParameterIsNamed) {
  std::string xml = test::slurp(kBase);  // without its <simulationdomain>, which DomainFixed cannot join
  const auto a = xml.find("<simulationdomain>"), b = xml.find("</simulationdomain>");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos);
  xml.erase(a, b + std::string("</simulationdomain>").size() - a);
  const std::string fixed = replace_once(xml, "</parameters>",
                                         R"(<parameter key="DomainFixed" value="0:0:0:0.1:0.1:0.1" />
</parameters>)");
  const CaseError e = setup_error(fixed);
  EXPECT_EQ(e.element, "simulationdomain") << e.what();
  EXPECT_EQ(e.line, line_of(fixed, R"(key="DomainFixed")")) << e.what();
}
