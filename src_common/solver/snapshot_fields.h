// The snapshot of an engine's host-side arrays (both engines write the same fields).
// Runs with fibres add "orient" (6 comps a11 a22 a33 a12 a13 a23, zero on particles whose mk
// carries no fibres) and "has_orient" (u8: 1 where the particle carries an orientation tensor).
#pragma once
#include <cstdint>
#include <vector>

#include "core/sym_tensor.h"
#include "io/snapshot.h"
#include "physics/eos.h"
#include "physics/particle_checks.h"
#include "physics/sph_params.h"
#include "particles/particle_view.h"

namespace fsph {

template <class Real>
Snapshot build_snapshot(double t, std::uint64_t step, std::size_t n, const Vec3d* pos_, const VelRho<Real>* velrho_,
                        const std::uint16_t* mk_, const std::uint8_t* kind_,
                        const std::uint32_t* idp_, const std::uint8_t* excl_, const TaitEos<Real>& eos,
                        const Real* visc_ = nullptr, const Sym3<Real>* orient_ = nullptr,
                        const signed char* fibre_of_mk = nullptr, const DomainBox* wrap = nullptr) {
  std::vector<std::uint32_t> idp;
  std::vector<Vec3d> pos;
  std::vector<Vec3<Real>> vel;
  std::vector<Real> rho, press, visc;
  std::vector<std::uint16_t> mk;
  std::vector<std::uint8_t> kind, has_orient;
  std::vector<Sym3<Real>> orient;
  for (std::size_t i = 0; i < n; ++i) {
    if (excl_[i] != kKeep) continue;  // flagged in the last step: not part of the state any more
    idp.push_back(idp_[i]);
    pos.push_back(wrap ? wrap_periodic(pos_[i], *wrap) : pos_[i]);
    vel.push_back(velrho_[i].vel);
    rho.push_back(velrho_[i].rho);
    press.push_back(eos.pressure(velrho_[i].rho));
    mk.push_back(mk_[i]);
    kind.push_back(kind_[i]);
    if (visc_) visc.push_back(visc_[i]);
    if (orient_) {
      const bool has = kind_[i] == kKindFluid && mk_[i] < kMaxPhaseMk && fibre_of_mk[mk_[i]] >= 0;
      has_orient.push_back(has ? 1 : 0);
      orient.push_back(has ? orient_[i] : Sym3<Real>{0, 0, 0, 0, 0, 0});
    }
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
  if (orient_) {
    static_assert(sizeof(Sym3<Real>) == 6 * sizeof(Real), "Sym3 must be 6 packed components");
    sn.fields.push_back(SnapshotField::make("orient", rt, 6, orient));
    sn.fields.push_back(SnapshotField::make("has_orient", FieldType::u8, 1, has_orient));
  }
  return sn;
}

}  // namespace fsph
