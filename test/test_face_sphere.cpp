/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The scaling by powers of two that the circumspheres use (face_sphere.h)
// gives what std::ilogb and std::ldexp give, bit for bit, also where the
// result is subnormal, overflows or the power is out of double's range.

#include "face_sphere.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace
{

bool
sameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST(FaceSphere, PowersOfTwoLikeLdexp)
{
  using pcl_gamma::detail::exponentOf;
  using pcl_gamma::detail::timesPow2;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> exponent(-1074, 1023), shift(-1200, 1200);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  int subnormal = 0, overflow = 0;
  for (int i = 0; i < 200000; ++i) {
    double x = std::ldexp(mantissa(rng), exponent(rng));
    if (rng() % 2)
      x = -x;
    if (x != 0.0) {
      ASSERT_EQ(exponentOf(x), std::ilogb(x)) << x;
    }
    const int k = i % 4 == 0 ? shift(rng) / 20 : shift(rng);
    const double want = std::ldexp(x, k), got = timesPow2(x, k);
    ASSERT_TRUE(sameBits(want, got)) << x << " * 2^" << k << ": " << want << " vs " << got;
    subnormal += std::fpclassify(want) == FP_SUBNORMAL;
    overflow += std::isinf(want);
  }
  EXPECT_GT(subnormal, 100); // the cases that round did come up
  EXPECT_GT(overflow, 100);
  EXPECT_EQ(exponentOf(std::numeric_limits<double>::denorm_min()), -1074);
  EXPECT_TRUE(sameBits(timesPow2(-0.0, 5), -0.0));
}

TEST(FaceSphere, NearlyFlatCellsTheSameInEveryVertexOrder)
{
  // Four points of a plane, the fourth lifted off it by a few units in the
  // last place: a positively oriented cell whose determinant is a tiny
  // remainder of large terms. Its circumsphere must not depend on which
  // vertex the edge vectors start from (its 12 even permutations).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int even[12][4] = {{0, 1, 2, 3},
                           {0, 2, 3, 1},
                           {0, 3, 1, 2},
                           {1, 0, 3, 2},
                           {1, 2, 0, 3},
                           {1, 3, 2, 0},
                           {2, 0, 1, 3},
                           {2, 1, 3, 0},
                           {2, 3, 0, 1},
                           {3, 0, 2, 1},
                           {3, 1, 0, 2},
                           {3, 2, 1, 0}};
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double p[4][3];
    const double n[3] = {0.36, 0.48, 0.8}; // a unit normal, slanted to all axes
    for (int i = 0; i < 4; ++i) {
      const double s = 10.0 + u(rng), t = 10.0 + u(rng);
      // s, t along two directions of the plane through (10, 10, 10).
      const double a[3] = {0.8, -0.6, 0.0}, b[3] = {0.48, 0.64, -0.6};
      for (int j = 0; j < 3; ++j)
        p[i][j] = 10.0 + s * a[j] + t * b[j];
    }
    for (int j = 0; j < 3; ++j)
      p[3][j] += 4e-15 * n[j];
    double radius[12], centre[12][3];
    for (int k = 0; k < 12; ++k) {
      const int* o = even[k];
      radius[k] =
          pcl_gamma::detail::cellCircumsphere(p[o[0]], p[o[1]], p[o[2]], p[o[3]], centre[k]);
    }
    if (!std::isfinite(radius[0]))
      continue; // flat to double-word precision in every order (checked below)
    ++tested;
    for (int k = 1; k < 12; ++k) {
      ASSERT_TRUE(std::isfinite(radius[k])) << trial << " " << k;
      EXPECT_NEAR(radius[k], radius[0], 1e-9 * radius[0]) << trial << " " << k;
      double side0 = 0.0, side = 0.0;
      for (int j = 0; j < 3; ++j) {
        side0 += (centre[0][j] - p[0][j]) * n[j];
        side += (centre[k][j] - p[0][j]) * n[j];
      }
      EXPECT_GT(side0 * side, 0.0) << "the centre on the other side, trial " << trial;
    }
  }
  EXPECT_GT(tested, 100);
}
