/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The internal parts of the gamma(c) augmentation (src/), each against an
// independent brute-force reference: the exact closed-simplex intersection
// tests against clipping in exact rationals; the point and triangle grids
// against scanning everything; the explicit surface against a plain list of
// triangles after random carving; the gamma(c) membership against every
// cell and every point. Random inputs are small integer lattices (so that
// touching, co-planar and co-linear cases are common) and doubles; all use
// fixed seeds.

#include "cpp_int.h"
#include "gamma_graph.h"
#include "hull_check.h"
#include "simplex_meet.h"
#include "surface.h"
#include "uniform_grid.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{

using Z = boost::multiprecision::cpp_int;
using pcl_gamma::Delaunay3D;
using pcl_gamma::detail::GammaGraph;
using pcl_gamma::detail::GridGeometry;
using pcl_gamma::detail::PointGrid;
using pcl_gamma::detail::Surface;
using pcl_gamma::detail::TriangleGrid;
using P3 = std::array<double, 3>;
using Tri = std::array<std::uint32_t, 3>;

// ---------------------------------------------------------------------------
// Exact reference for closed simplices: a convex set is the hull of a cycle
// of rational points, clipped half-space by half-space (Sutherland-Hodgman,
// which stays exact and handles flat sets: a segment is the cycle p, q). No
// orientation predicate is used, so the reference shares no code path with
// the library. A rational point is kept as integers X / w (w > 0, reduced),
// which is the same exact arithmetic as cpp_rational without a gcd per
// operation (several times faster).

/** The least k >= 0 with every coordinate of \a pts times 2^k an integer.
 * Scaling by 2^k is exact and changes no intersection; integer input keeps
 * the numbers small (a large speed-up for random doubles). */
int
integerExponent(std::initializer_list<const double*> pts)
{
  int k = 0;
  for (const double* p : pts)
    for (int i = 0; i < 3; ++i) {
      if (p[i] == 0)
        continue;
      int e;
      const double f = std::frexp(std::fabs(p[i]), &e); // p = f 2^e, f in [0.5, 1)
      const auto m = static_cast<unsigned long long>(std::ldexp(f, 53));
      k = std::max(k, 53 - e - __builtin_ctzll(m));
    }
  return k;
}

using ZV = std::array<Z, 3>;

/** x 2^k as an integer (k from integerExponent, so that it is one). */
Z
toZ(double x, int k)
{
  if (x == 0)
    return Z(0);
  int e;
  const double f = std::frexp(std::fabs(x), &e);
  const auto m = static_cast<unsigned long long>(std::ldexp(f, 53)); // |x| = m 2^(e-53)
  const int tz = __builtin_ctzll(m);
  Z z(m >> tz);
  z <<= unsigned(e - 53 + tz + k);
  return x < 0 ? Z(-z) : z;
}

ZV
toZ(const double* p, int k)
{
  return {toZ(p[0], k), toZ(p[1], k), toZ(p[2], k)};
}

ZV
sub(const ZV& a, const ZV& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Z
dot(const ZV& a, const ZV& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

ZV
cross(const ZV& a, const ZV& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

ZV
neg(const ZV& a)
{
  return {-a[0], -a[1], -a[2]};
}

bool
isZero(const ZV& a)
{
  return a[0] == 0 && a[1] == 0 && a[2] == 0;
}

/** The rational point x / w, w > 0, in lowest terms (so equal points are
 * equal tuples). */
struct RPoint
{
  ZV x;
  Z w;
  bool
  operator==(const RPoint& o) const
  {
    return x == o.x && w == o.w;
  }
  bool
  operator!=(const RPoint& o) const
  {
    return !(*this == o);
  }
};

RPoint
reduced(ZV x, Z w)
{
  Z g = gcd(gcd(abs(x[0]), abs(x[1])), gcd(abs(x[2]), w));
  if (g > 1) {
    for (Z& c : x)
      c /= g;
    w /= g;
  }
  return {x, w};
}

RPoint
integerPoint(const ZV& x)
{
  return {x, Z(1)};
}

/** {x : n.x >= o} */
struct HalfSpace
{
  ZV n;
  Z o;
};

using RPoly = std::vector<RPoint>;

RPoly
clip(const RPoly& in, const HalfSpace& h)
{
  const std::size_t m = in.size();
  std::vector<Z> f(m); // w times n.x - o: the sign of n.x - o
  for (std::size_t i = 0; i < m; ++i)
    f[i] = dot(h.n, in[i].x) - h.o * in[i].w;
  RPoly out;
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = (i + 1) % m;
    if (f[i] >= 0)
      out.push_back(in[i]);
    if ((f[i] >= 0) != (f[j] >= 0)) {
      // Where the segment crosses n.x = o: (f_i X_j - f_j X_i) / (f_i w_j - f_j w_i).
      ZV x;
      for (int k = 0; k < 3; ++k)
        x[k] = f[i] * in[j].x[k] - f[j] * in[i].x[k];
      Z w = f[i] * in[j].w - f[j] * in[i].w;
      if (w < 0) {
        x = neg(x);
        w = -w;
      }
      out.push_back(reduced(x, w));
    }
  }
  // Drop repeats of the previous point (cyclically): keeps the cycle short.
  RPoly dedup;
  for (const RPoint& x : out)
    if (dedup.empty() || x != dedup.back())
      dedup.push_back(x);
  while (dedup.size() > 1 && dedup.front() == dedup.back())
    dedup.pop_back();
  return dedup;
}

/** The closed triangle abc (not co-linear) as its plane (two half-spaces)
 * and three in-plane edge half-spaces with inward normals N x (edge). */
std::vector<HalfSpace>
triangleHalfSpaces(const ZV& a, const ZV& b, const ZV& c)
{
  const ZV t[3] = {a, b, c};
  const ZV n = cross(sub(b, a), sub(c, a));
  std::vector<HalfSpace> hs = {{n, dot(n, a)}, {neg(n), -dot(n, a)}};
  for (int i = 0; i < 3; ++i) {
    const ZV e = cross(n, sub(t[(i + 1) % 3], t[i]));
    hs.push_back({e, dot(e, t[i])});
  }
  return hs;
}

RPoly
clipAll(RPoly poly, const std::vector<HalfSpace>& hs)
{
  for (const HalfSpace& h : hs) {
    if (poly.empty())
      break;
    poly = clip(poly, h);
  }
  return poly;
}

bool
refSegmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c)
{
  const int k = integerExponent({p, q, a, b, c});
  return !clipAll({integerPoint(toZ(p, k)), integerPoint(toZ(q, k))},
                  triangleHalfSpaces(toZ(a, k), toZ(b, k), toZ(c, k)))
              .empty();
}

bool
refInClosedTetrahedron(
    const double* a, const double* b, const double* c, const double* d, const double* x)
{
  const int k = integerExponent({a, b, c, d, x});
  const ZV v[4] = {toZ(a, k), toZ(b, k), toZ(c, k), toZ(d, k)};
  std::vector<HalfSpace> hs;
  for (int i = 0; i < 4; ++i) {
    const ZV& f0 = v[(i + 1) % 4];
    ZV n = cross(sub(v[(i + 2) % 4], f0), sub(v[(i + 3) % 4], f0));
    if (dot(n, sub(v[i], f0)) < 0)
      n = neg(n);
    hs.push_back({n, dot(n, f0)});
  }
  return !clipAll({integerPoint(toZ(x, k))}, hs).empty();
}

/** Is the exact intersection of the closed triangles s and t (ids into
 * \a pts) the hull of the vertices they share by id? */
bool
refMeetOnlyInSharedFace(const Tri& s, const Tri& t, const std::vector<double>& pts)
{
  const auto at = [&](std::uint32_t i) { return &pts[3 * std::size_t(i)]; };
  const int k = integerExponent({at(s[0]), at(s[1]), at(s[2]), at(t[0]), at(t[1]), at(t[2])});
  std::vector<ZV> shared;
  for (const std::uint32_t i : s)
    if (std::find(t.begin(), t.end(), i) != t.end())
      shared.push_back(toZ(at(i), k));
  if (shared.size() == 3)
    return false; // identical triangles: documented as false
  const RPoly meet =
      clipAll({integerPoint(toZ(at(s[0]), k)),
               integerPoint(toZ(at(s[1]), k)),
               integerPoint(toZ(at(s[2]), k))},
              triangleHalfSpaces(toZ(at(t[0]), k), toZ(at(t[1]), k), toZ(at(t[2]), k)));
  // The meet is the hull of these points: it lies in the shared face iff
  // each of them does (the shared face is in both triangles anyway).
  for (const RPoint& x : meet) {
    if (shared.empty())
      return false;
    if (shared.size() == 1 && x != integerPoint(shared[0]))
      return false;
    if (shared.size() == 2) {
      // w (x - u) = X - w u must be a multiple in [0, w] of e = v - u.
      const ZV e = sub(shared[1], shared[0]);
      const ZV f = {
          x.x[0] - x.w * shared[0][0], x.x[1] - x.w * shared[0][1], x.x[2] - x.w * shared[0][2]};
      const Z along = dot(e, f);
      if (!isZero(cross(e, f)) || along < 0 || along > x.w * dot(e, e))
        return false;
    }
  }
  return true;
}

bool
collinearQ(const double* a, const double* b, const double* c)
{
  const int k = integerExponent({a, b, c});
  return isZero(cross(sub(toZ(b, k), toZ(a, k)), sub(toZ(c, k), toZ(a, k))));
}

// ---------------------------------------------------------------------------
// Random points.

/** Coordinates drawn from one of several families, many of them degenerate. */
class PointSource
{
public:
  explicit PointSource(unsigned seed) : rng_(seed) {}

  /** Family: 0 lattice {0..3}, 1 lattice {-2..2}, 2 lattice {0,1}, 3 uniform
   * doubles in [-1, 1], 4 lattice {0..3} times 0.1 (inexact, so nearly but
   * not exactly degenerate), 5 lattice {1..4} moved by a few ulps. */
  P3
  draw(int family)
  {
    P3 p;
    for (double& x : p) {
      switch (family) {
      case 0:
        x = double(intIn(0, 3));
        break;
      case 1:
        x = double(intIn(-2, 2));
        break;
      case 2:
        x = double(intIn(0, 1));
        break;
      case 3:
        x = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
        break;
      case 4:
        x = 0.1 * double(intIn(0, 3));
        break;
      default: {
        x = double(intIn(1, 4));
        for (int k = intIn(-2, 2); k != 0; k += k > 0 ? -1 : 1)
          x = std::nextafter(x, k > 0 ? HUGE_VAL : -HUGE_VAL);
        break;
      }
      }
    }
    return p;
  }

  int
  intIn(int lo, int hi)
  {
    return std::uniform_int_distribution<int>(lo, hi)(rng_);
  }
  double
  real(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  std::mt19937&
  rng()
  {
    return rng_;
  }

private:
  std::mt19937 rng_;
};

/** Number of random cases per simplex test and family (lattices get more). */
int
casesFor(int family)
{
  return family <= 2 ? 6000 : 1500;
}

// ---------------------------------------------------------------------------
// simplex_meet

using pcl_gamma::detail::inClosedTetrahedron;
using pcl_gamma::detail::meetOnlyInSharedFace;
using pcl_gamma::detail::segmentMeetsTriangle;

std::string
str(const P3& p)
{
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

TEST(SimplexMeet, SegmentTriangleMatchesExactClipping)
{
  PointSource src(101);
  for (int family = 0; family < 6; ++family) {
    int meets = 0, misses = 0;
    for (int n = 0; n < casesFor(family); ++n) {
      const P3 a = src.draw(family), b = src.draw(family), c = src.draw(family);
      P3 p = src.draw(family), q = src.draw(family);
      if (collinearQ(a.data(), b.data(), c.data()))
        continue;
      if (family <= 2 && n % 4 == 0) {
        // Put the segment in the triangle's plane, often through its
        // vertices: p and q are then affine combinations of a, b, c.
        const double w0 = src.intIn(-1, 2), w1 = src.intIn(-1, 2);
        for (int k = 0; k < 3; ++k) {
          p[k] = a[k] + w0 * (b[k] - a[k]) + w1 * (c[k] - a[k]);
          q[k] = b[k] + w1 * (c[k] - b[k]) - w0 * (a[k] - b[k]) * 0.5;
        }
      }
      const bool expected =
          refSegmentMeetsTriangle(p.data(), q.data(), a.data(), b.data(), c.data());
      (expected ? meets : misses)++;
      ASSERT_EQ(segmentMeetsTriangle(p.data(), q.data(), a.data(), b.data(), c.data()), expected)
          << "family " << family << ": p " << str(p) << " q " << str(q) << " triangle " << str(a)
          << str(b) << str(c);
      // The answer depends on the sets only, not on their order.
      ASSERT_EQ(segmentMeetsTriangle(q.data(), p.data(), b.data(), c.data(), a.data()), expected);
      ASSERT_EQ(segmentMeetsTriangle(p.data(), q.data(), c.data(), b.data(), a.data()), expected);
    }
    // Both answers must be common, or the cases say little.
    EXPECT_GT(meets, casesFor(family) / 50) << "family " << family;
    EXPECT_GT(misses, casesFor(family) / 50) << "family " << family;
  }
}

TEST(SimplexMeet, InClosedTetrahedronMatchesExactClipping)
{
  PointSource src(202);
  for (int family = 0; family < 6; ++family) {
    int inside = 0, outside = 0;
    for (int n = 0; n < casesFor(family); ++n) {
      const P3 a = src.draw(family), b = src.draw(family), c = src.draw(family),
               d = src.draw(family);
      const P3 x = src.draw(family);
      if (pcl_gamma::predicates::orient3d(a.data(), b.data(), c.data(), d.data()) == 0)
        continue; // co-planar: excluded
      const bool expected =
          refInClosedTetrahedron(a.data(), b.data(), c.data(), d.data(), x.data());
      (expected ? inside : outside)++;
      ASSERT_EQ(inClosedTetrahedron(a.data(), b.data(), c.data(), d.data(), x.data()), expected)
          << "family " << family << ": x " << str(x) << " tetrahedron " << str(a) << str(b)
          << str(c) << str(d);
      ASSERT_EQ(inClosedTetrahedron(b.data(), a.data(), c.data(), d.data(), x.data()), expected);
    }
    EXPECT_GT(inside, casesFor(family) / 500) << "family " << family;
    EXPECT_GT(outside, casesFor(family) / 50) << "family " << family;
  }
}

TEST(SimplexMeet, TrianglePairsMatchExactClipping)
{
  PointSource src(303);
  for (int family = 0; family < 6; ++family)
    for (int k = 0; k <= 3; ++k) {
      int proper = 0, improper = 0;
      const int cases = k == 3 ? 50 : casesFor(family);
      for (int n = 0; n < cases; ++n) {
        // Six ids (coordinates may still coincide on a lattice); t takes k
        // of s's ids at random positions.
        std::vector<double> pts;
        for (int i = 0; i < 6; ++i) {
          const P3 p = src.draw(family);
          pts.insert(pts.end(), p.begin(), p.end());
        }
        Tri s = {0, 1, 2}, t = {3, 4, 5};
        std::shuffle(s.begin(), s.end(), src.rng());
        for (int i = 0; i < k; ++i)
          t[i] = s[i];
        std::shuffle(s.begin(), s.end(), src.rng());
        std::shuffle(t.begin(), t.end(), src.rng());
        if (collinearQ(&pts[3 * s[0]], &pts[3 * s[1]], &pts[3 * s[2]]) ||
            collinearQ(&pts[3 * t[0]], &pts[3 * t[1]], &pts[3 * t[2]]))
          continue;
        const auto point = [&](std::uint32_t i) { return &pts[3 * std::size_t(i)]; };
        const auto at = [&](std::uint32_t i) {
          return str({pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]});
        };
        const bool expected = refMeetOnlyInSharedFace(s, t, pts);
        (expected ? proper : improper)++;
        ASSERT_EQ(meetOnlyInSharedFace(s.data(), t.data(), point), expected)
            << "family " << family << ", " << k << " shared: s " << at(s[0]) << at(s[1]) << at(s[2])
            << " t " << at(t[0]) << at(t[1]) << at(t[2]) << " ids " << s[0] << s[1] << s[2] << " "
            << t[0] << t[1] << t[2];
        ASSERT_EQ(meetOnlyInSharedFace(t.data(), s.data(), point), expected);
      }
      // Both answers must be common on the lattices; random doubles sharing
      // an edge are never co-planar, so they always meet properly.
      if (k < 3) {
        EXPECT_GT(proper, cases / 50) << "family " << family << ", " << k << " shared";
        if (family <= 2 || k < 2) {
          EXPECT_GT(improper, cases / 50) << "family " << family << ", " << k << " shared";
        }
      }
      else {
        EXPECT_EQ(proper, 0);
      }
    }
}

/** Hand-made segment/triangle cases with the expected answer written down;
 * the reference is held to them too. */
// The floating-point plane used to cull before the exact tests: whenever it
// decides, it agrees with orient3d (on every family, also scaled by 2^+-200,
// where only the tolerance can be wrong); a box it rejects has all eight
// corners strictly on one side. It must also decide most generic cases, or
// it culls nothing.
TEST(SimplexMeet, TrianglePlaneAgreesWithOrient3d)
{
  using pcl_gamma::detail::TrianglePlane;
  using pcl_gamma::predicates::orient3d;
  PointSource src(111);
  for (const int e : {0, 200, -200})
    for (int family = 0; family < 6; ++family) {
      int decided = 0, cases = 0, rejected = 0;
      for (int n = 0; n < casesFor(family); ++n) {
        P3 a = src.draw(family), b = src.draw(family), c = src.draw(family);
        P3 x = src.draw(family), y = src.draw(family);
        for (P3* q : {&a, &b, &c, &x, &y})
          for (double& v : *q)
            v = std::ldexp(v, e);
        if (collinearQ(a.data(), b.data(), c.data()))
          continue;
        const TrianglePlane plane(a.data(), b.data(), c.data());
        const int side = plane.side(x.data());
        if (side != 0) {
          ASSERT_EQ(side, orient3d(a.data(), b.data(), c.data(), x.data()))
              << "2^" << e << " family " << family << ": " << str(a) << str(b) << str(c) << " x "
              << str(x);
          ++decided;
        }
        ++cases;
        // The box spanned by x and y.
        double lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(x[k], y[k]);
          hi[k] = std::max(x[k], y[k]);
        }
        if (!plane.mayMeet(lo, hi)) {
          ++rejected;
          const int o = orient3d(a.data(), b.data(), c.data(), lo);
          ASSERT_NE(o, 0);
          for (int corner = 0; corner < 8; ++corner) {
            const double q[3] = {
                corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1], corner & 4 ? hi[2] : lo[2]};
            ASSERT_EQ(orient3d(a.data(), b.data(), c.data(), q), o)
                << "2^" << e << " family " << family << ": a rejected box meets the plane";
          }
        }
        // A box around a vertex always may meet the plane.
        ASSERT_TRUE(plane.mayMeet(a.data(), a.data()));
      }
      if (family == 3) { // generic doubles: nearly always decided
        EXPECT_GT(decided, cases * 9 / 10) << "2^" << e;
        EXPECT_GT(rejected, cases / 10) << "2^" << e;
      }
    }
  const P3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const TrianglePlane plane(a.data(), b.data(), c.data());
  const double lo[3] = {-HUGE_VAL, -1, 1}, hi[3] = {0, 1, 2};
  EXPECT_TRUE(plane.mayMeet(lo, hi)); // infinite bounds are never rejected
  const double above[3] = {0.3, 0.3, 1e-300}, on[3] = {0.3, 0.3, 0.0};
  EXPECT_EQ(plane.side(on), 0);
  EXPECT_EQ(plane.side(above), 0); // below the tolerance: undecided, not wrong
}

TEST(SimplexMeet, SegmentTriangleHandMade)
{
  struct Case
  {
    P3 p, q, a, b, c;
    bool meets;
    const char* what;
  };
  const P3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  const double off = std::nextafter(1.0, 2.0); // just beyond the hypotenuse x + y = 2
  const Case cases[] = {
      {{0.5, 0.5, -1}, {0.5, 0.5, 1}, a, b, c, true, "crosses the interior"},
      {{0.5, 0.5, 0}, {0.5, 0.5, 1}, a, b, c, true, "ends in the interior"},
      {{0.5, 0.5, 1e-300}, {0.5, 0.5, 1}, a, b, c, false, "ends just above"},
      {{0, 0, 1}, {0, 0, -1}, a, b, c, true, "through a vertex"},
      {{1, 0, 1}, {1, 0, -1}, a, b, c, true, "through an edge"},
      {{1, 1, 1}, {1, 1, -1}, a, b, c, true, "through the hypotenuse"},
      {{1, off, 1}, {1, off, -1}, a, b, c, false, "one ulp beyond the hypotenuse"},
      {{0, 0, 1}, {1, 1, 1}, a, b, c, false, "parallel, above"},
      {{1, -1, 0}, {1, 1, 0}, a, b, c, true, "co-planar, across an edge"},
      {{-1, 2, 0}, {1, 2, 0}, a, b, c, true, "co-planar, touching a vertex"},
      {{-1, 3, 0}, {1, 1, 0}, a, b, c, true, "co-planar, ending on an edge"},
      {{3, 3, 0}, {4, 0, 0}, a, b, c, false, "co-planar, disjoint"},
      {{1, 0, 0}, {3, 0, 0}, a, b, c, true, "co-linear with an edge, overlapping"},
      {{2, 0, 0}, {3, 0, 0}, a, b, c, true, "co-linear with an edge, touching its end"},
      {{3, 0, 0}, {4, 0, 0}, a, b, c, false, "co-linear with an edge, beyond it"},
      {{0.5, 0.5, 0}, {0.5, 0.5, 0}, a, b, c, true, "a point in the triangle"},
      {{3, 3, 0}, {3, 3, 0}, a, b, c, false, "a point beside the triangle"},
      {{0.1, 0.1, 0}, {0.2, 0.3, 0}, a, b, c, true, "co-planar, inside"},
      // A vertical triangle: no projection along z.
      {{0.25, 0, -1}, {0.25, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, true, "vertical, in plane"},
      {{1, 0, 1}, {2, 0, 2}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, false, "vertical, in plane, off"},
      {{0, 0.25, 0.5},
       {1, 0, 1},
       {0, 0, 0},
       {0, 1, 1},
       {0, 0, 1},
       true,
       "x = 0 triangle, endpoint"},
  };
  for (const Case& k : cases) {
    EXPECT_EQ(refSegmentMeetsTriangle(k.p.data(), k.q.data(), k.a.data(), k.b.data(), k.c.data()),
              k.meets)
        << "reference: " << k.what;
    EXPECT_EQ(segmentMeetsTriangle(k.p.data(), k.q.data(), k.a.data(), k.b.data(), k.c.data()),
              k.meets)
        << k.what;
  }
}

TEST(SimplexMeet, InClosedTetrahedronHandMade)
{
  const P3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  struct Case
  {
    P3 x;
    bool inside;
  };
  const Case cases[] = {
      {{0, 0, 0}, true},
      {{0.25, 0.25, 0.25}, true},
      {{0.25, 0.25, 0.5}, true},
      {{0.5, 0.5, 0}, true},
      {{0.5, 0, 0.5}, true},
      {{0.5, 0.5, 0.5}, false},
      {{-1e-300, 0.1, 0.1}, false},
      {{1, 1e-300, 0}, false},
      {{0.1, 0.1, 0}, true},
  };
  for (const Case& k : cases) {
    EXPECT_EQ(refInClosedTetrahedron(a.data(), b.data(), c.data(), d.data(), k.x.data()), k.inside)
        << "reference: " << str(k.x);
    EXPECT_EQ(inClosedTetrahedron(a.data(), b.data(), c.data(), d.data(), k.x.data()), k.inside)
        << str(k.x);
    // Negatively oriented: the same set.
    EXPECT_EQ(inClosedTetrahedron(a.data(), c.data(), b.data(), d.data(), k.x.data()), k.inside)
        << str(k.x);
  }
}

TEST(SimplexMeet, TrianglePairsHandMade)
{
  // Ids 0..2 are s = (0,0,0) (2,0,0) (0,2,0); the others are t's own points.
  std::vector<double> pts = {0, 0, 0, 2, 0, 0, 0, 2, 0};
  const auto add = [&](P3 p) {
    pts.insert(pts.end(), p.begin(), p.end());
    return std::uint32_t(pts.size() / 3 - 1);
  };
  struct Case
  {
    Tri s, t;
    bool proper;
    const char* what;
  };
  const Tri s = {0, 1, 2};
  std::vector<Case> cases = {
      {s, {1, 0, add({1, -2, 0})}, true, "edge, co-planar, opposite sides"},
      {s, {1, 0, add({2, 2, 0})}, false, "edge, co-planar, same side"},
      {s, {1, 0, add({1, 1, 0})}, false, "edge, co-planar, apex on s's hypotenuse"},
      {s, {0, 1, add({0, 0, 2})}, true, "edge, distinct planes"},
      {s, {1, 0, add({0, 0, 2})}, true, "edge, distinct planes, t reversed"},
      {s, {0, add({0, 0, 2}), add({-1, -1, 2})}, true, "vertex, touching only there"},
      {s, {0, add({1, 1, 0}), add({3, 1, 0})}, false, "vertex, co-planar, angles overlap"},
      {s, {0, add({-1, 0, 0}), add({0, -1, 0})}, true, "vertex, co-planar, angles apart"},
      {s, {0, add({-2, 0, 0}), add({0, -2, 0})}, true, "vertex, co-planar, opposite quadrant"},
      {s, {0, add({4, 0, 0}), add({3, -1, 0})}, false, "vertex, co-planar, along a common ray"},
      {s, {0, add({0.5, 0.5, -1}), add({0.5, 0.5, 1})}, false, "vertex, edge through interior"},
      {s, {0, add({2, 0, -1}), add({2, 0, 1})}, false, "vertex, edge through s's vertex"},
      {s, {0, add({1, 1, 1}), add({1, 1, -1})}, false, "vertex, cutting s from that vertex"},
      {s, {0, add({-1, 1, 1}), add({-1, 1, -1})}, true, "vertex, cutting s's plane outside s"},
      {s, {add({0, 0, 1}), add({2, 0, 1}), add({0, 2, 1})}, true, "disjoint, parallel"},
      {s, {add({1, 1, 0}), add({2, 2, 1}), add({3, 3, -1})}, false, "disjoint ids, touching"},
      {s, {add({0, 0, 0}), add({-1, 0, 1}), add({0, -1, 1})}, false, "a duplicate point"},
      {s, {add({0.5, 0.5, 0}), add({0.6, 0.5, 0}), add({0.5, 0.6, 0})}, false, "t inside s"},
      {s, {add({-1, -1, 0}), add({5, -1, 0}), add({-1, 5, 0})}, false, "s inside t"},
      {s, {2, 0, 1}, false, "identical"},
      {s, {1, 0, 2}, false, "identical, reversed"},
  };
  const auto point = [&](std::uint32_t i) { return &pts[3 * std::size_t(i)]; };
  for (const Case& k : cases) {
    EXPECT_EQ(refMeetOnlyInSharedFace(k.s, k.t, pts), k.proper) << "reference: " << k.what;
    EXPECT_EQ(meetOnlyInSharedFace(k.s.data(), k.t.data(), point), k.proper) << k.what;
    EXPECT_EQ(meetOnlyInSharedFace(k.t.data(), k.s.data(), point), k.proper) << k.what;
  }
}

// ---------------------------------------------------------------------------
// uniform_grid

/** Point sets for the grids, by name. */
std::vector<std::pair<std::string, std::vector<double>>>
gridPointSets()
{
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::pair<std::string, std::vector<double>>> sets;
  std::vector<double> xyz;
  for (int i = 0; i < 300; ++i)
    xyz.insert(xyz.end(), {u(rng), u(rng), u(rng)});
  sets.emplace_back("uniform", xyz);
  xyz.clear();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        xyz.insert(xyz.end(), {double(i), double(j), double(k)});
  sets.emplace_back("lattice", xyz);
  xyz.clear();
  for (int i = 0; i < 200; ++i)
    xyz.insert(xyz.end(), {u(rng), u(rng), 0.5});
  sets.emplace_back("planar", xyz);
  xyz.clear();
  for (int i = 0; i < 100; ++i)
    xyz.insert(xyz.end(), {u(rng), -3.0, 7.0});
  sets.emplace_back("co-linear", xyz);
  sets.emplace_back("single point", std::vector<double>{0.25, -0.5, 3.0});
  sets.emplace_back("two points", std::vector<double>{0, 0, 0, 1e-3, 5, -2});
  xyz.clear();
  for (int i = 0; i < 300; ++i)
    xyz.insert(xyz.end(), {1e4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng)});
  sets.emplace_back("elongated", xyz);
  xyz.clear();
  for (int i = 0; i < 100; ++i) {
    const double p[3] = {std::floor(4 * u(rng)), std::floor(4 * u(rng)), std::floor(4 * u(rng))};
    xyz.insert(xyz.end(), p, p + 3);
    xyz.insert(xyz.end(), p, p + 3); // every point twice
  }
  sets.emplace_back("duplicates", xyz);
  xyz.clear();
  for (int i = 0; i < 200; ++i) // clustered at two far corners
    xyz.insert(xyz.end(),
               {(i % 2 ? 1e3 : 0) + 1e-3 * u(rng), 1e-3 * u(rng), (i % 2 ? -1e3 : 0) + u(rng)});
  sets.emplace_back("two clusters", xyz);
  return sets;
}

/** Query boxes for a point set: faces through the points' coordinates,
 * single points, random boxes, boxes outside, and infinite bounds. */
std::vector<std::array<double, 6>>
queryBoxes(const std::vector<double>& xyz, std::mt19937& rng, int count)
{
  const std::size_t n = xyz.size() / 3;
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
  std::vector<std::array<double, 6>> boxes;
  for (int q = 0; q < count; ++q) {
    std::array<double, 6> b;
    const int kind = q % 5;
    for (int k = 0; k < 3; ++k) {
      double x = xyz[3 * pick(rng) + k], y = xyz[3 * pick(rng) + k];
      const double ext = std::max(hi[k] - lo[k], 1.0);
      if (kind == 1)
        y = x; // a flat box (or a single point, on all three axes)
      else if (kind == 2) {
        x = std::uniform_real_distribution<double>(lo[k] - ext, hi[k] + ext)(rng);
        y = std::uniform_real_distribution<double>(lo[k] - ext, hi[k] + ext)(rng);
      }
      else if (kind == 3 && k == q % 3) {
        x = -HUGE_VAL;
        y = (q / 5) % 2 ? HUGE_VAL : y;
      }
      else if (kind == 4 && k == 0) {
        x = hi[k] + 0.5 * ext; // entirely outside
        y = hi[k] + ext;
      }
      b[k] = std::min(x, y);
      b[k + 3] = std::max(x, y);
    }
    boxes.push_back(b);
  }
  boxes.push_back({-HUGE_VAL, -HUGE_VAL, -HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL});
  boxes.push_back({lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]});
  boxes.push_back({lo[0], lo[1], lo[2], lo[0], lo[1], lo[2]});
  boxes.push_back({hi[0], hi[1], hi[2], hi[0], hi[1], hi[2]});
  return boxes;
}

bool
inBox(const double* p, const double* qlo, const double* qhi)
{
  for (int k = 0; k < 3; ++k)
    if (p[k] < qlo[k] || p[k] > qhi[k])
      return false;
  return true;
}

TEST(PointGrid, BoxQueriesMissNothing)
{
  std::mt19937 rng(505);
  std::size_t checked = 0;
  for (const auto& named : gridPointSets()) {
    const std::vector<double>& xyz = named.second;
    const std::uint32_t n = std::uint32_t(xyz.size() / 3);
    // All points, and every other one (the rest must never be reported).
    for (int every = 1; every <= 2; ++every) {
      std::vector<std::uint32_t> ids;
      for (std::uint32_t v = 0; v < n; v += std::uint32_t(every))
        ids.push_back(v);
      std::vector<char> indexed(n, 0);
      for (const std::uint32_t v : ids)
        indexed[v] = 1;
      PointGrid grid;
      grid.build(xyz.data(), ids);
      const GridGeometry& g = grid.geometry();
      ASSERT_GE(g.numCells(), 1u);

      // Each point is in exactly the cell cellOf() names, and the cells
      // partition the indexed points.
      std::vector<int> times(n, 0);
      for (std::size_t cell = 0; cell < g.numCells(); ++cell)
        grid.forEachInCell(cell, [&](std::uint32_t v) {
          ASSERT_LT(v, n);
          EXPECT_EQ(g.cellOf(&xyz[3 * v]), cell) << named.first;
          ++times[v];
        });
      for (std::uint32_t v = 0; v < n; ++v)
        ASSERT_EQ(times[v], indexed[v]) << named.first << ": point " << v;

      for (const auto& box : queryBoxes(xyz, rng, 200)) {
        const double* qlo = box.data();
        const double* qhi = box.data() + 3;
        std::fill(times.begin(), times.end(), 0);
        grid.forEachInBox(qlo, qhi, [&](std::uint32_t v) {
          ASSERT_LT(v, n);
          ++times[v];
        });
        for (std::uint32_t v = 0; v < n; ++v) {
          ASSERT_LE(times[v], int(indexed[v])) << named.first << ": point " << v;
          if (indexed[v] && inBox(&xyz[3 * v], qlo, qhi)) {
            ASSERT_EQ(times[v], 1)
                << named.first << ": missed point " << v << " in box [" << qlo[0] << " " << qlo[1]
                << " " << qlo[2] << ", " << qhi[0] << " " << qhi[1] << " " << qhi[2] << "]";
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3000u);
}

// The ring search used by the lens and vertex-in-cell searches: every
// indexed point in the box exactly once, with its coordinates, from any
// centre (also outside the box); the cell box holds every point binned to the
// cell; a cell the filter rejects is not entered; the search ends at a hit.
TEST(PointGrid, NearFirstSearchVisitsTheBoxOnceAndHonoursTheCellFilter)
{
  std::mt19937 rng(515);
  std::size_t checked = 0, rejected_cells = 0;
  for (const auto& named : gridPointSets()) {
    const std::vector<double>& xyz = named.second;
    const std::uint32_t n = std::uint32_t(xyz.size() / 3);
    std::vector<std::uint32_t> ids;
    for (std::uint32_t v = 0; v < n; ++v)
      ids.push_back(v);
    PointGrid grid;
    grid.build(xyz.data(), ids);
    const GridGeometry& g = grid.geometry();
    auto cellOf = [&](std::uint32_t v, int ijk[3]) {
      for (int k = 0; k < 3; ++k)
        ijk[k] = g.cellCoord(k, xyz[3 * v + k]);
    };
    for (std::uint32_t v = 0; v < n; ++v) {
      int ijk[3];
      cellOf(v, ijk);
      double lo[3], hi[3];
      g.cellBox(ijk, lo, hi);
      ASSERT_TRUE(inBox(&xyz[3 * v], lo, hi)) << named.first << ": point " << v;
    }
    std::uniform_int_distribution<std::uint32_t> pick(0, n - 1);
    for (const auto& box : queryBoxes(xyz, rng, 100)) {
      const double* qlo = box.data();
      const double* qhi = box.data() + 3;
      // Centres at a point, at a box corner, and far outside.
      const std::uint32_t at = pick(rng);
      const double centres[3][3] = {{xyz[3 * at], xyz[3 * at + 1], xyz[3 * at + 2]},
                                    {qlo[0], qhi[1], qlo[2]},
                                    {-1e9, 1e9, 0.0}};
      for (const auto& centre : centres)
        for (int filtered = 0; filtered < 2; ++filtered) {
          // The filter rejects the cells whose lower x corner lies in the
          // upper half of the points' x range (an arbitrary, box-based rule).
          const double split = 0.5 * (grid.lower()[0] + grid.upper()[0]);
          auto may_hold = [&](const double* lo, const double*) {
            return !filtered || !(lo[0] > split);
          };
          std::vector<int> times(n, 0);
          const bool hit = grid.anyInBoxNearFirst(
              qlo,
              qhi,
              centre,
              [&](std::uint32_t v, const double* p) {
                EXPECT_LT(v, n);
                EXPECT_TRUE(p[0] == xyz[3 * v] && p[1] == xyz[3 * v + 1] && p[2] == xyz[3 * v + 2]);
                ++times[v];
                return false;
              },
              may_hold);
          ASSERT_FALSE(hit);
          for (std::uint32_t v = 0; v < n; ++v) {
            ASSERT_LE(times[v], 1) << named.first << ": point " << v << " visited twice";
            int ijk[3];
            cellOf(v, ijk);
            double lo[3], hi[3];
            g.cellBox(ijk, lo, hi);
            const bool expected = inBox(&xyz[3 * v], qlo, qhi) && may_hold(lo, hi);
            rejected_cells += inBox(&xyz[3 * v], qlo, qhi) && !may_hold(lo, hi);
            if (expected) {
              ASSERT_EQ(times[v], 1) << named.first << ": missed point " << v;
            }
            if (!may_hold(lo, hi)) {
              ASSERT_EQ(times[v], 0) << named.first << ": entered a rejected cell";
            }
          }
          ++checked;
        }
      // A search that stops at a given point in the box reports the hit.
      if (inBox(&xyz[3 * at], qlo, qhi)) {
        std::size_t visits = 0;
        EXPECT_TRUE(
            grid.anyInBoxNearFirst(qlo, qhi, centres[0], [&](std::uint32_t v, const double*) {
              ++visits;
              return v == at;
            }));
        EXPECT_GE(visits, 1u);
      }
    }
  }
  EXPECT_GT(checked, 5000u);
  EXPECT_GT(rejected_cells, 100u); // the filter did reject cells with points in the box
}

TEST(PointGrid, NoPointsIndexed)
{
  const std::vector<double> xyz = {0, 0, 0, 1, 1, 1};
  PointGrid grid;
  grid.build(xyz.data(), {});
  const double qlo[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, qhi[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  int visits = 0;
  grid.forEachInBox(qlo, qhi, [&](std::uint32_t) { ++visits; });
  EXPECT_EQ(visits, 0);
}

/** The grid must stay usable over the whole exponent range the predicates
 * cover (1e-300 .. 1e+300, predicates.h): about target_cells cells, and
 * every coordinate, also an infinite query bound, in a valid cell. Checked
 * on GridGeometry first, so that a failure does not take the binary down. */
TEST(PointGrid, ExtremeScales)
{
  for (const double scale : {1e-200, 1e-110, 1e-30, 1.0, 1e30, 1e110, 1e200}) {
    std::mt19937 rng(606);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> xyz;
    std::vector<std::uint32_t> ids;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::uint32_t i = 0; i < 100; ++i) {
      for (int k = 0; k < 3; ++k) {
        xyz.push_back(scale * u(rng));
        lo[k] = std::min(lo[k], xyz.back());
        hi[k] = std::max(hi[k], xyz.back());
      }
      ids.push_back(i);
    }
    GridGeometry g;
    g.init(lo, hi, 50);
    bool usable = g.numCells() <= 8u * 50u + 64u;
    EXPECT_TRUE(usable) << "scale " << scale << ": " << g.numCells() << " cells for 50";
    const double probes[] = {-HUGE_VAL, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], HUGE_VAL};
    for (int k = 0; k < 3; ++k)
      for (const double x : probes) {
        const int i = g.cellCoord(k, x);
        EXPECT_TRUE(i >= 0 && i < g.dim(k))
            << "scale " << scale << ": axis " << k << ", x = " << x << " -> cell " << i;
        usable = usable && i >= 0 && i < g.dim(k);
      }
    if (!usable)
      continue; // building a PointGrid on it could allocate or index out of bounds
    PointGrid grid;
    grid.build(xyz.data(), ids);
    const double qlo[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL},
                 qhi[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
    std::size_t visits = 0;
    grid.forEachInBox(qlo, qhi, [&](std::uint32_t) { ++visits; });
    EXPECT_EQ(visits, ids.size()) << "scale " << scale;
  }
}

/** Triangles of all sizes over a point set: each triangle has its own three
 * points near a random centre, with a log-uniform size; every tenth one
 * spans the whole set (these go to the 'big' list). */
struct TriangleSoup
{
  std::vector<double> xyz;
  std::vector<Tri> tris;
};

TriangleSoup
makeSoup(std::mt19937& rng, std::size_t count, const double ext[3], bool lattice)
{
  TriangleSoup soup;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::uint32_t t = 0; t < count; ++t) {
    const double size = std::pow(10.0, -3.0 + 3.0 * u(rng));
    double centre[3];
    for (int k = 0; k < 3; ++k)
      centre[k] = ext[k] * u(rng);
    const bool spanning = t % 10 == 0; // corner to corner: over 64 cells
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        double x = centre[k] + ext[k] * size * (u(rng) - 0.5);
        if (spanning && i < 2)
          x = ext[k] * (i ? 1.5 - 0.1 * u(rng) : -0.5 + 0.1 * u(rng));
        if (lattice)
          x = std::round(x * 4.0) / 4.0; // boxes that share faces exactly
        soup.xyz.push_back(x);
      }
    soup.tris.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return soup;
}

void
boxOf(const TriangleSoup& soup, const Tri& t, double lo[3], double hi[3])
{
  for (int k = 0; k < 3; ++k) {
    lo[k] = HUGE_VAL;
    hi[k] = -HUGE_VAL;
    for (const std::uint32_t v : t) {
      lo[k] = std::min(lo[k], soup.xyz[3 * v + k]);
      hi[k] = std::max(hi[k], soup.xyz[3 * v + k]);
    }
  }
}

TEST(TriangleGrid, ForEachNearVisitsExactlyTheMeetingBoxesOnce)
{
  std::mt19937 rng(707);
  std::size_t queries = 0, reported = 0;
  const double shapes[][3] = {{1, 1, 1}, {100, 1, 1}, {1, 1, 0}, {1, 0, 0}};
  for (int variant = 0; variant < 12; ++variant) {
    // Mode 0: build with half of the triangles, then add the rest, with the
    // grid over the initial triangles' points only (added ones may lie
    // outside); 1: the same on a 1/4 lattice (boxes sharing faces exactly),
    // the grid over all points, as the augmentation's is; 2: build empty,
    // add all.
    const int mode = variant / 4;
    const double* ext = shapes[variant % 4];
    const std::size_t initial = mode < 2 ? 400 : 0;
    const TriangleSoup soup = makeSoup(rng, 800, ext, mode == 1);
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    const std::size_t span = mode == 0 ? 3 * initial : soup.xyz.size() / 3;
    for (std::size_t i = 0; i < span; ++i)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], soup.xyz[3 * i + k]);
        hi[k] = std::max(hi[k], soup.xyz[3 * i + k]);
      }
    TriangleGrid grid;
    grid.build(soup.xyz.data(),
               lo,
               hi,
               std::vector<Tri>(soup.tris.begin(), soup.tris.begin() + std::ptrdiff_t(initial)));
    // Registered triangles: id -> soup index. Added ids skip some numbers
    // (ids of triangles killed elsewhere are never reused).
    std::map<std::uint32_t, std::size_t> live;
    for (std::size_t t = 0; t < initial; ++t)
      live[std::uint32_t(t)] = t;
    std::uint32_t next_id = std::uint32_t(initial);
    std::size_t next = initial;
    while (true) {
      // Queries between the additions.
      for (const auto& box : queryBoxes(soup.xyz, rng, 25)) {
        const double* qlo = box.data();
        const double* qhi = box.data() + 3;
        std::map<std::uint32_t, int> seen;
        grid.forEachNear(qlo, qhi, [&](std::uint32_t id) { ++seen[id]; });
        for (const auto& s : seen) {
          ASSERT_EQ(s.second, 1) << "variant " << variant << ": triangle " << s.first
                                 << " visited twice";
          ASSERT_TRUE(live.count(s.first)) << "variant " << variant << ": unknown id " << s.first;
        }
        for (const auto& l : live) {
          double tlo[3], thi[3];
          boxOf(soup, soup.tris[l.second], tlo, thi);
          bool meets = true;
          for (int k = 0; k < 3; ++k)
            meets = meets && tlo[k] <= qhi[k] && thi[k] >= qlo[k];
          ASSERT_EQ(seen.count(l.first) == 1, meets)
              << "variant " << variant << ": triangle " << l.first << (meets ? " missed" : "")
              << " for box [" << qlo[0] << " " << qlo[1] << " " << qlo[2] << ", " << qhi[0] << " "
              << qhi[1] << " " << qhi[2] << "]";
        }
        reported += seen.size();
        ++queries;
      }
      if (next == soup.tris.size())
        break;
      for (int i = 0; i < 50 && next < soup.tris.size(); ++i, ++next) {
        next_id += std::uint32_t(rng() % 3); // gaps
        grid.add(next_id, soup.tris[next]);
        live[next_id++] = next;
      }
    }
    // Touching: a box that is one triangle's box meets it, and a box that
    // is a corner of it (a point) does too.
    for (const auto& l : live) {
      double tlo[3], thi[3];
      boxOf(soup, soup.tris[l.second], tlo, thi);
      int found = 0;
      grid.forEachNear(thi, thi, [&](std::uint32_t id) { found += id == l.first; });
      grid.forEachNear(tlo, tlo, [&](std::uint32_t id) { found += id == l.first; });
      ASSERT_EQ(found, 2) << "variant " << variant << ": triangle " << l.first;
    }
  }
  EXPECT_GT(queries, 1500u);
  EXPECT_GT(reported, 10 * queries);
}

// ---------------------------------------------------------------------------
// surface

/** Rotated so that the smallest id comes first (orientation kept). */
Tri
canonical(Tri t)
{
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::vector<Tri>
octahedron()
{
  // 0/1: +-x, 2/3: +-y, 4/5: +-z; face (X, Y, Z) is outward for an even
  // number of minus signs.
  std::vector<Tri> tris;
  for (std::uint32_t sx = 0; sx < 2; ++sx)
    for (std::uint32_t sy = 0; sy < 2; ++sy)
      for (std::uint32_t sz = 0; sz < 2; ++sz) {
        const std::uint32_t x = sx, y = 2 + sy, z = 4 + sz;
        tris.push_back((sx + sy + sz) % 2 ? Tri{x, z, y} : Tri{x, y, z});
      }
  return tris;
}

/** The outward hull triangles of \a n random points on a sphere. */
std::vector<Tri>
hullOfRandomPoints(std::mt19937& rng, std::size_t n)
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> xyz;
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {g(rng), g(rng), g(rng)};
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    xyz.insert(xyz.end(), {p[0] / r, p[1] / r, p[2] / r});
  }
  Delaunay3D dt;
  EXPECT_TRUE(dt.build(xyz));
  std::vector<Tri> tris;
  for (const auto& face : dt.hullFaces()) {
    Tri t;
    dt.hullTriangle(face.first, t.data());
    tris.push_back(t);
  }
  return tris;
}

/** Check \a s against the plain list \a model of its triangles (canonical):
 * the same live triangles, a closed oriented sphere, symmetric neighbours
 * across matching edges, and forEachAround / onSurface / hasEdge agreeing
 * with a scan of the list. */
void
checkSurface(const Surface& s,
             const std::set<Tri>& model,
             std::size_t num_points,
             std::mt19937& rng)
{
  std::vector<Tri> tris = s.triangles();
  std::set<Tri> got;
  for (const Tri& t : tris)
    got.insert(canonical(t));
  ASSERT_EQ(got.size(), tris.size()) << "a triangle twice";
  ASSERT_TRUE(got == model) << "the live triangles differ from the carving steps'";
  ASSERT_EQ(s.numAlive(), model.size());
  std::string why;
  ASSERT_TRUE(pcl_gamma::detail::isClosedSphere(tris, &why)) << why;

  std::vector<std::vector<std::uint32_t>> around(num_points);
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t t = 0; t < s.size(); ++t) {
    if (!s.alive(t))
      continue;
    const Tri& tri = s.triangle(t);
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t u = tri[e], v = tri[(e + 1) % 3];
      around[u].push_back(t);
      edges.insert({std::min(u, v), std::max(u, v)});
      const std::uint32_t n = s.neighbor(t, e);
      ASSERT_LT(n, s.size()) << "triangle " << t << " edge " << e;
      ASSERT_TRUE(s.alive(n)) << "triangle " << t << " edge " << e << ": dead neighbour " << n;
      const Tri& o = s.triangle(n);
      int back = -1;
      for (int f = 0; f < 3; ++f)
        if (o[f] == v && o[(f + 1) % 3] == u)
          back = f;
      ASSERT_GE(back, 0) << "triangle " << n << " is across edge " << e << " of " << t
                         << " but has no edge " << v << "->" << u;
      ASSERT_EQ(s.neighbor(n, back), t) << "neighbours not symmetric";
    }
  }
  for (std::uint32_t v = 0; v < num_points; ++v) {
    ASSERT_EQ(s.onSurface(v), !around[v].empty()) << "vertex " << v;
    if (around[v].empty())
      continue;
    std::vector<std::uint32_t> visited;
    s.forEachAround(v, [&](std::uint32_t t) {
      if (visited.size() > s.size())
        throw std::runtime_error("forEachAround does not come back to its start");
      visited.push_back(t);
    });
    std::sort(visited.begin(), visited.end());
    ASSERT_TRUE(visited == around[v]) << "forEachAround(" << v << ")";
  }
  for (const auto& e : edges) {
    ASSERT_TRUE(s.hasEdge(e.first, e.second)) << e.first << "-" << e.second;
    ASSERT_TRUE(s.hasEdge(e.second, e.first)) << e.second << "-" << e.first;
  }
  std::uniform_int_distribution<std::uint32_t> any(0, std::uint32_t(num_points - 1));
  for (int i = 0; i < 200; ++i) {
    const std::uint32_t u = any(rng), v = any(rng);
    if (u == v)
      continue;
    ASSERT_EQ(s.hasEdge(u, v), edges.count({std::min(u, v), std::max(u, v)}) == 1) << u << "-" << v;
  }
}

TEST(Surface, BuildsClosedSurfaces)
{
  std::mt19937 rng(808);
  for (int shape = 0; shape < 4; ++shape) {
    const std::vector<Tri> tris = shape == 0 ? octahedron() : hullOfRandomPoints(rng, 10 * shape);
    const std::size_t num_points = 10 * std::size_t(shape) + 10; // some ids off the surface
    Surface s;
    ASSERT_TRUE(s.build(tris, num_points));
    std::set<Tri> model;
    for (const Tri& t : tris)
      model.insert(canonical(t));
    checkSurface(s, model, num_points, rng);
    EXPECT_EQ(s.size(), tris.size());
  }
}

TEST(Surface, RejectsOpenNonManifoldAndMisorientedInput)
{
  const std::vector<Tri> oct = octahedron();
  std::vector<Tri> open(oct.begin() + 1, oct.end());
  std::vector<Tri> flipped = oct;
  std::swap(flipped[3][0], flipped[3][1]);
  std::vector<Tri> doubled = oct;
  doubled.push_back(oct[5]);
  // Two tetrahedra on the edge 0-1: four triangles at that edge.
  const std::vector<Tri> two_tets = {
      {0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}, {0, 1, 4}, {0, 5, 1}, {0, 4, 5}, {1, 5, 4}};
  // Each tetrahedron on its own is fine (checks the fixture).
  const std::vector<Tri> tet(two_tets.begin(), two_tets.begin() + 4);
  Surface s;
  EXPECT_TRUE(s.build(oct, 6));
  EXPECT_TRUE(s.build(tet, 6));
  EXPECT_FALSE(s.build(open, 6)) << "open";
  EXPECT_FALSE(s.build(flipped, 6)) << "one triangle flipped";
  EXPECT_FALSE(s.build(doubled, 6)) << "one triangle twice";
  EXPECT_FALSE(s.build(two_tets, 6)) << "non-manifold edge";
  std::vector<Tri> reversed = oct;
  for (Tri& t : reversed)
    std::swap(t[1], t[2]);
  EXPECT_TRUE(s.build(reversed, 6)) << "all reversed is consistent (orientation is not checked)";
}

TEST(Surface, RandomCarvingKeepsAClosedOrientedSphere)
{
  std::mt19937 rng(909);
  std::size_t one_face = 0, two_face = 0;
  for (int run = 0; run < 8; ++run) {
    const std::vector<Tri> start = run % 2 ? hullOfRandomPoints(rng, 12 + 4 * run) : octahedron();
    std::uint32_t next_vertex = 0;
    for (const Tri& t : start)
      for (const std::uint32_t v : t)
        next_vertex = std::max(next_vertex, v + 1);
    const std::size_t steps = 250;
    const std::size_t num_points = next_vertex + steps + 5;
    Surface s;
    ASSERT_TRUE(s.build(start, num_points));
    std::set<Tri> model;
    for (const Tri& t : start)
      model.insert(canonical(t));
    for (std::size_t step = 0; step < steps; ++step) {
      std::vector<std::uint32_t> live;
      for (std::uint32_t t = 0; t < s.size(); ++t)
        if (s.alive(t))
          live.push_back(t);
      const std::uint32_t t = live[rng() % live.size()];
      const Tri tri = s.triangle(t);
      const std::size_t size_before = s.size();
      if (rng() % 5 < 2) {
        const std::uint32_t d = next_vertex++;
        const auto out = s.carveOneFace(t, d);
        model.erase(canonical(tri));
        const Tri expect[3] = {{tri[0], tri[1], d}, {tri[1], tri[2], d}, {tri[2], tri[0], d}};
        for (int i = 0; i < 3; ++i) {
          model.insert(canonical(expect[i]));
          ASSERT_TRUE(s.alive(out[i]));
          ASSERT_EQ(canonical(s.triangle(out[i])), canonical(expect[i]));
        }
        EXPECT_EQ(s.size(), size_before + 3);
        ++one_face;
      }
      else {
        const int e = int(rng() % 3);
        const std::uint32_t a = tri[e], b = tri[(e + 1) % 3], c = tri[(e + 2) % 3];
        const std::uint32_t g = s.neighbor(t, e);
        const Tri other = s.triangle(g);
        std::uint32_t d = Surface::kNone;
        for (const std::uint32_t v : other)
          if (v != a && v != b)
            d = v;
        bool joined = false;
        for (const Tri& m : model)
          joined =
              joined || (std::count(m.begin(), m.end(), c) && std::count(m.begin(), m.end(), d));
        ASSERT_EQ(s.hasEdge(c, d), joined);
        if (joined)
          continue; // the flip would make a non-manifold edge
        const auto out = s.carveTwoFace(t, e);
        model.erase(canonical(tri));
        model.erase(canonical(other));
        const Tri expect[2] = {{b, c, d}, {c, a, d}};
        for (int i = 0; i < 2; ++i) {
          model.insert(canonical(expect[i]));
          ASSERT_TRUE(s.alive(out[i]));
          ASSERT_EQ(canonical(s.triangle(out[i])), canonical(expect[i]));
        }
        EXPECT_FALSE(s.alive(g));
        EXPECT_FALSE(s.hasEdge(a, b)); // only t and g had both a and b
        EXPECT_TRUE(s.hasEdge(c, d));
        EXPECT_EQ(s.size(), size_before + 2);
        ++two_face;
      }
      EXPECT_FALSE(s.alive(t));
      checkSurface(s, model, num_points, rng);
      if (HasFatalFailure())
        return;
    }
  }
  EXPECT_GT(one_face, 500u);
  EXPECT_GT(two_face, 500u);
}

// ---------------------------------------------------------------------------
// gamma_graph

struct GammaCase
{
  std::string name;
  std::vector<double> xyz;
};

std::vector<GammaCase>
gammaCases()
{
  std::mt19937 rng(1111);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<GammaCase> cases;
  GammaCase c;
  c.name = "uniform";
  for (int i = 0; i < 60; ++i)
    c.xyz.insert(c.xyz.end(), {u(rng), u(rng), u(rng)});
  cases.push_back(c);

  // Distinct points of the {0..3}^3 lattice: co-spherical and co-planar sets
  // everywhere.
  c = GammaCase{"lattice", {}};
  std::vector<int> cells(64);
  for (int i = 0; i < 64; ++i)
    cells[i] = i;
  std::shuffle(cells.begin(), cells.end(), rng);
  for (int i = 0; i < 40; ++i)
    c.xyz.insert(c.xyz.end(),
                 {double(cells[i] % 4), double(cells[i] / 4 % 4), double(cells[i] / 16)});
  cases.push_back(c);

  // Duplicates: 30 points, then 12 copies of some of them, shuffled in.
  c = GammaCase{"duplicates", {}};
  std::vector<std::array<double, 3>> pts;
  for (int i = 0; i < 30; ++i)
    pts.push_back({u(rng), u(rng), std::round(4 * u(rng)) / 4});
  for (int i = 0; i < 12; ++i)
    pts.push_back(pts[rng() % 30]);
  std::shuffle(pts.begin(), pts.end(), rng);
  for (const auto& p : pts)
    c.xyz.insert(c.xyz.end(), p.begin(), p.end());
  cases.push_back(c);

  // Near a gently bent line, plus a few points around it: thin triangles
  // with large circumradii, whose lenses reach far from their vertices.
  c = GammaCase{"thin", {}};
  for (int i = 0; i < 25; ++i) {
    const double x = 4.0 * u(rng);
    c.xyz.insert(c.xyz.end(), {x, 0.05 * x * x + 0.01 * u(rng), 0.01 * u(rng)});
  }
  for (int i = 0; i < 15; ++i)
    c.xyz.insert(c.xyz.end(), {4.0 * u(rng), 2.0 * u(rng) - 0.5, 2.0 * u(rng) - 1.0});
  cases.push_back(c);
  return cases;
}

/** Every face of every finite cell: the Delaunay triangles, sorted ids. */
std::set<Tri>
delaunayTriangles(const Delaunay3D& dt)
{
  std::set<Tri> dtris;
  for (std::uint32_t cell = 0; cell < dt.numCells(); ++cell)
    if (!dt.isInfinite(cell))
      for (int i = 0; i < 4; ++i) {
        Tri t;
        for (int j = 0, m = 0; j < 4; ++j)
          if (j != i)
            t[m++] = dt.vertex(cell, j);
        std::sort(t.begin(), t.end());
        dtris.insert(t);
      }
  return dtris;
}

TEST(GammaGraph, MatchesBruteForceAndItsCache)
{
  const double cs[] = {-0.05, -0.1, -0.3, -0.7, -1.0};
  std::mt19937 rng(1212);
  std::size_t answers = 0, delaunay = 0, in_by_lens = 0, out = 0;
  for (const GammaCase& gc : gammaCases()) {
    Delaunay3D dt;
    ASSERT_TRUE(dt.build(gc.xyz)) << gc.name;
    std::vector<std::uint32_t> reps;
    for (std::uint32_t v = 0; v < dt.numPoints(); ++v)
      if (dt.representative(v) == v)
        reps.push_back(v);
    if (gc.name == "duplicates") {
      ASSERT_LT(reps.size(), dt.numPoints());
    }
    PointGrid grid;
    grid.build(dt.point(0), reps);

    const std::set<Tri> dtris = delaunayTriangles(dt);
    // The triangles asked about: all Delaunay ones and random others (not
    // co-linear: their lens is undefined).
    std::set<Tri> asked(dtris.begin(), dtris.end());
    std::uniform_int_distribution<std::size_t> pick(0, reps.size() - 1);
    // Half of them local (a vertex and two of its 8 nearest), where the
    // lenses are small enough to be empty.
    std::vector<std::vector<std::uint32_t>> nearest(dt.numPoints());
    for (const std::uint32_t v : reps) {
      std::vector<std::pair<double, std::uint32_t>> by_distance;
      for (const std::uint32_t w : reps) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k)
          d2 += (dt.point(v)[k] - dt.point(w)[k]) * (dt.point(v)[k] - dt.point(w)[k]);
        if (w != v)
          by_distance.emplace_back(d2, w);
      }
      std::sort(by_distance.begin(), by_distance.end());
      for (std::size_t i = 0; i < 8 && i < by_distance.size(); ++i)
        nearest[v].push_back(by_distance[i].second);
    }
    while (asked.size() < dtris.size() + 2400) {
      const std::uint32_t u = reps[pick(rng)];
      Tri t = {u, reps[pick(rng)], reps[pick(rng)]};
      if (rng() % 2) {
        t[1] = nearest[u][rng() % nearest[u].size()];
        t[2] = nearest[u][rng() % nearest[u].size()];
      }
      std::sort(t.begin(), t.end());
      if (t[0] == t[1] || t[1] == t[2] ||
          pcl_gamma::predicates::collinear3d(dt.point(t[0]), dt.point(t[1]), dt.point(t[2])))
        continue;
      asked.insert(t);
    }
    std::vector<Tri> tris;
    for (const Tri& t : asked)
      if (!pcl_gamma::predicates::collinear3d(dt.point(t[0]), dt.point(t[1]), dt.point(t[2])))
        tris.push_back(t);

    // Brute force: Delaunay, or no vertex in the open lens.
    std::vector<std::array<bool, 5>> expected(tris.size());
    for (std::size_t i = 0; i < tris.size(); ++i) {
      const Tri& t = tris[i];
      const bool is_dt = dtris.count(t) == 1;
      for (int ci = 0; ci < 5; ++ci) {
        bool empty = true;
        for (const std::uint32_t x : reps)
          if (empty && x != t[0] && x != t[1] && x != t[2])
            empty = !pcl_gamma::predicates::inLens(
                dt.point(t[0]), dt.point(t[1]), dt.point(t[2]), dt.point(x), cs[ci]);
        expected[i][ci] = is_dt || empty;
        if (ci < 4) { // (at c = -1 every triangle is in)
          delaunay += is_dt;
          in_by_lens += !is_dt && empty;
          out += !is_dt && !empty;
        }
      }
    }
    const auto ask = [&](GammaGraph& g, std::size_t i, int ci, const char* how) {
      Tri t = tris[i];
      std::shuffle(t.begin(), t.end(), rng); // the vertex order must not matter
      ASSERT_EQ(g.contains(t[0], t[1], t[2], cs[ci]), expected[i][ci])
          << gc.name << ", " << how << ": triangle " << t[0] << " " << t[1] << " " << t[2]
          << ", c = " << cs[ci] << (dtris.count(tris[i]) ? " (Delaunay)" : "");
      ++answers;
    };

    // A fresh graph per c.
    for (int ci = 0; ci < 5; ++ci) {
      GammaGraph g(dt, grid);
      for (std::size_t i = 0; i < tris.size(); ++i)
        ask(g, i, ci, "fresh");
    }
    // One graph: c decreasing, then increasing, then in random order.
    GammaGraph g(dt, grid);
    for (const int ci : {0, 1, 2, 3, 4, 3, 2, 1, 0})
      for (std::size_t i = 0; i < tris.size(); ++i)
        ask(g, i, ci, "cached, sweep");
    for (std::size_t n = 0; n < 4 * tris.size(); ++n)
      ask(g, rng() % tris.size(), int(rng() % 5), "cached, random");
    if (HasFatalFailure())
      return;
  }
  std::printf(
      "gamma graph: %zu answers; for c > -1: %zu Delaunay, %zu in by an empty lens, %zu out\n",
      answers,
      delaunay,
      in_by_lens,
      out);
  // All three kinds of answer must be common.
  EXPECT_GT(delaunay, 500u);
  EXPECT_GT(in_by_lens, 1000u);
  EXPECT_GT(out, 300u);
  EXPECT_GT(answers, 50000u);
}

/** Scaling by a power of two is exact, so it must not change a single
 * answer: the candidate search (circumcentre, reach, lens thickness in
 * floating point) has to survive under- and overflow down to 1e-270 and up
 * to 1e+270. */
TEST(GammaGraph, ScaledByPowersOfTwo)
{
  std::mt19937 rng(1313);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz;
  for (int i = 0; i < 20; ++i)
    xyz.insert(xyz.end(), {u(rng), u(rng), u(rng)});
  const double cs[] = {-0.1, -0.5};
  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const std::set<Tri> dtris = delaunayTriangles(dt);
  std::vector<Tri> tris;
  std::vector<std::array<bool, 2>> expected;
  std::size_t lens_in = 0;
  for (std::uint32_t a = 0; a < 20; ++a)
    for (std::uint32_t b = a + 1; b < 20; ++b)
      for (std::uint32_t c = b + 1; c < 20; ++c) {
        tris.push_back({a, b, c});
        std::array<bool, 2> e;
        for (int ci = 0; ci < 2; ++ci) {
          bool empty = true;
          for (std::uint32_t x = 0; x < 20 && empty; ++x)
            if (x != a && x != b && x != c)
              empty = !pcl_gamma::predicates::inLens(
                  dt.point(a), dt.point(b), dt.point(c), dt.point(x), cs[ci]);
          e[ci] = dtris.count({a, b, c}) || empty;
          lens_in += !dtris.count({a, b, c}) && empty;
        }
        expected.push_back(e);
      }
  EXPECT_GT(lens_in, 50u);
  for (const int e : {0, -200, -230, -330, -600, -900, 200, 230, 330, 600, 900}) {
    std::vector<double> scaled(xyz);
    for (double& x : scaled)
      x = std::ldexp(x, e);
    Delaunay3D sdt;
    ASSERT_TRUE(sdt.build(scaled)) << "2^" << e;
    ASSERT_TRUE(delaunayTriangles(sdt) == dtris) << "2^" << e;
    std::vector<std::uint32_t> ids(20);
    for (std::uint32_t v = 0; v < 20; ++v)
      ids[v] = v;
    PointGrid grid;
    grid.build(sdt.point(0), ids);
    GammaGraph g(sdt, grid);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (int ci = 0; ci < 2; ++ci)
        if (g.contains(tris[i][0], tris[i][1], tris[i][2], cs[ci]) != expected[i][ci] &&
            wrong++ < 3)
          ADD_FAILURE() << "scale 2^" << e << ", c = " << cs[ci] << ": triangle " << tris[i][0]
                        << " " << tris[i][1] << " " << tris[i][2] << " should be "
                        << (expected[i][ci] ? "in" : "out");
    EXPECT_EQ(wrong, 0u) << "scale 2^" << e;
  }
}

// The lens is thickest on its axis: the poles m +- (R - h) n. A point just
// inside a pole must be found, one just outside must not, for normals along
// an axis and oblique, at several c; this is where the search box and the
// cell filter are tightest. 400 points on a shell outside the diametral ball
// make the grid fine and keep the triangle from being a Delaunay triangle.
TEST(GammaGraph, PointsAtTheLensPoles)
{
  std::mt19937 rng(1313);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double s3 = std::sqrt(3.0) / 2.0;
  std::size_t checked = 0;
  for (const double c : {-0.1, -0.5, -0.9}) {
    const double q = 1.0 + c;
    const double pole = q / (1.0 + std::sqrt(1.0 - q * q)); // R - h for r = 1
    for (int oblique = 0; oblique < 2; ++oblique)
      for (const double side : {1.0, -1.0})
        for (const double f : {0.98, 1.02}) {
          // An orthonormal frame (e1, e2, n): n = z, or a skew direction.
          double n[3] = {0.0, 0.0, 1.0}, e1[3] = {1.0, 0.0, 0.0}, e2[3] = {0.0, 1.0, 0.0};
          if (oblique) {
            const double l = std::sqrt(1.0 + 4.0 + 9.0);
            n[0] = 1.0 / l, n[1] = 2.0 / l, n[2] = 3.0 / l;
            const double m = std::sqrt(4.0 + 1.0);
            e1[0] = 2.0 / m, e1[1] = -1.0 / m, e1[2] = 0.0;
            e2[0] = n[1] * e1[2] - n[2] * e1[1];
            e2[1] = n[2] * e1[0] - n[0] * e1[2];
            e2[2] = n[0] * e1[1] - n[1] * e1[0];
          }
          auto at = [&](double x, double y, double z) {
            return std::array<double, 3>{x * e1[0] + y * e2[0] + z * n[0],
                                         x * e1[1] + y * e2[1] + z * n[1],
                                         x * e1[2] + y * e2[2] + z * n[2]};
          };
          std::vector<double> xyz;
          for (const auto& p :
               {at(1, 0, 0), at(-0.5, s3, 0), at(-0.5, -s3, 0), at(0, 0, side * f * pole)})
            xyz.insert(xyz.end(), p.begin(), p.end());
          for (int i = 0; i < 400; ++i) {
            double d[3] = {gauss(rng), gauss(rng), gauss(rng)};
            const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const double radius = 1.05 + 0.5 * u(rng);
            for (double& x : d)
              xyz.push_back(radius * x / len);
          }
          Delaunay3D dt;
          ASSERT_TRUE(dt.build(xyz));
          std::vector<std::uint32_t> reps;
          for (std::uint32_t v = 0; v < dt.numPoints(); ++v)
            reps.push_back(v);
          PointGrid grid;
          grid.build(dt.point(0), reps);
          ASSERT_EQ(delaunayTriangles(dt).count(Tri{0, 1, 2}), 0u);
          GammaGraph g(dt, grid);
          EXPECT_EQ(g.contains(0, 1, 2, c), f > 1.0)
              << "c " << c << (oblique ? " oblique" : " along z") << " side " << side << " at " << f
              << " of the pole";
          ++checked;
        }
  }
  EXPECT_EQ(checked, 24u);
}

} // namespace
