// The snapshot of an engine's host-side arrays (both engines write the same fields).
#pragma once
#include <cstdint>
#include <vector>

#include "io/snapshot.h"
#include "physics/eos.h"
#include "physics/particle_checks.h"

namespace fsph {

template <class Real>
Snapshot build_snapshot(double t, std::uint64_t step, std::size_t n, const Vec3d* pos_, const Vec3<Real>* vel_,
                        const Real* rho_, const std::uint16_t* mk_, const std::uint8_t* kind_,
                        const std::uint32_t* idp_, const std::uint8_t* excl_, const TaitEos<Real>& eos,
                        const Real* visc_ = nullptr) {
  std::vector<std::uint32_t> idp;
  std::vector<Vec3d> pos;
  std::vector<Vec3<Real>> vel;
  std::vector<Real> rho, press, visc;
  std::vector<std::uint16_t> mk;
  std::vector<std::uint8_t> kind;
  for (std::size_t i = 0; i < n; ++i) {
    if (excl_[i] != kKeep) continue;  // flagged in the last step: not part of the state any more
    idp.push_back(idp_[i]);
    pos.push_back(pos_[i]);
    vel.push_back(vel_[i]);
    rho.push_back(rho_[i]);
    press.push_back(eos.pressure(rho_[i]));
    mk.push_back(mk_[i]);
    kind.push_back(kind_[i]);
    if (visc_) visc.push_back(visc_[i]);
  }
  Snapshot sn;
  sn.time = t;
  sn.step = step;
  sn.np = idp.size();
  const FieldType rt = sizeof(Real) == 4 ? FieldType::f32 : FieldType::f64;
  sn.fields.push_back(SnapshotField::make("idp", FieldType::u32, 1, idp));
  sn.fields.push_back(SnapshotField::make("pos", FieldType::f64, 3, pos));
  sn.fields.push_back(SnapshotField::make("vel", rt, 3, vel));
  sn.fields.push_back(SnapshotField::make("rho", rt, 1, rho));
  sn.fields.push_back(SnapshotField::make("press", rt, 1, press));
  sn.fields.push_back(SnapshotField::make("mk", FieldType::u16, 1, mk));
  sn.fields.push_back(SnapshotField::make("kind", FieldType::u8, 1, kind));
  if (visc_) sn.fields.push_back(SnapshotField::make("visc", rt, 1, visc));  // apparent viscosity, Pa s
  return sn;
}

}  // namespace fsph
