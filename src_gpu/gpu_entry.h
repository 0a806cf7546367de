// Plain C++ entry points of the CUDA engine: the rest of the build never sees CUDA headers.
#pragma once
#include <memory>
#include <string>

#include "solver/engine.h"
#include "solver/sim_setup.h"

namespace fsph {
bool gpu_engine_built();
// Number of usable GPUs (0 without a driver or device); never throws.
int gpu_device_count();
// Throws RunError with a clear message where the GPU engine cannot run.
std::unique_ptr<Engine> make_gpu_engine(const SimSetup& setup, const EngineOptions& opt);
}  // namespace fsph
