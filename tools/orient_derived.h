// Quantities derived from the orientation tensor a of a snapshot (field "orient", 6 comps
// a11 a22 a33 a12 a13 a23) for the VTK and CSV exports: its eigenvalues (largest first), the
// principal direction (unit eigenvector of the largest eigenvalue, the mean fibre direction)
// and the alignment (the largest eigenvalue: 1/3 random in 3-D, 1 all fibres parallel).
// The principal direction is defined up to sign; its largest-magnitude component is made
// positive so that neighbouring particles agree. Particles without fibres (has_orient = 0,
// or a zero tensor) get zeros throughout.
#pragma once
#include <cmath>

#include "core/eigen_sym3.h"
#include "io/snapshot.h"

namespace fsph::tools {

struct OrientDerived {
  double w[3] = {0, 0, 0};  // eigenvalues, w[0] >= w[1] >= w[2]
  double p[3] = {0, 0, 0};  // principal direction
  double alignment = 0;     // w[0]
};

// orient: the 6-component field; has: the u8 field has_orient, or null.
inline OrientDerived orient_derived(const SnapshotField& orient, const SnapshotField* has, std::size_t i) {
  OrientDerived d;
  if (has && has->get(i) == 0) return d;
  const Sym3<double> a{orient.get(i, 0), orient.get(i, 1), orient.get(i, 2),
                       orient.get(i, 3), orient.get(i, 4), orient.get(i, 5)};
  if (max_abs(a) == 0) return d;
  const EigenSym3 e = eigen_sym3(a);
  double p[3] = {e.v[0].x, e.v[0].y, e.v[0].z};
  int big = 0;
  for (int c = 1; c < 3; ++c)
    if (std::fabs(p[c]) > std::fabs(p[big])) big = c;
  const double sign = p[big] < 0 ? -1.0 : 1.0;
  for (int c = 0; c < 3; ++c) {
    d.w[c] = e.w[c];
    d.p[c] = sign * p[c] + 0.0;  // + 0.0: no negative zeros
  }
  d.alignment = e.w[0];
  return d;
}

}  // namespace fsph::tools
