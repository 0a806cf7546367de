// Profile entries are named for the loop body's type; a fused update and check keeps its update's name.
#include <gtest/gtest.h>

#include "solver/profile.h"
#include "solver/step_bodies.h"

using namespace fsph;

TEST(ProfileNames, BodiesByTheirShortName) {
  EXPECT_EQ(body_name(typeid(VerletBody<float>)), "VerletBody");
  EXPECT_EQ(body_name(typeid(CheckBody<double>)), "CheckBody");
  EXPECT_EQ(body_name(typeid(UpdateAndCheck<VerletBody<float>, float>)), "VerletBody + CheckBody");
  EXPECT_EQ(body_name(typeid(UpdateAndCheck<SymplecticCorrectBody<double>, double>)), "SymplecticCorrectBody + CheckBody");
}
