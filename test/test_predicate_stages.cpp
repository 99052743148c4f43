/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The intermediate stages of orient3d and insphere on their own: whenever the
// x87 extended-precision filter or the double-word filter decides, its sign
// must be the exact one. Inputs are near-degenerate, so that the stages are
// really exercised (each test also checks that they decide often). And the
// lexicographic perturbation: never zero, antisymmetric, label-independent.

#include "cpp_int.h"
#include "predicate_filters.h"
#include "predicates_dd.h"

#include <pcl_gamma/predicates.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace
{

using boost::multiprecision::cpp_rational;
using P3 = std::array<double, 3>;

int
sign(const cpp_rational& x)
{
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

cpp_rational
det3(const cpp_rational m[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/** Shewchuk's convention: det[a-d; b-d; c-d], exactly. */
int
orient3dReference(const P3& a, const P3& b, const P3& c, const P3& d)
{
  cpp_rational m[3][3];
  const P3* p[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[i][j] = cpp_rational((*p[i])[j]) - cpp_rational(d[j]);
  return sign(det3(m));
}

/** Shewchuk's convention: det of rows [p - e, |p - e|^2], exactly, by
 * cofactor expansion along the lifted column. */
int
insphereReference(const P3& a, const P3& b, const P3& c, const P3& d, const P3& e)
{
  cpp_rational r[4][4];
  const P3* p[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i) {
    cpp_rational lift = 0;
    for (int j = 0; j < 3; ++j) {
      r[i][j] = cpp_rational((*p[i])[j]) - cpp_rational(e[j]);
      lift += r[i][j] * r[i][j];
    }
    r[i][3] = lift;
  }
  cpp_rational det = 0;
  for (int i = 0; i < 4; ++i) {
    cpp_rational m[3][3];
    for (int k = 0, row = 0; k < 4; ++k) {
      if (k == i)
        continue;
      for (int j = 0; j < 3; ++j)
        m[row][j] = r[k][j];
      ++row;
    }
    const cpp_rational term = r[i][3] * det3(m);
    det += (i % 2 == 0) ? -term : term; // cofactor sign (-1)^(i + 3), 0-based
  }
  return sign(det);
}

/** Five points on the unit sphere, normalised in double (co-spherical up to
 * rounding), spread over a small cap so the configuration is nearly flat. */
std::array<P3, 5>
nearlyCospherical(std::mt19937_64& rng, double spread)
{
  std::normal_distribution<double> g(0.0, 1.0);
  std::array<P3, 5> pts;
  const P3 centre = {g(rng), g(rng), g(rng)};
  for (P3& p : pts) {
    double x = centre[0] + spread * g(rng), y = centre[1] + spread * g(rng),
           z = centre[2] + spread * g(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    p = {x / r, y / r, z / r};
  }
  return pts;
}

// Whenever the x87 extended filter decides insphere, it is right; on nearly
// co-spherical points it decides most cases the double filter cannot.
TEST(PredicateStages, ExtendedInsphereFilterIsExactWhenItDecides)
{
  if (!pcl_gamma::predicates::filters::kExtendedLongDouble)
    GTEST_SKIP() << "long double is not more precise than double here";
  std::mt19937_64 rng(21);
  int decided = 0, double_undecided = 0;
  for (int t = 0; t < 3000; ++t) {
    const auto p = nearlyCospherical(rng, 0.01);
    using pcl_gamma::predicates::filters::insphereFilterT;
    using pcl_gamma::predicates::filters::kUndecided;
    const int ld = insphereFilterT<long double>(
        p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    const int d =
        insphereFilterT<double>(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    double_undecided += d == kUndecided;
    if (ld == kUndecided)
      continue;
    ++decided;
    ASSERT_EQ(ld, insphereReference(p[0], p[1], p[2], p[3], p[4])) << "case " << t;
  }
  EXPECT_GT(double_undecided, 300) << "inputs not degenerate enough to test the stage";
  EXPECT_GT(decided, 2500);
}

// The Delaunay build's insphere filter with the bound from the largest
// differences: right whenever it decides, on nearly co-spherical points and on
// points rounded to a coarse grid (exact ties are frequent there). It decides
// less often than insphereFilter() on such input, but nearly always on
// points in general position.
TEST(PredicateStages, MaxBoundInsphereFilterIsExactWhenItDecides)
{
  using pcl_gamma::predicates::filters::insphereFilter;
  using pcl_gamma::predicates::filters::insphereFilterMaxBound;
  using pcl_gamma::predicates::filters::insphereFilterMaxBoundScalar;
  using pcl_gamma::predicates::filters::kUndecided;
  std::mt19937_64 rng(23);
  int decided = 0, undecided = 0, full_decided = 0;
  for (int t = 0; t < 6000; ++t) {
    auto p = nearlyCospherical(rng, t % 2 == 0 ? 0.01 : 1.0);
    if (t % 3 == 0)
      for (P3& q : p)
        for (double& x : q)
          x = std::round(x * 64.0) / 64.0;
    const int s =
        insphereFilterMaxBound(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    const int full =
        insphereFilter(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    full_decided += full != kUndecided;
    ASSERT_EQ(s,
              insphereFilterMaxBoundScalar(
                  p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data()))
        << "the two-lane and the scalar version differ, case " << t;
    if (s == kUndecided) {
      ++undecided;
      continue;
    }
    ++decided;
    ASSERT_EQ(s, insphereReference(p[0], p[1], p[2], p[3], p[4])) << "case " << t;
    if (full != kUndecided) {
      ASSERT_EQ(s, full) << "case " << t;
    }
  }
  EXPECT_GT(undecided, 300) << "inputs not degenerate enough to test the bound";
  EXPECT_GT(decided, 1000) << "of " << full_decided << " the full filter decides";

  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int general_undecided = 0;
  for (int t = 0; t < 20000; ++t) {
    P3 p[5];
    for (P3& q : p)
      q = {u(rng), u(rng), u(rng)};
    const int s =
        insphereFilterMaxBound(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    ASSERT_EQ(s,
              insphereFilterMaxBoundScalar(
                  p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data()))
        << "general case " << t;
    if (s == kUndecided) {
      ++general_undecided;
      continue;
    }
    ASSERT_EQ(s, insphereReference(p[0], p[1], p[2], p[3], p[4])) << "general case " << t;
  }
  EXPECT_LT(general_undecided, 20);
}

// The same for the double-word stage, insphere and orient3d.
TEST(PredicateStages, DoubleWordFiltersAreExactWhenTheyDecide)
{
  namespace dd = pcl_gamma::predicates::dd;
  std::mt19937_64 rng(22);
  int decided = 0;
  for (int t = 0; t < 3000; ++t) {
    const auto p = nearlyCospherical(rng, 0.01);
    const int s = dd::insphereDW(p[0].data(), p[1].data(), p[2].data(), p[3].data(), p[4].data());
    if (s == dd::kUndecided)
      continue;
    ++decided;
    ASSERT_EQ(s, insphereReference(p[0], p[1], p[2], p[3], p[4])) << "case " << t;
  }
  EXPECT_GT(decided, 2500);

  // orient3d: four points nearly on a plane (the fourth moved by a few ulps).
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> ulps(-4, 4);
  int decided3 = 0;
  for (int t = 0; t < 3000; ++t) {
    const P3 a = {u(rng), u(rng), 0.5}, b = {u(rng), u(rng), 0.5}, c = {u(rng), u(rng), 0.5};
    P3 d = {u(rng), u(rng), 0.5};
    for (int k = ulps(rng); k != 0; k += (k > 0 ? -1 : 1))
      d[2] = std::nextafter(d[2], k > 0 ? 2.0 : -2.0);
    const int s = dd::orient3dDW(a.data(), b.data(), c.data(), d.data());
    const int ref = orient3dReference(a, b, c, d);
    if (s == dd::kUndecided) {
      EXPECT_EQ(ref, 0) << "undecided only where the exact sign is 0 here, case " << t;
      continue;
    }
    ++decided3;
    ASSERT_EQ(s, ref) << "case " << t;
  }
  EXPECT_GT(decided3, 1000);
}

// On an exact tie no stage may claim a sign: the double-word insphere must
// stay undecided on exactly co-spherical points that are not a small binary
// lattice (a cube of side 1/3 in double), and be right elsewhere.
TEST(PredicateStages, DoubleWordRefusesExactTies)
{
  namespace dd = pcl_gamma::predicates::dd;
  // The 8 corners of a unit cube scaled by 1/3 (not a small lattice in
  // binary): any five are co-spherical.
  std::vector<P3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({(i & 1) / 3.0, ((i >> 1) & 1) / 3.0, ((i >> 2) & 1) / 3.0});
  int zeros = 0;
  for (int a = 0; a < 8; ++a)
    for (int e = 0; e < 8; ++e) {
      if (e == a)
        continue;
      const P3 &p0 = corners[a], &p1 = corners[(a + 1) % 8], &p2 = corners[(a + 2) % 8],
               &p3 = corners[(a + 4) % 8], &q = corners[e];
      if (&q == &p1 || &q == &p2 || &q == &p3)
        continue;
      const int ref = insphereReference(p0, p1, p2, p3, q);
      const int s = dd::insphereDW(p0.data(), p1.data(), p2.data(), p3.data(), q.data());
      if (ref == 0) {
        ++zeros;
        EXPECT_EQ(s, dd::kUndecided);
      }
      else if (s != dd::kUndecided) {
        EXPECT_EQ(s, ref);
      }
    }
  EXPECT_GT(zeros, 0);
}

// The lexicographic perturbation never returns 0 on co-spherical,
// non-co-planar points, flips sign when two points are swapped, and does not
// depend on labels (it has none).
TEST(PerturbedLex, NonZeroAntisymmetricOnCosphericalLattice)
{
  using pcl_gamma::predicates::insphere;
  using pcl_gamma::predicates::inspherePerturbedLex;
  using pcl_gamma::predicates::orient3d;
  std::vector<P3> pts;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z)
        if (x * x + y * y + z * z == 25)
          pts.push_back({double(x), double(y), double(z)});
  ASSERT_GE(pts.size(), 20u);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  int tested = 0;
  for (int t = 0; t < 2000; ++t) {
    std::size_t i[5];
    for (auto& k : i)
      k = pick(rng);
    bool distinct = true;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < a; ++b)
        distinct &= i[a] != i[b];
    if (!distinct)
      continue;
    const double *a = pts[i[0]].data(), *b = pts[i[1]].data(), *c = pts[i[2]].data(),
                 *d = pts[i[3]].data(), *e = pts[i[4]].data();
    if (orient3d(a, b, c, d) == 0)
      continue;
    ASSERT_EQ(insphere(a, b, c, d, e), 0);
    const int s = inspherePerturbedLex(a, b, c, d, e);
    ASSERT_NE(s, 0);
    EXPECT_EQ(inspherePerturbedLex(b, a, c, d, e), -s);
    EXPECT_EQ(inspherePerturbedLex(a, b, c, e, d), -s);
    ++tested;
  }
  EXPECT_GT(tested, 500);
}

// The lexicographic rule equals the id rule with ids = lexicographic ranks.
TEST(PerturbedLex, EqualsIdRuleWithLexicographicRanks)
{
  using pcl_gamma::predicates::inspherePerturbed;
  using pcl_gamma::predicates::inspherePerturbedLex;
  // The cube corners: co-spherical; ranks by (x, y, z) lexicographic order.
  std::vector<P3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back({double((i >> 2) & 1), double((i >> 1) & 1), double(i & 1)});
  // corners[i] is then the i-th in lexicographic order.
  int tested = 0;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b)
      for (int c = 0; c < 8; ++c)
        for (int d = 0; d < 8; ++d)
          for (int e = 0; e < 8; ++e) {
            const int ids[5] = {a, b, c, d, e};
            bool distinct = true;
            for (int x = 0; x < 5; ++x)
              for (int y = 0; y < x; ++y)
                distinct &= ids[x] != ids[y];
            if (!distinct)
              continue;
            const double *pa = corners[a].data(), *pb = corners[b].data(), *pc = corners[c].data(),
                         *pd = corners[d].data(), *pe = corners[e].data();
            EXPECT_EQ(inspherePerturbedLex(pa, pb, pc, pd, pe),
                      inspherePerturbed(pa,
                                        pb,
                                        pc,
                                        pd,
                                        pe,
                                        std::uint32_t(a),
                                        std::uint32_t(b),
                                        std::uint32_t(c),
                                        std::uint32_t(d),
                                        std::uint32_t(e)));
            ++tested;
          }
  EXPECT_EQ(tested, 8 * 7 * 6 * 5 * 4);
}

} // namespace
