#include "case/particle_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "core/error.h"

namespace fsph {
namespace {

using Op = DrawCommand::Op;
constexpr std::uint16_t kTemp = 0xFFFF;  // marks points reached by a running flood fill

double comp(const Vec3d& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }

// world = m * local + t
struct Affine {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double t[3] = {0, 0, 0};
  Vec3d apply(const Vec3d& p) const {
    return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + t[0], m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + t[1],
            m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + t[2]};
  }
  double axis_scale(int a) const { return std::sqrt(m[0][a] * m[0][a] + m[1][a] * m[1][a] + m[2][a] * m[2][a]); }
};

Affine compose(const Affine& a, const Affine& b) {
  Affine r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    r.t[i] = a.m[i][0] * b.t[0] + a.m[i][1] * b.t[1] + a.m[i][2] * b.t[2] + a.t[i];
  }
  return r;
}

Affine inverse(const Affine& a) {
  const auto& m = a.m;
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Affine r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      r.m[i][j] = (m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]) / det;
    }
  for (int i = 0; i < 3; ++i) r.t[i] = -(r.m[i][0] * a.t[0] + r.m[i][1] * a.t[1] + r.m[i][2] * a.t[2]);
  return r;
}

// Exact values for multiples of 90 degrees, so such rotations map lattice points onto lattice points.
double clean(double v) {
  for (double k : {-1.0, 0.0, 1.0})
    if (std::fabs(v - k) < 1e-15) return k;
  return v;
}

Affine rotation(double deg, Vec3d u) {
  const double n = std::sqrt(norm2(u));
  u = (1.0 / n) * u;
  const double a = deg * kPi / 180, c = clean(std::cos(a)), s = clean(std::sin(a)), k = 1 - c;
  Affine r;
  const double R[3][3] = {{c + u.x * u.x * k, u.x * u.y * k - u.z * s, u.x * u.z * k + u.y * s},
                          {u.y * u.x * k + u.z * s, c + u.y * u.y * k, u.y * u.z * k - u.x * s},
                          {u.z * u.x * k - u.y * s, u.z * u.y * k + u.x * s, c + u.z * u.z * k}};
  std::copy(&R[0][0], &R[0][0] + 9, &r.m[0][0]);
  return r;
}

struct Bounds {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  bool empty() const { return lo[0] > hi[0]; }
  void add(const Vec3d& p) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], comp(p, a)), hi[a] = std::max(hi[a], comp(p, a));
  }
  void merge(const Bounds& b) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], b.lo[a]), hi[a] = std::max(hi[a], b.hi[a]);
  }
};

// World bounds of the local box [lo, hi] under M.
Bounds world_bounds(const Affine& M, const double lo[3], const double hi[3]) {
  Bounds b;
  for (int c = 0; c < 8; ++c) b.add(M.apply({(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]}));
  return b;
}

// Dense grid of spacing h = dp/sub over absolute lattice indices (index 0 = pointref).
// With sub = 2 only all-even (cubic) and all-odd (body-centred) index triples are lattice sites.
struct Grid {
  double dp = 0;
  int sub = 1;
  Vec3d ref{0, 0, 0};
  bool two_d = false;
  double y2d = 0;
  long long lo[3] = {0, 0, 0}, hi[3] = {-1, -1, -1}, n[3] = {0, 0, 0};
  std::vector<std::uint16_t> code;

  std::size_t idx(long long I, long long J, long long K) const {
    return std::size_t(I - lo[0]) + std::size_t(n[0]) * (std::size_t(J - lo[1]) + std::size_t(n[1]) * std::size_t(K - lo[2]));
  }
  // Exactly ref + i*dp on cubic sites ((2i*dp)/2 == i*dp in floating point).
  Vec3d pos(long long I, long long J, long long K) const {
    return {ref.x + double(I) * dp / sub, two_d ? y2d : ref.y + double(J) * dp / sub, ref.z + double(K) * dp / sub};
  }
  int site(long long I, long long J, long long K) const {  // 0 none, 1 cubic, 2 body-centred
    if (sub == 1) return 1;
    const bool i = I & 1, j = J & 1, k = K & 1;
    if (two_d) return i == k ? 1 + i : 0;
    return (i == j && j == k) ? 1 + i : 0;
  }
  bool inside(long long I, long long J, long long K) const {
    return I >= lo[0] && I <= hi[0] && J >= lo[1] && J <= hi[1] && K >= lo[2] && K <= hi[2];
  }
  // Index range covering world bounds b (one extra layer each side), clipped to the grid.
  bool range(const Bounds& b, long long r0[3], long long r1[3]) const {
    for (int a = 0; a < 3; ++a) {
      if (a == 1 && two_d) { r0[a] = r1[a] = 0; continue; }
      const double h = dp / sub, o = comp(ref, a);
      const double f0 = std::floor((b.lo[a] - o) / h) - 1, f1 = std::ceil((b.hi[a] - o) / h) + 1;
      r0[a] = f0 < double(lo[a]) ? lo[a] : (long long)f0;
      r1[a] = f1 > double(hi[a]) ? hi[a] : (long long)f1;
      if (r0[a] > r1[a]) return false;
    }
    return true;
  }
};

class Painter {
 public:
  Painter(const CaseDef& c, double dp, Grid* g) : c_(c), dp_(dp), g_(g) {}
  void run() {
    for (const auto& d : c_.commands) command(d);
  }
  const Bounds& used() const { return used_; }
  const std::vector<std::pair<int, bool>>& table() const { return table_; }  // code-1 -> (mk, fluid)

 private:
  int lattice() const { return fluid_ ? c_.constants.lattice_fluid : c_.constants.lattice_bound; }
  void need_mk(const DrawCommand& d, const char* what) const {
    if (!selected_)
      throw CaseError(c_.file, d.line, what, "", "drawing before any setmkfluid, setmkbound or setmkvoid",
                      "a setmk... command first");
  }
  void select(int mk, bool fluid, int line) {
    selected_ = true;
    fluid_ = fluid;
    auto key = std::make_pair(mk, fluid);
    auto it = codes_.find(key);
    if (it == codes_.end()) {
      if (table_.size() + 1 >= kTemp)
        throw CaseError(c_.file, line, fluid ? "setmkfluid" : "setmkbound", "mk", "too many distinct mk numbers",
                        "fewer than 65534");
      table_.push_back(key);
      it = codes_.emplace(key, std::uint16_t(table_.size())).first;
    }
    cur_ = it->second;
  }
  void command(const DrawCommand& d);
  void box(const DrawCommand& d);
  void round_shape(const DrawCommand& d);
  void fillbox(const DrawCommand& d);

  // Writes the current code at every lattice site in wb whose local position satisfies pred.
  template <class Pred> void paint(const Bounds& wb, Pred pred) {
    if (!g_) {
      if (cur_ != 0) used_.merge(wb);
      return;
    }
    long long r0[3], r1[3];
    if (!g_->range(wb, r0, r1)) return;
    const bool both = (cur_ == 0 || lattice() == 2);
    for (long long K = r0[2]; K <= r1[2]; ++K)
      for (long long J = r0[1]; J <= r1[1]; ++J)
        for (long long I = r0[0]; I <= r1[0]; ++I) {
          const int s = g_->site(I, J, K);
          if (!s || !pred(inv_.apply(g_->pos(I, J, K)))) continue;
          // A cubic-lattice shape also clears body-centred sites of earlier lattice-2 drawing.
          g_->code[g_->idx(I, J, K)] = (s == 1 || both) ? cur_ : 0;
        }
  }

  const CaseDef& c_;
  double dp_;
  Grid* g_;
  Bounds used_;
  Affine M_, inv_;
  std::string mode_ = "full";
  bool selected_ = false, fluid_ = false;
  std::uint16_t cur_ = 0;
  std::map<std::pair<int, bool>, std::uint16_t> codes_;
  std::vector<std::pair<int, bool>> table_;
};

void Painter::command(const DrawCommand& d) {
  auto transform = [&](const Affine& t) {
    M_ = compose(M_, t);
    inv_ = inverse(M_);
  };
  switch (d.op) {
    case Op::setmkfluid: return select(d.mk, true, d.line);
    case Op::setmkbound: return select(d.mk, false, d.line);
    case Op::setmkvoid: selected_ = true; cur_ = 0; return;
    case Op::setdrawmode: mode_ = d.mode; return;
    case Op::drawbox: need_mk(d, "drawbox"); return box(d);
    case Op::drawcylinder: need_mk(d, "drawcylinder"); return round_shape(d);
    case Op::drawsphere: need_mk(d, "drawsphere"); return round_shape(d);
    case Op::fillbox: need_mk(d, "fillbox"); return fillbox(d);
    case Op::move: {
      Affine t;
      t.t[0] = d.vec.x, t.t[1] = d.vec.y, t.t[2] = d.vec.z;
      return transform(t);
    }
    case Op::scale: {
      Affine t;
      t.m[0][0] = d.size.x, t.m[1][1] = d.size.y, t.m[2][2] = d.size.z;
      return transform(t);
    }
    case Op::rotate: return transform(rotation(d.angle, d.vec));
    case Op::matrixreset: M_ = inv_ = Affine(); return;
  }
}

void Painter::box(const DrawCommand& d) {
  const Vec3d p = d.points.at(0), e = p + d.size;
  const double lo[3] = {p.x, p.y, p.z}, hi[3] = {e.x, e.y, e.z};
  // A face is one lattice plane: planes are dp apart on lattice 1, dp/2 on lattice 2 (cubic and
  // body-centred planes alternate); erasing (void) acts on every site.
  const int sub = (c_.constants.lattice_bound == 2 || c_.constants.lattice_fluid == 2) ? 2 : 1;
  const double spacing = dp_ / (cur_ == 0 ? sub : lattice());
  double hl[3], tl[3];  // half plane spacing and tolerance, in local units per axis
  for (int a = 0; a < 3; ++a) hl[a] = 0.5 * spacing / M_.axis_scale(a), tl[a] = 1e-9 * dp_ / M_.axis_scale(a);
  // faces: 0 bottom (z-), 1 top (z+), 2 left (x-), 3 right (x+), 4 front (y-), 5 back (y+)
  static const char* names[6] = {"bottom", "top", "left", "right", "front", "back"};
  static const int fax[6] = {2, 2, 0, 0, 1, 1}, fside[6] = {0, 1, 0, 1, 0, 1};
  bool face[6] = {}, solid = false;
  for (const auto& w : d.boxfill) {
    if (w == "solid") solid = true;
    for (int f = 0; f < 6; ++f) face[f] = face[f] || w == "all" || w == names[f];
  }
  if (solid && mode_ != "solid") std::fill(face, face + 6, true);
  if (solid && mode_ == "face") solid = false;
  if (c_.two_d)  // faces whose normal lies along y do not exist in a single x-z plane
    for (int f = 0; f < 6; ++f)
      if (std::fabs(M_.m[1][fax[f]]) > 0.5 * M_.axis_scale(fax[f])) face[f] = false;

  double blo[3], bhi[3];
  for (int a = 0; a < 3; ++a) blo[a] = lo[a] - hl[a], bhi[a] = hi[a] + hl[a];
  if (solid)
    paint(world_bounds(M_, blo, bhi), [&](const Vec3d& l) {
      for (int a = 0; a < 3; ++a)
        if (comp(l, a) < lo[a] - tl[a] || comp(l, a) > hi[a] + tl[a]) return false;
      return true;
    });
  for (int f = 0; f < 6; ++f) {
    if (!face[f]) continue;
    const int ax = fax[f];
    const double v = fside[f] ? hi[ax] : lo[ax];
    double flo[3], fhi[3];
    std::copy(blo, blo + 3, flo), std::copy(bhi, bhi + 3, fhi);
    flo[ax] = v - hl[ax], fhi[ax] = v + hl[ax];
    paint(world_bounds(M_, flo, fhi), [&](const Vec3d& l) {
      for (int a = 0; a < 3; ++a) {
        const double x = comp(l, a);
        if (a == ax ? (x - v < -hl[a] || x - v >= hl[a]) : (x < lo[a] - hl[a] || x >= hi[a] + hl[a])) return false;
      }
      return true;
    });
  }
}

void Painter::round_shape(const DrawCommand& d) {
  const bool cyl = d.op == Op::drawcylinder;
  double smin = 1e300;
  for (int a = 0; a < 3; ++a) smin = std::min(smin, M_.axis_scale(a));
  const double hl = 0.5 * dp_ / smin, tl = 1e-9 * dp_ / smin, R = d.radius;
  const Vec3d p1 = d.points.at(0), p2 = cyl ? d.points.at(1) : p1;
  const double L = std::sqrt(norm2(p2 - p1));
  const Vec3d u = cyl ? (1.0 / L) * (p2 - p1) : Vec3d{0, 0, 1};
  const bool want_in = mode_ != "face", want_shell = mode_ != "solid";
  const double rin2 = R > hl ? (R - hl) * (R - hl) : -1, rout2 = (R + hl) * (R + hl), rtol2 = (R + tl) * (R + tl);
  const double m = R + 2 * hl;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
    lo[a] = std::min(comp(p1, a), comp(p2, a)) - m, hi[a] = std::max(comp(p1, a), comp(p2, a)) + m;
  paint(world_bounds(M_, lo, hi), [&](const Vec3d& l) {
    const Vec3d q = l - p1;
    const double t = cyl ? dot(q, u) : 0;
    const double r2 = norm2(q - t * u);
    if (want_in && r2 <= rtol2 && t >= -tl && t <= L + tl) return true;
    if (!want_shell) return false;
    if (!cyl) return r2 >= rin2 && r2 < rout2;
    if (r2 >= rout2 || t < -hl || t >= L + hl) return false;
    return r2 >= rin2 || t < hl || t >= L - hl;  // lateral shell or one of the end caps
  });
}

void Painter::fillbox(const DrawCommand& d) {
  const Vec3d p = d.points.at(0), e = p + d.size;
  const double lo[3] = {p.x, p.y, p.z}, hi[3] = {e.x, e.y, e.z};
  double tl[3], blo[3], bhi[3];
  for (int a = 0; a < 3; ++a) {
    const double s = M_.axis_scale(a);
    tl[a] = 1e-9 * dp_ / s, blo[a] = lo[a] - dp_ / s, bhi[a] = hi[a] + dp_ / s;
  }
  const Bounds wb = world_bounds(M_, blo, bhi);
  if (!g_) {
    if (cur_ != 0) used_.merge(wb);
    return;
  }
  if (cur_ == 0) return;  // filling with void changes nothing
  Grid& g = *g_;
  auto in_box = [&](long long I, long long J, long long K) {
    const Vec3d l = inv_.apply(g.pos(I, J, K));
    for (int a = 0; a < 3; ++a)
      if (comp(l, a) < lo[a] - tl[a] || comp(l, a) > hi[a] + tl[a]) return false;
    return true;
  };
  // Flood over the cubic sites from the one nearest the seed, through empty sites in the box.
  const Vec3d s = M_.apply(d.seed);
  const int st = g.sub;
  long long S[3];
  for (int a = 0; a < 3; ++a) S[a] = std::llround((comp(s, a) - comp(g.ref, a)) / dp_) * st;
  if (c_.two_d) S[1] = 0;
  if (!g.inside(S[0], S[1], S[2]) || g.code[g.idx(S[0], S[1], S[2])] != 0 || !in_box(S[0], S[1], S[2])) return;
  std::vector<std::size_t> stack{g.idx(S[0], S[1], S[2])};
  g.code[stack.back()] = kTemp;
  const std::size_t nx = std::size_t(g.n[0]), ny = std::size_t(g.n[1]);
  while (!stack.empty()) {
    const std::size_t id = stack.back();
    stack.pop_back();
    const long long I = g.lo[0] + (long long)(id % nx), J = g.lo[1] + (long long)((id / nx) % ny),
                    K = g.lo[2] + (long long)(id / nx / ny);
    for (int nb = 0; nb < 6; ++nb) {
      if (c_.two_d && nb >= 2 && nb < 4) continue;
      const long long dI = nb == 0 ? -st : nb == 1 ? st : 0, dJ = nb == 2 ? -st : nb == 3 ? st : 0,
                      dK = nb == 4 ? -st : nb == 5 ? st : 0;
      const long long a = I + dI, b = J + dJ, c = K + dK;
      if (!g.inside(a, b, c)) continue;
      const std::size_t nid = g.idx(a, b, c);
      if (g.code[nid] != 0 || !in_box(a, b, c)) continue;
      g.code[nid] = kTemp;
      stack.push_back(nid);
    }
  }
  long long r0[3], r1[3];
  if (!g.range(wb, r0, r1)) return;
  if (g.sub == 2 && lattice() == 2) {
    // A body-centred site is filled when the corners of its cell were reached by the flood or are
    // drawn particles (walls), at least one of them reached.
    for (long long K = r0[2]; K <= r1[2]; ++K)
      for (long long J = r0[1]; J <= r1[1]; ++J)
        for (long long I = r0[0]; I <= r1[0]; ++I) {
          if (g.site(I, J, K) != 2 || g.code[g.idx(I, J, K)] != 0 || !in_box(I, J, K)) continue;
          bool all = true, reached = false;
          for (int cnr = 0; cnr < 8 && all; ++cnr) {
            const long long a = I + ((cnr & 1) ? 1 : -1), c = K + ((cnr & 4) ? 1 : -1);
            const long long b = c_.two_d ? J : J + ((cnr & 2) ? 1 : -1);
            const std::uint16_t v = g.inside(a, b, c) ? g.code[g.idx(a, b, c)] : 0;
            all = v != 0;
            reached = reached || v == kTemp;
          }
          if (all && reached) g.code[g.idx(I, J, K)] = cur_;
        }
  }
  for (long long K = r0[2]; K <= r1[2]; ++K)
    for (long long J = r0[1]; J <= r1[1]; ++J)
      for (long long I = r0[0]; I <= r1[0]; ++I) {
        auto& v = g.code[g.idx(I, J, K)];
        if (v == kTemp) v = cur_;
      }
}

}  // namespace

GeneratedParticles generate_particles(const CaseDef& c, double dp_override) {
  const double dp = dp_override > 0 ? dp_override : c.dp;
  if (!(dp > 0)) throw CaseError(c.file, c.dp_line, "definition", "dp", "dp must be > 0", "a number > 0 (metres)");
  GeneratedParticles out;

  // First pass: where can particles be? The grid then covers only that part of the domain.
  Painter dry(c, dp, nullptr);
  dry.run();
  if (dry.used().empty()) return out;

  Grid g;
  g.dp = dp;
  g.sub = (c.constants.lattice_bound == 2 || c.constants.lattice_fluid == 2) ? 2 : 1;
  g.ref = c.pointref;
  g.two_d = c.two_d;
  g.y2d = c.pointmin.y;
  const double eps = 1e-9 * g.sub, h = dp / g.sub;
  std::size_t total = 1;
  for (int a = 0; a < 3; ++a) {
    if (a == 1 && c.two_d) {
      g.lo[a] = g.hi[a] = 0;
    } else {
      const double o = comp(c.pointref, a);
      const double lo = std::max(std::ceil((comp(c.pointmin, a) - o) / h - eps), std::floor((dry.used().lo[a] - o) / h) - 1);
      const double hi = std::min(std::floor((comp(c.pointmax, a) - o) / h + eps), std::ceil((dry.used().hi[a] - o) / h) + 1);
      if (lo > hi) return out;
      g.lo[a] = (long long)lo, g.hi[a] = (long long)hi;
    }
    g.n[a] = g.hi[a] - g.lo[a] + 1;
    if (double(total) * double(g.n[a]) > 4e9)
      // c.dp_line also for --dp: the definition element holds the box the lattice fills
      throw CaseError(c.file, c.dp_line, "definition", "dp",
                      "the lattice needs more than 4e9 grid points at dp=" + std::to_string(dp) +
                          (dp_override > 0 ? " (--dp on the command line)" : ""),
                      "a larger dp or a smaller pointmin..pointmax box");
    total *= std::size_t(g.n[a]);
  }
  g.code.assign(total, 0);

  Painter paint(c, dp, &g);
  paint.run();

  // Group codes as DualSPHysics orders particles: fixed, moving, fluid; each by mk.
  const auto& table = paint.table();
  std::set<int> moving;
  for (const auto& m : c.motions) moving.insert(m.ref_mk);
  std::vector<std::uint8_t> kind(table.size() + 1, 0);
  std::vector<std::size_t> count(table.size() + 1, 0), order;
  for (std::size_t k = 0; k < table.size(); ++k) {
    kind[k + 1] = table[k].second ? kFluid : (moving.count(table[k].first) ? kMovingBound : kFixedBound);
    order.push_back(k + 1);
  }
  for (auto v : g.code) ++count[v];
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return kind[a] != kind[b] ? kind[a] < kind[b] : table[a - 1].first < table[b - 1].first;
  });
  std::vector<std::size_t> next(table.size() + 1, 0);
  std::size_t n = 0;
  for (auto k : order) next[k] = n, n += count[k];
  out.pos.resize(n);
  out.mk.resize(n);
  out.kind.resize(n);
  std::size_t id = 0;
  for (long long K = g.lo[2]; K <= g.hi[2]; ++K)
    for (long long J = g.lo[1]; J <= g.hi[1]; ++J)
      for (long long I = g.lo[0]; I <= g.hi[0]; ++I, ++id) {
        const auto v = g.code[id];
        if (!v) continue;
        const std::size_t p = next[v]++;
        out.pos[p] = g.pos(I, J, K);
        out.mk[p] = std::uint16_t(table[v - 1].first);
        out.kind[p] = kind[v];
      }
  return out;
}

}  // namespace fsph
