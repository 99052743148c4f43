/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The rare cases of ConflictTest::inConflict(), out of line so that the
// common one inlines into the cavity search.

#include "delaunay3d_conflict.h"

namespace pcl_gamma
{
namespace detail
{

bool
ConflictTest::inSphereSlow(
    const double* a, const double* b, const double* c, const double* d, const double* q) const
{
  const int s = moderate_ ? -predicates::detail::insphereExactShewchuk(a, b, c, d, q)
                          : predicates::insphere(a, b, c, d, q);
  if (s != 0)
    return s > 0;
  return predicates::detail::insphereTieBreakLex(a, b, c, d, q) > 0;
}

bool
ConflictTest::inConflictInfinite(const std::uint32_t* v, std::uint32_t p) const
{
  const std::uint32_t w[4] = {v[0] & 0x7fffffffu, v[1] & 0x7fffffffu, v[2], v[3]};
  int inf = 0;
  while (w[inf] != Delaunay3D::kInfinite)
    ++inf;
  const double* q = point(p);
  const double* x[4];
  for (int i = 0; i < 4; ++i)
    x[i] = i == inf ? q : point(w[i]);
  const int o = orient(x[0], x[1], x[2], x[3]);
  if (o != 0)
    return o > 0;
  const double* f[3];
  int m = 0;
  for (int i = 0; i < 4; ++i)
    if (i != inf)
      f[m++] = x[i];
  return predicates::coplanarIncirclePerturbedLex(f[0], f[1], f[2], q) > 0;
}

} // namespace detail
} // namespace pcl_gamma
