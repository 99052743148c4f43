/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Closed-simplex intersection by signs of orientation determinants only, so
// every answer is exact. Co-planar configurations are decided in a 2D
// projection along a coordinate axis (dropping a coordinate is exact); the
// axis is one along which the reference triangle does not project to a line.

#include "simplex_meet.h"

#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>

namespace pcl_gamma
{
namespace detail
{
namespace
{

using predicates::orient2d;
using predicates::orient3d;

struct Projection
{
  int u, v; // the two kept coordinates
  void
  apply(const double* p, double* out) const
  {
    out[0] = p[u];
    out[1] = p[v];
  }
};

Projection
projectionFor(const double* a, const double* b, const double* c)
{
  for (int drop = 2; drop >= 0; --drop) {
    const Projection pr{drop == 0 ? 1 : 0, drop == 2 ? 1 : 2};
    double pa[2], pb[2], pc[2];
    pr.apply(a, pa);
    pr.apply(b, pb);
    pr.apply(c, pc);
    if (orient2d(pa, pb, pc) != 0)
      return pr;
  }
  return Projection{0, 1}; // co-linear triangle: excluded by the callers
}

/** x on the closed segment pq, given that the three are co-linear. */
bool
betweenCollinear(const double* p, const double* q, const double* x)
{
  for (int k = 0; k < 2; ++k)
    if (x[k] < std::min(p[k], q[k]) || x[k] > std::max(p[k], q[k]))
      return false;
  return true;
}

bool
segmentsMeet2d(const double* p, const double* q, const double* a, const double* b)
{
  const int o1 = orient2d(p, q, a), o2 = orient2d(p, q, b);
  const int o3 = orient2d(a, b, p), o4 = orient2d(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return true;
  return (o1 == 0 && betweenCollinear(p, q, a)) || (o2 == 0 && betweenCollinear(p, q, b)) ||
         (o3 == 0 && betweenCollinear(a, b, p)) || (o4 == 0 && betweenCollinear(a, b, q));
}

bool
inClosedTriangle2d(const double* a, const double* b, const double* c, const double* x)
{
  const int s1 = orient2d(a, b, x), s2 = orient2d(b, c, x), s3 = orient2d(c, a, x);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

/** Is x in the closed wedge at apex p spanned by rays pa and pb (angle < pi)? */
bool
inClosedWedge2d(const double* p, const double* a, const double* b, const double* x)
{
  const int o = orient2d(p, a, b);
  return orient2d(p, a, x) * o >= 0 && orient2d(p, x, b) * o >= 0;
}

/** Two triangles sharing the edge pq, with other vertices x and y. */
bool
edgeSharingMeetProperly(const double* p, const double* q, const double* x, const double* y)
{
  if (orient3d(p, q, x, y) != 0)
    return true; // distinct planes: they meet on line pq only, i.e. in pq
  const Projection pr = projectionFor(p, q, x);
  double pp[2], pq[2], px[2], py[2];
  pr.apply(p, pp);
  pr.apply(q, pq);
  pr.apply(x, px);
  pr.apply(y, py);
  return orient2d(pp, pq, px) * orient2d(pp, pq, py) < 0; // on opposite sides of pq
}

/** Two triangles p a b and p c d sharing only the vertex p. */
bool
vertexSharingMeetProperly(
    const double* p, const double* a, const double* b, const double* c, const double* d)
{
  // Off p, each triangle's intersection with the other's plane ends on the
  // edge opposite p (or is empty); so if they meet beyond p, that edge of one
  // meets the other.
  if (segmentMeetsTriangle(a, b, p, c, d) || segmentMeetsTriangle(c, d, p, a, b))
    return false;
  if (orient3d(p, a, b, c) != 0 || orient3d(p, a, b, d) != 0)
    return true;
  // Co-planar: they also overlap when their angles at p overlap.
  const Projection pr = projectionFor(p, a, b);
  double pp[2], pa[2], pb[2], pc[2], pd[2];
  pr.apply(p, pp);
  pr.apply(a, pa);
  pr.apply(b, pb);
  pr.apply(c, pc);
  pr.apply(d, pd);
  return !(inClosedWedge2d(pp, pa, pb, pc) || inClosedWedge2d(pp, pa, pb, pd) ||
           inClosedWedge2d(pp, pc, pd, pa) || inClosedWedge2d(pp, pc, pd, pb));
}

/** +1 for an even permutation of 0..3, -1 for an odd one. */
int
permutationSign(const int v[4])
{
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      inversions += v[i] > v[j];
  return inversions % 2 ? -1 : 1;
}

/** Does the open segment (p, q) meet the closed segment [x, y] (2D)? */
bool
openSegmentMeetsSegment2d(const double* p, const double* q, const double* x, const double* y)
{
  const int d1 = orient2d(p, q, x), d2 = orient2d(p, q, y);
  if (d1 == 0 && d2 == 0) { // one line: overlap of (p, q) with [x, y] along it
    const int k = p[0] != q[0] ? 0 : 1;
    const double lo = std::min(p[k], q[k]), hi = std::max(p[k], q[k]);
    return std::max(x[k], y[k]) > lo && std::min(x[k], y[k]) < hi;
  }
  if (d1 == d2)
    return false; // x and y strictly on one side of line pq
  // Line pq meets [x, y]; the meeting point is inside (p, q) only when p and
  // q lie strictly on opposite sides of line xy.
  const int d3 = orient2d(x, y, p), d4 = orient2d(x, y, q);
  return d3 != 0 && d4 != 0 && d3 != d4;
}

} // namespace

bool
segmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int o1 = orient3d(a, b, c, p), o2 = orient3d(a, b, c, q);
  if (o1 * o2 > 0)
    return false;
  if (o1 == 0 && o2 == 0) {
    const Projection pr = projectionFor(a, b, c);
    double pp[2], pq[2], pa[2], pb[2], pc[2];
    pr.apply(p, pp);
    pr.apply(q, pq);
    pr.apply(a, pa);
    pr.apply(b, pb);
    pr.apply(c, pc);
    return inClosedTriangle2d(pa, pb, pc, pp) || inClosedTriangle2d(pa, pb, pc, pq) ||
           segmentsMeet2d(pp, pq, pa, pb) || segmentsMeet2d(pp, pq, pb, pc) ||
           segmentsMeet2d(pp, pq, pc, pa);
  }
  // The line pq crosses the plane in one point, which is on the segment; it
  // is in the closed triangle when the line passes no edge on the wrong side.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

bool
inClosedTetrahedron(
    const double* a, const double* b, const double* c, const double* d, const double* x)
{
  const int o = orient3d(a, b, c, d);
  return orient3d(x, b, c, d) * o >= 0 && orient3d(a, x, c, d) * o >= 0 &&
         orient3d(a, b, x, d) * o >= 0 && orient3d(a, b, c, x) * o >= 0;
}

bool
meetOnlyInSharedFaceCoords(const double* const s[3],
                           const double* const t[3],
                           const bool s_shared[3],
                           const bool t_shared[3])
{
  const int k = int(s_shared[0]) + int(s_shared[1]) + int(s_shared[2]);
  if (k == 3)
    return false;
  if (k == 2) {
    const int si = !s_shared[0] ? 0 : !s_shared[1] ? 1 : 2; // s's own vertex
    const int ti = !t_shared[0] ? 0 : !t_shared[1] ? 1 : 2;
    return edgeSharingMeetProperly(s[(si + 1) % 3], s[(si + 2) % 3], s[si], t[ti]);
  }
  if (k == 1) {
    const int si = s_shared[0] ? 0 : s_shared[1] ? 1 : 2; // the shared vertex
    const int ti = t_shared[0] ? 0 : t_shared[1] ? 1 : 2;
    return vertexSharingMeetProperly(
        s[si], s[(si + 1) % 3], s[(si + 2) % 3], t[(ti + 1) % 3], t[(ti + 2) % 3]);
  }
  // Disjoint vertex sets. One strictly on one side of the other's plane: apart.
  for (int pass = 0; pass < 2; ++pass) {
    const double* const* x = pass == 0 ? s : t;
    const double* const* y = pass == 0 ? t : s;
    const int o0 = orient3d(x[0], x[1], x[2], y[0]);
    if (o0 != 0 && orient3d(x[0], x[1], x[2], y[1]) == o0 && orient3d(x[0], x[1], x[2], y[2]) == o0)
      return true;
  }
  // Otherwise they meet exactly when an edge of one meets the other (in a
  // plane or across).
  for (int i = 0; i < 3; ++i) {
    if (segmentMeetsTriangle(s[i], s[(i + 1) % 3], t[0], t[1], t[2]) ||
        segmentMeetsTriangle(t[i], t[(i + 1) % 3], s[0], s[1], s[2]))
      return false;
  }
  return true;
}

TrianglePlane::TrianglePlane(const double* a, const double* b, const double* c) : a_(a)
{
  // In units of the largest coordinate difference, so that the normal
  // neither under- nor overflows.
  double e1[3], e2[3], big = 0.0;
  for (int k = 0; k < 3; ++k) {
    e1[k] = b[k] - a[k];
    e2[k] = c[k] - a[k];
    big = std::max({big, std::fabs(e1[k]), std::fabs(e2[k]), std::fabs(c[k] - b[k])});
  }
  if (!(big > 1e-290) || !std::isfinite(big))
    return;
  scale_ = 1.0 / big;
  for (int k = 0; k < 3; ++k) {
    e1[k] *= scale_;
    e2[k] *= scale_;
  }
  double largest = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    n_[k] = e1[i] * e2[j] - e1[j] * e2[i];
    n_abs_[k] = std::fabs(e1[i] * e2[j]) + std::fabs(e1[j] * e2[i]) + std::fabs(n_[k]);
    largest = std::max(largest, n_abs_[k]);
  }
  if (largest < 1e-150)
    scale_ = 0.0; // a sliver whose normal may have underflowed: decide nothing
}

bool
TrianglePlane::mayMeet(const double lo[3], const double hi[3]) const
{
  if (scale_ == 0.0)
    return true;
  // n.(x - a) over the box is centre +- spread.
  double centre = 0.0, spread = 0.0, size = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double l = (lo[k] - a_[k]) * scale_, h = (hi[k] - a_[k]) * scale_;
    if (!std::isfinite(l) || !std::isfinite(h))
      return true;
    const double mid = 0.5 * (l + h), half = 0.5 * (h - l);
    centre += n_[k] * mid;
    spread += std::fabs(n_[k]) * half;
    size += n_abs_[k] * (std::fabs(mid) + half);
  }
  // The normal's components are off by at most ~1e-16 n_abs, the sums by a
  // few roundings of size: 1e-12 size covers both many times over.
  const double tolerance = 1e-12 * size + 1e-300;
  return std::fabs(centre) <= spread + tolerance;
}

int
TrianglePlane::side(const double* x) const
{
  if (scale_ == 0.0)
    return 0;
  double value = 0.0, size = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double d = (x[k] - a_[k]) * scale_;
    value += n_[k] * d;
    size += n_abs_[k] * std::fabs(d);
  }
  const double tolerance = 1e-12 * size + 1e-300; // as in mayMeet()
  return value > tolerance ? 1 : value < -tolerance ? -1 : 0;
}

bool
openSegmentMeetsTetrahedron(const double* p,
                            const double* q,
                            const double* const t[4],
                            bool* holds_q)
{
  const int s = orient3d(t[0], t[1], t[2], t[3]);
  if (holds_q)
    *holds_q = false;
  if (s == 0)
    return false;
  // a[i], b[i]: the signs of the barycentric coordinate i of p and of q
  // (positive on the side of face i that holds vertex i).
  int a[4], b[4];
  for (int i = 0; i < 4; ++i) {
    const double* u[4] = {t[0], t[1], t[2], t[3]};
    u[i] = p;
    a[i] = s * orient3d(u[0], u[1], u[2], u[3]);
    u[i] = q;
    b[i] = s * orient3d(u[0], u[1], u[2], u[3]);
  }
  if (holds_q)
    *holds_q = b[0] >= 0 && b[1] >= 0 && b[2] >= 0 && b[3] >= 0;
  // Along x(t) = p + t (q - p), t in (0, 1), coordinate i is affine in t:
  // a face with p behind it and q in front bounds t from below, one with p
  // in front and q behind bounds it from above.
  int lower[4], upper[4], nl = 0, nu = 0;
  for (int i = 0; i < 4; ++i) {
    if (a[i] < 0 && b[i] < 0)
      return false;
    if (a[i] < 0) {
      if (b[i] == 0)
        return false; // the bound is t >= 1
      lower[nl++] = i;
    }
    else if (b[i] < 0) {
      if (a[i] == 0)
        return false; // the bound is t <= 0
      upper[nu++] = i;
    }
  }
  // Every lower bound at most every upper bound. For faces i and j, lower
  // bound i <= upper bound j is lambda_j(p) lambda_i(q) >= lambda_i(p)
  // lambda_j(q), a 2x2 minor of barycentric coordinates, which equals
  // -s sign(i j k l) orient3d(t_k, t_l, p, q) up to a positive factor (k, l
  // the other two vertices).
  for (int x = 0; x < nl; ++x)
    for (int y = 0; y < nu; ++y) {
      int v[4] = {lower[x], upper[y], 0, 0}, m = 2;
      for (int k = 0; k < 4; ++k)
        if (k != v[0] && k != v[1])
          v[m++] = k;
      const int minor = -s * permutationSign(v) * orient3d(t[v[2]], t[v[3]], p, q);
      if (minor < 0)
        return false;
    }
  return true;
}

bool
openSegmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int o1 = orient3d(a, b, c, p), o2 = orient3d(a, b, c, q);
  if (o1 != 0 || o2 != 0) {
    // Only a strict crossing of the plane puts a point of the open segment in it.
    if (o1 == 0 || o2 == 0 || o1 == o2)
      return false;
    const int e1 = orient3d(p, q, a, b), e2 = orient3d(p, q, b, c), e3 = orient3d(p, q, c, a);
    const bool pos = e1 > 0 || e2 > 0 || e3 > 0, neg = e1 < 0 || e2 < 0 || e3 < 0;
    return !(pos && neg);
  }
  // All in one plane: look at it along an axis that keeps the triangle a
  // triangle. q is not in the triangle, so the open segment meets it only by
  // meeting its boundary.
  const Projection pr = projectionFor(a, b, c);
  double pp[2], pq[2], corner[3][2];
  pr.apply(p, pp);
  pr.apply(q, pq);
  pr.apply(a, corner[0]);
  pr.apply(b, corner[1]);
  pr.apply(c, corner[2]);
  for (int k = 0; k < 3; ++k)
    if (openSegmentMeetsSegment2d(pp, pq, corner[k], corner[(k + 1) % 3]))
      return true;
  return false;
}

} // namespace detail
} // namespace pcl_gamma
