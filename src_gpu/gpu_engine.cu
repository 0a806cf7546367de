// CUDA engine: owns the particle arrays in device memory, sorts them into cells with CUB and
// launches the shared loop bodies (solver/step_bodies.h) as kernels. No formula lives here:
// the Stepper, the bodies and the physics are the very code the CPU engine runs.
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>
#include <cub/device/device_scan.cuh>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/iterator/reverse_iterator.h>

#include <cuda/functional>
#include <cuda/std/functional>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "core/error.h"
#include "device_buffer.cuh"
#include "gpu_entry.h"
#include "neighbours/cell_grid_setup.h"
#include "solver/snapshot_fields.h"
#include "solver/stepper.h"

namespace fsph {
namespace {

// Threads per block of the loop-body kernels: FIBERSPH_GPU_BLOCK (a benchmark knob), default 128
// (H100, 1-4 M particles: 7 % faster than 256, 30 % faster than 512; bench/results/gpu_block_size_h100.csv).
unsigned block_setting() {
  const char* v = std::getenv("FIBERSPH_GPU_BLOCK");
  const int b = v ? std::atoi(v) : 0;
  return b == 64 || b == 128 || b == 256 || b == 512 || b == 1024 ? unsigned(b) : 128u;
}
const unsigned kBlock = block_setting();
inline unsigned blocks_for(unsigned n) { return (n + kBlock - 1) / kBlock; }

// Bounds for the largest block allowed (1024) cap a body at 64 registers: the interaction kernel's 72
// left 7 blocks of 128 a SM, 64 leave 8 (H100: 4-5 % faster, same bits; bench/results/gpu_register_cap.md).
template <class F> __global__ void __launch_bounds__(1024) for_each_kernel(unsigned n, F body) {
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) body(i);
}

// The sort's gathers, several arrays a launch: element i of each array's sorted copy (in the
// scratch buffer) is element perm[i] of the array; then the copies go back in place.
struct GatherItem {
  std::uint8_t* data;  // the array
  std::uint8_t* tmp;   // its sorted copy
  unsigned size;       // bytes an element
};
constexpr int kGatherMax = 8;
struct GatherGroup {
  GatherItem item[kGatherMax];
  int count = 0;
};
// One element in the widest words its size allows (every base is 256-byte aligned).
__device__ inline void copy_element(const std::uint8_t* s, std::uint8_t* d, unsigned size) {
  if (size % 16 == 0) {
    for (unsigned b = 0; b < size; b += 16) *reinterpret_cast<uint4*>(d + b) = *reinterpret_cast<const uint4*>(s + b);
  } else if (size % 8 == 0) {
    for (unsigned b = 0; b < size; b += 8) *reinterpret_cast<uint2*>(d + b) = *reinterpret_cast<const uint2*>(s + b);
  } else if (size % 4 == 0) {
    for (unsigned b = 0; b < size; b += 4) *reinterpret_cast<unsigned*>(d + b) = *reinterpret_cast<const unsigned*>(s + b);
  } else if (size % 2 == 0) {
    for (unsigned b = 0; b < size; b += 2)
      *reinterpret_cast<unsigned short*>(d + b) = *reinterpret_cast<const unsigned short*>(s + b);
  } else {
    for (unsigned b = 0; b < size; ++b) d[b] = s[b];
  }
}
// One array of the group a row of blocks (blockIdx.y): uniform control flow in a block. The gather
// reads element perm[i]; the copy back is one contiguous range, moved in 16-byte words.
__global__ void gather_group_kernel(unsigned n, const unsigned* perm, GatherGroup g) {
  const GatherItem& it = g.item[blockIdx.y];
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) copy_element(it.data + std::size_t(perm[i]) * it.size, it.tmp + std::size_t(i) * it.size, it.size);
}
__global__ void copy_back_group_kernel(unsigned n, GatherGroup g) {
  const GatherItem& it = g.item[blockIdx.y];
  const std::size_t bytes = std::size_t(n) * it.size, words = bytes / 16;
  const std::size_t first = std::size_t(blockIdx.x) * blockDim.x + threadIdx.x, stride = std::size_t(gridDim.x) * blockDim.x;
  for (std::size_t w = first; w < words; w += stride)
    reinterpret_cast<uint4*>(it.data)[w] = reinterpret_cast<const uint4*>(it.tmp)[w];
  if (first < bytes % 16) it.data[words * 16 + first] = it.tmp[words * 16 + first];
}

// Cell key per particle (excluded ones sort past the last cell) and counts of exclusions.
__global__ void cell_keys_kernel(unsigned n, CellGrid g, const Vec3d* pos, const std::uint8_t* excl, unsigned* key,
                                 unsigned* idx, unsigned long long* counts) {
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  idx[i] = i;
  if (excl[i] != kKeep) {
    key[i] = g.ncells();
    atomicAdd(&counts[excl[i]], 1ULL);
  } else {
    key[i] = g.cell_of(pos[i]);
  }
}

// Member-wise maximum (the terms are not NaN: the same value as cuda::maximum on each member).
struct TermsMaximum {
  template <class T> __host__ __device__ MaxTerms<T> operator()(const MaxTerms<T>& x, const MaxTerms<T>& y) const {
    return {x.a < y.a ? y.a : x.a, x.b < y.b ? y.b : x.b, x.c < y.c ? y.c : x.c};
  }
};

// Particles flagged since the last sort, by reason (flags are rare: few atomics).
__global__ void count_flags_kernel(unsigned n, const std::uint8_t* excl, unsigned long long* counts) {
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n && excl[i] != kKeep) atomicAdd(&counts[excl[i]], 1ULL);
}

// Start of every cell in the sorted keys (lower bound), for c = 0 .. ncells + 1: empty cells get
// the start of the next one, so a run of neighbouring cells is one contiguous range, as on the CPU.
__global__ void cell_starts_kernel(unsigned ncells_plus2, unsigned n, const unsigned* key, unsigned* start) {
  const unsigned c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= ncells_plus2) return;
  unsigned lo = 0, hi = n;
  while (lo < hi) {
    const unsigned mid = (lo + hi) / 2;
    if (key[mid] < c) lo = mid + 1;
    else hi = mid;
  }
  start[c] = lo;
}

// The same from the particles' side: the first particle of each non-empty cell marks its start
// (start[] holds ~0u before), and start[ncells + 1] = n; a suffix minimum then gives every empty
// cell the start of the next non-empty one. Two passes over n keys and ncells + 2 starts instead
// of a binary search per cell (about 5 cells a particle at cells of 2h/3).
__global__ void cell_marks_kernel(unsigned ncells_plus2, unsigned n, const unsigned* key, unsigned* start) {
  const unsigned i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i == 0) start[ncells_plus2 - 1] = n;
  if (i < n && (i == 0 || key[i] != key[i - 1])) start[key[i]] = i;
}
// FIBERSPH_CELL_STARTS=search (a benchmark knob): the binary search per cell of sessions 1-20.
bool cell_starts_by_search() {
  const char* v = std::getenv("FIBERSPH_CELL_STARTS");
  return v && std::string(v) == "search";
}
const bool kStartsBySearch = cell_starts_by_search();

int end_bit_for(unsigned max_key) {
  int b = 1;
  while (b < 32 && (max_key >> b) != 0) ++b;
  return b;
}

template <class Real> class GpuEngine final : public Engine {
 public:
  GpuEngine(const SimSetup& s, const EngineOptions& o) : s_(s), stepper_(s_, *this) {
    int count = 0;
    FSPH_CUDA(cudaGetDeviceCount(&count));
    if (o.gpu_id < 0 || o.gpu_id >= count)
      throw RunError("GPU " + std::to_string(o.gpu_id) + " does not exist (" + std::to_string(count) + " found)");
    FSPH_CUDA(cudaSetDevice(o.gpu_id));
    cudaDeviceProp prop{};
    FSPH_CUDA(cudaGetDeviceProperties(&prop, o.gpu_id));
    device_ = std::string(prop.name) + ", " + std::to_string(prop.totalGlobalMem >> 20) + " MiB, sm_" +
              std::to_string(prop.major) + std::to_string(prop.minor);
    grid_ = make_cell_grid(s.domain, s.h, s.dim, gpu_cell_reach(s.domain, s.h, s.dim, s.pos.size(), s.cell_skin()),
                           s.cell_skin());
    const std::size_t n = s.pos.size();
    std::vector<VelRho<Real>> velrho(n);
    std::vector<Vec3<Real>> vel(n);
    std::vector<Real> rho(n);
    for (std::size_t i = 0; i < n; ++i) {
      vel[i] = vcast<Real>(s.vel[i]);
      rho[i] = Real(s.rho[i]);
      velrho[i] = {vel[i], rho[i]};
    }
    pos_.upload(s.pos);
    velrho_.upload(velrho);
    kind_.upload(s.kind);
    mk_.upload(s.mk);
    idp_.upload(s.idp);
    excl_.upload(std::vector<std::uint8_t>(n, kKeep));
    if (stepper_.symplectic()) {
      velpre_.resize(n);
      rhopre_.resize(n);
    } else {
      velm1_.upload(vel);
      rhom1_.upload(rho);
    }
    nn_ = s.visco_kind == kViscoNnLaminar || s.visco_kind == kViscoNnStress;
    stress_ = s.visco_kind == kViscoNnStress;
    shifting_ = s.params.shifting != 0;
    fibres_ = s.has_fibres();
    implicit_ = s.params.visco_implicit != 0;
    chebyshev_ = implicit_ && s.params.visco_implicit_precond == "chebyshev";
    if (implicit_) {
      kv_av_.upload(std::vector<Vec3<Real>>(n, Vec3<Real>{0, 0, 0}));
    }
    if (fibres_) {  // runs with fibres only
      std::vector<Sym3<Real>> a(n);
      for (std::size_t i = 0; i < n; ++i) a[i] = scast<Real>(s.orient[i]);
      orient_.upload(a);
      if (stepper_.symplectic()) orientpre_.resize(n);
      else orientm1_.upload(a);
      sum_d_.resize(1);
    }
    resize_rates(n);
    counts_d_.upload(std::vector<unsigned long long>(4, 0));
    pend_d_.upload(std::vector<unsigned long long>(4, 0));
    max_d_.resize(1);
    terms_d_.resize(1);
    dsum_d_.resize(1);  // every run: the kinetic energy (StopKineticRatio, run.json) is a sum
    nfluid_ = s.count(kKindFluid);
    n_ = unsigned(n);
  }

  // --- Engine ---
  std::string name() const override { return "gpu"; }
  std::string device() const override { return device_; }
  std::size_t active_particles() const override { return n_; }
  std::size_t fluid_particles() const override { return nfluid_ - pending_excluded(); }
  StepInfo step(double t) override { return stepper_.step(t); }
  double max_fluid_speed() override { return stepper_.max_fluid_speed(); }
  double fluid_kinetic_energy() override { return stepper_.fluid_kinetic_energy(); }
  EngineCounters counters() const override {
    refresh_pending();
    EngineCounters c = stepper_.dt_counters();
    c.excluded_domain = excluded_[kOutOfDomain];
    c.excluded_rho = excluded_[kRhoOutOfRange];
    c.excluded_nonfinite = excluded_[kNotFinite];
    c.excluded_domain += pending_[kOutOfDomain];
    c.excluded_rho += pending_[kRhoOutOfRange];
    c.excluded_nonfinite += pending_[kNotFinite];
    return c;
  }
  int cell_reach() const override { return grid_.reach; }
  double cell_skin() const override { return grid_.skin; }
  double bytes_per_particle() const override {
    double b = pos_.bytes() + velrho_.bytes() + kind_.bytes() + mk_.bytes() + idp_.bytes() + excl_.bytes() +
               velm1_.bytes() + rhom1_.bytes() + velpre_.bytes() + rhopre_.bytes() + perm_.bytes() + cell_begin_.bytes() +
               scratch_.bytes() + cub_tmp_.bytes() + visc_.bytes() + nu_.bytes() + tau_.bytes() + gradc_.bytes() +
               divr_.bytes() + orient_.bytes() + orientm1_.bytes() + orientpre_.bytes() + dorient_.bytes() +
               vgrad_.bytes() + orient_fix_.bytes() + kv_rhs_.bytes() + kv_x_.bytes() + kv_r_.bytes() + kv_p_.bytes() + kv_q_.bytes() +
               kv_dinv_.bytes() + kv_z_.bytes() + kv_cd_.bytes() + kv_cr_.bytes() + kv_av_.bytes();
    return b / double(std::max(1u, n_));
  }
  std::vector<ProfileEntry> profile() const override { return prof_.entries(); }
  double next_dt() const override { return stepper_.next_dt(); }
  Snapshot snapshot(double t, std::uint64_t step) const override {
    const auto pos = pos_.download();
    const auto velrho = velrho_.download();
    const auto mk = mk_.download();
    const auto kind = kind_.download();
    const auto idp = idp_.download();
    const auto excl = excl_.download();
    const auto visc = visc_.download();
    const auto orient = orient_.download();
    return build_snapshot(t, step, n_, pos.data(), velrho.data(), mk.data(), kind.data(), idp.data(),
                          excl.data(), stepper_.params().eos, nn_ ? visc.data() : nullptr,
                          fibres_ ? orient.data() : nullptr, stepper_.params().orient.fibre_of_mk,
                          stepper_.snapshot_wrap());
  }

  // --- Backend for Stepper ---
  StateArrays<Real> arrays() {
    return {n_, pos_.data(), velrho_.data(), tr_.press, kind_.data(), mk_.data(), idp_.data(),
            excl_.data(), velm1_.data(), rhom1_.data(), velpre_.data(), rhopre_.data(), tr_.ace,
            tr_.arho, tr_.viscdt, visc_.data(), nu_.data(), tau_.data(), gradc_.data(), divr_.data(),
            orient_.data(), orientm1_.data(), orientpre_.data(), dorient_.data(), vgrad_.data(), orient_fix_.data(), tr_.pc};
  }
  KrylovArrays<Real> krylov() {
    return {kv_rhs_.data(), kv_x_.data(),  kv_r_.data(),  kv_p_.data(),  kv_q_.data(),
            kv_dinv_.data(), kv_z_.data(), kv_cd_.data(), kv_cr_.data(), kv_av_.data()};
  }
  CellGrid grid() const { return grid_; }
  const unsigned* cell_begin() const { return cell_begin_.data(); }
  const unsigned* cell_end() const { return cell_begin_.data() + 1; }
  template <class F> void for_each(unsigned n, const F& body) {
    if (n == 0) return;
    const double t0 = prof_start();
    for_each_kernel<<<blocks_for(n), kBlock>>>(n, body);
    FSPH_CUDA_LAUNCH();
    prof_stop(body_name(typeid(F)), t0);
    pending_valid_ = false;
    if constexpr (SetsFlags<F>::value) flags_counted_ = false;
  }
  template <class F> double max_over(unsigned n, const F& f) {
    return double(transform_reduce(n, f, cuda::maximum<Real>{}, Real(0), max_d_.data(), "reduce: max"));
  }
  // The maxima of a pass in one reduction and one copy back (the time step's terms, the move bound).
  template <class F> MaxTerms<double> max_terms_over(unsigned n, const F& f) {
    const MaxTerms<Real> m = transform_reduce(n, f, TermsMaximum{}, MaxTerms<Real>{0, 0, 0}, terms_d_.data(), "reduce: max");
    return {double(m.a), double(m.b), double(m.c)};
  }
  // Sum in double on the device (the Krylov dot products, whatever Real is); one scalar comes back.
  template <class F> double sum_over(unsigned n, const F& f) {
    return transform_reduce(n, f, cuda::std::plus<double>{}, 0.0, dsum_d_.data(), "reduce: sum");
  }
  std::uint64_t sum_of(const std::uint32_t* x, unsigned n) {
    if (n == 0) return 0;
    std::size_t bytes = 0;
    FSPH_CUDA(cub::DeviceReduce::Sum(nullptr, bytes, x, sum_d_.data(), int(n)));
    cub_tmp_.resize(bytes);
    FSPH_CUDA(cub::DeviceReduce::Sum(cub_tmp_.data(), bytes, x, sum_d_.data(), int(n)));
    std::uint32_t t = 0;  // at most n: one flag per particle
    FSPH_CUDA(cudaMemcpy(&t, sum_d_.data(), sizeof t, cudaMemcpyDeviceToHost));
    return t;
  }
  // Radix sort by cell key. The sort's inputs, the sorted keys (read only by the cell starts) and
  // CUB's temporary storage live in the scratch buffer that the gathers reuse afterwards, and the
  // transients after them (place_transients), so sorting costs only the permutation.
  void sort_cells(bool carry_start) {
    double t0 = prof_start();
    const unsigned n = n_, nc = grid_.ncells();
    perm_.resize(n);
    unsigned* key = nullptr;
    FSPH_CUDA(cudaMemset(counts_d_.data(), 0, 4 * sizeof(unsigned long long)));
    const std::size_t words = align_up(std::size_t(n) * sizeof(unsigned));
    std::size_t scan_bytes = 0;  // the cell starts' suffix minimum
    if (n) {
      const int end_bit = end_bit_for(nc);
      std::size_t bytes = 0;
      FSPH_CUDA(cub::DeviceRadixSort::SortPairs(nullptr, bytes, static_cast<unsigned*>(nullptr),
                                                static_cast<unsigned*>(nullptr), perm_.data(), perm_.data(), int(n), 0,
                                                end_bit));
      const auto none = thrust::make_reverse_iterator(static_cast<unsigned*>(nullptr));  // a size query
      FSPH_CUDA(
          cub::DeviceScan::InclusiveScan(nullptr, scan_bytes, none, none, cuda::minimum<unsigned>{}, int(nc + 2)));
      reserve_scratch(3 * words + std::max(bytes, scan_bytes), n);
      unsigned* key_in = reinterpret_cast<unsigned*>(scratch_.data());
      unsigned* idx_in = reinterpret_cast<unsigned*>(scratch_.data() + words);
      key = reinterpret_cast<unsigned*>(scratch_.data() + 2 * words);
      cell_keys_kernel<<<blocks_for(n), kBlock>>>(n, grid_, pos_.data(), excl_.data(), key_in, idx_in, counts_d_.data());
      FSPH_CUDA_LAUNCH();
      prof_stop("sort: cell keys", t0);
      t0 = prof_start();
      FSPH_CUDA(cub::DeviceRadixSort::SortPairs(scratch_.data() + 3 * words, bytes, key_in, key, idx_in, perm_.data(),
                                                int(n), 0, end_bit));
      prof_stop("sort: radix sort", t0);
      t0 = prof_start();
    }
    cell_begin_.resize(nc + 2);  // cell c spans [start[c], start[c + 1])
    if (kStartsBySearch || n == 0) {
      cell_starts_kernel<<<blocks_for(nc + 2), kBlock>>>(nc + 2, n, key, cell_begin_.data());
      FSPH_CUDA_LAUNCH();
    } else {  // CUB's storage where the sort's was: the sorted keys before it stay intact
      FSPH_CUDA(cudaMemsetAsync(cell_begin_.data(), 0xFF, (std::size_t(nc) + 2) * sizeof(unsigned)));
      cell_marks_kernel<<<blocks_for(n), kBlock>>>(nc + 2, n, key, cell_begin_.data());
      FSPH_CUDA_LAUNCH();
      const auto starts = thrust::make_reverse_iterator(cell_begin_.data() + std::size_t(nc) + 2);
      FSPH_CUDA(cub::DeviceScan::InclusiveScan(scratch_.data() + 3 * words, scan_bytes, starts, starts,
                                               cuda::minimum<unsigned>{}, int(nc + 2)));
    }
    // The flags counted since the last check (the driver counts them after every step) are the ones
    // the keys counted: no copy back, and no wait for the device here.
    unsigned long long counts[4];
    if (flags_counted_)
      for (int r = 0; r < 4; ++r) counts[r] = pending_[r];
    else
      FSPH_CUDA(cudaMemcpy(counts, counts_d_.data(), sizeof counts, cudaMemcpyDeviceToHost));
    prof_stop("sort: cell starts", t0);
    t0 = prof_start();
    unsigned removed = 0;
    for (int r = 1; r < 4; ++r) {
      excluded_[r] += counts[r];
      removed += unsigned(counts[r]);
    }
    nfluid_ -= removed;
    const unsigned nkeep = n - removed;
    gather_state(perm_.data(), nkeep, carry_start);
    n_ = nkeep;
    resize_rates(nkeep);
    for (auto& p : pending_) p = 0;
    pending_valid_ = true;
    flags_counted_ = true;
    prof_stop("sort: gather arrays", t0);
  }

  // Particles flagged in the last step and not yet removed by a sort.
  std::size_t pending_excluded() const {
    refresh_pending();
    return std::size_t(pending_[1] + pending_[2] + pending_[3]);
  }

 private:
  double prof_start() const {
    if (!prof_.on()) return 0;
    FSPH_CUDA(cudaDeviceSynchronize());
    return wall_now();
  }
  void prof_stop(const std::string& what, double t0) {
    if (!prof_.on()) return;
    FSPH_CUDA(cudaDeviceSynchronize());
    prof_.add(what, wall_now() - t0);
  }
  // op over f(0) .. f(n-1) from init, with CUB into out (one T on the device), copied back.
  template <class T, class Op, class F>
  T transform_reduce(unsigned n, const F& f, Op op, T init, T* out, const char* what) {
    if (n == 0) return init;
    const double t0 = prof_start();
    const thrust::counting_iterator<unsigned> first(0);
    std::size_t bytes = 0;
    FSPH_CUDA(cub::DeviceReduce::TransformReduce(nullptr, bytes, first, out, n, op, f, init));
    cub_tmp_.resize(bytes);
    FSPH_CUDA(cub::DeviceReduce::TransformReduce(cub_tmp_.data(), bytes, first, out, n, op, f, init));
    T r = init;
    FSPH_CUDA(cudaMemcpy(&r, out, sizeof r, cudaMemcpyDeviceToHost));
    prof_stop(what, t0);
    return r;
  }
  static std::size_t align_up(std::size_t b) { return (b + 255) / 256 * 256; }
  // Scratch for n particles: at least `bytes`, room for the largest gathered array and for the transients.
  void reserve_scratch(std::size_t bytes, unsigned n) {
    const std::size_t elem =
        std::max({sizeof(Vec3d), sizeof(VelRho<Real>), fibres_ ? sizeof(Sym3<Real>) : std::size_t(0)});
    const std::size_t need = std::max({bytes, align_up(elem * n), lay_out_transients(n, nullptr, nullptr)});
    if (need > scratch_.size()) scratch_.reset(need);
  }
  // The transients: arrays written after every sort (the cell-relative positions) or in every
  // interaction pass (pressures, rates) and dead at the next sort, which alone uses the scratch
  // buffer otherwise. Sharing it saves 24 bytes a particle in single precision, 32 in double.
  struct Transients {
    CellPos* pc = nullptr;  // single precision only: double runs read the double positions
    PressInv<Real>* press = nullptr;
    Vec3<Real>* ace = nullptr;
    Real *arho = nullptr, *viscdt = nullptr;
  };
  // One array after the other from base, each 256-byte aligned, into t; the bytes they take
  // (base and t null: only measured).
  static std::size_t lay_out_transients(unsigned n, std::uint8_t* base, Transients* t) {
    Transients measured;
    Transients& x = t ? *t : measured;
    std::size_t off = 0;
    const auto take = [&](auto*& a, bool used) {
      using T = std::remove_reference_t<decltype(*a)>;
      a = used && base ? reinterpret_cast<T*>(base + off) : nullptr;
      if (used) off += align_up(std::size_t(n) * sizeof(T));
    };
    take(x.pc, sizeof(Real) == sizeof(float));
    take(x.press, true);
    take(x.ace, true);
    take(x.arho, true);
    take(x.viscdt, true);
    return off;
  }
  void place_transients(unsigned n) {
    reserve_scratch(0, n);
    lay_out_transients(n, scratch_.data(), &tr_);
  }
  // Every per-particle state array (empty ones skipped: fibres, the Symplectic and implicit ones);
  // f(array, start): start marks the Symplectic start-of-step arrays, which SaveStart rewrites.
  template <class F> void for_each_state_array(F&& f) {
    f(pos_, false), f(velrho_, false), f(kind_, false), f(mk_, false), f(idp_, false), f(excl_, false);
    f(velm1_, false), f(rhom1_, false), f(velpre_, true), f(rhopre_, true);
    f(orient_, false), f(orientm1_, false), f(orientpre_, true), f(kv_av_, false);
  }
  // Sorted copies through the scratch buffer, written back in place (the arrays keep their storage),
  // as many arrays a launch as the buffer holds: two launches a group instead of two an array.
  // carry_start false: the start-of-step arrays are only resized.
  void gather_state(const unsigned* perm, unsigned n, bool carry_start) {
    GatherGroup g;
    std::size_t used = 0;
    const auto flush = [&] {
      if (g.count == 0) return;
      const dim3 blocks(blocks_for(n), unsigned(g.count));
      gather_group_kernel<<<blocks, kBlock>>>(n, perm, g);
      FSPH_CUDA_LAUNCH();
      copy_back_group_kernel<<<blocks, kBlock>>>(n, g);
      FSPH_CUDA_LAUNCH();
      g.count = 0;
      used = 0;
    };
    if (n)
      for_each_state_array([&](auto& v, bool start) {
        if (v.empty() || (start && !carry_start)) return;
        const std::size_t bytes = align_up(std::size_t(n) * sizeof(*v.data()));
        if (g.count == kGatherMax || used + bytes > scratch_.size()) flush();
        g.item[g.count++] = {reinterpret_cast<std::uint8_t*>(v.data()), scratch_.data() + used, unsigned(sizeof(*v.data()))};
        used += bytes;
      });
    flush();
    for_each_state_array([&](auto& v, bool) {
      if (!v.empty()) v.resize(n);  // n never exceeds the old size: no reallocation
    });
  }
  // Counted on the device: the driver asks after every step, and copying the flags of every
  // particle would cost more than the count.
  void refresh_pending() const {
    if (pending_valid_) return;
    FSPH_CUDA(cudaMemset(pend_d_.data(), 0, 4 * sizeof(unsigned long long)));
    if (n_) {
      count_flags_kernel<<<blocks_for(n_), kBlock>>>(n_, excl_.data(), pend_d_.data());
      FSPH_CUDA_LAUNCH();
    }
    unsigned long long c[4];
    FSPH_CUDA(cudaMemcpy(c, pend_d_.data(), sizeof c, cudaMemcpyDeviceToHost));
    for (int r = 0; r < 4; ++r) pending_[r] = r == 0 ? 0 : c[r];
    pending_valid_ = true;
    flags_counted_ = true;
  }
  void resize_rates(unsigned n) {
    place_transients(n);
    if (nn_) {  // recomputed by every interaction pass: resized, never gathered
      visc_.resize(n);
      nu_.resize(n);
      if (stress_) tau_.resize(6 * n);
    }
    if (shifting_) {
      gradc_.resize(n);
      divr_.resize(n);
    }
    if (fibres_) {  // rewritten by every pass / update: resized, never gathered
      dorient_.resize(n);
      vgrad_.resize(n);
      orient_fix_.resize(n);
    }
    if (implicit_) {  // Krylov vectors live within one update: resized, never gathered
      kv_rhs_.resize(n);
      for (auto* v : {&kv_x_, &kv_r_, &kv_p_, &kv_q_}) v->resize(n);
      kv_dinv_.resize(n);
      if (chebyshev_)
        for (auto* v : {&kv_z_, &kv_cd_, &kv_cr_}) v->resize(n);
    }
  }

  SimSetup s_;
  ProfileTable prof_;
  Stepper<Real, GpuEngine> stepper_;
  std::string device_;
  CellGrid grid_{};
  unsigned n_ = 0;
  std::size_t nfluid_ = 0;
  bool nn_ = false, stress_ = false, shifting_ = false, fibres_ = false, implicit_ = false, chebyshev_ = false;
  std::uint64_t excluded_[4] = {};
  mutable std::uint64_t pending_[4] = {};
  mutable bool pending_valid_ = true;
  mutable bool flags_counted_ = true;  // pending_ holds every flag set since the last sort (no check since)
  DeviceBuffer<Vec3d> pos_;
  Transients tr_;  // in the scratch buffer (place_transients)
  DeviceBuffer<VelRho<Real>> velrho_;  // velocity and density: one load per neighbour
  DeviceBuffer<Vec3<Real>> velm1_, velpre_, gradc_;
  DeviceBuffer<Real> rhom1_, rhopre_, max_d_, visc_, nu_, tau_, divr_;
  DeviceBuffer<MaxTerms<Real>> terms_d_;
  DeviceBuffer<std::uint8_t> kind_, excl_, cub_tmp_, scratch_;
  DeviceBuffer<std::uint16_t> mk_;
  DeviceBuffer<std::uint32_t> idp_, orient_fix_, sum_d_;
  DeviceBuffer<Sym3<Real>> orient_, orientm1_, orientpre_, dorient_;
  DeviceBuffer<Mat3<Real>> vgrad_;
  DeviceBuffer<unsigned> perm_, cell_begin_;  // sort permutation, cell starts
  DeviceBuffer<unsigned long long> counts_d_;
  mutable DeviceBuffer<unsigned long long> pend_d_;
  DeviceBuffer<Vec3<Real>> kv_rhs_, kv_av_;  // implicit viscosity only
  DeviceBuffer<KVec> kv_x_, kv_r_, kv_p_, kv_q_, kv_z_, kv_cd_, kv_cr_;  //   double whatever Real is
  DeviceBuffer<KrylovReal> kv_dinv_;
  DeviceBuffer<double> dsum_d_;
};

}  // namespace

bool gpu_engine_built() { return true; }

int gpu_device_count() {
  int n = 0;
  if (cudaGetDeviceCount(&n) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no driver / no device" error
    return 0;
  }
  return n;
}

std::unique_ptr<Engine> make_gpu_engine(const SimSetup& setup, const EngineOptions& opt) {
  // The first moment is not compiled in (no device parity run of it yet).
  if (setup.first_moment_correction())
    throw RunError("NNViscousFirstMoment 1 runs on the CPU engine only (its CPU/GPU parity has not been run yet); "
                   "run with -cpu or set NNViscousFirstMoment 0");
  if (gpu_device_count() == 0)
    throw RunError("no CUDA GPU is available on this machine (the GPU engine is built); run with -cpu");
  if (opt.double_precision) return std::make_unique<GpuEngine<double>>(setup, opt);
  return std::make_unique<GpuEngine<float>>(setup, opt);
}

}  // namespace fsph
