// The L-box case's geometry (xml_cases/lbox/lbox_Def.xml): the lifted gate must not own any
// particle of the tank's floor or side walls. Drawn over them, it carried them up and left holes
// the width of the gate: at dp 0.0016 (1.1 M particles) 6066 fluid particles fell through them
// out of the domain (bench/results/lbox_resolution.md), at dp 0.01 none, so the run's test
// cannot see it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"

using namespace fsph;

TEST(LboxCase, GateLeavesTheFloorAndSideWallsWhole) {
  const CaseDef c = read_case(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/lbox/lbox_Def.xml");
  for (const double dp : {0.01, 0.005, 0.0025}) {
    const GeneratedParticles g = generate_particles(c, dp);
    std::size_t gate = 0, floor_under_gate = 0, gate_on_tank = 0;
    for (std::size_t i = 0; i < g.pos.size(); ++i) {
      const Vec3d& p = g.pos[i];
      const bool under_gate = p.x > 0.15 - 1e-9 && p.x < 0.16 + 1e-9;
      if (g.kind[i] == kMovingBound) {
        ++gate;
        gate_on_tank += p.z < 0.5 * dp || p.y < 0.5 * dp || p.y > 0.1 - 0.5 * dp;  // floor or side wall
      } else if (g.kind[i] == kFixedBound && under_gate && std::fabs(p.z) < 1e-9) {
        ++floor_under_gate;
      }
    }
    // The gate is a solid 1 cm plate across the channel; the floor under it is whole.
    const long nx = std::lround(0.01 / dp) + 1, ny = std::lround(0.1 / dp) + 1;
    EXPECT_GT(gate, 0u);
    EXPECT_EQ(gate_on_tank, 0u) << "dp " << dp << ": gate particles on the tank's floor or side walls";
    EXPECT_EQ(floor_under_gate, std::size_t(nx * ny)) << "dp " << dp;
  }
}
