// A diverging run stops with a diagnosis and keeps what it wrote: the tank at rest with a fixed
// time step 2.6 times its acoustic limit blows up within a few steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_case.h"

using namespace fsph;

TEST(Validation, UnstableRunStopsWhenFluidOutrunsSound) {
  std::ifstream in(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/tank_at_rest2d_Def.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "<parameter key=\"DtFixed\" value=\"0\"";
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos);
  s.replace(at, from.size(), "<parameter key=\"DtFixed\" value=\"0.002\"");
  const auto file = std::filesystem::temp_directory_path() / ("fibersph_blowup_" + std::to_string(::getpid()) + "_Def.xml");
  std::ofstream(file) << s;
  const test::CaseRun r = test::run_case(file.string(), {}, "blowup");
  EXPECT_FALSE(r.outcome.ok);
  EXPECT_NE(r.outcome.status.find("faster than the speed of sound"), std::string::npos) << r.outcome.status;
  EXPECT_NE(r.outcome.status.find("DtFixed"), std::string::npos) << r.outcome.status;
  EXPECT_LT(r.outcome.steps, 100u);
  ASSERT_GE(r.snaps.size(), 1u);  // the initial snapshot is kept
  EXPECT_EQ(r.snaps.front().time, 0.0);
}
