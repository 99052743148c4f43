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
: dt_(dt), grid_(grid), incident_(dt.incidentCells())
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
  for (std::size_t next = 0; next < star_.size(); ++next) {
    const std::uint32_t c = star_[next];
    const int iu = dt_.indexOf(c, u), iv = dt_.indexOf(c, v);
    if (iv >= 0)
      return dt_.anyCellAroundEdge(c, iu, iv, [&](std::uint32_t n) { return dt_.indexOf(n, w) >= 0; });
    for (int i = 0; i < 4; ++i) {
      if (i == iu)
        continue;
      const std::uint32_t n = dt_.neighbor(c, i);
      if (std::find(star_.begin(), star_.end(), n) == star_.end())
        star_.push_back(n);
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
  // Every point of the lens is within the diametral ball, hence within 2r of
  // a. r = |ab| |bc| |ca| / (2 |(b-a) x (c-a)|); the cross product's rounding
  // error is far below 1e-13 |b-a| |c-a| per component, so subtracting that
  // gives an upper bound on r (no bound: search everywhere).
  double e1[3], e2[3], e3[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    e3[k] = c[k] - b[k];
  }
  const double cx = e1[1] * e2[2] - e1[2] * e2[1];
  const double cy = e1[2] * e2[0] - e1[0] * e2[2];
  const double cz = e1[0] * e2[1] - e1[1] * e2[0];
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  const double l2 = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
  const double l3 = std::sqrt(e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]);
  const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
  const double err = 1e-13 * l1 * l2;
  double lo[3], hi[3];
  if (cross > 2.0 * err && std::isfinite(l1 * l2 * l3)) {
    const double reach = (1.0 + 1e-9) * l1 * l2 * l3 / (cross - err);
    for (int k = 0; k < 3; ++k) {
      lo[k] = a[k] - reach;
      hi[k] = a[k] + reach;
    }
  }
  else {
    for (int k = 0; k < 3; ++k) {
      lo[k] = -HUGE_VAL;
      hi[k] = HUGE_VAL;
    }
  }
  bool empty = true;
  grid_.forEachInBox(lo, hi, [&](std::uint32_t x) {
    if (!empty || x == u || x == v || x == w)
      return;
    ++lens_tests;
    if (predicates::inLens(a, b, c, dt_.point(x), gamma_c))
      empty = false;
  });
  return empty;
}

} // namespace detail
} // namespace pcl_gamma
