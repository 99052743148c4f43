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

#include <cmath>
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
    const std::uint32_t a = v[0] & 0x7fffffffu, b = v[1] & 0x7fffffffu;
    if (a == Delaunay3D::kInfinite || b == Delaunay3D::kInfinite || v[2] == Delaunay3D::kInfinite ||
        v[3] == Delaunay3D::kInfinite)
      return inConflictInfinite(v, p);
    // The finite case is most of the build's tests: kept small enough to be
    // inlined into the cavity search, the rest out of line.
    const double *pa = point(a), *pb = point(b), *pc = point(v[2]), *pd = point(v[3]);
    const double* q = point(p);
    if (moderate_) {
      double errbound;
      const double det =
          predicates::filters::insphereMaxBoundDeterminant(pa, pb, pc, pd, q, errbound);
      // Shewchuk's sign is the opposite of ours. The answer is read from the
      // sign bit, as data: the cavity search keeps it without a branch.
      if (std::fabs(det) > errbound)
        return std::signbit(det);
    }
    return inSphereSlow(pa, pb, pc, pd, q);
  }

private:
  /** The finite case when the filter cannot decide: exact, then the tie-break. */
  bool
  inSphereSlow(
      const double* a, const double* b, const double* c, const double* d, const double* q) const;
  /** inConflict() for a cell with the vertex at infinity. */
  bool
  inConflictInfinite(const std::uint32_t* v, std::uint32_t p) const;

  const double* coords_;
  bool moderate_;
};

} // namespace detail
} // namespace pcl_gamma
