// Keeps every src_common/physics header compiling under nvcc (DESIGN.md).
#include "core/math.h"
#include "core/vec3.h"
#include "neighbours/cell_grid.h"
#include "physics/dispatch.h"
#include "physics/eos.h"
#include "physics/integrators.h"
#include "physics/interaction.h"
#include "physics/kernels.h"
#include "physics/particle_checks.h"
#include "physics/sph_params.h"
#include "physics/time_step.h"
#include "solver/step_bodies.h"

namespace fsph {
__global__ void physics_headers_check_kernel(float* out) {
  const auto k = WendlandKernel<float>::make(0.1, 3);
  const TaitEos<float> e{1000.f, 1e5f, 7.f};
  out[0] = k.w(0.05f) + k.fac(0.05f) + e.pressure(1001.f) + float(choose_dt(0.1, 0.2, 10, 1, 0, 0, 0.125).dt);
}
}  // namespace fsph
