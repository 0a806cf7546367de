// A jittered 2-D particle block (fluid above two wall rows) with a per-particle viscosity, and a
// serial Backend over it: what the implicit-viscosity tests run the shared solver on.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "physics/kernels.h"
#include "solver/implicit_solver.h"
#include "particle_block.h"

namespace fsph::test {

struct ViscousBlock : ParticleBlock {
  std::vector<double> visc;
  std::vector<std::uint16_t> mk;
  std::vector<Vec3<double>> kv[9];  // rhs x r p q z cd cr av
  std::vector<double> dinv;
  double dp = 0.01, h = 0;
  WendlandKernel<double> k{};

  // nx x nz particles; the bottom two rows are walls. mu(x, z) gives each particle's viscosity.
  template <class Mu> ViscousBlock(int nx, int nz, unsigned seed, Mu mu) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jit(-0.15, 0.15), drho(-20, 20);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < nz; ++j) {
        const bool wall = j < 2;
        pos.push_back({(i + (wall ? 0 : jit(rng))) * dp, 0.0, (j + (wall ? 0 : jit(rng))) * dp});
        kind.push_back(wall ? kKindFixedBound : kKindFluid);
      }
    end = unsigned(pos.size());
    vel.assign(pos.size(), {0, 0, 0});
    press.assign(pos.size(), 0.0);
    rho.resize(pos.size());
    visc.resize(pos.size());
    mk.assign(pos.size(), 0);
    for (std::size_t i = 0; i < pos.size(); ++i) {
      rho[i] = 1000 + drho(rng);
      visc[i] = kind[i] == kKindFluid ? mu(pos[i].x / dp, pos[i].z / dp) : 0.0;
    }
    pack();
    h = 1.2 * std::sqrt(2.0) * dp;
    k = WendlandKernel<double>::make(h, 2);
    p.h = h;
    p.support2 = 4 * h * h;
    p.eta2 = 0.01 * h * h;
    p.massfluid = p.massbound = 1000 * dp * dp;
    p.visco = 1e-3;
    p.visco_bound = 1e-3;
    p.nn.visco_bound_factor = 1;
    for (auto& v : kv) v.assign(pos.size(), {0, 0, 0});
    dinv.assign(pos.size(), 0.0);
  }
  ParticleView<double> vview() const {
    return {unsigned(pos.size()), pos.data(), velrho.data(), pinv.data(), kind.data(), mk.data(), visc.data(), nullptr};
  }
  Neighbours<double, WendlandKernel<double>> nb() const { return {grid, &begin, &end, p, k}; }

  // --- Backend (serial) ---
  StateArrays<double> arrays() {
    StateArrays<double> a{};
    a.n = unsigned(pos.size());
    a.pos = pos.data();
    a.velrho = velrho.data();
    a.press = pinv.data();
    a.kind = kind.data();
    a.mk = mk.data();
    a.visc = visc.data();
    return a;
  }
  KrylovArrays<double> krylov() {
    return {kv[0].data(), kv[1].data(), kv[2].data(), kv[3].data(), kv[4].data(), dinv.data(),
            kv[5].data(), kv[6].data(), kv[7].data(), kv[8].data()};
  }
  template <class F> void for_each(unsigned n, const F& f) {
    for (unsigned i = 0; i < n; ++i) f(i);
  }
  template <class F> double sum_over(unsigned n, const F& f) {
    double s = 0;
    for (unsigned i = 0; i < n; ++i) s += f(i);
    return s;
  }
};

}  // namespace fsph::test
