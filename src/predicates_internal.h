/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Predicates for callers that have checked their whole input once with
// isModerate(): they skip the per-call range check of the public functions.

#include "predicate_filters.h"

#include <cmath>
#include <cstddef>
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

// The exact stages of orient3d and insphere, in Shewchuk's sign convention.
int
orient3dExactShewchuk(const double* a, const double* b, const double* c, const double* d);
int
insphereExactShewchuk(
    const double* a, const double* b, const double* c, const double* d, const double* e);

/** orient3d() for moderate coordinates: inline filter, exact stage on failure. */
inline int
orient3dModerate(const double* a, const double* b, const double* c, const double* d)
{
  const int s = filters::orient3dFilter(a, b, c, d);
  return -(s != filters::kUndecided ? s : orient3dExactShewchuk(a, b, c, d));
}

/** insphere() for moderate coordinates: inline filter, exact stage on failure. */
inline int
insphereModerate(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const int s = filters::insphereFilter(a, b, c, d, e);
  return -(s != filters::kUndecided ? s : insphereExactShewchuk(a, b, c, d, e));
}

/** The perturbed insphere sign of five points whose exact insphere is 0
 * (the second half of inspherePerturbedLex). */
int
insphereTieBreakLex(
    const double* a, const double* b, const double* c, const double* d, const double* e);

} // namespace detail
} // namespace predicates
} // namespace pcl_gamma
