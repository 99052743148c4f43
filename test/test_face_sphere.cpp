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
