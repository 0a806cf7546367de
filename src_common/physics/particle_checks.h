// Exclusion of particles that can no longer be trusted (PHYSICS.md section 1): they are
// removed from the run and counted by reason, never kept silently.
#pragma once
#include "core/hd.h"
#include "core/vec3.h"

namespace fsph {

enum ExclusionReason : unsigned char { kKeep = 0, kOutOfDomain = 1, kRhoOutOfRange = 2, kNotFinite = 3 };

struct DomainBox {
  double min[3], max[3];
  int periodic[3];
};

template <class Real>
FIBERSPH_INL ExclusionReason check_fluid_particle(const Vec3d& pos, const Vec3<Real>& vel, Real rho, const DomainBox& d,
                                                  Real rho_min, Real rho_max) {
  if (!vfinite(pos) || !vfinite(vel) || !ffinite(rho)) return kNotFinite;
  const double x[3] = {pos.x, pos.y, pos.z};
  for (int a = 0; a < 3; ++a)
    if (!d.periodic[a] && (x[a] < d.min[a] || x[a] > d.max[a])) return kOutOfDomain;
  if (rho < rho_min || rho > rho_max) return kRhoOutOfRange;
  return kKeep;
}

// Periodic axes: bring a position back into [min, max).
FIBERSPH_INL Vec3d wrap_periodic(Vec3d p, const DomainBox& d) {
  double* x[3] = {&p.x, &p.y, &p.z};
  for (int a = 0; a < 3; ++a) {
    if (!d.periodic[a]) continue;
    const double L = d.max[a] - d.min[a];
    if (*x[a] >= d.max[a]) *x[a] -= L;
    else if (*x[a] < d.min[a]) *x[a] += L;
  }
  return p;
}

}  // namespace fsph
