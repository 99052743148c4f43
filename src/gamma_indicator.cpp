/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The gamma-indicator, the greedy key of the constriction (DESIGN §1.2). It
// ranks cells and decides nothing combinatorial, so it is computed in plain
// floating point, relative to one vertex, in a form with no division by a
// quantity that can vanish.

#include <pcl_gamma/constriction.h>

#include <algorithm>
#include <cmath>

namespace pcl_gamma
{

double
gammaIndicator(const double* a, const double* b, const double* c, const double* d)
{
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double e[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  // The indicator is a ratio of lengths: scale the cell to unit size by a
  // power of two (exact), so that the terms of degree 4 and 5 below neither
  // overflow nor underflow for coordinates far from 1.
  double largest = 0.0;
  for (const double* x : {u, v, e})
    for (int j = 0; j < 3; ++j)
      largest = std::max(largest, std::fabs(x[j]));
  if (!(largest > 0.0) || !std::isfinite(largest))
    return 0.0;
  const int k = std::ilogb(largest);
  for (double* x : {u, v, e})
    for (int j = 0; j < 3; ++j)
      x[j] = std::ldexp(x[j], -k);
  auto dot = [](const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  auto cross = [](const double* x, const double* y, double* z) {
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
  };
  double w[3];
  cross(u, v, w);
  const double ww = dot(w, w);
  if (!(ww > 0.0))
    return 0.0; // a degenerate face: no circle, no ranking information
  // Circumcentre m of abc relative to a: ((|u|^2 v - |v|^2 u) x w) / (2 |w|^2).
  const double uu = dot(u, u), vv = dot(v, v);
  const double s[3] = {uu * v[0] - vv * u[0], uu * v[1] - vv * u[1], uu * v[2] - vv * u[2]};
  double m[3];
  cross(s, w, m);
  for (double& x : m)
    x /= 2.0 * ww;
  const double r2 = dot(m, m);
  // t: distance of d from plane(abc). The circumcentre of abcd is m + h n
  // (n the unit normal towards d) with r^2 + h^2 = |d - m|^2 - 2 t h + h^2,
  // so h = q / (2t) with q = |d - m|^2 - r^2, and
  //   r / R = r / sqrt(r^2 + h^2) = 2 r t / sqrt(4 r^2 t^2 + q^2).
  const double t = std::fabs(dot(e, w)) / std::sqrt(ww);
  const double dm[3] = {e[0] - m[0], e[1] - m[1], e[2] - m[2]};
  const double q = dot(dm, dm) - r2;
  const double rt2 = 2.0 * std::sqrt(r2) * t;
  const double denom = std::sqrt(rt2 * rt2 + q * q);
  if (!(denom > 0.0))
    return 0.0; // d on the circumcircle of abc, in its plane
  const double magnitude = 1.0 - rt2 / denom;
  return q > 0.0 ? magnitude : (q < 0.0 ? -magnitude : 0.0);
}

} // namespace pcl_gamma
