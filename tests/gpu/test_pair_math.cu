// pair_sqrt and pair_rcp (core/math.h) against IEEE sqrtf and 1/x on the device, over every float
// (2^32 bit patterns): the pair loop's shortcut must give the bits of the operations it replaces on
// its whole domain. Skipped where no GPU is present (CI compiles it; bench/gpu_change_check.sh runs it).
#include <cuda_runtime.h>
#include <gtest/gtest.h>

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

// The sweep must see failures where there are some: outside its domain pair_rcp differs from IEEE
// (1/inf is 0, pair_rcp(inf) NaN), so the same comparison there has to count them.
__global__ void outside(unsigned* differs) {
  const float inf = __uint_as_float(0x7f800000u);
  *differs = __float_as_uint(fsph::pair_rcp(inf)) != __float_as_uint(1.f / inf);
}

TEST(GpuPairMath, TheComparisonSeesAReciprocalOutsideTheDomain) {
  if (!have_gpu()) GTEST_SKIP() << "no CUDA device";
  unsigned h = 0, *d = nullptr;
  ASSERT_EQ(cudaMalloc(&d, sizeof h), cudaSuccess);
  outside<<<1, 1>>>(d);
  ASSERT_EQ(cudaMemcpy(&h, d, sizeof h, cudaMemcpyDeviceToHost), cudaSuccess);
  cudaFree(d);
  EXPECT_EQ(h, 1u);
}

}  // namespace
