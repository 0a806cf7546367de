// A diverging run stops with a diagnosis and keeps what it wrote: the tank at rest with a fixed
// time step 2.6 times its acoustic limit blows up within a few steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "run_case.h"

using namespace fsph;

TEST(Validation, UnstableRunStopsWhenFluidOutrunsSound) {
  const std::string file = test::edited_case("tank_at_rest2d_Def.xml", "<parameter key=\"DtFixed\" value=\"0\"",
                                             "<parameter key=\"DtFixed\" value=\"0.002\"", "blowup");
  const test::CaseRun r = test::run_case(file, {}, "blowup");
  EXPECT_FALSE(r.outcome.ok);
  EXPECT_NE(r.outcome.status.find("faster than the speed of sound"), std::string::npos) << r.outcome.status;
  EXPECT_NE(r.outcome.status.find("DtFixed"), std::string::npos) << r.outcome.status;
  EXPECT_LT(r.outcome.steps, 100u);
  ASSERT_GE(r.snaps.size(), 1u);  // the initial snapshot is kept
  EXPECT_EQ(r.snaps.front().time, 0.0);
}
