/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The circumsphere of a cell abcd seen from its face abc, shared by the keys
// of the selection rules (DESIGN §1.2, §1.2b). They rank and decide nothing
// combinatorial, so this is plain floating point, relative to a, at unit
// scale (a power of two, exact), with no division by a quantity that can
// vanish.

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace pcl_gamma
{
namespace detail
{

/** Scales the given 3-vectors (null: skipped) by one power of two 2^-k so
 * that the largest coordinate is about 1; returns k (0 when all are zero or
 * one is not finite, and then nothing is scaled). Exact. */
inline int
unitScale(std::initializer_list<double*> vectors)
{
  double largest = 0.0;
  for (const double* x : vectors)
    if (x)
      for (int j = 0; j < 3; ++j)
        largest = std::max(largest, std::fabs(x[j]));
  if (!(largest > 0.0) || !std::isfinite(largest))
    return 0;
  const int k = std::ilogb(largest);
  for (double* x : vectors)
    if (x)
      for (int j = 0; j < 3; ++j)
        x[j] = std::ldexp(x[j], -k);
  return k;
}

/** Face abc and apex d, in units of 2^scale: r2 the squared circumradius of
 * abc, t the distance of d from plane(abc), q = |d - m|^2 - r^2 for m the
 * circumcentre of abc. The circumcentre of abcd is m + h n, n the unit
 * normal towards d, with h = q / (2t). valid is false for a degenerate face
 * or a cell too far from unit size to be scaled. */
struct FaceSphere
{
  bool valid = false;
  int scale = 0;
  double r2 = 0.0, t = 0.0, q = 0.0;
};

inline FaceSphere
faceSphere(const double* a, const double* b, const double* c, const double* d)
{
  FaceSphere out;
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double e[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  // Terms of degree 4 and 5 below neither overflow nor underflow at unit scale.
  double largest = 0.0;
  for (const double* x : {u, v, e})
    for (int j = 0; j < 3; ++j)
      largest = std::max(largest, std::fabs(x[j]));
  if (!(largest > 0.0) || !std::isfinite(largest))
    return out;
  out.scale = unitScale({u, v, e});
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
    return out; // a degenerate face: no circle
  // Circumcentre m of abc relative to a: ((|u|^2 v - |v|^2 u) x w) / (2 |w|^2).
  const double uu = dot(u, u), vv = dot(v, v);
  const double s[3] = {uu * v[0] - vv * u[0], uu * v[1] - vv * u[1], uu * v[2] - vv * u[2]};
  double m[3];
  cross(s, w, m);
  for (double& x : m)
    x /= 2.0 * ww;
  out.r2 = dot(m, m);
  out.t = std::fabs(dot(e, w)) / std::sqrt(ww);
  const double dm[3] = {e[0] - m[0], e[1] - m[1], e[2] - m[2]};
  out.q = dot(dm, dm) - out.r2;
  out.valid = true;
  return out;
}

} // namespace detail
} // namespace pcl_gamma
