/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The two geometric questions Bowyer-Watson asks, on cells of Delaunay3D:
// which side of a face a point is, and whether a point is in conflict with a
// cell (inside its perturbed circumsphere). Shared by the builder and by
// Delaunay3D::validate(), so that both answer them the same way.

#include "predicates_internal.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>

#include <cstdint>

namespace pcl_gamma
{
namespace detail
{

class ConflictTest
{
public:
  /** \a coords: 3 doubles per point; \a n points. The range check of the
   * predicates is done once here for the whole input. */
  ConflictTest(const double* coords, std::size_t n)
  : coords_(coords)
  , moderate_(predicates::detail::allModerate(coords, 3 * n))
  {}

  const double*
  point(std::uint32_t v) const
  {
    return coords_ + 3 * std::size_t(v);
  }

  int
  orient(const double* a, const double* b, const double* c, const double* d) const
  {
    return moderate_ ? predicates::detail::orient3dModerate(a, b, c, d)
                     : predicates::orient3d(a, b, c, d);
  }

  /**
   * Is point p in conflict with the cell whose vertices are v[0..3] (the top
   * bits of v[0] and v[1] may carry marks and are ignored)?
   * Finite cell: p is inside the circumsphere, ties broken by the
   * lexicographic perturbation. Infinite cell: p is strictly beyond its hull
   * face, or in the face's plane and inside its (perturbed) circumcircle,
   * which is the limit of the finite rule as the fourth vertex goes to
   * infinity.
   */
  bool
  inConflict(const std::uint32_t* v, std::uint32_t p) const
  {
    const std::uint32_t w[4] = {v[0] & 0x7fffffffu, v[1] & 0x7fffffffu, v[2], v[3]};
    int inf = -1;
    for (int i = 0; i < 4; ++i)
      if (w[i] == Delaunay3D::kInfinite)
        inf = i;
    const double* q = point(p);
    if (inf < 0) {
      const double *a = point(w[0]), *b = point(w[1]), *c = point(w[2]), *d = point(w[3]);
      const int s = moderate_ ? predicates::detail::insphereModerate(a, b, c, d, q)
                              : predicates::insphere(a, b, c, d, q);
      if (s != 0)
        return s > 0;
      return predicates::detail::insphereTieBreakLex(a, b, c, d, q) > 0;
    }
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

private:
  const double* coords_;
  bool moderate_;
};

} // namespace detail
} // namespace pcl_gamma
