// Keeps the orientation headers compiling under nvcc (DESIGN.md): every closure, the
// Folgar-Tucker right-hand side, the correction and the eigen-decomposition in device code.
#include "core/eigen_sym3.h"
#include "physics/closures.h"
#include "physics/orientation.h"

namespace fsph {
__global__ void orientation_headers_check_kernel(float* out, int* fixes) {
  const Mat3<float> l = {{{0.f, 1.f, 0.f}, {0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}}};
  const auto p = FolgarTuckerParams<float>::make(10.0, 0.01);
  Sym3<float> a = sym3_isotropic<float>();
  for (int c = 0; c < 4; ++c) a = a + 0.01f * folgar_tucker_rhs(Closure(c), a, l, p);
  a = a + 0.01f * folgar_tucker_rhs<Closure::ibof>(a, l, p);
  fixes[0] = restore_orientation(a) ? 1 : 0;
  const EigenSym3 e = eigen_sym3(a);
  Closure c;
  const float a4 = a4_component(closure_basis<Closure::hybrid>(a), a, 0, 1, 0, 1);
  out[0] = a.xy + a4 + float(e.w[0] + e.v[0].x) + (closure_from_name("ibof", c) ? 1.f : 0.f);
}
}  // namespace fsph
