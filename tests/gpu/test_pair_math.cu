// pair_sqrt and pair_rcp (core/math.h) against IEEE sqrtf and 1/x on the device, over every float
// (2^32 bit patterns): the pair loop's shortcut must give the bits of the operations it replaces on
// its whole domain. Skipped where no GPU is present (CI compiles it; bench/gpu_change_check.sh runs it).
#include <cuda_runtime.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/math.h"

namespace {

struct Mismatches {
  unsigned long long sqrt_count, rcp_count;
  unsigned sqrt_first, rcp_first;  // the smallest failing bit pattern (0xFFFFFFFF: none)
};

__device__ bool finite_bits(unsigned b) { return (b & 0x7f800000u) != 0x7f800000u; }

__global__ void sweep(Mismatches* m) {
  const unsigned long long stride = static_cast<unsigned long long>(gridDim.x) * blockDim.x;
  for (unsigned long long k = blockIdx.x * blockDim.x + threadIdx.x; k < (1ull << 32); k += stride) {
    const unsigned b = unsigned(k);
    const float x = __uint_as_float(b);
    // pair_sqrt's domain: a squared distance, finite and >= 0 (0 below 2^-100 on both engines).
    if (finite_bits(b) && !(b >> 31)) {
      const float ref = x < 0x1p-100f ? 0.f : sqrtf(x);
      if (__float_as_uint(fsph::pair_sqrt(x)) != __float_as_uint(ref)) {
        atomicAdd(&m->sqrt_count, 1ull);
        atomicMin(&m->sqrt_first, b);
      }
    }
    // pair_rcp's domain: x and 1/x normal (either sign).
    const float ax = fabsf(x);
    if (ax >= 0x1p-126f && ax < 0x1p126f) {
      const float ref = 1.f / x;
      if (__float_as_uint(fsph::pair_rcp(x)) != __float_as_uint(ref)) {
        atomicAdd(&m->rcp_count, 1ull);
        atomicMin(&m->rcp_first, b);
      }
    }
  }
}

bool have_gpu() {
  int n = 0;
  return cudaGetDeviceCount(&n) == cudaSuccess && n > 0;
}

TEST(GpuPairMath, SqrtAndReciprocalGiveTheIeeeBitsOnEveryFloatOfTheirDomain) {
  if (!have_gpu()) GTEST_SKIP() << "no CUDA device";
  Mismatches h{0, 0, 0xFFFFFFFFu, 0xFFFFFFFFu}, *d = nullptr;
  ASSERT_EQ(cudaMalloc(&d, sizeof h), cudaSuccess);
  ASSERT_EQ(cudaMemcpy(d, &h, sizeof h, cudaMemcpyHostToDevice), cudaSuccess);
  sweep<<<4096, 256>>>(d);
  ASSERT_EQ(cudaGetLastError(), cudaSuccess);
  ASSERT_EQ(cudaMemcpy(&h, d, sizeof h, cudaMemcpyDeviceToHost), cudaSuccess);
  cudaFree(d);
  EXPECT_EQ(h.sqrt_count, 0u) << "first failing pattern 0x" << std::hex << h.sqrt_first;
  EXPECT_EQ(h.rcp_count, 0u) << "first failing pattern 0x" << std::hex << h.rcp_first;
}

// The comparison must see failures where there are some, on the hardware (inputs from memory, so
// ptxas cannot fold them): outside their domains pair_rcp(inf) is NaN where IEEE gives 0, and
// pair_sqrt(1e-35) is 0 where sqrtf is not.
__global__ void outside(const float* x, unsigned* differs) {
  differs[0] = __float_as_uint(fsph::pair_rcp(x[0])) != __float_as_uint(1.f / x[0]);
  differs[1] = __float_as_uint(fsph::pair_sqrt(x[1])) != __float_as_uint(sqrtf(x[1]));
}

TEST(GpuPairMath, TheComparisonSeesResultsOutsideTheDomain) {
  if (!have_gpu()) GTEST_SKIP() << "no CUDA device";
  const float in[2] = {std::numeric_limits<float>::infinity(), 1e-35f};
  unsigned out[2] = {0, 0}, *d = nullptr;
  float* x = nullptr;
  ASSERT_EQ(cudaMalloc(&d, sizeof out), cudaSuccess);
  ASSERT_EQ(cudaMalloc(&x, sizeof in), cudaSuccess);
  ASSERT_EQ(cudaMemcpy(x, in, sizeof in, cudaMemcpyHostToDevice), cudaSuccess);
  outside<<<1, 1>>>(x, d);
  ASSERT_EQ(cudaMemcpy(out, d, sizeof out, cudaMemcpyDeviceToHost), cudaSuccess);
  cudaFree(d);
  cudaFree(x);
  EXPECT_EQ(out[0], 1u) << "pair_rcp(inf)";
  EXPECT_EQ(out[1], 1u) << "pair_sqrt(1e-35)";
}

}  // namespace
