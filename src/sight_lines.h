/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Lines of sight (issue 11): a range scan saw each point from a viewpoint,
// so the open segment from the point to its viewpoint is empty space. The
// Delaunay cells whose closure meets such a segment are "seen through": the
// solid must not hold them, else its surface touches the segment. Both tests
// are exact (simplex_meet.h).

#include <pcl_gamma/delaunay3d.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** One line of sight: input point \a point seen from \a viewpoint. */
struct SightLine
{
  std::uint32_t point;
  std::array<double, 3> viewpoint;
};

/** The lines of \a n points from \a viewpoints (3 doubles: one viewpoint for
 * every point; 3n: one per point, a non-finite one meaning none). Points
 * that are not finite or lie on their viewpoint have no line. False with a
 * message when the sizes do not match or a viewpoint is not finite where one
 * was given for all. */
bool
sightLines(const double* xyz,
           std::size_t n,
           const std::vector<double>& viewpoints,
           std::vector<SightLine>& lines,
           std::string& error);

/** Per cell of \a dt: 1 when it is finite and the open segment of some line
 * meets its closure. False with a message when a viewpoint lies in the
 * closed convex hull of the points (a scan taken from inside: no closed
 * surface seen from outside can be meshed from it). With \a lines_per_cell,
 * also how many lines meet each cell. */
bool
cellsSeenThrough(const Delaunay3D& dt,
                 const std::vector<SightLine>& lines,
                 std::vector<char>& seen,
                 std::string& error,
                 std::vector<std::uint32_t>* lines_per_cell = nullptr);

/** The points of \a lines (input indices) whose open segment meets a triangle
 * of the mesh (input indices, duplicates by their representative) that is
 * not incident to the line's point. Exact; an AABB tree keeps it near
 * O(lines log triangles). */
std::vector<std::uint32_t>
linesCrossingMesh(const Delaunay3D& dt,
                  const std::vector<std::array<std::uint32_t, 3>>& triangles,
                  const std::vector<SightLine>& lines);

} // namespace detail
} // namespace pcl_gamma
