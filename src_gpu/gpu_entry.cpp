// Without nvcc the GPU engine is not built: -gpu is refused with a clear message.
#include "gpu_entry.h"

#include "core/error.h"

namespace fsph {
#ifndef FIBERSPH_HAVE_CUDA
bool gpu_engine_built() { return false; }
int gpu_device_count() { return 0; }
std::unique_ptr<Engine> make_gpu_engine(const SimSetup&, const EngineOptions&) {
  throw RunError("the GPU engine is not part of this build (no CUDA compiler was found when it was configured); run with -cpu");
}
#endif
}  // namespace fsph
