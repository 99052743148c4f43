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
  // Every point of the lens is within the closed diametral ball B(m, r).
  // m and r are computed in floating point; "slack" bounds their error
  // generously (the rounding of the circumcentre grows like l^3 / |n| and
  // l^5 / |n|^2 for edge length l and normal n = (b-a) x (c-a)), so a point
  // farther than r + slack from m is certainly outside the lens. When |n| is
  // not clearly above its own rounding error, search everywhere.
  double e1[3], e2[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
  }
  const double n[3] = {
      e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const double l1 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
  const double l2 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
  const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  const double lmax =
      std::sqrt(std::max(l1,
                         std::max(l2,
                                  (c[0] - b[0]) * (c[0] - b[0]) + (c[1] - b[1]) * (c[1] - b[1]) +
                                      (c[2] - b[2]) * (c[2] - b[2]))));
  const double nlen = std::sqrt(nn);
  double m[3], reach = HUGE_VAL, half_thickness = HUGE_VAL;
  if (nlen > 1e-12 * lmax * lmax && std::isfinite(nn) && std::isfinite(lmax * lmax * lmax)) {
    // m - a = (l1 (e2 x n) + l2 (n x e1)) / (2 |n|^2)
    double s[3];
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      s[k] = l1 * (e2[i] * n[j] - e2[j] * n[i]) + l2 * (n[i] * e1[j] - n[j] * e1[i]);
    }
    double r2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = s[k] / (2.0 * nn);
      m[k] = a[k] + d;
      r2 += d * d;
    }
    const double l3 = lmax * lmax * lmax;
    const double slack = 1e-9 * (l3 / nlen + (l3 / nlen) * (lmax * lmax / nlen)) +
                         1e-12 * (std::fabs(a[0]) + std::fabs(a[1]) + std::fabs(a[2]));
    reach = std::sqrt(r2) + slack;
    // The lens is also within its thickness of the plane: R - h = r^2 / (R + h)
    // with R = r / (1 - |c|), h = sqrt(R^2 - r^2) (no cancellation near c = -1).
    const double r = std::sqrt(r2);
    const double big_r = r / (1.0 + std::max(gamma_c, -1.0)); // inf at c = -1
    const double h = std::sqrt(std::max(big_r * big_r - r2, 0.0));
    half_thickness = r2 / (big_r + h) * (1.0 + 1e-9) + 1e-9 * r + slack;
  }
  if (!std::isfinite(reach))
    reach = HUGE_VAL;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = reach == HUGE_VAL ? -HUGE_VAL : m[k] - reach;
    hi[k] = reach == HUGE_VAL ? HUGE_VAL : m[k] + reach;
  }
  const double reach2 = reach * reach;
  bool empty = true;
  grid_.forEachInBox(lo, hi, [&](std::uint32_t x) {
    if (!empty || x == u || x == v || x == w)
      return;
    if (reach != HUGE_VAL) {
      const double* y = dt_.point(x);
      const double d2 = (y[0] - m[0]) * (y[0] - m[0]) + (y[1] - m[1]) * (y[1] - m[1]) +
                        (y[2] - m[2]) * (y[2] - m[2]);
      if (d2 > reach2)
        return; // outside the diametral ball, so outside the lens
      const double off =
          ((y[0] - m[0]) * n[0] + (y[1] - m[1]) * n[1] + (y[2] - m[2]) * n[2]) / nlen;
      if (std::fabs(off) > half_thickness)
        return; // too far from the plane for the lens
    }
    ++lens_tests;
    if (predicates::inLens(a, b, c, dt_.point(x), gamma_c))
      empty = false;
  });
  return empty;
}

} // namespace detail
} // namespace pcl_gamma
