// A typed device allocation (cudaMalloc, no managed memory) that grows but never shrinks.
#pragma once
#include <cstddef>
#include <vector>

#include "cuda_check.cuh"

namespace fsph {

template <class T> class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  ~DeviceBuffer() { if (p_) cudaFree(p_); }
  void resize(std::size_t n) {
    if (n > cap_) {
      T* q = nullptr;
      FSPH_CUDA(cudaMalloc(&q, n * sizeof(T)));
      if (p_) {
        FSPH_CUDA(cudaMemcpy(q, p_, n_ * sizeof(T), cudaMemcpyDeviceToDevice));
        FSPH_CUDA(cudaFree(p_));
      }
      p_ = q;
      cap_ = n;
    }
    n_ = n;
  }
  // Exactly n elements, contents discarded: frees the old storage before allocating.
  void reset(std::size_t n) {
    if (p_) FSPH_CUDA(cudaFree(p_));
    p_ = nullptr;
    n_ = cap_ = 0;
    resize(n);
  }
  void upload(const std::vector<T>& v) {
    resize(v.size());
    if (!v.empty()) FSPH_CUDA(cudaMemcpy(p_, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice));
  }
  std::vector<T> download() const {
    std::vector<T> v(n_);
    if (n_) FSPH_CUDA(cudaMemcpy(v.data(), p_, n_ * sizeof(T), cudaMemcpyDeviceToHost));
    return v;
  }
  void swap(DeviceBuffer& o) {
    std::swap(p_, o.p_);
    std::swap(n_, o.n_);
    std::swap(cap_, o.cap_);
  }
  T* data() const { return p_; }
  std::size_t size() const { return n_; }
  std::size_t bytes() const { return cap_ * sizeof(T); }
  bool empty() const { return n_ == 0; }

 private:
  T* p_ = nullptr;
  std::size_t n_ = 0, cap_ = 0;
};

}  // namespace fsph
