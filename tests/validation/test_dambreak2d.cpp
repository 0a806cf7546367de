// 2-D dam break: front position against Koshizuka & Oka (1996).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "run_case.h"

using namespace fsph;

namespace {
std::vector<std::pair<double, double>> read_front_data() {
  std::ifstream f(std::string(FIBERSPH_SOURCE_DIR) + "/tests/data/dambreak2d_front_koshizuka_oka_1996.txt");
  std::vector<std::pair<double, double>> d;
  std::string line;
  while (std::getline(f, line)) {  // a citation line, a header line, then "time xmax" rows
    std::istringstream row(line);
    double t, x;
    if (row >> t >> x) d.push_back({t, x});
  }
  return d;
}
// Front: the largest x reached by fluid.
double front(const Snapshot& s) {
  const auto *pos = s.find("pos"), *kind = s.find("kind");
  double xmax = -1e9;
  for (std::size_t i = 0; i < s.np; ++i)
    if (kind->get(i) == 2) xmax = std::max(xmax, pos->get(i, 0));
  return xmax;
}
}  // namespace

TEST(Validation, DamBreak2DFrontAgainstKoshizukaOka) {
  const auto data = read_front_data();
  ASSERT_EQ(data.size(), 15u);
  RunOverrides ov;
  ov.tmax = 0.71;
  // bench/dambreak2d_dp_study.sh reruns this test at other resolutions.
  if (const char* dp = std::getenv("FIBERSPH_DAMBREAK_DP")) ov.dp = std::atof(dp);
  const test::CaseRun r = test::run_case("dambreak2d_koshizuka_Def.xml", ov, "dambreak2d");
  ASSERT_TRUE(r.outcome.ok) << r.outcome.status;
  std::vector<double> ts, xs;
  for (const auto& s : r.snaps) {
    ts.push_back(s.time);
    xs.push_back(front(s));
  }
  // Compare where the experiment's front is still inside the 4 m tank (the last point, 4.13 m, is past its wall).
  double sum2 = 0;
  int n = 0;
  for (const auto& [t, x] : data) {
    if (x >= 4.0 || t > ts.back()) continue;
    std::size_t k = 1;
    while (k + 1 < ts.size() && ts[k] < t) ++k;
    const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
    const double xs_t = xs[k - 1] + w * (xs[k] - xs[k - 1]);
    std::printf("t=%.3f s  experiment %.3f m  SPH %.3f m\n", t, x, xs_t);
    sum2 += (xs_t - x) * (xs_t - x);
    ++n;
  }
  ASSERT_GE(n, 13);
  const double rms = std::sqrt(sum2 / n);
  std::printf("dam break 2-D dp=%.3f: RMS front error %.3f m over %d points\n", r.setup.dp, rms, n);
  EXPECT_LT(rms, 0.3);
}
