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
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>

namespace pcl_gamma
{
namespace detail
{

/** std::ilogb(x) for finite non-zero x, read off the exponent bits: the
 * libm call is most of the cost of the scaling below, millions of times. */
inline int
exponentOf(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int e = int((bits >> 52) & 0x7ff);
  return e != 0 ? e - 1023 : std::ilogb(x); // subnormal: the slow way
}

/** std::ldexp(x, k): one multiplication by 2^k, rounded once like ldexp,
 * when 2^k is a normal double; ldexp otherwise. */
inline double
timesPow2(double x, int k)
{
  if (k < -1022 || k > 1023)
    return std::ldexp(x, k);
  const std::uint64_t bits = std::uint64_t(k + 1023) << 52;
  double p;
  std::memcpy(&p, &bits, sizeof p);
  return x * p;
}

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
  const int k = exponentOf(largest);
  for (double* x : vectors)
    if (x)
      for (int j = 0; j < 3; ++j)
        x[j] = timesPow2(x[j], -k);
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

/** The determinant of the cell abcd's edge vectors from a, scaled by 2^-k
 * each, in double-word arithmetic on their exact differences: within about
 * 2^-100 of its permanent, whatever the order of the vertices. */
double
cellDeterminantDW(const double* a, const double* b, const double* c, const double* d, int k);

/** The circumsphere of the cell abcd: its centre (absolute coordinates) in
 * \a centre and its radius; +infinity (and the centre unset) for a flat cell
 * or one too far from unit size. Plain floating point at unit scale, for
 * ranking and labelling only. */
inline double
cellCircumsphere(const double* a, const double* b, const double* c, const double* d, double* centre)
{
  double e[3][3];
  const double* p[3] = {b, c, d};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      e[i][j] = p[i][j] - a[j];
  const int k = unitScale({e[0], e[1], e[2]}); // degree 3 below: keep it in range
  // The circumcentre o (relative to a) solves 2 e_i . o = |e_i|^2.
  double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
               e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
               e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
  // A nearly flat cell: the rounding of the edge vectors would decide the
  // size of det, even its sign, and so put the centre on either side, by the
  // order of the vertices. Recomputed from the exact differences, it is that
  // of the cell itself (DESIGN §1.2b: the labels must not depend on how a
  // cell's vertices are numbered).
  const double permanent =
      std::fabs(e[0][0]) * (std::fabs(e[1][1] * e[2][2]) + std::fabs(e[1][2] * e[2][1])) +
      std::fabs(e[0][1]) * (std::fabs(e[1][0] * e[2][2]) + std::fabs(e[1][2] * e[2][0])) +
      std::fabs(e[0][2]) * (std::fabs(e[1][0] * e[2][1]) + std::fabs(e[1][1] * e[2][0]));
  if (std::fabs(det) < 0x1p-30 * permanent) {
    det = cellDeterminantDW(a, b, c, d, k);
    if (!(std::fabs(det) > 0x1p-96 * permanent))
      return std::numeric_limits<double>::infinity(); // flat to double-word precision
  }
  if (!(det != 0.0))
    return std::numeric_limits<double>::infinity();
  double r[3];
  for (int i = 0; i < 3; ++i)
    r[i] = 0.5 * (e[i][0] * e[i][0] + e[i][1] * e[i][1] + e[i][2] * e[i][2]);
  const double o[3] = {
      (r[0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
       e[0][1] * (r[1] * e[2][2] - e[1][2] * r[2]) + e[0][2] * (r[1] * e[2][1] - e[1][1] * r[2])) /
          det,
      (e[0][0] * (r[1] * e[2][2] - e[1][2] * r[2]) -
       r[0] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
       e[0][2] * (e[1][0] * r[2] - r[1] * e[2][0])) /
          det,
      (e[0][0] * (e[1][1] * r[2] - r[1] * e[2][1]) - e[0][1] * (e[1][0] * r[2] - r[1] * e[2][0]) +
       r[0] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
          det};
  const double radius = timesPow2(std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]), k);
  if (centre)
    for (int j = 0; j < 3; ++j)
      centre[j] = a[j] + timesPow2(o[j], k);
  return radius;
}

} // namespace detail
} // namespace pcl_gamma
