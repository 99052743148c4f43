/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstdint>

namespace pcl_gamma
{
namespace detail
{

/** Exact intersection tests between closed simplices, built on orient2d and
 * orient3d only (DESIGN §2): the γ(c) augmentation uses them to keep the
 * carved surface embedded. Closed sets: touching counts as meeting, so a
 * caller that rejects on "meets" is conservative on degenerate input.
 * Triangles must not be co-linear. */

/** Does the closed segment pq meet the closed triangle abc? */
bool
segmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c);

/** Does the open segment (p, q) meet the closed triangle abc, where q is not
 * in the triangle? (A line of sight and a mesh triangle, sight_lines.h.) */
bool
openSegmentMeetsTriangle(
    const double* p, const double* q, const double* a, const double* b, const double* c);

/** Does the open segment (p, q) meet the closed tetrahedron t (not flat)?
 * With \a holds_q, also: does the closed tetrahedron hold q? */
bool
openSegmentMeetsTetrahedron(const double* p,
                            const double* q,
                            const double* const t[4],
                            bool* holds_q = nullptr);

/** Is x in the closed tetrahedron abcd (abcd not co-planar)? */
bool
inClosedTetrahedron(
    const double* a, const double* b, const double* c, const double* d, const double* x);

/** The plane of a triangle, for culling in floating point before the exact
 * tests: mayMeet() is false only when the closed box is certainly strictly on
 * one side of the plane, side() is 0 unless the side is certain (a tolerance
 * far above the rounding of the normal and of the distance; overflow and
 * infinite bounds give the undecided answer). */
class TrianglePlane
{
public:
  TrianglePlane(const double* a, const double* b, const double* c);
  bool
  mayMeet(const double lo[3], const double hi[3]) const;
  /** The sign of orient3d(a, b, c, x) when the floating-point value is far
   * from zero, else 0. */
  int
  side(const double* x) const;

private:
  const double* a_;
  double scale_ = 0.0; // 1 / the largest coordinate difference; 0: cull nothing
  double n_[3] = {0, 0, 0}, n_abs_[3] = {0, 0, 0}; // normal and its rounding scale
};

/** Two triangles given by vertex ids \a s, \a t (coordinates through \a point,
 * a callable id -> const double*): is their intersection exactly the face
 * spanned by the vertices they share (empty, a vertex or an edge)? This is
 * the condition for both to be faces of one embedded surface. Identical
 * triangles give false. */
template <class PointOf>
bool
meetOnlyInSharedFace(const std::uint32_t s[3], const std::uint32_t t[3], PointOf point);

bool
meetOnlyInSharedFaceCoords(const double* const s[3],
                           const double* const t[3],
                           const bool s_shared[3],
                           const bool t_shared[3]);

template <class PointOf>
bool
meetOnlyInSharedFace(const std::uint32_t s[3], const std::uint32_t t[3], PointOf point)
{
  bool s_shared[3] = {false, false, false}, t_shared[3] = {false, false, false};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j])
        s_shared[i] = t_shared[j] = true;
  const double* const ps[3] = {point(s[0]), point(s[1]), point(s[2])};
  const double* const pt[3] = {point(t[0]), point(t[1]), point(t[2])};
  return meetOnlyInSharedFaceCoords(ps, pt, s_shared, t_shared);
}

} // namespace detail
} // namespace pcl_gamma
