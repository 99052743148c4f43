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
      return dt_.anyCellAroundEdgeBothWays(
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
  // x = m + d is in the lens iff |d|^2 + 2 h |n.d| < r^2 (both balls
  // B(m -+ h n, R) at once, with R^2 - h^2 = r^2: no cancellation as c -> -1).
  // m and r are computed in floating point, in units of the largest
  // coordinate difference M (so that nothing under- or overflows at any
  // scale) and relative to a; "slack" bounds their rounding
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
  // An upper bound of q = 1 + c: exact for c <= -1/2, within one rounding above.
  const double q = std::min((1.0 + std::max(gamma_c, -1.0)) * (1.0 + 1e-15), 1.0);
  double f1[3], f2[3], n[3], m[3] = {0, 0, 0};
  double reach = HUGE_VAL, slack = 0.0, h_low = 0.0, nlen = 0.0;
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
      slack = 1e-9 * (l3n + l3n * (lmax * lmax / nlen) + r);
      reach = r + slack;
      // A lower bound of h = r sqrt(1 / q^2 - 1), infinite at c = -1.
      const double r_low = r - slack;
      if (r_low > 0.0)
        h_low = r_low * std::sqrt(std::max(1.0 / (q * q) - 1.0, 0.0)) * (1.0 - 1e-9);
    }
  }
  // The lens also lies within thick of the plane (its half-thickness
  // R - h = r q / (1 + sqrt(1 - q^2)), q = 1 + c), so within the cylinder of
  // radius reach and half-height thick around the circumdisc: per axis k
  // that reaches reach sqrt(1 - n_k^2) + thick |n_k| from the centre.
  double unit_n[3] = {0, 0, 0}, thick = HUGE_VAL;
  if (reach != HUGE_VAL) {
    thick = reach * q / (1.0 + std::sqrt(1.0 - q * q)) * (1.0 + 1e-9) + 2.0 * slack;
    for (int k = 0; k < 3; ++k)
      unit_n[k] = n[k] / nlen;
  }
  double lo[3], hi[3], centre[3];
  for (int k = 0; k < 3; ++k) {
    if (reach == HUGE_VAL) {
      lo[k] = -HUGE_VAL;
      hi[k] = HUGE_VAL;
      centre[k] = a[k];
      continue;
    }
    const double nk = std::fabs(unit_n[k]);
    const double reach_k =
        std::min(reach, reach * std::sqrt(std::max(1.0 - nk * nk, 0.0)) + thick * nk) + slack +
        1e-9 * reach;
    centre[k] = a[k] + big_m * m[k];
    const double half = big_m * reach_k + 1e-15 * (std::fabs(a[k]) + std::fabs(centre[k]));
    lo[k] = centre[k] - half;
    hi[k] = centre[k] + half;
  }
  const double reach2 = reach * reach;
  // A cell is skipped when its box misses the diametral ball or the slab.
  auto may_hold = [&](const double* cell_lo, const double* cell_hi) {
    if (reach == HUGE_VAL)
      return true;
    double rl[3], rh[3], dist2 = 0.0;
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      rl[k] = (cell_lo[k] - a[k]) / big_m - m[k];
      rh[k] = (cell_hi[k] - a[k]) / big_m - m[k];
      const double dk = std::max({rl[k], -rh[k], 0.0});
      dist2 += dk * dk;
      finite = finite && std::isfinite(rl[k]) && std::isfinite(rh[k]);
    }
    if (dist2 > reach2)
      return false;
    if (!finite)
      return true;
    double below = 0.0, above = 0.0; // the box's extent along the normal
    for (int k = 0; k < 3; ++k) {
      below += unit_n[k] * (unit_n[k] > 0.0 ? rl[k] : rh[k]);
      above += unit_n[k] * (unit_n[k] > 0.0 ? rh[k] : rl[k]);
    }
    return below <= thick && above >= -thick;
  };
  // A point in the lens ends the search; it is most likely near the centre.
  const bool found = grid_.anyInBoxNearFirst(
      lo,
      hi,
      centre,
      [&](std::uint32_t x, const double* y) {
        if (x == u || x == v || x == w)
          return false;
        if (reach != HUGE_VAL) {
          double d[3];
          for (int k = 0; k < 3; ++k)
            d[k] = (y[k] - a[k]) / big_m - m[k];
          const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
          if (dd > reach2)
            return false; // outside the diametral ball, so outside the lens
          // |d| and |n.d| may be overestimated by up to slack and 2 slack.
          const double dn = std::fabs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]) / nlen - 2.0 * slack;
          if (dn > 0.0 && dd - 2.0 * reach * slack + 2.0 * h_low * dn > reach2 * (1.0 + 1e-9))
            return false; // outside one of the two balls
        }
        ++lens_tests;
        return predicates::inLens(a, b, c, y, gamma_c);
      },
      may_hold);
  return !found;
}

} // namespace detail
} // namespace pcl_gamma
