// The one place where runtime case choices become template arguments: kernel, viscosity
// treatment and density diffusion. f is called as f(KernelTag<K>, IntTag<Visco>, IntTag<Ddt>).
#pragma once
#include <stdexcept>
#include <type_traits>

#include "physics/closures.h"
#include "physics/kernels.h"
#include "physics/sph_params.h"

namespace fsph {

template <class K> struct KernelTag { using type = K; };
template <int V> using IntTag = std::integral_constant<int, V>;

template <class Real, class F> void dispatch_physics(int kernel, int visco, int ddt, F&& f) {
  auto with_kernel = [&](auto ktag) {
    auto with_visco = [&](auto vtag) {
      switch (ddt) {
        case kDdtNone: return f(ktag, vtag, IntTag<kDdtNone>{});
        case kDdtMolteni: return f(ktag, vtag, IntTag<kDdtMolteni>{});
        case kDdtFourtakas: return f(ktag, vtag, IntTag<kDdtFourtakas>{});
        case kDdtFourtakasFull: return f(ktag, vtag, IntTag<kDdtFourtakasFull>{});
        default: throw std::invalid_argument("DensityDT must be 0..3");
      }
    };
    if (visco == kViscoArtificial) return with_visco(IntTag<kViscoArtificial>{});
    if (visco == kViscoLaminar) return with_visco(IntTag<kViscoLaminar>{});
    if (visco == kViscoNnLaminar) return with_visco(IntTag<kViscoNnLaminar>{});
    if (visco == kViscoNnStress) return with_visco(IntTag<kViscoNnStress>{});
    throw std::invalid_argument("viscosity treatment must be 1, 3, 4 or 5");
  };
  if (kernel == 1) return with_kernel(KernelTag<CubicKernel<Real>>{});
  if (kernel == 2) return with_kernel(KernelTag<WendlandKernel<Real>>{});
  throw std::invalid_argument("Kernel must be 1 or 2");
}

// Runs with fibres: the closure of the orientation rate. f is called as f(IntTag<Cl>), Cl a
// Closure value shared by every fibre mk, or kClosurePerMk (closure < 0: the mks differ and the
// body reads each one's closure at run time).
template <class F> void dispatch_closure(int closure, F&& f) {
  switch (closure) {
    case int(Closure::ibof): return f(IntTag<int(Closure::ibof)>{});
    case int(Closure::hybrid): return f(IntTag<int(Closure::hybrid)>{});
    case int(Closure::quadratic): return f(IntTag<int(Closure::quadratic)>{});
    case int(Closure::linear): return f(IntTag<int(Closure::linear)>{});
    default: return f(IntTag<kClosurePerMk>{});
  }
}

}  // namespace fsph
