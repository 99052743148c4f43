/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The last, always exact stage of the predicates: big integers.

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcl_gamma
{
namespace detail
{

using BigInt = boost::multiprecision::number<boost::multiprecision::cpp_int_backend<>,
                                             boost::multiprecision::et_off>;

/** Integer images of the coordinates: every double is m * 2^e with an integer
 * m of at most 53 bits; scaling all of them by 2^-emin (emin the smallest such
 * e) gives integers, and the sign of a homogeneous polynomial is unchanged. */
template <int K, int Dim>
void
toBigIntDifferences(const double* const (&pts)[K], const double* pivot, BigInt (&out)[K][Dim])
{
  int emin = 0;
  bool any = false;
  auto lowExponent = [](double x) {
    int e;
    std::frexp(x, &e);
    return e - 53;
  };
  auto consider = [&](double x) {
    if (x != 0.0) {
      const int e = lowExponent(x);
      emin = any ? std::min(emin, e) : e;
      any = true;
    }
  };
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j)
      consider(pts[k][j]);
  for (int j = 0; j < Dim; ++j)
    consider(pivot[j]);
  auto toInt = [&](double x) {
    if (x == 0.0)
      return BigInt(0);
    int e;
    const double f = std::frexp(x, &e);
    const auto m = static_cast<std::int64_t>(std::ldexp(f, 53)); // exact
    BigInt r(m);
    r <<= static_cast<unsigned>(e - 53 - emin);
    return r;
  };
  BigInt piv[Dim];
  for (int j = 0; j < Dim; ++j)
    piv[j] = toInt(pivot[j]);
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j)
      out[k][j] = toInt(pts[k][j]) - piv[j];
}

} // namespace detail
} // namespace pcl_gamma
