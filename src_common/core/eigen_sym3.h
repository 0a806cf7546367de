// Eigen-decomposition of a symmetric 3x3 matrix, host and device, always in double.
// Cyclic Jacobi rotations (Numerical Recipes' jacobi): unconditionally stable, accurate for
// repeated eigenvalues (isotropic orientation, a = I/3), where the analytic trigonometric
// method loses digits. A 3x3 converges to round-off in 4-6 sweeps.
// Result: w[0] >= w[1] >= w[2]; v[k] the unit eigenvector of w[k]; v[0], v[1], v[2] right-handed.
#pragma once
#include "hd.h"
#include "math.h"
#include "sym_tensor.h"
#include "vec3.h"

namespace fsph {

struct EigenSym3 {
  double w[3];
  Vec3d v[3];
};

template <class T> FIBERSPH_INL EigenSym3 eigen_sym3(const Sym3<T>& s) {
  double a[3][3] = {{double(s.xx), double(s.xy), double(s.xz)},
                    {double(s.xy), double(s.yy), double(s.yz)},
                    {double(s.xz), double(s.yz), double(s.zz)}};
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double scale = fabs(a[0][0]) + fabs(a[1][1]) + fabs(a[2][2]) + fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
    if (!(off > 1e-18 * scale)) break;  // also stops on NaN
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const double apq = a[p][q];
        if (apq == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
        // Smaller root of t^2 + 2 theta t - 1 = 0; 1/(2 theta) where theta^2 would overflow.
        const double t = fabs(theta) > 1e150 ? 0.5 / theta
                                              : (theta >= 0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
        const double c = 1.0 / sqrt(t * t + 1.0), sn = t * c, tau = sn / (1.0 + c);
        a[p][p] -= t * apq;
        a[q][q] += t * apq;
        a[p][q] = a[q][p] = 0.0;
        const int r = 3 - p - q;  // the remaining index
        const double g = a[r][p], h = a[r][q];
        a[r][p] = a[p][r] = g - sn * (h + g * tau);
        a[r][q] = a[q][r] = h + sn * (g - h * tau);
        for (int k = 0; k < 3; ++k) {
          const double vg = v[k][p], vh = v[k][q];
          v[k][p] = vg - sn * (vh + vg * tau);
          v[k][q] = vh + sn * (vg - vh * tau);
        }
      }
  }
  int idx[3] = {0, 1, 2};  // sort descending
  for (int i = 0; i < 2; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (a[idx[j]][idx[j]] > a[idx[i]][idx[i]]) { const int t = idx[i]; idx[i] = idx[j]; idx[j] = t; }
  EigenSym3 e;
  for (int k = 0; k < 3; ++k) {
    e.w[k] = a[idx[k]][idx[k]];
    e.v[k] = {v[0][idx[k]], v[1][idx[k]], v[2][idx[k]]};
  }
  const Vec3d c = {e.v[0].y * e.v[1].z - e.v[0].z * e.v[1].y, e.v[0].z * e.v[1].x - e.v[0].x * e.v[1].z,
                   e.v[0].x * e.v[1].y - e.v[0].y * e.v[1].x};
  if (dot(c, e.v[2]) < 0) e.v[2] = -1.0 * e.v[2];
  return e;
}

// Rebuilds sum_k w[k] v[k] (x) v[k].
FIBERSPH_INL Sym3<double> sym3_from_eigen(const EigenSym3& e) {
  Sym3<double> r = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 3; ++k) r = r + e.w[k] * sym3_outer(e.v[k].x, e.v[k].y, e.v[k].z);
  return r;
}

}  // namespace fsph
