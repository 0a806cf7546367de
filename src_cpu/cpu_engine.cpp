// OpenMP engine: owns the particle arrays in host memory, sorts them into cells and runs the
// shared loop bodies (solver/step_bodies.h) in parallel loops. No formula lives here.
#include "cpu_engine.h"

#include <omp.h>

#include <algorithm>
#include <fstream>
#include <vector>

#include "neighbours/cell_grid_setup.h"
#include "solver/snapshot_fields.h"
#include "solver/stepper.h"

namespace fsph {
namespace {

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

// carry false: v's contents are dead (rewritten before read), so only its count follows the sort.
template <class T> void gather(std::vector<T>& v, const std::vector<unsigned>& perm, std::vector<T>& tmp, bool carry = true) {
  if (v.empty()) return;
  if (!carry) return v.resize(perm.size());
  tmp.resize(perm.size());
  const long n = long(perm.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) tmp[i] = v[perm[i]];
  v.swap(tmp);
}

template <class T> T* ptr(std::vector<T>& v) { return v.empty() ? nullptr : v.data(); }

template <class Real> class CpuEngine final : public Engine {
 public:
  CpuEngine(const SimSetup& s, const EngineOptions& o) : s_(s), stepper_(s_, *this) {
    if (o.threads > 0) omp_set_num_threads(o.threads);
    grid_ = make_cell_grid(s.domain, s.h, s.dim, cell_reach_setting(), s.cell_skin());
    const std::size_t n = s.pos.size();
    pos_ = s.pos;
    velrho_.resize(n);
    for (std::size_t i = 0; i < n; ++i) velrho_[i] = {vcast<Real>(s.vel[i]), Real(s.rho[i])};
    kind_ = s.kind;
    mk_ = s.mk;
    idp_ = s.idp;
    excl_.assign(n, kKeep);
    if (stepper_.symplectic()) {
      velpre_.resize(n);
      rhopre_.resize(n);
    } else {
      velm1_.resize(n);
      rhom1_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        velm1_[i] = velrho_[i].vel;
        rhom1_[i] = velrho_[i].rho;
      }
    }
    nn_ = s.visco_kind == kViscoNnLaminar || s.visco_kind == kViscoNnStress;
    stress_ = s.visco_kind == kViscoNnStress;
    shifting_ = s.params.shifting != 0;
    fibres_ = s.has_fibres();
    implicit_ = s.params.visco_implicit != 0;
    chebyshev_ = implicit_ && s.params.visco_implicit_precond == "chebyshev";
    if (implicit_) kv_av_.assign(n, Vec3<Real>{0, 0, 0});
    if (fibres_) {  // runs with fibres only
      orient_.resize(n);
      for (std::size_t i = 0; i < n; ++i) orient_[i] = scast<Real>(s.orient[i]);
      if (stepper_.symplectic()) orientpre_.resize(n);
      else orientm1_ = orient_;
    }
    resize_rates(n);
    nfluid_ = s.count(kKindFluid);
  }

  // --- Engine ---
  std::string name() const override { return "cpu"; }
  std::string device() const override { return cpu_model() + " (" + std::to_string(omp_get_max_threads()) + " threads)"; }
  std::size_t active_particles() const override { return pos_.size(); }
  std::size_t fluid_particles() const override { return nfluid_ - pending_excluded(); }
  StepInfo step(double t) override { return stepper_.step(t); }
  double max_fluid_speed() override { return stepper_.max_fluid_speed(); }
  double fluid_kinetic_energy() override { return stepper_.fluid_kinetic_energy(); }
  EngineCounters counters() const override {
    EngineCounters c = stepper_.dt_counters();
    c.excluded_domain = excluded_[kOutOfDomain];
    c.excluded_rho = excluded_[kRhoOutOfRange];
    c.excluded_nonfinite = excluded_[kNotFinite];
    for (std::size_t i = 0; i < excl_.size(); ++i)  // flagged this step, removed at the next sort
      if (excl_[i] != kKeep) {
        c.excluded_domain += excl_[i] == kOutOfDomain;
        c.excluded_rho += excl_[i] == kRhoOutOfRange;
        c.excluded_nonfinite += excl_[i] == kNotFinite;
      }
    return c;
  }
  int cell_reach() const override { return grid_.reach; }
  double cell_skin() const override { return grid_.skin; }
  double bytes_per_particle() const override {
    const double n = double(std::max<std::size_t>(1, pos_.size()));
    double b = 0;
    b += bytes(pos_) + bytes(velrho_) + bytes(press_) + bytes(kind_) + bytes(mk_) + bytes(idp_) + bytes(excl_);
    b += bytes(velm1_) + bytes(rhom1_) + bytes(velpre_) + bytes(rhopre_);
    b += bytes(ace_) + bytes(arho_) + bytes(viscdt_) + bytes(key_) + bytes(perm_);
    b += bytes(visc_) + bytes(nu_) + bytes(tau_) + bytes(gradc_) + bytes(divr_);
    b += bytes(orient_) + bytes(orientm1_) + bytes(orientpre_) + bytes(dorient_) + bytes(vgrad_) + bytes(orient_fix_);
    b += bytes(cell_begin_) + bytes(cell_end_) + bytes(pc_);
    b += bytes(kv_rhs_) + bytes(kv_x_) + bytes(kv_r_) + bytes(kv_p_) + bytes(kv_q_) + bytes(kv_dinv_) + bytes(kv_z_) + bytes(kv_cd_) +
         bytes(kv_cr_) + bytes(kv_av_);
    return b / n;
  }
  std::vector<ProfileEntry> profile() const override { return prof_.entries(); }
  double next_dt() const override { return stepper_.next_dt(); }
  Snapshot snapshot(double t, std::uint64_t step) const override {
    return build_snapshot(t, step, pos_.size(), pos_.data(), velrho_.data(), mk_.data(), kind_.data(),
                          idp_.data(), excl_.data(), stepper_.params().eos, nn_ ? visc_.data() : nullptr,
                          fibres_ ? orient_.data() : nullptr, stepper_.params().orient.fibre_of_mk,
                          stepper_.snapshot_wrap());
  }

  // --- Backend for Stepper ---
  StateArrays<Real> arrays() {
    return {unsigned(pos_.size()), ptr(pos_), ptr(velrho_), ptr(press_), ptr(kind_), ptr(mk_), ptr(idp_),
            ptr(excl_), ptr(velm1_), ptr(rhom1_), ptr(velpre_), ptr(rhopre_), ptr(ace_), ptr(arho_),
            ptr(viscdt_), ptr(visc_), ptr(nu_), ptr(tau_), ptr(gradc_), ptr(divr_),
            ptr(orient_), ptr(orientm1_), ptr(orientpre_), ptr(dorient_), ptr(vgrad_), ptr(orient_fix_), ptr(pc_)};
  }
  KrylovArrays<Real> krylov() {
    return {ptr(kv_rhs_), ptr(kv_x_),  ptr(kv_r_),  ptr(kv_p_),  ptr(kv_q_),
            ptr(kv_dinv_), ptr(kv_z_), ptr(kv_cd_), ptr(kv_cr_), ptr(kv_av_)};
  }
  CellGrid grid() const { return grid_; }
  const unsigned* cell_begin() const { return cell_begin_.data(); }
  const unsigned* cell_end() const { return cell_end_.data(); }
  template <class F> void for_each(unsigned n, const F& body) {
    const double t0 = prof_.on() ? wall_now() : 0;
    // Dynamic chunks: cell order groups walls and fluid, whose per-particle work differs widely.
#pragma omp parallel for schedule(dynamic, 256)
    for (long i = 0; i < long(n); ++i) body(unsigned(i));
    if (prof_.on()) prof_.add(body_name(typeid(F)), wall_now() - t0);
  }
  template <class F> double max_over(unsigned n, const F& f) {
    const double t0 = prof_.on() ? wall_now() : 0;
    double m = 0;
#pragma omp parallel for schedule(static) reduction(max : m)
    for (long i = 0; i < long(n); ++i) {
      const double x = double(f(unsigned(i)));
      if (x > m) m = x;
    }
    if (prof_.on()) prof_.add("reduce: max", wall_now() - t0);
    return m;
  }
  template <class F> MaxTerms<double> max_terms_over(unsigned n, const F& f) {
    const double t0 = prof_.on() ? wall_now() : 0;
    double ma = 0, mb = 0, mc = 0;
#pragma omp parallel for schedule(static) reduction(max : ma, mb, mc)
    for (long i = 0; i < long(n); ++i) {
      const auto m = f(unsigned(i));
      if (double(m.a) > ma) ma = double(m.a);
      if (double(m.b) > mb) mb = double(m.b);
      if (double(m.c) > mc) mc = double(m.c);
    }
    if (prof_.on()) prof_.add("reduce: max", wall_now() - t0);
    return {ma, mb, mc};
  }
  template <class F> double sum_over(unsigned n, const F& f) {
    const double t0 = prof_.on() ? wall_now() : 0;
    double t = 0;
#pragma omp parallel for schedule(static) reduction(+ : t)
    for (long i = 0; i < long(n); ++i) t += double(f(unsigned(i)));
    if (prof_.on()) prof_.add("reduce: sum", wall_now() - t0);
    return t;
  }
  std::uint64_t sum_of(const std::uint32_t* x, unsigned n) {
    std::uint64_t t = 0;
#pragma omp parallel for schedule(static) reduction(+ : t)
    for (long i = 0; i < long(n); ++i) t += x[i];
    return t;
  }
  // Particles flagged since the last sort.
  std::size_t pending_excluded() const {
    return std::size_t(std::count_if(excl_.begin(), excl_.end(), [](std::uint8_t e) { return e != kKeep; }));
  }
  // Counting sort by cell (stable), dropping excluded particles; rebuilds the cell ranges.
  // carry_start false: the Symplectic start-of-step arrays are only resized (SaveStart refills them).
  void sort_cells(bool carry_start) {
    const double t0 = prof_.on() ? wall_now() : 0;
    const std::size_t n = pos_.size();
    const unsigned nc = grid_.ncells();
    key_.resize(n);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < long(n); ++i) key_[i] = excl_[i] == kKeep ? grid_.cell_of(pos_[i]) : nc;
    cell_begin_.assign(nc + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++cell_begin_[key_[i]];
      if (excl_[i] != kKeep) {
        ++excluded_[excl_[i]];
        --nfluid_;
      }
    }
    unsigned acc = 0;
    for (unsigned c = 0; c <= nc; ++c) {
      const unsigned k = cell_begin_[c];
      cell_begin_[c] = acc;
      acc += k;
    }
    const unsigned nkeep = cell_begin_[nc];
    perm_.resize(n);
    cell_end_ = cell_begin_;  // insertion cursor; ends as the end of each cell
    for (std::size_t i = 0; i < n; ++i) perm_[cell_end_[key_[i]]++] = unsigned(i);
    perm_.resize(nkeep);
    gather(pos_, perm_, tmp_pos_);
    gather(velrho_, perm_, tmp_velrho_);
    gather(kind_, perm_, tmp_u8_);
    gather(mk_, perm_, tmp_u16_);
    gather(idp_, perm_, tmp_u32_);
    gather(excl_, perm_, tmp_u8_);
    gather(velm1_, perm_, tmp_vel_);
    gather(rhom1_, perm_, tmp_real_);
    gather(orient_, perm_, tmp_orient_);  // empty (skipped) without fibres
    gather(orientm1_, perm_, tmp_orient_);
    // The Symplectic start-of-step arrays: the sort before the corrector carries them along.
    gather(velpre_, perm_, tmp_vel_, carry_start);
    gather(rhopre_, perm_, tmp_real_, carry_start);
    gather(orientpre_, perm_, tmp_orient_, carry_start);
    gather(kv_av_, perm_, tmp_vel_);  // implicit viscosity only (else empty)
    resize_rates(nkeep);
    if (prof_.on()) prof_.add("sort_cells", wall_now() - t0);
  }

 private:
  template <class T> static double bytes(const std::vector<T>& v) { return double(v.capacity() * sizeof(T)); }
  void resize_rates(std::size_t n) {
    if (sizeof(Real) == sizeof(float)) pc_.resize(n);  // rebuilt after every sort
    press_.resize(n);
    ace_.resize(n);
    arho_.resize(n);
    viscdt_.resize(n);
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
  Stepper<Real, CpuEngine> stepper_;
  CellGrid grid_{};
  std::size_t nfluid_ = 0;
  bool nn_ = false, stress_ = false, shifting_ = false, fibres_ = false, implicit_ = false, chebyshev_ = false;
  std::uint64_t excluded_[4] = {};
  std::vector<Vec3d> pos_, tmp_pos_;
  std::vector<VelRho<Real>> velrho_, tmp_velrho_;
  std::vector<CellPos> pc_;
  std::vector<Vec3<Real>> kv_rhs_, kv_av_;
  std::vector<KVec> kv_x_, kv_r_, kv_p_, kv_q_, kv_z_, kv_cd_, kv_cr_;  // double whatever Real is
  std::vector<KrylovReal> kv_dinv_;
  std::vector<Sym3<Real>> orient_, orientm1_, orientpre_, dorient_, tmp_orient_;
  std::vector<Mat3<Real>> vgrad_;
  std::vector<std::uint32_t> orient_fix_;
  std::vector<Vec3<Real>> velm1_, velpre_, ace_, tmp_vel_, gradc_;
  std::vector<Real> rhom1_, rhopre_, arho_, viscdt_, tmp_real_, visc_, nu_, tau_, divr_;
  std::vector<PressInv<Real>> press_;
  std::vector<std::uint8_t> kind_, excl_, tmp_u8_;
  std::vector<std::uint16_t> mk_, tmp_u16_;
  std::vector<std::uint32_t> idp_, tmp_u32_;
  std::vector<unsigned> key_, perm_, cell_begin_, cell_end_;
};

}  // namespace

std::unique_ptr<Engine> make_cpu_engine(const SimSetup& setup, const EngineOptions& opt) {
  if (opt.double_precision) return std::make_unique<CpuEngine<double>>(setup, opt);
  return std::make_unique<CpuEngine<float>>(setup, opt);
}

}  // namespace fsph
