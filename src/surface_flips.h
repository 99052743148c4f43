/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// DESIGN §1.2b, after the inflation: edge flips on the solid's boundary that
// unfold it. A boundary edge ab with triangles abc and bad flips to cd when
// abcd is a Delaunay cell with those two faces on the boundary: the flip
// removes that cell from the solid (it is in it) or adds it (it is not), the
// two-face step of DESIGN §1.3 in either direction. The solid stays a union
// of Delaunay cells and a ball, every vertex stays on its boundary, so the
// boundary stays a Hamilton polyhedron.

#include <pcl_gamma/delaunay3d.h>

#include <cstddef>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

struct FlipOptions
{
  /** A flip to a longer edge only when it lowers the bending by more than
   * this (a fold opened); a flip to a shorter edge whenever it lowers it.
   * Bending: the sum of 1 - cos(dihedral angle) over the five edges a flip
   * changes. Where the points are a coarse mesh's vertices, flips to longer
   * edges that smooth a little measured farther from that mesh. */
  double longer_edge_gain = 0.2;
  /** At most this many flips per boundary triangle (a guard: each flip
   * lowers the total bending, so the flips end anyway). */
  std::size_t max_flips_per_triangle = 8;
  /** Per cell: never added by a flip (cells a line of sight went through,
   * sight_lines.h), or null. Flips that remove such a cell are made as any. */
  const std::vector<char>* forbidden = nullptr;
  /** Threads for the first pass over the cells (0: all). */
  unsigned threads = 1;
};

struct FlipResult
{
  std::size_t flips = 0;
  std::size_t cells_added = 0; ///< of the flips, those that added a cell
};

/**
 * Flips boundary edges of \a solid (per cell: 1 in the solid; its boundary a
 * closed 2-manifold through every vertex) while a flip lowers the bending,
 * the largest drop first. \a solid is changed in place.
 */
FlipResult
flipToUnfold(const Delaunay3D& dt, std::vector<char>& solid, const FlipOptions& options = {});

} // namespace detail
} // namespace pcl_gamma
