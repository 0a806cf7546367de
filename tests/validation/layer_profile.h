// Layer means of a snapshot's fluid velocity u_x, keyed by layer index z / dp (plane channel flows).
#pragma once
#include <cmath>
#include <map>
#include <utility>

#include "io/snapshot.h"

namespace fsph::test {

inline std::map<long, double> layer_profile(const Snapshot& s, double dp) {
  const auto *pos = s.find("pos"), *vel = s.find("vel"), *kind = s.find("kind");
  std::map<long, std::pair<double, int>> sum;
  for (std::size_t i = 0; i < s.np; ++i) {
    if (kind->get(i) != 2) continue;
    auto& l = sum[std::lround(pos->get(i, 2) / dp)];
    l.first += vel->get(i, 0);
    ++l.second;
  }
  std::map<long, double> out;
  for (const auto& [k, l] : sum) out[k] = l.first / l.second;
  return out;
}

}  // namespace fsph::test
