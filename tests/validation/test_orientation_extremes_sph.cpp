// Fibre orientation at the extremes carried by SPH particles (fibre issue: aspect ratio 1-1000,
// C_I 0-0.1, shear rates 0-1e4 1/s with the flow's own time step: a stays physical, nothing NaN,
// and the correction counts the known weak spots). xml_cases/couette_fibres2d_Def.xml (uniform
// shear G = 10 1/s, exact linear field) is rescaled to G: velocities and c0 scale with G, TimeMax
// with 1/G, so the run takes the same 400 steps per strain unit at every G (dt G = 2.4e-3).
// Eight fibre mks of one run carry eight parameter combinations; the Couette flow is planar
// (x-z), so y is the vorticity axis and a fibre along y log-rolls: an exact equilibrium.
// The point-level tests (tests/unit/test_orientation_extremes.cpp) cover the whole grid.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <regex>

#include "core/eigen_sym3.h"
#include "core/sym_tensor.h"
#include "extremes_run.h"
#include "particles/particle_view.h"

using namespace fsph;

namespace {

constexpr double kDp = 0.0005, kZc = 7.5 * kDp;  // the case's spacing and centre height

struct Fibres {
  int mk;
  const char* closure;
  double aspect, ci;
  const char* initial;
};

// Weak spots on purpose (mk 4-6, 11) next to combinations that need no correction (mk 7-10).
const std::vector<Fibres> kMixed = {
    {4, "ibof", 1000, 0, "0 1 0 0 0 0"},      // IBOF log-rolling at C_I = 0: drifts, corrected
    {5, "ibof", 1000, 0, "0 0 1 0 0 0"},      // IBOF, one fibre across the flow, C_I = 0
    {6, "linear", 1000, 0, "isotropic"},      // linear closure, no interaction
    {7, "ibof", 20, 0.01, "isotropic"},       // the paper's suspension
    {8, "hybrid", 1.001, 0.1, "isotropic"},   // nearly spheres, strongest interaction
    {9, "quadratic", 1000, 0.1, "isotropic"},
    {10, "hybrid", 50, 0, "0 1 0 0 0 0"},     // log-rolling with a closure exact at a = p p
    {11, "ibof", 2, 1e-4, "0.9999000033 0 0.0000999967 0 0.0099993333 0"},  // near x, in-plane
};
// Isotropic starts with the accurate closures: nothing to correct at any aspect ratio or C_I.
const std::vector<Fibres> kClean = {
    {4, "ibof", 1000, 0.1, "isotropic"},  {5, "ibof", 1.001, 0, "isotropic"},
    {6, "ibof", 20, 0.01, "isotropic"},   {7, "hybrid", 1000, 0, "isotropic"},
    {8, "hybrid", 20, 1e-2, "isotropic"}, {9, "quadratic", 2, 1e-4, "isotropic"},
    {10, "quadratic", 1000, 0, "isotropic"}, {11, "hybrid", 50, 0, "0 1 0 0 0 0"},
};

std::string scaled(const std::string& text, const std::regex& re, double s) {
  std::string out;
  auto it = std::sregex_iterator(text.begin(), text.end(), re);
  std::size_t at = 0;
  for (; it != std::sregex_iterator(); ++it) {
    char v[40];
    std::snprintf(v, sizeof v, "%.17g", std::stod((*it)[2]) * s);
    out += text.substr(at, it->position(0) - at) + (*it)[1].str() + v + (*it)[3].str();
    at = it->position(0) + it->length(0);
  }
  return out + text.substr(at);
}

// The Couette case at shear rate g (0: at rest) for `strain` strain units, with these fibres.
std::string couette(double g, const std::vector<Fibres>& fibres, double strain) {
  std::string t = test::read_text(std::string(FIBERSPH_SOURCE_DIR) + "/xml_cases/couette_fibres2d_Def.xml");
  const double s = g / 10.0;
  t = scaled(t, std::regex(R"((<velocity mkfluid="\d+" x=")([-0-9.e]+)("))"), s);
  t = scaled(t, std::regex(R"((<vel x=")([-0-9.e]+)("))"), s);
  const double tmax = g > 0 ? strain / g : 1.0, c0 = 0.6 * std::max(s, 1.0);
  t = test::edit(t, {{R"(<speedsound value="0.6")", "<speedsound value=\"" + std::to_string(c0) + "\""},
                     {R"(key="TimeMax" value="2")", "key=\"TimeMax\" value=\"" + std::to_string(tmax) + "\""},
                     {R"(key="TimeOut" value="0.1")", "key=\"TimeOut\" value=\"" + std::to_string(tmax / 5) + "\""}});
  std::string special = "<special>";
  for (const Fibres& f : fibres) {
    char b[512];
    std::snprintf(b, sizeof b,
                  "<fibres mkfluid=\"%d\"><volumefraction value=\"0.001\" /><aspectratio value=\"%g\" />"
                  "<interaction value=\"%g\" /><closure value=\"%s\" /><initial value=\"%s\" />"
                  "<viscosity value=\"none\" /></fibres>",
                  f.mk, f.aspect, f.ci, f.closure, f.initial);
    special += b;
  }
  const auto a = t.find("<special>"), b = t.find("</special>");
  return t.substr(0, a) + special + t.substr(b);
}

struct Seen {
  double trace_err = 0, below0 = 0, above1 = 0, drift = 0;  // drift: largest |v - G (z - zc)|
  bool finite = true;
  int fibres_at_end = 0;
};

Seen inspect(const test::ExtremeRun& r, double g) {
  Seen w;
  for (const Snapshot& s : r.snaps) {
    const auto *o = s.find("orient"), *has = s.find("has_orient"), *pos = s.find("pos"), *vel = s.find("vel"),
               *kind = s.find("kind"), *rho = s.find("rho");
    for (std::size_t i = 0; i < s.np; ++i) {
      if (kind->get(i) != kKindFluid) continue;
      for (int c = 0; c < 3; ++c) w.finite = w.finite && std::isfinite(pos->get(i, c)) && std::isfinite(vel->get(i, c));
      w.finite = w.finite && std::isfinite(rho->get(i));
      w.drift = std::max(w.drift, std::fabs(vel->get(i, 0) - g * (pos->get(i, 2) - kZc)));
      if (has->get(i) == 0) continue;
      const Sym3<double> a{o->get(i, 0), o->get(i, 1), o->get(i, 2), o->get(i, 3), o->get(i, 4), o->get(i, 5)};
      if (!std::isfinite(max_abs(a))) {
        w.finite = false;
        continue;
      }
      const EigenSym3 e = eigen_sym3(a);
      w.trace_err = std::max(w.trace_err, std::fabs(trace(a) - 1));
      w.below0 = std::max(w.below0, -e.w[2]);
      w.above1 = std::max(w.above1, e.w[0] - 1);
      if (&s == &r.snaps.back()) ++w.fibres_at_end;
    }
  }
  return w;
}

// Largest |a - target| over the fibre particles of one mk in the last snapshot.
double off_target(const test::ExtremeRun& r, int mk, const Sym3<double>& target) {
  const Snapshot& s = r.snaps.back();
  const auto *o = s.find("orient"), *m = s.find("mk"), *kind = s.find("kind");
  double d = 0;
  for (std::size_t i = 0; i < s.np; ++i)
    if (kind->get(i) == kKindFluid && int(m->get(i)) == mk)
      d = std::max(d, max_abs(Sym3<double>{o->get(i, 0), o->get(i, 1), o->get(i, 2), o->get(i, 3), o->get(i, 4),
                                           o->get(i, 5)} - target));
  return d;
}

test::ExtremeRun run(double g, const std::vector<Fibres>& fibres, double strain, const std::string& tag,
                     bool double_precision, long long max_steps, double tol) {
  RunOverrides ov;
  ov.max_steps = max_steps;
  const auto t0 = std::chrono::steady_clock::now();
  test::ExtremeRun r = test::run_file(test::write_case(couette(g, fibres, strain), tag), ov, double_precision);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.outcome.ok) << r.outcome.status;
  EXPECT_GE(r.snaps.size(), 2u);
  const Seen w = inspect(r, g);
  const auto& o = r.json.at("orientation");
  std::printf("[%s] G=%g 1/s, %s, %llu steps (%.1f s): corrections %llu in %llu updates; trace off by <= %.2g, "
              "eigenvalues below 0 by <= %.2g, above 1 by <= %.2g; velocity off the linear profile <= %.2g m/s\n",
              tag.c_str(), g, double_precision ? "double" : "single", (unsigned long long)r.outcome.steps, wall,
              (unsigned long long)o.at("corrections").get<std::uint64_t>(),
              (unsigned long long)o.at("updates").get<std::uint64_t>(), w.trace_err, w.below0, w.above1, w.drift);
  EXPECT_TRUE(w.finite);
  EXPECT_EQ(w.fibres_at_end, 128);  // 8 rows of 16: none excluded
  EXPECT_LE(w.trace_err, tol);
  EXPECT_LE(w.below0, tol);
  EXPECT_LE(w.above1, tol);
  EXPECT_LE(w.drift, 0.05 * std::max(g, 1.0) * kZc);  // the flow stays the uniform shear it started as
  EXPECT_EQ(r.json.at("excluded").at("total").get<std::uint64_t>(), 0u);
  return r;
}

std::uint64_t corrections(const test::ExtremeRun& r) { return r.json.at("orientation").at("corrections"); }
const Sym3<double> kAlongY{0, 1, 0, 0, 0, 0};

}  // namespace

// G = 1e4 1/s, the weak spots on purpose: physical and finite everywhere, and corrected.
TEST(Validation, OrientationExtremesHighShearRateStaysPhysicalAndCountsCorrections) {
  const test::ExtremeRun r = run(1e4, kMixed, 10, "orient_ext_mixed", true, -1, 1e-12);
  EXPECT_GT(corrections(r), 0u);
  EXPECT_LT(off_target(r, 10, kAlongY), 1e-12);  // hybrid keeps log-rolling exactly
  EXPECT_LT(off_target(r, 4, kAlongY), 1e-2);    // IBOF drifts, corrected, but stays near it
}

// The same in single precision (the GPU engine's default): physical to float accuracy.
TEST(Validation, OrientationExtremesHighShearRateSinglePrecision) {
  const test::ExtremeRun r = run(1e4, kMixed, 5, "orient_ext_single", false, -1, 1e-6);
  EXPECT_GT(corrections(r), 0u);
}

// G = 10 1/s, only combinations that need no correction: the counter stays at zero.
TEST(Validation, OrientationExtremesCleanCombinationsNeedNoCorrection) {
  const test::ExtremeRun r = run(10, kClean, 10, "orient_ext_clean", true, -1, 1e-12);
  EXPECT_EQ(corrections(r), 0u);
}

// G = 0: at rest nothing turns, whatever the closure, aspect ratio or C_I.
TEST(Validation, OrientationExtremesZeroShearRateChangesNothing) {
  const test::ExtremeRun r = run(0, kMixed, 0, "orient_ext_rest", true, 300, 1e-12);
  EXPECT_EQ(corrections(r), 0u);
  for (const Fibres& f : kMixed) {
    const FibreSetup* fs = nullptr;
    for (const auto& x : r.setup.fibres)
      if (x.mkfluid == f.mk) fs = &x;
    ASSERT_NE(fs, nullptr);
    EXPECT_LT(off_target(r, f.mk, fs->initial), 1e-15) << "mk " << f.mk;
  }
}
