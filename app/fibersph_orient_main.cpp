// fibersph-orient: the Folgar-Tucker orientation equation at a point in a homogeneous flow of
// constant velocity gradient L, integrated with adaptive Dormand-Prince 5(4) (PHYSICS.md
// sections 3 and 4). Same physics functions as the SPH engines; output CSV on stdout.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/eigen_sym3.h"
#include "core/sym_tensor.h"
#include "physics/closures.h"
#include "physics/ode_rk45.h"
#include "physics/orientation.h"

namespace {

const char* kUsage =
    "usage: fibersph-orient --L \"L11 L12 L13 L21 L22 L23 L31 L32 L33\" --aspect R --tmax T --dt-out D\n"
    "                       [--ci C] [--closure ibof|hybrid|quadratic|linear] [--init iso|\"a11 a22 a33 a12 a13 a23\"]\n"
    "                       [--tol TOL]\n"
    "  --L        velocity gradient L_ij = dv_i/dx_j [1/s], row by row (simple shear v = (G y,0,0): \"0 G 0 0 0 0 0 0 0\")\n"
    "  --aspect   fibre aspect ratio r_e > 0; lambda = (r_e^2 - 1)/(r_e^2 + 1)\n"
    "  --ci       interaction coefficient C_I >= 0 (default 0)\n"
    "  --closure  closure for a4 (default ibof)\n"
    "  --init     initial orientation tensor: iso (I/3, default) or its 6 components, trace 1, semi-definite\n"
    "  --tmax     end time [s] > 0;  --dt-out  output interval [s] > 0 (T itself is always written)\n"
    "  --tol      relative and absolute tolerance of the integrator (default 1e-9)\n"
    "Output (stdout): CSV t,a11,a12,a13,a22,a23,a33 at t = 0, D, 2D, ..., T.\n";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "fibersph-orient: %s\n%s", msg.c_str(), kUsage);
  std::exit(2);
}

bool parse_numbers(const std::string& s, std::vector<double>& out) {
  std::istringstream in(s);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0' || !std::isfinite(x)) return false;
    out.push_back(x);
  }
  return true;
}

double number(const std::string& opt, const std::string& v) {
  std::vector<double> x;
  if (!parse_numbers(v, x) || x.size() != 1) usage_error(opt + " needs one finite number, got '" + v + "'");
  return x[0];
}

std::array<double, 6> to_state(const fsph::Sym3<double>& a) { return {a.xx, a.yy, a.zz, a.xy, a.xz, a.yz}; }

}  // namespace

int main(int argc, char** argv) {
  using namespace fsph;
  std::string l_arg, init = "iso";
  double aspect = -1, ci = 0, tmax = -1, dt_out = -1, tol = 1e-9;
  Closure closure = Closure::ibof;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") { std::printf("%s", kUsage); return 0; }
    if (a.rfind("--", 0) != 0) usage_error("unexpected argument '" + a + "'");
    if (i + 1 >= argc) usage_error(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--L") l_arg = v;
    else if (a == "--aspect") aspect = number(a, v);
    else if (a == "--ci") ci = number(a, v);
    else if (a == "--closure") { if (!closure_from_name(v.c_str(), closure)) usage_error("unknown closure '" + v + "' (allowed: ibof, hybrid, quadratic, linear)"); }
    else if (a == "--init") init = v;
    else if (a == "--tmax") tmax = number(a, v);
    else if (a == "--dt-out") dt_out = number(a, v);
    else if (a == "--tol") tol = number(a, v);
    else usage_error("unknown option '" + a + "'");
  }
  if (l_arg.empty()) usage_error("--L is required");
  std::vector<double> lv;
  if (!parse_numbers(l_arg, lv) || lv.size() != 9) usage_error("--L needs 9 finite numbers, got '" + l_arg + "'");
  if (!(aspect > 0)) usage_error("--aspect R is required and must be > 0");
  if (!(ci >= 0)) usage_error("--ci must be >= 0");
  if (!(tmax > 0)) usage_error("--tmax T is required and must be > 0");
  if (!(dt_out > 0)) usage_error("--dt-out D is required and must be > 0");
  if (!(tol > 0 && tol < 1)) usage_error("--tol must be in (0, 1)");
  if (tmax / dt_out > 1e7) usage_error("--tmax/--dt-out asks for more than 1e7 output rows");

  Sym3<double> a0 = sym3_isotropic<double>();
  if (init != "iso") {
    std::vector<double> av;
    if (!parse_numbers(init, av) || av.size() != 6)
      usage_error("--init needs 'iso' or 6 numbers a11 a22 a33 a12 a13 a23, got '" + init + "'");
    a0 = load_sym3(av.data());
    const double w_min = eigen_sym3(a0).w[2];
    if (std::fabs(trace(a0) - 1.0) > 1e-6 || w_min < -1e-9) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--init is not an orientation tensor: trace %.9g (must be 1), smallest eigenvalue %.3g (must be >= 0)",
                    trace(a0), w_min);
      usage_error(buf);
    }
  }

  Mat3<double> l;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l.m[i][j] = lv[3 * i + j];
  const auto params = FolgarTuckerParams<double>::make(aspect, ci);
  auto rhs = [&](double, const std::array<double, 6>& y) {
    return to_state(folgar_tucker_rhs(closure, load_sym3(y.data()), l, params));
  };

  Rk45Options opt;
  opt.rtol = opt.atol = tol;
  std::array<double, 6> y = to_state(a0);
  double t = 0, worst_w = 0, worst_tr = 0;
  const long n_out = long(std::floor(tmax / dt_out * (1 + 1e-12)));
  std::printf("t,a11,a12,a13,a22,a23,a33\n");
  for (long k = 0;; ++k) {
    const double tk = k <= n_out ? double(k) * dt_out : tmax;
    if (k > 0) {
      const Rk45Result<6> r = rk45_integrate<6>(rhs, t, y, tk, opt);
      if (!r.ok) {
        std::fprintf(stderr, "fibersph-orient: integration failed between t = %.9g and %.9g (%ld steps)\n", t, tk,
                     r.accepted + r.rejected);
        return 1;
      }
      y = r.y;
      opt.h0 = r.h_next;
      t = tk;
    }
    std::printf("%.15g,%.15g,%.15g,%.15g,%.15g,%.15g,%.15g\n", tk, y[0], y[3], y[4], y[1], y[5], y[2]);
    const Sym3<double> a = load_sym3(y.data());
    worst_w = std::fmin(worst_w, eigen_sym3(a).w[2]);
    worst_tr = std::fmax(worst_tr, std::fabs(trace(a) - 1.0));
    if (k >= n_out && tk >= tmax * (1 - 1e-12)) break;
  }
  // The point solver applies no correction: it shows what the model does.
  if (worst_w < -1e-6 || worst_tr > 1e-6)
    std::fprintf(stderr, "fibersph-orient: warning: %s left the physical set (smallest eigenvalue %.3g, trace error %.3g)\n",
                 closure_name(closure), worst_w, worst_tr);
  return 0;
}
