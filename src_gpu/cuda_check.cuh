// Every CUDA call is checked; a failure becomes a RunError naming the call and place.
#pragma once
#include <cuda_runtime.h>

#include <string>

#include "core/error.h"

namespace fsph {
inline void cuda_check(cudaError_t e, const char* what, const char* file, int line) {
  if (e != cudaSuccess)
    throw RunError(std::string("CUDA error in ") + what + " (" + file + ":" + std::to_string(line) + "): " +
                   cudaGetErrorString(e));
}
}  // namespace fsph
#define FSPH_CUDA(x) ::fsph::cuda_check((x), #x, __FILE__, __LINE__)
#define FSPH_CUDA_LAUNCH() ::fsph::cuda_check(cudaGetLastError(), "kernel launch", __FILE__, __LINE__)
