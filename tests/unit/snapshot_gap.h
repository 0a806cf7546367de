// Field differences between two runs' snapshots, particle by particle (tests of the unit and validation suites).
#pragma once
#include <cmath>
#include <map>
#include <string>

#include "io/snapshot.h"

namespace fsph::test {

// Largest |x_a - x_b| over the particles and components of `field`, matched by particle id (the engines
// sort by cell, so two runs' orders differ), and the largest |x_a|.
struct Gap {
  double diff = 0, scale = 0;
};
inline Gap gap_by_id(const Snapshot& a, const Snapshot& b, const std::string& field) {
  const SnapshotField &fa = *a.find(field), &fb = *b.find(field), &ia = *a.find("idp"), &ib = *b.find("idp");
  std::map<double, std::size_t> at;
  for (std::size_t j = 0; j < b.np; ++j) at[ib.get(j)] = j;
  Gap g;
  for (std::size_t i = 0; i < a.np; ++i) {
    const std::size_t j = at.at(ia.get(i));
    for (int k = 0; k < fa.ncomp; ++k) {
      g.scale = std::fmax(g.scale, std::fabs(fa.get(i, k)));
      g.diff = std::fmax(g.diff, std::fabs(fa.get(i, k) - fb.get(j, k)));
    }
  }
  return g;
}

}  // namespace fsph::test
