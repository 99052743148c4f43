/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "hamilton_validator.h"

#include "cpp_int.h"

#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace pcl_gamma_test
{
namespace
{

using pcl_gamma::predicates::orient2d;
using pcl_gamma::predicates::orient3d;

struct Geometry
{
  const std::vector<double>& xyz;
  const double*
  p(std::uint32_t v) const
  {
    return &xyz[3 * std::size_t(v)];
  }
};

/** 2D projection of a point, dropping coordinate \a axis. */
struct Flat
{
  double x[2];
  Flat(const double* p, int axis) : x{p[(axis + 1) % 3], p[(axis + 2) % 3]} {}
};

/** An axis whose drop keeps triangle abc non-degenerate in 2D. */
int
projectionAxis(const double* a, const double* b, const double* c)
{
  for (int axis = 0; axis < 3; ++axis) {
    const Flat fa(a, axis), fb(b, axis), fc(c, axis);
    if (orient2d(fa.x, fb.x, fc.x) != 0)
      return axis;
  }
  return -1;
}

bool
segmentsMeet2d(const double* p, const double* q, const double* a, const double* b)
{
  const int o1 = orient2d(p, q, a), o2 = orient2d(p, q, b);
  const int o3 = orient2d(a, b, p), o4 = orient2d(a, b, q);
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return true;
  auto onSegment = [](const double* s, const double* t, const double* x) {
    return std::min(s[0], t[0]) <= x[0] && x[0] <= std::max(s[0], t[0]) &&
           std::min(s[1], t[1]) <= x[1] && x[1] <= std::max(s[1], t[1]);
  };
  return (o1 == 0 && onSegment(p, q, a)) || (o2 == 0 && onSegment(p, q, b)) ||
         (o3 == 0 && onSegment(a, b, p)) || (o4 == 0 && onSegment(a, b, q));
}

bool
pointInTriangle2d(const double* x, const double* a, const double* b, const double* c)
{
  const int s1 = orient2d(a, b, x), s2 = orient2d(b, c, x), s3 = orient2d(c, a, x);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

/** Closed segment pq against closed triangle abc, all in one plane. */
bool
coplanarSegmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int axis = projectionAxis(a, b, c);
  if (axis < 0)
    return false;
  const Flat fp(p, axis), fq(q, axis), fa(a, axis), fb(b, axis), fc(c, axis);
  return pointInTriangle2d(fp.x, fa.x, fb.x, fc.x) || pointInTriangle2d(fq.x, fa.x, fb.x, fc.x) ||
         segmentsMeet2d(fp.x, fq.x, fa.x, fb.x) || segmentsMeet2d(fp.x, fq.x, fb.x, fc.x) ||
         segmentsMeet2d(fp.x, fq.x, fc.x, fa.x);
}

/** Closed segment pq against closed triangle abc (exact). */
bool
segmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int o1 = orient3d(a, b, c, p), o2 = orient3d(a, b, c, q);
  if (o1 == o2 && o1 != 0)
    return false;
  if (o1 == 0 && o2 == 0)
    return coplanarSegmentMeetsTriangle(p, q, a, b, c);
  // The segment reaches the plane: it meets the triangle iff its line passes
  // through the triangle.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

/** Does segment v->a (v a vertex of triangle vcd) enter the triangle beyond v? */
bool
edgeFromSharedVertexEnters(const double* v, const double* a, const double* c, const double* d)
{
  if (orient3d(v, c, d, a) != 0)
    return false; // leaves the plane at v
  const int axis = projectionAxis(v, c, d);
  const Flat fv(v, axis), fa(a, axis), fc(c, axis), fd(d, axis);
  const double* pc = fc.x;
  const double* pd = fd.x;
  if (orient2d(fv.x, pc, pd) < 0)
    std::swap(pc, pd);
  return orient2d(fv.x, pc, fa.x) >= 0 && orient2d(fv.x, pd, fa.x) <= 0;
}

/** Do triangles s and t meet anywhere but in their shared vertices/edge? */
bool
trianglesIntersect(const Geometry& g, const Triangle& s, const Triangle& t)
{
  int shared = 0;
  for (std::uint32_t x : s)
    for (std::uint32_t y : t)
      shared += x == y;
  if (shared == 0) {
    for (int k = 0; k < 3; ++k) {
      if (segmentMeetsTriangle(g.p(s[k]), g.p(s[(k + 1) % 3]), g.p(t[0]), g.p(t[1]), g.p(t[2])))
        return true;
      if (segmentMeetsTriangle(g.p(t[k]), g.p(t[(k + 1) % 3]), g.p(s[0]), g.p(s[1]), g.p(s[2])))
        return true;
    }
    return false;
  }
  // Rotate both so that the shared vertices come first.
  auto rotate = [](Triangle x, const Triangle& other) {
    for (int r = 0; r < 3; ++r) {
      if (std::find(other.begin(), other.end(), x[0]) != other.end())
        break;
      std::rotate(x.begin(), x.begin() + 1, x.end());
    }
    return x;
  };
  Triangle a = rotate(s, t), b = rotate(t, s);
  if (shared == 1) {
    while (b[0] != a[0])
      std::rotate(b.begin(), b.begin() + 1, b.end());
    const double *v = g.p(a[0]), *a1 = g.p(a[1]), *a2 = g.p(a[2]), *b1 = g.p(b[1]), *b2 = g.p(b[2]);
    return segmentMeetsTriangle(a1, a2, v, b1, b2) || segmentMeetsTriangle(b1, b2, v, a1, a2) ||
           edgeFromSharedVertexEnters(v, a1, b1, b2) || edgeFromSharedVertexEnters(v, a2, b1, b2) ||
           edgeFromSharedVertexEnters(v, b1, a1, a2) || edgeFromSharedVertexEnters(v, b2, a1, a2);
  }
  if (shared == 2) {
    // Third vertices c (of s) and d (of t); they meet beyond the edge only
    // when folded onto each other: co-planar and on the same side of it.
    std::uint32_t c = 0, d = 0, e0 = 0, e1 = 0;
    int m = 0;
    for (std::uint32_t x : s) {
      if (std::find(t.begin(), t.end(), x) == t.end())
        c = x;
      else
        (m++ == 0 ? e0 : e1) = x;
    }
    for (std::uint32_t y : t)
      if (std::find(s.begin(), s.end(), y) == s.end())
        d = y;
    if (orient3d(g.p(e0), g.p(e1), g.p(c), g.p(d)) != 0)
      return false;
    const int axis = projectionAxis(g.p(e0), g.p(e1), g.p(c));
    const Flat f0(g.p(e0), axis), f1(g.p(e1), axis), fc(g.p(c), axis), fd(g.p(d), axis);
    return orient2d(f0.x, f1.x, fc.x) * orient2d(f0.x, f1.x, fd.x) >= 0;
  }
  return true; // the same three vertices twice
}

/** The sign of six times the signed volume of a closed mesh, the sum of
 * det(a, b, c) over its triangles: long double with an error bound first,
 * exact big integers when that cannot decide (coordinates of very different
 * magnitudes, e.g. 1e283 beside 1e-158, or a volume near zero). */
int
volumeSign(const std::vector<double>& xyz, const std::vector<Triangle>& triangles)
{
  using L = long double;
  L sum = 0.0L, magnitude = 0.0L;
  for (const Triangle& t : triangles) {
    const double* a = &xyz[3 * std::size_t(t[0])];
    const double* b = &xyz[3 * std::size_t(t[1])];
    const double* c = &xyz[3 * std::size_t(t[2])];
    const L terms[6] = {L(a[0]) * b[1] * c[2],
                        -L(a[0]) * b[2] * c[1],
                        -L(a[1]) * b[0] * c[2],
                        L(a[1]) * b[2] * c[0],
                        L(a[2]) * b[0] * c[1],
                        -L(a[2]) * b[1] * c[0]};
    for (const L x : terms) {
      sum += x;
      magnitude += std::fabs(x);
    }
  }
  // Each product and each addition rounds by at most eps relative, so the
  // sum of n terms errs by at most (n + 2) * eps * magnitude (a loose
  // bound); tiny magnitudes may have underflowed and are not trusted.
  const L eps = std::numeric_limits<L>::epsilon();
  const L bound = (6.0L * L(triangles.size()) + 4.0L) * eps * magnitude;
  if (std::isfinite(sum) && std::isfinite(bound) && std::fabs(sum) > bound &&
      magnitude > 1e4L * std::numeric_limits<L>::min())
    return sum > 0 ? 1 : -1;
  // Exact: every double is m * 2^e with an integer m; scale all by 2^-emin.
  using boost::multiprecision::cpp_int;
  int emin = std::numeric_limits<int>::max();
  for (const double v : xyz)
    if (v != 0.0) {
      int e = 0;
      std::frexp(v, &e);
      emin = std::min(emin, e - 53);
    }
  if (emin == std::numeric_limits<int>::max())
    return 0;
  std::vector<cpp_int> m(xyz.size());
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    int e = 0;
    const double f = std::frexp(xyz[i], &e);
    const auto mantissa = static_cast<long long>(std::ldexp(f, 53)); // exact: 53 bits
    m[i] = cpp_int(mantissa) << (e - 53 - emin);
  }
  cpp_int total = 0;
  for (const Triangle& t : triangles) {
    const cpp_int* a = &m[3 * std::size_t(t[0])];
    const cpp_int* b = &m[3 * std::size_t(t[1])];
    const cpp_int* c = &m[3 * std::size_t(t[2])];
    total += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return total > 0 ? 1 : total < 0 ? -1 : 0;
}

} // namespace

bool
hasNoSelfIntersection(const std::vector<double>& xyz,
                      const std::vector<Triangle>& triangles,
                      std::string* why)
{
  const Geometry g{xyz};
  const std::size_t nt = triangles.size();
  if (nt == 0)
    return true;
  std::vector<std::array<double, 6>> box(nt);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < nt; ++i)
    for (int j = 0; j < 3; ++j) {
      double mn = HUGE_VAL, mx = -HUGE_VAL;
      for (std::uint32_t v : triangles[i]) {
        mn = std::min(mn, g.p(v)[j]);
        mx = std::max(mx, g.p(v)[j]);
      }
      box[i][j] = mn;
      box[i][3 + j] = mx;
      lo[j] = std::min(lo[j], mn);
      hi[j] = std::max(hi[j], mx);
    }
  // A uniform grid with about two triangles per cell.
  const int k = std::max(1, int(std::cbrt(double(nt) / 2.0)));
  auto cellOf = [&](int j, double x) {
    const double extent = hi[j] - lo[j];
    if (!(extent > 0.0))
      return 0;
    return std::min(k - 1, std::max(0, int((x - lo[j]) / extent * k)));
  };
  std::map<long long, std::vector<std::uint32_t>> grid;
  auto cellKey = [&](int x, int y, int z) { return (static_cast<long long>(x) * k + y) * k + z; };
  for (std::size_t i = 0; i < nt; ++i)
    for (int x = cellOf(0, box[i][0]); x <= cellOf(0, box[i][3]); ++x)
      for (int y = cellOf(1, box[i][1]); y <= cellOf(1, box[i][4]); ++y)
        for (int z = cellOf(2, box[i][2]); z <= cellOf(2, box[i][5]); ++z)
          grid[cellKey(x, y, z)].push_back(std::uint32_t(i));
  for (const auto& cell : grid) {
    const auto& list = cell.second;
    for (std::size_t a = 0; a < list.size(); ++a)
      for (std::size_t b = a + 1; b < list.size(); ++b) {
        const auto &p = box[list[a]], &q = box[list[b]];
        double corner[3];
        bool overlap = true;
        for (int j = 0; j < 3; ++j) {
          overlap &= p[j] <= q[3 + j] && q[j] <= p[3 + j];
          corner[j] = std::max(p[j], q[j]);
        }
        // Test each pair once: in the cell holding the low corner of the
        // overlap of the two boxes.
        if (!overlap ||
            cellKey(cellOf(0, corner[0]), cellOf(1, corner[1]), cellOf(2, corner[2])) != cell.first)
          continue;
        if (trianglesIntersect(g, triangles[list[a]], triangles[list[b]])) {
          if (why)
            *why = "triangles " + std::to_string(list[a]) + " and " + std::to_string(list[b]) +
                   " intersect";
          return false;
        }
      }
  }
  return true;
}

bool
isHamiltonPolyhedron(const std::vector<double>& xyz,
                     const std::vector<std::uint32_t>& vertices,
                     const std::vector<Triangle>& triangles,
                     std::string* why)
{
  auto fail = [&](const std::string& reason) {
    if (why)
      *why = reason;
    return false;
  };
  const std::size_t np = xyz.size() / 3;
  const std::set<std::uint32_t> expected(vertices.begin(), vertices.end());
  std::set<std::uint32_t> used;
  for (const Triangle& t : triangles)
    for (std::uint32_t v : t) {
      if (v >= np)
        return fail("vertex index out of range");
      if (!expected.count(v))
        return fail("vertex " + std::to_string(v) + " is not one of the expected vertices");
      used.insert(v);
    }
  if (used.size() != expected.size())
    return fail(std::to_string(expected.size() - used.size()) + " vertices are not on the mesh");
  const std::size_t nv = expected.size();
  if (triangles.size() + 4 != 2 * nv)
    return fail(std::to_string(triangles.size()) +
                " triangles, expected 2V - 4 = " + std::to_string(2 * nv - 4));

  // Undirected edge -> the triangles using it, with the direction they use.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::size_t, bool>>>
      edge_uses;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      return fail("triangle " + std::to_string(i) + " repeats a vertex");
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      edge_uses[{std::min(a, b), std::max(a, b)}].push_back({i, a < b});
    }
  }
  for (const auto& e : edge_uses) {
    if (e.second.size() != 2)
      return fail("edge (" + std::to_string(e.first.first) + "," + std::to_string(e.first.second) +
                  ") is in " + std::to_string(e.second.size()) + " triangles");
    if (e.second[0].second == e.second[1].second)
      return fail("edge (" + std::to_string(e.first.first) + "," + std::to_string(e.first.second) +
                  ") has the same orientation twice");
  }
  // Vertex links: the edges opposite v in its triangles form one cycle.
  std::map<std::uint32_t, std::map<std::uint32_t, std::uint32_t>> link;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k)
      link[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  for (const auto& l : link) {
    std::uint32_t a = l.second.begin()->first;
    std::size_t steps = 0;
    do {
      const auto it = l.second.find(a);
      if (it == l.second.end())
        return fail("vertex " + std::to_string(l.first) + " has an open link");
      a = it->second;
      ++steps;
    }
    while (a != l.second.begin()->first && steps <= l.second.size());
    if (steps != l.second.size())
      return fail("vertex " + std::to_string(l.first) + " has a pinched link");
  }
  // Connected: breadth-first over triangles sharing edges.
  std::vector<char> seen(triangles.size(), 0);
  std::queue<std::size_t> todo;
  todo.push(0);
  seen[0] = 1;
  std::size_t reached = 1;
  while (!todo.empty()) {
    const Triangle& t = triangles[todo.front()];
    todo.pop();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      for (const auto& use : edge_uses[{std::min(a, b), std::max(a, b)}])
        if (!seen[use.first]) {
          seen[use.first] = 1;
          ++reached;
          todo.push(use.first);
        }
    }
  }
  if (reached != triangles.size())
    return fail("more than one connected component");
  const long long euler = static_cast<long long>(nv) - static_cast<long long>(edge_uses.size()) +
                          static_cast<long long>(triangles.size());
  if (euler != 2)
    return fail("Euler characteristic " + std::to_string(euler));
  // Outward orientation: positive signed volume.
  if (volumeSign(xyz, triangles) <= 0)
    return fail("signed volume is not positive: normals point inwards");
  return hasNoSelfIntersection(xyz, triangles, why);
}

std::vector<std::uint32_t>
distinctPoints(const std::vector<double>& xyz)
{
  std::vector<std::uint32_t> out;
  std::set<std::array<double, 3>> seen;
  for (std::uint32_t i = 0; i < xyz.size() / 3; ++i)
    if (seen.insert({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}).second)
      out.push_back(i);
  return out;
}

} // namespace pcl_gamma_test
