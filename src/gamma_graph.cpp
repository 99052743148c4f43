/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "gamma_graph.h"

#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>

namespace pcl_gamma
{
namespace detail
{

GammaGraph::GammaGraph(const Delaunay3D& dt, const PointGrid& grid)
: dt_(dt)
, grid_(grid)
, incident_(dt.incidentCells())
, seen_(dt.numCells(), 0)
{}

bool
GammaGraph::contains(std::uint32_t u, std::uint32_t v, std::uint32_t w, double gamma_c)
{
  std::uint32_t s[3] = {u, v, w};
  std::sort(s, s + 3);
  Known& k = known_[Key{s[0], s[1], s[2]}];
  if (k.delaunay < 0)
    k.delaunay = isDelaunayTriangle(u, v, w) ? 1 : 0;
  if (k.delaunay) {
    ++delaunay_triangles;
    return true;
  }
  // Monotone in c: a lens empty for some c is empty for every smaller c, one
  // that holds a point does for every larger c.
  if (k.lens_c <= 1.0) {
    if (k.lens_empty && gamma_c <= k.lens_c)
      return true;
    if (!k.lens_empty && gamma_c >= k.lens_c)
      return false;
  }
  k.lens_empty = lensIsEmpty(u, v, w, gamma_c);
  k.lens_c = gamma_c;
  return k.lens_empty;
}

bool
GammaGraph::isDelaunayTriangle(std::uint32_t u, std::uint32_t v, std::uint32_t w)
{
  // Walk the star of u (the cells containing it) to a cell with edge uv,
  // then turn around that edge looking for w.
  star_.clear();
  star_.push_back(incident_[u]);
  if (++stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0u);
    stamp_ = 1;
  }
  seen_[incident_[u]] = stamp_;
  for (std::size_t next = 0; next < star_.size(); ++next) {
    const std::uint32_t c = star_[next];
    const int iu = dt_.indexOf(c, u), iv = dt_.indexOf(c, v);
    if (iv >= 0)
      return dt_.anyCellAroundEdge(
          c, iu, iv, [&](std::uint32_t n) { return dt_.indexOf(n, w) >= 0; });
    for (int i = 0; i < 4; ++i) {
      if (i == iu)
        continue;
      const std::uint32_t n = dt_.neighbor(c, i);
      if (seen_[n] != stamp_) {
        seen_[n] = stamp_;
        star_.push_back(n);
      }
    }
  }
  return false;
}

bool
GammaGraph::lensIsEmpty(std::uint32_t u, std::uint32_t v, std::uint32_t w, double gamma_c)
{
  ++lens_queries;
  const double* a = dt_.point(u);
  const double* b = dt_.point(v);
  const double* c = dt_.point(w);
  // Every point of the lens is within the closed diametral ball B(m, r), and
  // within R - h of the plane. m and r are computed in floating point, in
  // units of the largest coordinate difference M (so that nothing under- or
  // overflows at any scale) and relative to a; "slack" bounds their rounding
  // error generously (the circumcentre's grows like l^3 / |n| and l^5 / |n|^2
  // for edge length l and normal n), so a point outside these bounds by more
  // is certainly outside the lens. When |n| is not clearly above its own
  // rounding error, every point is a candidate.
  double e[3][3], big_m = 0.0;
  for (int k = 0; k < 3; ++k) {
    e[0][k] = b[k] - a[k];
    e[1][k] = c[k] - a[k];
    e[2][k] = c[k] - b[k];
    for (int i = 0; i < 3; ++i)
      big_m = std::max(big_m, std::fabs(e[i][k]));
  }
  double f1[3], f2[3], n[3], m[3] = {0, 0, 0};
  double reach = HUGE_VAL, half_thickness = HUGE_VAL, nlen = 0.0;
  if (big_m > 1e-290 && std::isfinite(big_m)) {
    for (int k = 0; k < 3; ++k) {
      f1[k] = e[0][k] / big_m;
      f2[k] = e[1][k] / big_m;
    }
    n[0] = f1[1] * f2[2] - f1[2] * f2[1];
    n[1] = f1[2] * f2[0] - f1[0] * f2[2];
    n[2] = f1[0] * f2[1] - f1[1] * f2[0];
    const double l1 = f1[0] * f1[0] + f1[1] * f1[1] + f1[2] * f1[2];
    const double l2 = f2[0] * f2[0] + f2[1] * f2[1] + f2[2] * f2[2];
    const double l3 = (f2[0] - f1[0]) * (f2[0] - f1[0]) + (f2[1] - f1[1]) * (f2[1] - f1[1]) +
                      (f2[2] - f1[2]) * (f2[2] - f1[2]);
    const double lmax = std::sqrt(std::max(l1, std::max(l2, l3)));
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    nlen = std::sqrt(nn);
    if (nlen > 1e-12 * lmax * lmax) {
      // m - a = (l1 (f2 x n) + l2 (n x f1)) / (2 |n|^2), in units of M
      double r2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        m[k] =
            (l1 * (f2[i] * n[j] - f2[j] * n[i]) + l2 * (n[i] * f1[j] - n[j] * f1[i])) / (2.0 * nn);
        r2 += m[k] * m[k];
      }
      const double r = std::sqrt(r2);
      const double l3n = lmax * lmax * lmax / nlen;
      const double slack = 1e-9 * (l3n + l3n * (lmax * lmax / nlen) + r);
      reach = r + slack;
      // R - h = r^2 / (R + h) with R = r / (1 - |c|), h = sqrt(R^2 - r^2): no
      // cancellation near c = -1.
      const double big_r = r / (1.0 + std::max(gamma_c, -1.0)); // inf at c = -1
      const double h = std::sqrt(std::max(big_r * big_r - r2, 0.0));
      half_thickness = r2 / (big_r + h) * (1.0 + 1e-9) + slack;
    }
  }
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    if (reach == HUGE_VAL) {
      lo[k] = -HUGE_VAL;
      hi[k] = HUGE_VAL;
      continue;
    }
    const double centre = a[k] + big_m * m[k];
    const double half = big_m * reach + 1e-15 * (std::fabs(a[k]) + std::fabs(centre));
    lo[k] = centre - half;
    hi[k] = centre + half;
  }
  const double reach2 = reach * reach;
  double centre[3];
  for (int k = 0; k < 3; ++k)
    centre[k] = reach == HUGE_VAL ? a[k] : a[k] + big_m * m[k];
  // A point in the lens ends the search; it is most likely near the centre.
  const bool found = grid_.anyInBoxNearFirst(lo, hi, centre, [&](std::uint32_t x) {
    if (x == u || x == v || x == w)
      return false;
    if (reach != HUGE_VAL) {
      const double* y = dt_.point(x);
      double d[3];
      for (int k = 0; k < 3; ++k)
        d[k] = (y[k] - a[k]) / big_m - m[k];
      if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > reach2)
        return false; // outside the diametral ball, so outside the lens
      if (std::fabs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nlen > half_thickness)
        return false; // too far from the plane for the lens
    }
    ++lens_tests;
    return predicates::inLens(a, b, c, dt_.point(x), gamma_c);
  });
  return !found;
}

} // namespace detail
} // namespace pcl_gamma
