/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sight_lines.h"

#include "simplex_meet.h"
#include "vertex_link.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcl_gamma
{
namespace detail
{
namespace
{

/** Finite point? */
bool
finite3(const double* p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

std::string
format3(const double* p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

/** A bounding-volume hierarchy over triangles, for the crossing count. */
class TriangleTree
{
public:
  TriangleTree(const double* xyz, const std::vector<std::array<std::uint32_t, 3>>& triangles)
  : xyz_(xyz)
  , triangles_(triangles)
  , order_(triangles.size())
  {
    for (std::uint32_t i = 0; i < order_.size(); ++i)
      order_[i] = i;
    if (!order_.empty()) {
      nodes_.resize(1);
      build(0, 0, std::uint32_t(order_.size()));
    }
  }

  /** Calls \a visit(triangle) for every triangle whose box the segment pq
   * may meet (a superset: the boxes are padded against rounding); stops
   * when it returns true. */
  template <class Visit>
  bool
  anyNear(const double* p, const double* q, Visit visit) const
  {
    if (nodes_.empty())
      return false;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
      const Node& n = nodes_[stack.back()];
      stack.pop_back();
      if (!mayMeet(p, q, n))
        continue;
      if (n.count > 0) {
        for (std::uint32_t k = n.first; k < n.first + n.count; ++k)
          if (visit(order_[k]))
            return true;
        continue;
      }
      stack.push_back(n.left);
      stack.push_back(n.left + 1);
    }
    return false;
  }

private:
  struct Node
  {
    double lo[3], hi[3];
    std::uint32_t first = 0, count = 0, left = 0; // children: left, left + 1
  };

  const double*
  corner(std::uint32_t t, int k) const
  {
    return xyz_ + 3 * std::size_t(triangles_[t][k]);
  }

  double
  centre(std::uint32_t t, int axis) const
  {
    return corner(t, 0)[axis] + corner(t, 1)[axis] + corner(t, 2)[axis];
  }

  /** Fills node \a at for order_[first, end); its two children (if any)
   * are adjacent, at left and left + 1. */
  void
  build(std::uint32_t at, std::uint32_t first, std::uint32_t end)
  {
    Node box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = INFINITY;
      box.hi[a] = -INFINITY;
    }
    for (std::uint32_t k = first; k < end; ++k)
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) {
          box.lo[a] = std::min(box.lo[a], corner(order_[k], c)[a]);
          box.hi[a] = std::max(box.hi[a], corner(order_[k], c)[a]);
        }
    if (end - first <= 4) {
      box.first = first;
      box.count = end - first;
      nodes_[at] = box;
      return;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (box.hi[a] - box.lo[a] > box.hi[axis] - box.lo[axis])
        axis = a;
    const std::uint32_t mid = first + (end - first) / 2;
    std::nth_element(
        order_.begin() + first,
        order_.begin() + mid,
        order_.begin() + end,
        [&](std::uint32_t x, std::uint32_t y) { return centre(x, axis) < centre(y, axis); });
    box.left = std::uint32_t(nodes_.size());
    nodes_.resize(nodes_.size() + 2);
    nodes_[at] = box;
    build(box.left, first, mid);
    build(box.left + 1, mid, end);
  }

  /** Slab test of segment pq against the node's box, padded so that
   * rounding cannot miss a box the segment truly meets. */
  static bool
  mayMeet(const double* p, const double* q, const Node& n)
  {
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double scale = std::fabs(n.lo[a]) + std::fabs(n.hi[a]) + std::fabs(p[a]) +
                           std::fabs(q[a]) + (n.hi[a] - n.lo[a]);
      const double pad = 1e-9 * scale;
      const double lo = n.lo[a] - pad, hi = n.hi[a] + pad, d = q[a] - p[a];
      if (d == 0.0) {
        if (p[a] < lo || p[a] > hi)
          return false;
        continue;
      }
      double ta = (lo - p[a]) / d, tb = (hi - p[a]) / d;
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta - 1e-9);
      t1 = std::min(t1, tb + 1e-9);
      if (t0 > t1)
        return false;
    }
    return true;
  }

  const double* xyz_;
  const std::vector<std::array<std::uint32_t, 3>>& triangles_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

} // namespace

bool
sightLines(const double* xyz,
           std::size_t n,
           const std::vector<double>& viewpoints,
           std::vector<SightLine>& lines,
           std::string& error)
{
  lines.clear();
  const bool one = viewpoints.size() == 3;
  if (!one && viewpoints.size() != 3 * n) {
    error = std::to_string(viewpoints.size()) + " viewpoint coordinates for " + std::to_string(n) +
            " points: give 3 (one viewpoint for all) or 3 per point";
    return false;
  }
  if (one && !finite3(viewpoints.data())) {
    error = "the viewpoint " + format3(viewpoints.data()) + " is not finite";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* v = one ? viewpoints.data() : &viewpoints[3 * i];
    const double* p = xyz + 3 * i;
    if (!finite3(v) || !finite3(p) || (v[0] == p[0] && v[1] == p[1] && v[2] == p[2]))
      continue;
    lines.push_back(SightLine{std::uint32_t(i), {v[0], v[1], v[2]}});
  }
  return true;
}

bool
cellsSeenThrough(const Delaunay3D& dt,
                 const std::vector<SightLine>& lines,
                 std::vector<char>& seen,
                 std::string& error,
                 std::vector<std::uint32_t>* lines_per_cell)
{
  const std::size_t nc = dt.numCells();
  seen.assign(nc, 0);
  if (lines_per_cell)
    lines_per_cell->assign(nc, 0);
  if (lines.empty())
    return true;
  const std::vector<std::uint32_t> incident = dt.incidentCells();
  std::vector<std::uint32_t> stamp(nc, 0), queue;
  for (std::size_t li = 0; li < lines.size(); ++li) {
    const std::uint32_t mark = std::uint32_t(li + 1);
    const std::uint32_t p = dt.representative(lines[li].point);
    const double* q = lines[li].viewpoint.data();
    bool inside_hull = false;
    // Finite cells whose closure meets the segment; they are face-connected
    // and begin in the star of p (the segment leaves p into one of them).
    auto test = [&](std::uint32_t c) {
      if (dt.isInfinite(c) || stamp[c] == mark)
        return;
      stamp[c] = mark;
      const double* t[4] = {dt.point(dt.vertex(c, 0)),
                            dt.point(dt.vertex(c, 1)),
                            dt.point(dt.vertex(c, 2)),
                            dt.point(dt.vertex(c, 3))};
      bool holds_q = false;
      if (!openSegmentMeetsTetrahedron(dt.point(p), q, t, &holds_q))
        return;
      inside_hull = inside_hull || holds_q;
      seen[c] = 1;
      if (lines_per_cell)
        ++(*lines_per_cell)[c];
      queue.push_back(c);
    };
    queue.clear();
    for (const std::uint32_t c : starOf(dt, p, incident[p], [](std::uint32_t) { return true; }))
      test(c);
    while (!queue.empty() && !inside_hull) {
      const std::uint32_t c = queue.back();
      queue.pop_back();
      for (int i = 0; i < 4; ++i)
        test(dt.neighbor(c, i));
    }
    if (inside_hull) {
      error = "the viewpoint " + format3(q) + " of point " + std::to_string(lines[li].point) +
              " is inside the convex hull of the points (or on it): lines of sight are used "
              "only from viewpoints outside the scanned object";
      return false;
    }
  }
  return true;
}

std::vector<std::uint32_t>
linesCrossingMesh(const Delaunay3D& dt,
                  const std::vector<std::array<std::uint32_t, 3>>& triangles,
                  const std::vector<SightLine>& lines)
{
  std::vector<std::uint32_t> crossing;
  if (lines.empty() || triangles.empty())
    return crossing;
  const TriangleTree tree(dt.point(0), triangles);
  for (const SightLine& line : lines) {
    const std::uint32_t p = dt.representative(line.point);
    const double* q = line.viewpoint.data();
    const bool crosses = tree.anyNear(dt.point(p), q, [&](std::uint32_t t) {
      const std::array<std::uint32_t, 3>& f = triangles[t];
      if (f[0] == p || f[1] == p || f[2] == p)
        return false;
      return openSegmentMeetsTriangle(
          dt.point(p), q, dt.point(f[0]), dt.point(f[1]), dt.point(f[2]));
    });
    if (crosses)
      crossing.push_back(line.point);
  }
  return crossing;
}

} // namespace detail
} // namespace pcl_gamma
