// Host-device markers: physics headers compile under g++ and nvcc alike.
#pragma once
#if defined(__CUDACC__)
#define FIBERSPH_HD __host__ __device__
#define FIBERSPH_INL __host__ __device__ __forceinline__
#else
#define FIBERSPH_HD
#define FIBERSPH_INL inline
#endif
