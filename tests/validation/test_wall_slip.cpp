// Navier slip at the walls (ViscoBoundSlipLength, physics/wall_slip.h): steady plane Poiseuille
// flow between plates 1 mm apart (xml_cases/poiseuille2d_Def.xml, nu 1e-6, g 1e-4, dp 1e-5) with a
// slip length b = 0.2 mm has u(z) = g/(2 nu) (z (L - z) + b L): the fitted slip length and the
// centre velocity match it. Implicit viscosity reaches the steady state (2 s, 20 viscous times)
// in about 900 steps. ViscoBoundPlasticSlipLength gives the same slip for the fluid as a Bingham
// phase with no yield stress (all plastic).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "extremes_run.h"
#include "layer_profile.h"

using namespace fsph;

namespace {

const double kG = 1e-4, kNu = 1e-6, kL = 1e-3, kB = 2e-4;

std::string slip_case(const std::string& wall) {
  const std::string src = std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/poiseuille2d_Def.xml";
  return test::edit(test::read_text(src),
                    {{R"(<parameter key="ViscoBoundFactor" value="1" />)", wall},
                     {R"(<parameter key="TimeMax" value="0.5")", R"(<parameter key="TimeMax" value="2")"},
                     {R"(<parameter key="TimeOut" value="0.05")", R"(<parameter key="TimeOut" value="0.5")"},
                     {R"(<parameter key="XPeriodicIncZ" value="0" />)",
                      R"(<parameter key="XPeriodicIncZ" value="0" /><parameter key="ViscoImplicit" value="1" />)"}});
}

// The same fluid as a Bingham phase of no yield stress (k = rho nu), all of it plastic.
std::string plastic_case(const std::string& wall, const std::string& hbp_n = "1") {
  return test::edit(slip_case(wall),
                    {{"    </execution>", "        <special><nnphases><phase mkfluid=\"0\"><rhop value=\"1000\" /><visco value=\"1e-6\" />"
                                         "<tau_yield value=\"0\" /><HBP_m value=\"100\" /><HBP_n value=\"" + hbp_n +
                                         "\" /></phase></nnphases></special>\n    </execution>"}});
}

// Runs the case and checks the fitted slip length and centre velocity against Navier's; factor_key,
// length_key: where run.json reports the factor the slip length set, and the slip length itself.
void expect_navier_slip(const std::string& xml, const std::string& name, const char* factor_key, const char* length_key) {
  const test::ExtremeRun r = test::run_file(test::write_case(xml, name), RunOverrides{});
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  const double dp = r.setup.dp;
  const double factor = r.json.at("wall_viscosity").at(factor_key).get<double>();
  EXPECT_NEAR(factor, 1.15 * dp / (1.15 * dp + kB), 1e-12);
  EXPECT_DOUBLE_EQ(r.json.at("wall_viscosity").at(length_key).get<double>(), kB);

  // Layer means of u_x in the last snapshot, at z = k dp; A from u + g/(2 nu) (z - L/2)^2 (the curvature is the body force's).
  const Snapshot& s = r.snaps.back();
  ASSERT_NEAR(s.time, 2.0, 0.01);
  const std::map<long, double> prof = test::layer_profile(s, dp);
  double a = 0;
  for (const auto& [k, u] : prof) a += u + kG / (2 * kNu) * std::pow(k * dp - kL / 2, 2);
  a /= double(prof.size());
  const double u_wall = a - kG / (2 * kNu) * kL * kL / 4, b = u_wall / (kG * kL / (2 * kNu));
  const double centre = kG / (2 * kNu) * (kL * kL / 4 + kB * kL);
  std::printf("%s: dp %g, factor %.4f: slip length %.4e m (asked %.1e), centre %.5e m/s (Navier %.5e)\n", name.c_str(), dp,
              factor, b, kB, a, centre);
  EXPECT_NEAR(b / kB, 1.0, 0.03);
  EXPECT_NEAR(a / centre, 1.0, 0.015);  // b's error times b L / (L^2 / 4 + b L) = 0.44
}

}  // namespace

TEST(Validation, WallSlipLengthGivesNavierSlipPoiseuille) {
  const std::string wall = "<parameter key=\"ViscoBoundSlipLength\" value=\"" + std::to_string(kB) + "\" />";
  expect_navier_slip(slip_case(wall), "wall_slip", "visco_bound_factor", "slip_length_m");
}

// ViscoBoundPlasticSlipLength on a fluid that is all plastic is the same Navier slip.
TEST(Validation, PlasticWallSlipLengthGivesNavierSlipPoiseuille) {
  const std::string wall = "<parameter key=\"ViscoBoundPlasticSlipLength\" value=\"" + std::to_string(kB) + "\" />";
  expect_navier_slip(plastic_case(wall), "plastic_wall_slip", "plastic_factor", "plastic_slip_length_m");
}

TEST(Validation, PlasticWallSlipLengthRefusedWithoutABinghamLaminarPhase) {
  const std::string wall = "<parameter key=\"ViscoBoundPlasticSlipLength\" value=\"2e-4\" />";
  const std::string m1 = test::refusal_of(test::write_case(slip_case(wall), "plastic_wall_newtonian"), RunOverrides{});
  EXPECT_NE(m1.find("the case has no nnphases"), std::string::npos) << m1;
  const std::string m2 = test::refusal_of(test::write_case(plastic_case(wall, "0.5"), "plastic_wall_hb"), RunOverrides{});
  EXPECT_NE(m2.find("needs a Bingham law"), std::string::npos) << m2;
  EXPECT_NE(m2.find("HBP_n"), std::string::npos) << m2;
  const std::string stress = test::edit(plastic_case(wall), {{wall, wall + "<parameter key=\"NNViscousForm\" value=\"stress\" />"}});
  const std::string m3 = test::refusal_of(test::write_case(stress, "plastic_wall_stress"), RunOverrides{});
  EXPECT_NE(m3.find("NNViscousForm is stress"), std::string::npos) << m3;
  for (const std::string& m : {m1, m2, m3}) EXPECT_EQ(m.find(":0:"), std::string::npos) << m;  // names a line
}

TEST(Validation, WallSlipLengthRefusedWithFactorOrArtificialViscosity) {
  const std::string both = "<parameter key=\"ViscoBoundSlipLength\" value=\"2e-4\" /><parameter key=\"ViscoBoundFactor\" value=\"0.5\" />";
  const std::string m1 = test::refusal_of(test::write_case(slip_case(both), "wall_slip_both"), RunOverrides{});
  EXPECT_NE(m1.find("cannot be given too"), std::string::npos) << m1;
  const std::string art = test::edit(slip_case("<parameter key=\"ViscoBoundSlipLength\" value=\"2e-4\" />"),
                                     {{R"(<parameter key="ViscoTreatment" value="3")", R"(<parameter key="ViscoTreatment" value="1")"},
                                      {R"(<parameter key="ViscoImplicit" value="1" />)", ""}});
  const std::string m2 = test::refusal_of(test::write_case(art, "wall_slip_art"), RunOverrides{});
  EXPECT_NE(m2.find("needs a physical viscosity"), std::string::npos) << m2;
}
