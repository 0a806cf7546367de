// Keeps every src_common/physics header compiling under nvcc (DESIGN.md).
#include "core/math.h"
#include "core/vec3.h"
#include "neighbours/cell_grid.h"
#include "physics/dispatch.h"
#include "physics/eos.h"
#include "physics/implicit_viscosity.h"
#include "physics/integrators.h"
#include "physics/interaction.h"
#include "physics/kernels.h"
#include "physics/ode_rk45.h"  // host-only (point solver), but must still compile under nvcc
#include "physics/particle_checks.h"
#include "physics/rheology.h"
#include "physics/shifting.h"
#include "physics/strain_rate.h"
#include "physics/velocity_gradient.h"
#include "physics/viscous_operator.h"
#include "physics/sph_params.h"
#include "physics/time_step.h"
#include "solver/implicit_bodies.h"
#include "solver/step_bodies.h"

namespace fsph {
__global__ void physics_headers_check_kernel(float* out) {
  const auto k = WendlandKernel<float>::make(0.1, 3);
  const TaitEos<float> e{1000.f, 1e5f, 7.f};
  const HbpLaw<float> law{1.5f, 1.f, 440.f, 100.f, 0.f};
  out[0] = law.apparent_viscosity(out[1]) + k.w(0.05f) + k.fac(0.05f) + e.pressure(1001.f) + float(choose_dt(0.1, 0.2, 10, 1, 0, 0, 0.125).dt);
}
}  // namespace fsph
