// --resume: a run resumed from one of its snapshots writes the snapshots the whole run wrote, byte for
// byte (Symplectic; with fibres; with particles excluded before the snapshot); an implicit-viscosity
// run, whose solver guess a snapshot does not keep, stays within the solver tolerance; a Verlet run,
// which restarts its leapfrog with an Euler step, within the leapfrog's own step error; a snapshot of
// another case, dp or past TimeMax is refused with the file named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "case/case_reader.h"
#include "case/particle_generator.h"
#include "core/error.h"
#include "cpu_engine.h"
#include "io/snapshot.h"
#include "particles/particle_view.h"
#include "solver/driver.h"
#include "solver/resume.h"
#include "solver/sim_setup.h"
#include "case_test_helpers.h"
#include "snapshot_gap.h"

using namespace fsph;
using fsph::test::replace_once;

namespace {

std::string case_path(const std::string& name) { return std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/" + name + "_Def.xml"; }

SimSetup setup_of(const std::string& xml, const std::string& file, double dp, double tmax, double tout) {
  const CaseDef c = read_case_string(xml, file);
  RunOverrides o;
  o.dp = dp;
  o.tmax = tmax;
  o.tout = tout;
  return make_setup(c, generate_particles(c, dp), o);
}

RunOutcome run(const SimSetup& s, const std::string& out, const ResumePoint* rp = nullptr) {
  EngineOptions eo;
  eo.threads = 1;
  auto e = make_cpu_engine(s, eo);
  return run_simulation(s, *e, RunContext{out, "double", 1, true, rp});
}

// Runs the case whole (to tmax) and again from its snapshot `from`; the later snapshots of both.
struct Pair {
  test::TempDir dir{"fsph_resume"};
  std::string whole, resumed;
  RunOutcome a, b;
  ResumePoint rp;
  Pair(const std::string& xml, double dp, double tmax, double tout, int from) {
    whole = dir / "whole", resumed = dir / "resumed";
    const std::string file = dir / "Case_Def.xml";
    a = run(setup_of(xml, file, dp, tmax, tout), whole);
    SimSetup s = setup_of(xml, file, dp, tmax, tout);
    rp = apply_resume(snapshot_path(whole, std::uint64_t(from)), s);
    b = run(s, resumed, &rp);
  }
};

void expect_same_files(const Pair& p, int from) {
  ASSERT_TRUE(p.a.ok) << p.a.status;
  ASSERT_TRUE(p.b.ok) << p.b.status;
  const auto wa = list_snapshots(p.whole), wb = list_snapshots(p.resumed);
  ASSERT_GT(wa.size(), std::size_t(from) + 2);
  ASSERT_EQ(wb.size(), wa.size() - std::size_t(from) - 1);
  for (std::size_t k = 0; k < wb.size(); ++k) {
    std::uint64_t na = 0, nb = 0;
    ASSERT_TRUE(parse_snapshot_name(wa[k + std::size_t(from) + 1], &na) && parse_snapshot_name(wb[k], &nb));
    EXPECT_EQ(na, nb);
    EXPECT_TRUE(test::slurp(wa[k + std::size_t(from) + 1]) == test::slurp(wb[k])) << wb[k] << " differs from the whole run's";
  }
  EXPECT_EQ(p.b.time, p.a.time);
  EXPECT_EQ(p.b.steps + p.rp.step, p.a.steps);
  const auto ja = nlohmann::json::parse(test::slurp(p.whole + "/run.json"));
  const auto jb = nlohmann::json::parse(test::slurp(p.resumed + "/run.json"));
  EXPECT_EQ(jb.at("resumed_from").at("step").get<std::uint64_t>(), p.rp.step);
  EXPECT_EQ(jb.at("particles"), ja.at("particles")) << "the counts are the whole run's, from its start to its end";
  EXPECT_EQ(jb.at("excluded"), ja.at("excluded"));
  EXPECT_EQ(jb.at("kinetic_energy").at("peak_j").get<double>(), ja.at("kinetic_energy").at("peak_j").get<double>());
  EXPECT_EQ(jb.at("status").get<std::string>(), ja.at("status").get<std::string>());
}

}  // namespace

TEST(Resume, SymplecticDamBreakGoesOnByteForByte) {
  const Pair p(test::slurp(case_path("dambreak2d_koshizuka")), 0.04, 0.12, 0.02, 2);
  expect_same_files(p, 2);
}

TEST(Resume, FibreOrientationGoesOnByteForByte) {
  const Pair p(test::slurp(case_path("fibre_shear2d")), 0, 0.006, 0.001, 2);
  ASSERT_NE(read_snapshot(snapshot_path(p.resumed, 4)).find("orient"), nullptr);
  expect_same_files(p, 2);
}

TEST(Resume, ExcludedParticlesStayCountedAfterTheSnapshot) {
  // A RhopOutMax just above the column's hydrostatic density excludes particles from the start of the
  // collapse on (14 by 0.1 s, 44 by 0.2 s at dp 0.04): before and after the snapshot.
  const std::string xml = replace_once(test::slurp(case_path("dambreak2d_koshizuka")), "</parameters>",
                                       R"(<parameter key="RhopOutMax" value="1003" /><parameter key="PartsOutMax" value="0.5" /></parameters>)");
  const Pair p(xml, 0.04, 0.2, 0.05, 2);
  const Snapshot first = read_snapshot(snapshot_path(p.whole, 0)), from = read_snapshot(snapshot_path(p.whole, 2));
  ASSERT_LT(from.np, first.np) << "no particle was excluded before the snapshot: the test needs another setting";
  const SnapshotField& kind = *first.find("kind");
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < first.np; ++i) fluid += kind.get(i) == kKindFluid;
  EXPECT_EQ(from.attributes.at("fluid_initial"), std::to_string(fluid));
  expect_same_files(p, 2);
  EXPECT_NE(p.b.status.find("more than 1 % of the fluid"), std::string::npos) << p.b.status;
}

TEST(Resume, ImplicitViscosityGoesOnWithinItsSolverTolerance) {
  // The solver's first guess is the last solve's viscous acceleration, which a snapshot does not keep:
  // the resumed solves start from zero and stop at the same relative residual, not the same bits.
  const std::string xml = test::slurp(case_path("bingham_poiseuille2d_implicit"));
  ASSERT_NE(xml.find(R"(<parameter key="ViscoImplicitTolerance" value="1e-6")"), std::string::npos);
  const double tol = 1e-6;
  const Pair p(xml, 0, 0.2, 0.05, 2);
  ASSERT_TRUE(p.a.ok && p.b.ok) << p.a.status << " / " << p.b.status;
  const Snapshot a = read_snapshot(snapshot_path(p.whole, 4)), b = read_snapshot(snapshot_path(p.resumed, 4));
  ASSERT_EQ(a.np, b.np);
  const test::Gap g = test::gap_by_id(a, b, "vel");
  const double dv = g.diff, vmax = g.scale;
  EXPECT_GT(dv, 0.0);  // not bitwise: else this test should be the byte-for-byte one
  EXPECT_LT(dv, 10 * tol * vmax) << "max |dv| " << dv << " m/s against vmax " << vmax << " m/s";
}

TEST(Resume, VerletRestartsWithinTheLeapfrogsStepError) {
  // Verlet keeps the previous step's velocities, which a snapshot does not: the resumed run starts with
  // an Euler step and keeps the whole run's Euler steps after it. Against the scheme's own error (the
  // whole run against one whose Euler steps fall elsewhere, VerletSteps 40 against 41) it is one extra
  // Euler step: 1e-6 m against 4.5e-4 m here; a leapfrog restarted from v_{n-1} = v_n, or Euler steps
  // out of phase, move it to the scheme's size.
  const std::string base = replace_once(test::slurp(case_path("dambreak2d_koshizuka")), R"(<parameter key="StepAlgorithm" value="2")",
                                        R"(<parameter key="StepAlgorithm" value="1")");
  const Pair p(base, 0.04, 0.12, 0.02, 2);
  ASSERT_TRUE(p.a.ok && p.b.ok) << p.a.status << " / " << p.b.status;
  const std::string shifted = replace_once(base, "</parameters>", R"(<parameter key="VerletSteps" value="41" /></parameters>)");
  const test::TempDir d2("fsph_resume_v41");
  ASSERT_TRUE(run(setup_of(shifted, d2 / "Case_Def.xml", 0.04, 0.12, 0.02), d2 / "out").ok);
  const auto end_of = [](const std::string& dir) { return read_snapshot(list_snapshots(dir).back()); };
  const Snapshot a = end_of(p.whole), b = end_of(p.resumed), c = end_of(d2 / "out");
  ASSERT_EQ(a.np, b.np);
  ASSERT_EQ(a.np, c.np);
  EXPECT_NEAR(a.time, b.time, 1e-3);  // each at the first step past 0.12 s
  const double resumed = test::gap_by_id(a, b, "pos").diff, scheme = test::gap_by_id(a, c, "pos").diff;
  EXPECT_GT(scheme, 0.0);
  EXPECT_LE(resumed, 0.02 * scheme) << "resumed " << resumed << " m against the scheme's " << scheme << " m";
  std::printf("Verlet: resumed run %.3g m from the whole run's positions, VerletSteps 41 %.3g m\n", resumed, scheme);
  EXPECT_LT(resumed, 0.01 * 0.04);  // and a hundredth of dp
}

TEST(Resume, RefusesAnotherCaseDpOrTime) {
  const test::TempDir dir("fsph_resume_bad");
  const std::string xml = test::slurp(case_path("dambreak2d_koshizuka"));
  ASSERT_TRUE(run(setup_of(xml, dir / "Dam_Def.xml", 0.04, 0.04, 0.02), dir / "out").ok);
  const std::string snap = snapshot_path(dir / "out", 1);
  const auto refusal = [&](SimSetup s) {
    try {
      apply_resume(snap, s);
    } catch (const RunError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string other_dp = refusal(setup_of(xml, dir / "Dam_Def.xml", 0.05, 1, 0.02));
  EXPECT_NE(other_dp.find("cannot resume from " + snap + ": it was run at dp 0.04"), std::string::npos) << other_dp;
  const std::string other_case = refusal(setup_of(xml, dir / "Other_Def.xml", 0.04, 1, 0.02));
  EXPECT_NE(other_case.find("it is of case 'Dam', not 'Other'"), std::string::npos) << other_case;
  const std::string too_late = refusal(setup_of(xml, dir / "Dam_Def.xml", 0.04, 0.02, 0.02));
  EXPECT_NE(too_late.find("is not before TimeMax"), std::string::npos) << too_late;
  EXPECT_EQ(refusal(setup_of(xml, dir / "Dam_Def.xml", 0.04, 1, 0.02)), "accepted");
  // Particles taken out of, or doubled in, a good snapshot.
  const Snapshot good = read_snapshot(snap);
  const auto edited = [&](const std::string& name, auto keep_or_double) {
    Snapshot e = good;
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < good.np; ++i)
      for (int c = keep_or_double(i, good.find("kind")->get(i)); c > 0; --c) rows.push_back(i);
    e.np = rows.size();
    for (auto& f : e.fields) {
      const std::size_t w = field_type_size(f.type) * std::size_t(f.ncomp);
      std::vector<std::uint8_t> d;
      for (std::size_t i : rows) d.insert(d.end(), f.data.begin() + std::ptrdiff_t(i * w), f.data.begin() + std::ptrdiff_t((i + 1) * w));
      f.data = d;
    }
    const std::string p = dir / ("out/part_00" + name + ".fsph");
    write_snapshot(p, e);
    SimSetup s = setup_of(xml, dir / "Dam_Def.xml", 0.04, 1, 0.02);
    try {
      apply_resume(p, s);
    } catch (const RunError& x) {
      return std::string(x.what());
    }
    return std::string("accepted");
  };
  const std::string no_walls = edited("11", [](std::size_t, double kind) { return kind == kKindFluid ? 1 : 0; });
  EXPECT_NE(no_walls.find("it holds 0 boundary particles, the case"), std::string::npos) << no_walls;
  const std::string half = edited("12", [](std::size_t i, double kind) { return kind != kKindFluid || i % 2 ? 1 : 0; });
  EXPECT_NE(half.find("fluid particles of the case but counts 0 excluded"), std::string::npos) << half;
  const std::string twice = edited("13", [](std::size_t i, double) { return i == 5 ? 2 : 1; });
  EXPECT_NE(twice.find("appears twice"), std::string::npos) << twice;
  // A truncated file: read_snapshot's error, with the path.
  const std::string cut = dir / "out/part_0009.fsph";
  {
    const std::string bytes = test::slurp(snap);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  SimSetup s = setup_of(xml, dir / "Dam_Def.xml", 0.04, 1, 0.02);
  try {
    apply_resume(cut, s);
    ADD_FAILURE() << "a truncated snapshot was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
  }
}
