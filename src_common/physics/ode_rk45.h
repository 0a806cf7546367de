// Adaptive Dormand-Prince 5(4) integrator for small ODE systems dy/dt = f(t, y) (host only).
// Dormand & Prince (1980), J. Comput. Appl. Math. 6:19-26; Hairer, Norsett & Wanner, Solving
// ODEs I, section II.5 (step-size control, eq. 4.11-4.13). The 5th-order solution is propagated
// (local extrapolation); the error estimate is the difference to the embedded 4th-order one,
// measured per component against atol + rtol max(|y_old|, |y_new|) in the RMS norm. Used by the
// orientation point solver and the tests, so that their results reflect the model, not the steps.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <utility>

namespace fsph {

struct Rk45Options {
  double rtol = 1e-9, atol = 1e-9;
  double h0 = 0;             // first step; 0 picks one from |f(t0, y0)|
  long max_steps = 10000000;  // accepted + rejected
};

template <std::size_t N> struct Rk45Result {
  std::array<double, N> y;
  long accepted = 0, rejected = 0;
  double h_next = 0;  // pass as h0 to continue where this call stopped
  bool ok = true;     // false: step size underflow, too many steps or a non-finite state
};

// Integrates from t0 to t1 (t1 > t0), landing exactly on t1.
template <std::size_t N, class F>
Rk45Result<N> rk45_integrate(F&& f, double t0, const std::array<double, N>& y0, double t1, const Rk45Options& opt = {}) {
  using V = std::array<double, N>;
  // Butcher tableau of DOPRI5; e_i = b_i - bhat_i.
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  auto comb = [](const V& y, double h, std::initializer_list<std::pair<double, const V*>> terms) {
    V r = y;
    for (const auto& t : terms)
      for (std::size_t i = 0; i < N; ++i) r[i] += h * t.first * (*t.second)[i];
    return r;
  };
  Rk45Result<N> res;
  res.y = y0;
  V y = y0, k1 = f(t0, y), k2, k3, k4, k5, k6, k7;
  const double span = t1 - t0;
  double h = opt.h0;
  if (!(h > 0)) {  // Hairer's simple guess: 0.01 * |y|/|f|, bounded by the span
    double ny = 0, nf = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const double sc = opt.atol + opt.rtol * std::fabs(y[i]);
      ny += (y[i] / sc) * (y[i] / sc);
      nf += (k1[i] / sc) * (k1[i] / sc);
    }
    h = (ny < 1e-10 || nf < 1e-10) ? 1e-6 * span : 0.01 * std::sqrt(ny / nf);
  }
  double t = t0, err_prev = 1e-4;
  while (t < t1) {
    if (res.accepted + res.rejected >= opt.max_steps || !(h > 1e-14 * std::max(std::fabs(t), std::fabs(span)))) {
      res.ok = false;
      break;
    }
    bool last = false;
    const double h_try = h;
    if (t + 1.0001 * h >= t1) { h = t1 - t; last = true; }
    k2 = f(t + c2 * h, comb(y, h, {{a21, &k1}}));
    k3 = f(t + c3 * h, comb(y, h, {{a31, &k1}, {a32, &k2}}));
    k4 = f(t + c4 * h, comb(y, h, {{a41, &k1}, {a42, &k2}, {a43, &k3}}));
    k5 = f(t + c5 * h, comb(y, h, {{a51, &k1}, {a52, &k2}, {a53, &k3}, {a54, &k4}}));
    k6 = f(t + h, comb(y, h, {{a61, &k1}, {a62, &k2}, {a63, &k3}, {a64, &k4}, {a65, &k5}}));
    const V yn = comb(y, h, {{b1, &k1}, {b3, &k3}, {b4, &k4}, {b5, &k5}, {b6, &k6}});
    k7 = f(t + h, yn);  // FSAL: k1 of the next step
    double err = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const double ei = h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
      const double sc = opt.atol + opt.rtol * std::max(std::fabs(y[i]), std::fabs(yn[i]));
      err += (ei / sc) * (ei / sc);
    }
    err = std::sqrt(err / double(N));
    if (!std::isfinite(err)) {
      h *= 0.1;
      ++res.rejected;
      continue;
    }
    if (err <= 1.0) {  // accept; PI control (Hairer II.4: beta = 0.04)
      t = last ? t1 : t + h;
      y = yn;
      k1 = k7;
      ++res.accepted;
      const double fac = err == 0 ? 5.0 : std::clamp(0.9 * std::pow(err, -0.2 + 0.04 * 0.75) * std::pow(err_prev, 0.04), 0.2, 5.0);
      err_prev = std::max(err, 1e-4);
      if (!last) h *= fac;
      else res.h_next = std::max(h * fac, h_try);  // a step cut short to land on t1 says little
    } else {
      ++res.rejected;
      h *= std::max(0.2, 0.9 * std::pow(err, -0.2));
    }
  }
  for (std::size_t i = 0; i < N; ++i)
    if (!std::isfinite(y[i])) res.ok = false;
  res.y = y;
  if (res.h_next == 0) res.h_next = h;
  return res;
}

}  // namespace fsph
