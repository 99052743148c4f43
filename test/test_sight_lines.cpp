/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The exact tests behind the lines of sight (simplex_meet.h), against a
// reference of this file's own: on small integer coordinates (every kind of
// degeneracy is common there) it solves for the segment's parameter t with
// exact integer fractions instead of orientation signs.

#include "sight_lines.h"
#include "simplex_meet.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>

namespace
{

using I = long long;
using V = std::array<I, 3>;

I
det3(const V& a, const V& b, const V& c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

V
sub(const V& a, const V& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

/** A fraction n / d with d > 0. */
struct Frac
{
  I n, d;
};

bool
lessEq(const Frac& x, const Frac& y)
{
  return __int128(x.n) * y.d <= __int128(y.n) * x.d;
}

bool
less(const Frac& x, const Frac& y)
{
  return __int128(x.n) * y.d < __int128(y.n) * x.d;
}

/** Barycentric numerators of x in tetrahedron t (positive inside), with
 * their common positive denominator 6 |volume|. */
std::array<I, 4>
barycentric(const std::array<V, 4>& t, const V& x)
{
  const I vol = det3(sub(t[1], t[0]), sub(t[2], t[0]), sub(t[3], t[0]));
  std::array<I, 4> out{};
  for (int i = 0; i < 4; ++i) {
    std::array<V, 4> u = t;
    u[i] = x;
    const I d = det3(sub(u[1], u[0]), sub(u[2], u[0]), sub(u[3], u[0]));
    out[i] = vol > 0 ? d : -d;
  }
  return out;
}

/** Reference: is there t in (0, 1) with every barycentric coordinate of
 * p + t (q - p) at least 0? Each is affine in t: a + t (b - a). */
bool
referenceMeetsTetrahedron(const std::array<V, 4>& t, const V& p, const V& q)
{
  const std::array<I, 4> a = barycentric(t, p), b = barycentric(t, q);
  Frac lo{0, 1}, hi{1, 1};
  bool lo_closed = false, hi_closed = false;
  for (int i = 0; i < 4; ++i) {
    const I slope = b[i] - a[i];
    if (slope == 0) {
      if (a[i] < 0)
        return false;
      continue;
    }
    const Frac root = slope > 0 ? Frac{-a[i], slope} : Frac{a[i], -slope}; // a + t slope = 0
    if (slope > 0) { // t >= root
      if (less(lo, root) || (!less(root, lo) && !lo_closed)) {
        lo = root;
        lo_closed = true;
      }
    }
    else if (less(root, hi) || (!less(hi, root) && !hi_closed)) { // t <= root
      hi = root;
      hi_closed = true;
    }
  }
  // The interval from lo to hi, each end closed or not, within (0, 1).
  const bool lo_open = !lo_closed || lo.n == 0;
  const bool hi_open = !hi_closed || hi.n == hi.d;
  if (lo_closed && lo.n <= 0)
    lo = Frac{0, 1};
  if (hi_closed && hi.n >= hi.d)
    hi = Frac{1, 1};
  if (lo_open || hi_open)
    return less(lo, hi);
  return lessEq(lo, hi);
}

/** Reference: does the open segment (p, q) meet the closed triangle abc?
 * Solve p + t (q - p) = a + u (b - a) + w (c - a) by Cramer's rule; for a
 * segment in the triangle's plane, against each closed edge by the same
 * rule in 2D. */
bool
referenceMeetsTriangle(const V& p, const V& q, const V& a, const V& b, const V& c)
{
  const V d = sub(q, p), e1 = sub(b, a), e2 = sub(c, a), r = sub(p, a);
  // r + t d = u e1 + w e2  =>  [e1 e2 -d] (u w t)^T = r
  const V md = {-d[0], -d[1], -d[2]};
  const I D = det3(e1, e2, md);
  if (D != 0) {
    I u = det3(r, e2, md), w = det3(e1, r, md), t = det3(e1, e2, r);
    I den = D;
    if (den < 0) {
      u = -u, w = -w, t = -t, den = -den;
    }
    return u >= 0 && w >= 0 && u + w <= den && t > 0 && t < den;
  }
  if (det3(e1, e2, r) != 0)
    return false; // parallel to the plane, off it
  // In the plane: the open segment meets the closed triangle iff it meets
  // a closed edge (q is outside the triangle in these tests).
  const V corners[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const V& x = corners[k];
    const V& y = corners[(k + 1) % 3];
    // p + t d = x + s (y - x), t in (0,1), s in [0,1]; solve in the
    // coordinate pair where the 2x2 system is regular.
    const V f = sub(y, x), g = sub(x, p);
    bool solved = false;
    for (int i = 0; i < 3 && !solved; ++i)
      for (int j = i + 1; j < 3 && !solved; ++j) {
        const I det = d[i] * (-f[j]) - (-f[i]) * d[j];
        if (det == 0)
          continue;
        solved = true;
        I t = g[i] * (-f[j]) - (-f[i]) * g[j], s = d[i] * g[j] - g[i] * d[j];
        I den = det;
        if (den < 0) {
          t = -t, s = -s, den = -den;
        }
        // The third coordinate must agree (it does in one plane), so only
        // the ranges are checked.
        if (t > 0 && t < den && s >= 0 && s <= den)
          return true;
      }
    if (!solved) { // parallel: overlap on one line?
      const I cross0 = d[1] * g[2] - d[2] * g[1], cross1 = d[2] * g[0] - d[0] * g[2],
              cross2 = d[0] * g[1] - d[1] * g[0];
      if (cross0 != 0 || cross1 != 0 || cross2 != 0)
        continue; // parallel lines
      // x = p + tx d, y = p + ty d; open (0, 1) meets [tx, ty]?
      int k2 = d[0] != 0 ? 0 : d[1] != 0 ? 1 : 2;
      Frac tx{x[k2] - p[k2], d[k2]}, ty{y[k2] - p[k2], d[k2]};
      if (tx.d < 0)
        tx = Frac{-tx.n, -tx.d};
      if (ty.d < 0)
        ty = Frac{-ty.n, -ty.d};
      const Frac lo = less(tx, ty) ? tx : ty, hi = less(tx, ty) ? ty : tx;
      if (less(Frac{0, 1}, hi) && less(lo, Frac{1, 1}))
        return true;
    }
  }
  return false;
}

std::array<double, 3>
toDouble(const V& v)
{
  return {double(v[0]), double(v[1]), double(v[2])};
}

TEST(SightLines, SegmentAndTetrahedronAgreeWithExactFractions)
{
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-2, 2);
  int tried = 0, meets = 0, disagreements = 0;
  while (tried < 40000) {
    std::array<V, 4> t;
    for (V& v : t)
      for (I& x : v)
        x = coord(rng);
    if (det3(sub(t[1], t[0]), sub(t[2], t[0]), sub(t[3], t[0])) == 0)
      continue;
    V p, q;
    for (int k = 0; k < 3; ++k) {
      p[k] = coord(rng);
      q[k] = coord(rng);
    }
    if (p == q)
      continue;
    // Often start at a vertex, as a line of sight does.
    if (tried % 3 == 0)
      p = t[tried % 4];
    ++tried;
    const bool want = referenceMeetsTetrahedron(t, p, q);
    const std::array<double, 3> dp = toDouble(p), dq = toDouble(q);
    std::array<std::array<double, 3>, 4> dt;
    for (int i = 0; i < 4; ++i)
      dt[i] = toDouble(t[i]);
    const double* const tp[4] = {dt[0].data(), dt[1].data(), dt[2].data(), dt[3].data()};
    bool holds = false;
    const bool got = pcl_gamma::detail::openSegmentMeetsTetrahedron(dp.data(), dq.data(), tp, &holds);
    const std::array<I, 4> bq = barycentric(t, q);
    const bool holds_want = bq[0] >= 0 && bq[1] >= 0 && bq[2] >= 0 && bq[3] >= 0;
    disagreements += (got != want) + (holds != holds_want);
    meets += want;
    if (got != want && disagreements < 5)
      ADD_FAILURE() << "tetrahedron (" << t[0][0] << "," << t[0][1] << "," << t[0][2] << ") ("
                    << t[1][0] << "," << t[1][1] << "," << t[1][2] << ") (" << t[2][0] << ","
                    << t[2][1] << "," << t[2][2] << ") (" << t[3][0] << "," << t[3][1] << ","
                    << t[3][2] << "), p (" << p[0] << "," << p[1] << "," << p[2] << "), q ("
                    << q[0] << "," << q[1] << "," << q[2] << "): reference " << want;
  }
  EXPECT_EQ(disagreements, 0);
  // Both answers are common: the comparison means something.
  EXPECT_GT(meets, tried / 10);
  EXPECT_LT(meets, tried - tried / 10);
}

TEST(SightLines, SegmentAndTriangleAgreeWithExactFractions)
{
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> coord(-2, 2);
  int tried = 0, meets = 0, coplanar = 0, disagreements = 0;
  while (tried < 40000) {
    V a, b, c, p, q;
    for (V* v : {&a, &b, &c, &p, &q})
      for (I& x : *v)
        x = coord(rng);
    const V n = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                 (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                 (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
    if ((n[0] == 0 && n[1] == 0 && n[2] == 0) || p == q)
      continue;
    if (tried % 4 == 0) { // put the segment in the triangle's plane
      q = {p[0] + (b[0] - a[0]) * 3 - (c[0] - a[0]), p[1] + (b[1] - a[1]) * 3 - (c[1] - a[1]),
           p[2] + (b[2] - a[2]) * 3 - (c[2] - a[2])};
      p = {a[0] + (b[0] - a[0]) * coord(rng) + (c[0] - a[0]) * coord(rng),
           a[1] + (b[1] - a[1]) * coord(rng) + (c[1] - a[1]) * coord(rng),
           a[2] + (b[2] - a[2]) * coord(rng) + (c[2] - a[2]) * coord(rng)};
      if (p == q)
        continue;
    }
    {
      // The function's precondition: q not in the closed triangle.
      const V e1 = sub(b, a), e2 = sub(c, a), r = sub(q, a);
      if (det3(e1, e2, r) == 0) {
        // Solve r = u e1 + w e2 on the best pair of axes.
        bool inside = false;
        for (int i = 0; i < 3; ++i)
          for (int j = i + 1; j < 3; ++j) {
            const I det = e1[i] * e2[j] - e2[i] * e1[j];
            if (det == 0)
              continue;
            I u = r[i] * e2[j] - e2[i] * r[j], w = e1[i] * r[j] - r[i] * e1[j], den = det;
            if (den < 0)
              u = -u, w = -w, den = -den;
            inside = u >= 0 && w >= 0 && u + w <= den;
            i = j = 3;
          }
        if (inside)
          continue;
      }
    }
    ++tried;
    const bool want = referenceMeetsTriangle(p, q, a, b, c);
    const std::array<double, 3> dp = toDouble(p), dq = toDouble(q), da = toDouble(a),
                                db = toDouble(b), dc = toDouble(c);
    const bool got = pcl_gamma::detail::openSegmentMeetsTriangle(
        dp.data(), dq.data(), da.data(), db.data(), dc.data());
    disagreements += got != want;
    meets += want;
    coplanar += det3(sub(b, a), sub(c, a), sub(p, a)) == 0 &&
                det3(sub(b, a), sub(c, a), sub(q, a)) == 0 && want;
    if (got != want && disagreements < 5)
      ADD_FAILURE() << "triangle (" << a[0] << "," << a[1] << "," << a[2] << ") (" << b[0] << ","
                    << b[1] << "," << b[2] << ") (" << c[0] << "," << c[1] << "," << c[2]
                    << "), p (" << p[0] << "," << p[1] << "," << p[2] << "), q (" << q[0] << ","
                    << q[1] << "," << q[2] << "): reference " << want;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(meets, tried / 20);
  EXPECT_GT(coplanar, 100); // the in-plane cases were reached
}

} // namespace
