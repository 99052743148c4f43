/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Predicates for callers that have checked their whole input once with
// isModerate(): they skip the per-call range check of the public functions.

#include <cmath>
#include <cstdint>

namespace pcl_gamma
{
namespace predicates
{
namespace detail
{

/** True when the floating-point filters and the expansion stage are valid for
 * x: x is 0 or 2^-100 <= |x| <= 2^100. Within that range no product of up to
 * five coordinate differences (insphere's degree) can overflow or become
 * subnormal, which is what the filters' error bounds and the expansion
 * arithmetic assume. */
inline bool
isModerate(double x)
{
  const double a = std::fabs(x);
  return a == 0.0 || (a >= 0x1p-100 && a <= 0x1p100);
}

/** True when every one of the n doubles is moderate. */
inline bool
allModerate(const double* x, std::size_t n)
{
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i)
    ok &= isModerate(x[i]);
  return ok;
}

// Same contracts as the public functions, for moderate coordinates only.
int
orient3dModerate(const double* a, const double* b, const double* c, const double* d);
int
insphereModerate(const double* a, const double* b, const double* c, const double* d,
                 const double* e);

} // namespace detail
} // namespace predicates
} // namespace pcl_gamma
