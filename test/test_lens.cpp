/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The lens predicate of the gamma(c) graph against exact rational geometry
// computed another way (circumcentre from its linear system), on random,
// near-boundary and exactly-on-boundary points, and against the
// gamma-indicator it is equivalent to (DESIGN §1.1).

#include "cpp_int.h"

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/predicates.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace
{

using boost::multiprecision::cpp_rational;
using pcl_gamma::predicates::inLens;
using P3 = std::array<double, 3>;

/** Reference: m from (m-a).u = |u|^2/2, (m-a).v = |v|^2/2, (m-a).N = 0 by
 * Cramer's rule; then x is in the open lens iff q = |x-m|^2 - r^2 < 0 and
 * q^2 > 4 H^2 s^2, with H^2 = r^2 (1/(1+c)^2 - 1) and s^2 = (N.(x-a))^2/|N|^2. */
bool
lensReference(const P3& a, const P3& b, const P3& c, const P3& x, double gamma_c)
{
  cpp_rational u[3], v[3], e[3], n[3];
  for (int j = 0; j < 3; ++j) {
    u[j] = cpp_rational(b[j]) - cpp_rational(a[j]);
    v[j] = cpp_rational(c[j]) - cpp_rational(a[j]);
    e[j] = cpp_rational(x[j]) - cpp_rational(a[j]);
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  auto dot = [](const cpp_rational* p, const cpp_rational* q) {
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  };
  const cpp_rational rows[3][3] = {{u[0], u[1], u[2]}, {v[0], v[1], v[2]}, {n[0], n[1], n[2]}};
  const cpp_rational rhs[3] = {dot(u, u) / 2, dot(v, v) / 2, 0};
  auto det = [](const cpp_rational m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const cpp_rational d = det(rows);
  if (d == 0)
    return false;
  cpp_rational m[3]; // m - a
  for (int k = 0; k < 3; ++k) {
    cpp_rational t[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        t[i][j] = j == k ? rhs[i] : rows[i][j];
    m[k] = det(t) / d;
  }
  const cpp_rational r2 = dot(m, m);
  cpp_rational em[3];
  for (int j = 0; j < 3; ++j)
    em[j] = e[j] - m[j];
  const cpp_rational q = dot(em, em) - r2;
  const cpp_rational g(gamma_c);
  if (g == -1)
    return false; // the lens is flat: empty
  const cpp_rational H2 = r2 * (1 / ((1 + g) * (1 + g)) - 1);
  const cpp_rational s2 = dot(n, e) * dot(n, e) / dot(n, n);
  return q < 0 && q * q > 4 * H2 * s2;
}

P3
randomPoint(std::mt19937_64& rng, double scale)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return {scale * u(rng), scale * u(rng), scale * u(rng)};
}

// Random triangles and points near them, several c.
TEST(Lens, MatchesRationalGeometryOnRandomInput)
{
  std::mt19937_64 rng(31);
  int inside = 0, total = 0;
  for (int t = 0; t < 3000; ++t) {
    const P3 a = randomPoint(rng, 1.0), b = randomPoint(rng, 1.0), c = randomPoint(rng, 1.0);
    const P3 x = randomPoint(rng, 0.6);
    for (double gamma_c : {0.0, -0.1, -0.25, -0.5, -0.9, -1.0}) {
      const bool got = inLens(a.data(), b.data(), c.data(), x.data(), gamma_c);
      ASSERT_EQ(got, lensReference(a, b, c, x, gamma_c)) << "case " << t << " c " << gamma_c;
      inside += got;
      ++total;
    }
  }
  EXPECT_GT(inside, total / 20) << "too few inside points to test anything";
  EXPECT_LT(inside, total - total / 20);
}

// Points a few ulps from the lens surface along the triangle's normal
// through its circumcentre: the exact reference decides.
TEST(Lens, MatchesRationalGeometryNearTheBoundary)
{
  std::mt19937_64 rng(32);
  int inside = 0, outside = 0;
  for (int t = 0; t < 1500; ++t) {
    // A triangle in the plane z = z0 inscribed in a circle of radius r.
    std::uniform_real_distribution<double> ang(0.0, 6.283185307179586);
    const double r = 0.5 + 0.5 * ang(rng) / 6.3, z0 = 0.25;
    P3 p[3];
    for (P3& q : p) {
      const double phi = ang(rng);
      q = {r * std::cos(phi), r * std::sin(phi), z0};
    }
    const double gamma_c = -0.5 * ang(rng) / 6.3;
    // The lens reaches R - H above the plane on the axis (R = r/(1+c)).
    const double R = r / (1.0 + gamma_c), H = std::sqrt(R * R - r * r);
    P3 x = {0.0, 0.0, z0 + (R - H)};
    std::uniform_int_distribution<int> ulps(-3, 3);
    for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1)
      x[2] = std::nextafter(x[2], k > 0 ? 10.0 : -10.0);
    const bool got = inLens(p[0].data(), p[1].data(), p[2].data(), x.data(), gamma_c);
    ASSERT_EQ(got, lensReference(p[0], p[1], p[2], x, gamma_c)) << "case " << t;
    (got ? inside : outside) += 1;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

// Exactly on the boundary: the vertices, points of the circumcircle (the
// lens meets the plane in the open circumdisc), and for c = 0 the diametral
// sphere. None is in the open lens; one ulp inwards is.
TEST(Lens, OpenOnExactBoundaries)
{
  const P3 a = {1, 0, 0}, b = {0, 1, 0}, c = {-1, 0, 0}; // exactly the unit circumcircle
  for (double gamma_c : {0.0, -0.3, -0.75}) {
    for (const P3& v : {a, b, c})
      EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), v.data(), gamma_c));
    const P3 on_circle = {0, -1, 0};
    EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), on_circle.data(), gamma_c));
    const P3 just_inside = {0, std::nextafter(-1.0, 0.0), 0};
    EXPECT_TRUE(inLens(a.data(), b.data(), c.data(), just_inside.data(), gamma_c));
    const P3 centre = {0, 0, 0};
    EXPECT_TRUE(inLens(a.data(), b.data(), c.data(), centre.data(), gamma_c));
  }
  const P3 centre = {0, 0, 0};
  const P3 pole = {0, 0, 1}, below_pole = {0, 0, std::nextafter(1.0, 0.0)};
  EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), pole.data(), 0.0));
  EXPECT_TRUE(inLens(a.data(), b.data(), c.data(), below_pole.data(), 0.0));
  EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), below_pole.data(), -0.01));
  // c = -1: empty; outside [-1, 0] and co-linear triangles: false.
  EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), centre.data(), -1.0));
  EXPECT_FALSE(inLens(a.data(), b.data(), c.data(), centre.data(), 0.5));
  const P3 l0 = {0, 0, 0}, l1 = {1, 1, 1}, l2 = {2, 2, 2};
  EXPECT_FALSE(inLens(l0.data(), l1.data(), l2.data(), centre.data(), -0.5));
}

// The equivalence the design rests on: x in the lens of c iff
// gamma(abc; x) < c, away from ties (|gamma - c| > 1e-9).
TEST(Lens, AgreesWithTheGammaIndicator)
{
  std::mt19937_64 rng(33);
  int compared = 0;
  for (int t = 0; t < 3000; ++t) {
    const P3 a = randomPoint(rng, 1.0), b = randomPoint(rng, 1.0), c = randomPoint(rng, 1.0);
    const P3 x = randomPoint(rng, 0.6);
    // gammaIndicator wants d on the normal side it measures from; it takes
    // |distance|, so any side works.
    const double g = pcl_gamma::gammaIndicator(a.data(), b.data(), c.data(), x.data());
    for (double gamma_c : {-0.05, -0.2, -0.5, -0.8}) {
      if (std::fabs(g - gamma_c) < 1e-9)
        continue;
      EXPECT_EQ(inLens(a.data(), b.data(), c.data(), x.data(), gamma_c), g < gamma_c)
          << "case " << t << " gamma " << g << " c " << gamma_c;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

// Far from 1: the exact stage decides what the filter cannot (scaling by a
// power of two changes nothing).
TEST(Lens, ScaleInvariantFar1e150)
{
  std::mt19937_64 rng(34);
  for (int t = 0; t < 300; ++t) {
    P3 p[4] = {
        randomPoint(rng, 1.0), randomPoint(rng, 1.0), randomPoint(rng, 1.0), randomPoint(rng, 0.6)};
    const bool base = inLens(p[0].data(), p[1].data(), p[2].data(), p[3].data(), -0.3);
    for (int k : {-500, -200, 200, 500}) {
      P3 s[4];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
          s[i][j] = std::ldexp(p[i][j], k);
      ASSERT_EQ(inLens(s[0].data(), s[1].data(), s[2].data(), s[3].data(), -0.3), base)
          << "case " << t << " 2^" << k;
    }
  }
}

} // namespace
