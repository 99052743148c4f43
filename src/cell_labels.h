/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// DESIGN §1.2b, "label the outside as a set": an inside/outside labelling of
// the Delaunay cells from the points alone, after the pole labelling of
// Power Crust (Amenta, Choi, Kolluri 2001) done on the cells' circumspheres.
// It decides nothing about validity: the inflation (inflation.cpp) only takes
// it as an order, and every step there keeps a Hamilton polyhedron.

#include <pcl_gamma/delaunay3d.h>

#include <cstdint>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

struct CellLabels
{
  /** Per cell: 1 inside, 0 outside (infinite cells: 0). */
  std::vector<std::uint8_t> inside;
  /** Per cell: its circumradius at the labelling's unit scale (a power of
   * two times the true one; +infinity for flat and infinite cells). */
  std::vector<double> radius;
};

/**
 * Labels every cell by a greedy flood (most confident first). Two cells
 * sharing a face get the same label with the confidence cos(angle) at which
 * their circumspheres meet: near 1 for spheres that overlap deeply, near -1
 * for spheres that only touch, as the inner and outer balls at a sample of a
 * surface do. A hull face is the outside's sphere of infinite radius (its
 * half-space). At each vertex p the two poles — the incident cell with the
 * farthest circumcentre (for a hull vertex: infinity along the outward
 * normal) and the farthest one on the other side of p — get opposite labels
 * with confidence -cos of the angle between them at p. Cells flagged in
 * \a seen (seen through by a line of sight, sight_lines.h) are outside with
 * confidence 1 before anything else, and the flood starts from them too.
 * \a threads (0: all) compute the circumspheres; the labels do not depend
 * on it.
 */
CellLabels
labelCells(const Delaunay3D& dt, const std::vector<char>* seen = nullptr, unsigned threads = 1);

} // namespace detail
} // namespace pcl_gamma
