/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// DESIGN §1.2b, "label, carve as a set, repair", done from the inside: grow a
// solid of Delaunay cells from the most confidently inside cell, adding the
// cells labelled inside while each addition is a shelling step (the
// reverse of §1.3's removals, so the solid stays a ball and its boundary a
// sphere), then reach the vertices still outside it through the cells least
// likely outside. Where every vertex is reached the boundary is a Hamilton
// polyhedron. Carving the outside one cell at a time cannot peel an annular
// pocket (around a thin stem); growing the inside, a tube, can.

#include "cell_labels.h"

#include <pcl_gamma/delaunay3d.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

struct Inflation
{
  std::vector<char> solid;          ///< per cell: in the grown solid
  std::size_t vertices_reached = 0; ///< vertices on its boundary
  std::size_t added_inside = 0;     ///< cells labelled inside that were added
  std::size_t added_outside = 0;    ///< cells labelled outside, added to reach a vertex
  std::size_t inside_left_out = 0;  ///< cells labelled inside never added
  std::size_t sets_filled = 0;      ///< groups of left-out inside cells added at once
  std::size_t pinches_closed = 0;   ///< pinches closed by taking open cones into a set
  std::size_t added_seen = 0;       ///< of those, cells seen through (added as a last resort)
  int rescue_rounds = 0;            ///< rings widened to reach the last vertices
  bool cancelled = false;
};

struct InflationOptions
{
  /** Add the groups of cells labelled inside that the growth left out, each
   * as one set, where that keeps a Hamilton polyhedron. */
  bool fill_sets = true;
  std::size_t max_set_cells = 2048;
  /** Where a set pinches a vertex, take in all but one of the open cones
   * around it (else the set gives the vertex's cells up). */
  bool close_pinches = true;
  /** Rings of cells around a vertex not yet reached in which cells labelled
   * outside may fill dents, widened one ring at a time up to this. */
  int rescue_rings = 4;
  /** Per cell: seen through by a line of sight (sight_lines.h), or null.
   * Such cells are added only where the rescue rings reach no vertex
   * otherwise. */
  const std::vector<char>* seen = nullptr;
  /** With seen: how many lines of sight meet each cell; the rescue adds
   * those met by the fewest first. */
  const std::vector<std::uint32_t>* lines_per_cell = nullptr;
  /** Threads for the passes over all cells (0: one per hardware thread);
   * the result does not depend on it. */
  unsigned threads = 1;
  /** Called now and then with the fraction of vertices reached; false
   * cancels (Inflation::cancelled). */
  std::function<bool(double)> progress;
};

Inflation
inflate(const Delaunay3D& dt, const CellLabels& labels, const InflationOptions& options = {});

} // namespace detail
} // namespace pcl_gamma
