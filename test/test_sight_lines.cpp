/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The exact tests behind the lines of sight (simplex_meet.h), against a
// reference of this file's own: on small integer coordinates (every kind of
// degeneracy is common there) it solves for the segment's parameter t with
// exact integer fractions instead of orientation signs.

#include "hamilton_validator.h"
#include "line_crossings.h"
#include "sight_lines.h"
#include "simplex_meet.h"

#include <pcl_gamma/predicates.h>
#include <pcl_gamma/reconstruction.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <string>
#include <vector>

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
    if (slope > 0) {                                                       // t >= root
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
    const bool got =
        pcl_gamma::detail::openSegmentMeetsTetrahedron(dp.data(), dq.data(), tp, &holds);
    const std::array<I, 4> bq = barycentric(t, q);
    const bool holds_want = bq[0] >= 0 && bq[1] >= 0 && bq[2] >= 0 && bq[3] >= 0;
    disagreements += (got != want) + (holds != holds_want);
    meets += want;
    if (got != want && disagreements < 5)
      ADD_FAILURE() << "tetrahedron (" << t[0][0] << "," << t[0][1] << "," << t[0][2] << ") ("
                    << t[1][0] << "," << t[1][1] << "," << t[1][2] << ") (" << t[2][0] << ","
                    << t[2][1] << "," << t[2][2] << ") (" << t[3][0] << "," << t[3][1] << ","
                    << t[3][2] << "), p (" << p[0] << "," << p[1] << "," << p[2] << "), q (" << q[0]
                    << "," << q[1] << "," << q[2] << "): reference " << want;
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
      q = {p[0] + (b[0] - a[0]) * 3 - (c[0] - a[0]),
           p[1] + (b[1] - a[1]) * 3 - (c[1] - a[1]),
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

// ---------------------------------------------------------------------------
// Range scans with exact truth: the first hit of rays on a union of balls.

struct Ball
{
  double c[3], r;
};

/** Balls along an arc: a closed, genus-0 shape with a deep concavity on the
 * side of +y, where lines of sight reach in. */
std::vector<Ball>
arcOfBalls()
{
  std::vector<Ball> balls;
  for (int k = 0; k < 7; ++k) {
    const double a = -1.2 + 2.4 * k / 6.0;
    balls.push_back(Ball{{1.6 * std::sin(a), -1.6 * std::cos(a), 0.0}, 0.55});
  }
  return balls;
}

/** A synthetic scan: \a rays rays from each eye, directions uniform in the
 * cone around the shape; the first hit of each, kept when |cos| of its angle
 * with the surface normal is in [min_cos, max_cos]. The points carry their
 * eye as viewpoint. */
void
scan(const std::vector<Ball>& balls,
     const std::vector<std::array<double, 3>>& eyes,
     int rays,
     double min_cos,
     double max_cos,
     std::vector<double>& xyz,
     std::vector<double>& viewpoints)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& e : eyes) {
    const double dist = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double axis[3] = {-e[0] / dist, -e[1] / dist, -e[2] / dist};
    // An orthonormal frame around the axis.
    double a[3] = {1, 0, 0};
    if (std::fabs(axis[0]) > 0.9)
      a[0] = 0, a[1] = 1;
    double b1[3] = {axis[1] * a[2] - axis[2] * a[1],
                    axis[2] * a[0] - axis[0] * a[2],
                    axis[0] * a[1] - axis[1] * a[0]};
    const double nb = std::sqrt(b1[0] * b1[0] + b1[1] * b1[1] + b1[2] * b1[2]);
    for (double& x : b1)
      x /= nb;
    const double b2[3] = {axis[1] * b1[2] - axis[2] * b1[1],
                          axis[2] * b1[0] - axis[0] * b1[2],
                          axis[0] * b1[1] - axis[1] * b1[0]};
    const double cos_max = std::cos(std::asin(std::min(1.0, 2.4 / dist)));
    for (int k = 0; k < rays; ++k) {
      const double z = cos_max + (1.0 - cos_max) * u(rng), phi = 2.0 * M_PI * u(rng);
      const double s = std::sqrt(1.0 - z * z);
      double d[3];
      for (int j = 0; j < 3; ++j)
        d[j] = z * axis[j] + s * (std::cos(phi) * b1[j] + std::sin(phi) * b2[j]);
      double best = INFINITY;
      const Ball* hit = nullptr;
      for (const Ball& ball : balls) {
        double w[3], bd = 0.0, ww = 0.0;
        for (int j = 0; j < 3; ++j) {
          w[j] = ball.c[j] - e[j];
          bd += w[j] * d[j];
          ww += w[j] * w[j];
        }
        const double disc = bd * bd - (ww - ball.r * ball.r);
        if (disc <= 0.0)
          continue;
        const double t = bd - std::sqrt(disc);
        if (t > 0.0 && t < best) {
          best = t;
          hit = &ball;
        }
      }
      if (!hit)
        continue;
      double p[3], c = 0.0;
      for (int j = 0; j < 3; ++j) {
        p[j] = e[j] + best * d[j];
        c += d[j] * (p[j] - hit->c[j]) / hit->r;
      }
      if (std::fabs(c) < min_cos || std::fabs(c) > max_cos)
        continue;
      xyz.insert(xyz.end(), p, p + 3);
      viewpoints.insert(viewpoints.end(), e.begin(), e.end());
    }
  }
}

std::vector<pcl_gamma_test::Triangle>
trianglesOf(const pcl_gamma::Reconstruction& r)
{
  return std::vector<pcl_gamma_test::Triangle>(r.triangles.begin(), r.triangles.end());
}

struct Measured
{
  std::size_t lines = 0, crossed_with = 0, crossed_without = 0;
};

/** Meshes \a xyz with and without its viewpoints; checks both are Hamilton
 * polyhedra and that the status's count of crossing lines is this test's. */
Measured
meshBothWays(const std::vector<double>& xyz, const std::vector<double>& viewpoints)
{
  Measured m;
  const std::size_t n = xyz.size() / 3;
  const std::vector<std::uint32_t> vertices = pcl_gamma_test::distinctPoints(xyz);
  for (const bool with : {true, false}) {
    pcl_gamma::ReconstructionOptions options;
    if (with)
      options.viewpoints = viewpoints;
    const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), n, options);
    EXPECT_TRUE(r.status.complete()) << r.status.message;
    std::string why;
    EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(xyz, vertices, trianglesOf(r), &why)) << why;
    const std::vector<std::uint32_t> crossed =
        pcl_gamma_test::countCrossed(xyz, viewpoints, trianglesOf(r));
    if (with) {
      m.lines = r.status.lines_of_sight;
      m.crossed_with = crossed.size();
      EXPECT_EQ(r.status.lines_crossing, crossed);
    }
    else {
      EXPECT_EQ(r.status.lines_of_sight, 0u);
      m.crossed_without = crossed.size();
    }
  }
  ::testing::Test::RecordProperty("lines", int(m.lines));
  ::testing::Test::RecordProperty("crossed_with", int(m.crossed_with));
  ::testing::Test::RecordProperty("crossed_without", int(m.crossed_without));
  return m;
}

/** Scans the arc of balls from \a eyes (hits with |cos| up to \a max_cos),
 * meshes it both ways, and checks that at most 0.1 % of its lines cross the
 * mesh made with them, and, when \a must_differ, that more cross without
 * them (so that the check is not void). */
void
expectLinesKept(const std::vector<std::array<double, 3>>& eyes,
                int rays,
                double max_cos,
                std::size_t min_points,
                bool must_differ)
{
  std::vector<double> xyz, vp;
  scan(arcOfBalls(), eyes, rays, 0.0, max_cos, xyz, vp);
  ASSERT_GT(xyz.size() / 3, min_points);
  const Measured m = meshBothWays(xyz, vp);
  EXPECT_EQ(m.lines, xyz.size() / 3);
  EXPECT_LE(m.crossed_with * 1000, m.lines) << "no more than 0.1 % of the lines may cross";
  if (must_differ) {
    EXPECT_GT(m.crossed_without, m.crossed_with);
  }
}

TEST(SightLines, SixViewScanIsMeshedWithoutCrossingItsLines)
{
  const double d = 8.0;
  expectLinesKept({{{d, 0, 0}}, {{-d, 0, 0}}, {{0, d, 0}}, {{0, -d, 0}}, {{0, 0, d}}, {{0, 0, -d}}},
                  1300,
                  1.0,
                  1500,
                  false);
}

TEST(SightLines, SingleViewIntoTheConcavity)
{
  expectLinesKept({{{0.0, 7.0, 2.0}}}, 6000, 1.0, 1000, true);
}

TEST(SightLines, GrazingViewOnly)
{
  // Only the hits within 70 degrees of grazing: the silhouettes and the
  // concavity's walls, the hardest lines to keep.
  expectLinesKept({{{0.0, 7.0, 2.0}}, {{7.0, 0.0, -1.0}}}, 20000, 0.35, 800, true);
}

TEST(SightLines, ViewpointsThatCannotBeUsedAreBadInput)
{
  std::vector<double> xyz, vp;
  scan(arcOfBalls(), {{{0.0, 7.0, 2.0}}}, 500, 0.0, 1.0, xyz, vp);
  const std::size_t n = xyz.size() / 3;
  auto status = [&](const std::vector<double>& viewpoints) {
    pcl_gamma::ReconstructionOptions options;
    options.viewpoints = viewpoints;
    const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), n, options);
    EXPECT_TRUE(r.triangles.empty());
    return r.status;
  };
  // Inside the convex hull (the middle of the arc's chord), and on it (a point).
  pcl_gamma::ReconstructionStatus s = status({0.0, -1.0, 0.0});
  EXPECT_EQ(s.code, pcl_gamma::ReconstructionStatus::Code::BadInput);
  EXPECT_NE(s.message.find("inside the convex hull"), std::string::npos) << s.message;
  // A point of the hull itself: the farthest along +y.
  std::size_t top = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (xyz[3 * i + 1] > xyz[3 * top + 1])
      top = i;
  std::vector<double> on_hull(vp);
  for (int k = 0; k < 3; ++k)
    on_hull[3 * (top == 0 ? 1 : 0) + k] = xyz[3 * top + k];
  s = status(on_hull);
  EXPECT_EQ(s.code, pcl_gamma::ReconstructionStatus::Code::BadInput);
  EXPECT_NE(s.message.find("convex hull"), std::string::npos) << s.message;
  s = status({1.0, 2.0, 3.0, 4.0, 5.0, 6.0});
  EXPECT_EQ(s.code, pcl_gamma::ReconstructionStatus::Code::BadInput);
  EXPECT_NE(s.message.find("viewpoint coordinates"), std::string::npos) << s.message;
  s = status({0.0, NAN, 9.0});
  EXPECT_EQ(s.code, pcl_gamma::ReconstructionStatus::Code::BadInput);
  EXPECT_NE(s.message.find("not finite"), std::string::npos) << s.message;
}

TEST(SightLines, PerPointViewpointsMayBeMissing)
{
  std::vector<double> xyz, vp;
  scan(arcOfBalls(), {{{0.0, 7.0, 2.0}}}, 800, 0.0, 1.0, xyz, vp);
  const std::size_t n = xyz.size() / 3;
  for (std::size_t i = 0; i < n; i += 3)
    vp[3 * i] = NAN; // a third of the points have no viewpoint
  pcl_gamma::ReconstructionOptions options;
  options.viewpoints = vp;
  const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), n, options);
  EXPECT_TRUE(r.status.complete()) << r.status.message;
  EXPECT_EQ(r.status.lines_of_sight, n - (n + 2) / 3);
}

// Random clouds with random viewpoints outside them, and a lattice seen along
// its own rows (lines through other points and along edges exactly): every
// result is a Hamilton polyhedron whose status lists the crossing lines this
// test finds (on the lattice, where segments lie in triangles' planes, the
// test counts those as crossing, so its count is an upper bound there).
TEST(SightLines, RandomAndDegenerateScansStayConsistent)
{
  std::mt19937 rng(21);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::size_t n = 60 + 40 * std::size_t(trial);
    std::vector<double> xyz, vp;
    for (std::size_t i = 0; i < n; ++i) {
      double p[3] = {g(rng), g(rng), 0.5 * g(rng)}, d[3] = {g(rng), g(rng), g(rng)};
      const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int k = 0; k < 3; ++k) {
        xyz.push_back(p[k]);
        vp.push_back(20.0 * d[k] / norm);
      }
    }
    pcl_gamma::ReconstructionOptions options;
    options.viewpoints = vp;
    const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), n, options);
    if (r.status.code == pcl_gamma::ReconstructionStatus::Code::BadInput) {
      // A random viewpoint can fall inside the hull only if the cloud is
      // wider than 20: never here.
      ADD_FAILURE() << r.status.message;
      continue;
    }
    ASSERT_TRUE(r.status.complete()) << r.status.message;
    std::string why;
    EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
        xyz, pcl_gamma_test::distinctPoints(xyz), trianglesOf(r), &why))
        << why;
    EXPECT_EQ(r.status.lines_crossing, pcl_gamma_test::countCrossed(xyz, vp, trianglesOf(r)));
  }
  std::vector<double> lattice;
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 5; ++z)
        lattice.insert(lattice.end(), {double(x), double(y), double(z)});
  for (const std::vector<double>& view :
       {std::vector<double>{2.0, 2.0, 100.0}, std::vector<double>{0.0, 0.0, -50.0}}) {
    pcl_gamma::ReconstructionOptions options;
    options.viewpoints = view;
    const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(lattice.data(), 125, options);
    ASSERT_TRUE(r.status.complete()) << r.status.message;
    std::string why;
    EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
        lattice, pcl_gamma_test::distinctPoints(lattice), trianglesOf(r), &why))
        << why;
    const std::vector<std::uint32_t> upper =
        pcl_gamma_test::countCrossed(lattice, view, trianglesOf(r));
    EXPECT_TRUE(std::includes(upper.begin(),
                              upper.end(),
                              r.status.lines_crossing.begin(),
                              r.status.lines_crossing.end()));
    // The lines of the points under others pass through those points: at
    // least one crosses whatever the mesh.
    EXPECT_FALSE(r.status.lines_crossing.empty());
  }
}

/** Points of an xyz file, or empty. */
std::vector<double>
readPoints(const std::string& path)
{
  std::vector<double> xyz;
  std::ifstream in(path);
  if (!in)
    return xyz;
  std::string error;
  pcl_gamma::readXyz(in, path, xyz, &error);
  return xyz;
}

// PCL's bunny.pcd: one real range scan, downsampled from the Stanford scan
// bun000, in its frame. bun000 was scanned along +z: of lines from its
// points towards +z, 33 of 4,026 meet the true bunny (shared bunny.off, the
// same frame) 1 mm off the point, against 2,051 or more along the other axis
// directions. Its VIEWPOINT is not in the file; a viewpoint far along +z
// stands for the scanner.
const std::vector<double> kStanfordView = {0.0, 0.11, 100.0};

TEST(SightLines, RealScanBunny)
{
  const std::vector<double> xyz =
      readPoints(std::string(PCL_GAMMA_TEST_DATA_DIR) + "/bunny.pcd.xyz");
  ASSERT_EQ(xyz.size(), 3u * 397u);
  const Measured m = meshBothWays(xyz, kStanfordView);
  EXPECT_EQ(m.lines, 397u);
  EXPECT_EQ(m.crossed_with, 0u);
  EXPECT_GT(m.crossed_without, 0u);
}

// The whole scan bun000 (shared data, no licence to copy it here): 40,256
// points. Seen along +z exactly, 62 of its points have no tetrahedron joined
// to the rest of the space no line meets, so each can only be reached
// through one that a line meets; the status lists the lines that then
// cross, and a sample of them is checked here. Along +z turned 5 degrees
// towards +y every point can be reached without (62 points at 0 degrees, 19
// at 3, 12 at 7, 33 at 10): the direction the scan itself is consistent
// with, so at most one line may cross (none with the cells in build order,
// one with them along a Hilbert curve: ties decide which cells reach the
// last points).
TEST(SightLines, RealScanBun000)
{
  const std::vector<double> xyz =
      readPoints(std::string(PCL_GAMMA_SHARED_DATA_DIR) + "/bun000.ply.xyz");
  if (xyz.empty())
    GTEST_SKIP() << "no ../shared/data";
  const std::size_t n = xyz.size() / 3;
  pcl_gamma::ReconstructionOptions options;
  const double tilt = 5.0 * M_PI / 180.0;
  options.viewpoints = {0.0, 0.11 + 100.0 * std::sin(tilt), 100.0 * std::cos(tilt)};
  const pcl_gamma::Reconstruction tilted = pcl_gamma::reconstruct(xyz.data(), n, options);
  ASSERT_TRUE(tilted.status.complete()) << tilted.status.message;
  EXPECT_LE(tilted.status.lines_crossing.size(), 1u);
  EXPECT_LE(pcl_gamma_test::countCrossed(xyz, options.viewpoints, trianglesOf(tilted), 50).size(),
            1u);

  options.viewpoints = kStanfordView;
  const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), n, options);
  ASSERT_TRUE(r.status.complete()) << r.status.message;
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
      xyz, pcl_gamma_test::distinctPoints(xyz), trianglesOf(r), &why))
      << why;
  // Every 50th line, counted by this test, against the status.
  const std::size_t every = 50;
  const std::vector<std::uint32_t> crossed =
      pcl_gamma_test::countCrossed(xyz, kStanfordView, trianglesOf(r), every);
  std::vector<std::uint32_t> sampled;
  for (const std::uint32_t i : r.status.lines_crossing)
    if (i % every == 0)
      sampled.push_back(i);
  EXPECT_EQ(sampled, crossed);
  EXPECT_LE(r.status.lines_crossing.size() * 200, n) << "at most 0.5 %";
  RecordProperty("lines_crossing", int(r.status.lines_crossing.size()));
}

} // namespace
