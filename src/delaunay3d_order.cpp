/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Delaunay3D::sortCells(): the cells renumbered for locality.

#include "parallel.h"
#include "spatial_sort.h"

#include <pcl_gamma/delaunay3d.h>

#include <algorithm>
#include <cstring>

namespace pcl_gamma
{

void
Delaunay3D::sortCells(unsigned threads)
{
  threads = detail::threadCount(threads);
  const std::size_t nc = numCells(), np = numPoints();
  if (nc == 0)
    return;
  // Each vertex's rank along a Hilbert curve; the vertex at infinity last.
  std::vector<std::uint32_t> rank(np);
  {
    const std::vector<std::uint32_t> order = detail::hilbertOrder(coords_.data(), np, threads);
    for (std::size_t r = 0; r < np; ++r)
      rank[order[r]] = static_cast<std::uint32_t>(r);
  }
  auto smallest = [&](std::size_t c) {
    std::uint32_t k = std::uint32_t(np);
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = cells_[8 * c + i];
      if (v != kInfinite)
        k = std::min(k, rank[v]);
    }
    return k;
  };
  // Counting sort: to[c] is the new id of cell c. The counts are indexed by
  // rank, np + 1 of them.
  std::vector<std::uint32_t> to(nc);
  {
    std::vector<std::uint32_t> start(np + 1, 0);
    for (std::size_t c = 0; c < nc; ++c)
      ++start[smallest(c)];
    std::uint32_t sum = 0;
    for (std::uint32_t& s : start) {
      const std::uint32_t count = s;
      s = sum;
      sum += count;
    }
    for (std::size_t c = 0; c < nc; ++c)
      to[c] = start[smallest(c)]++;
  }
  // Out of place: every row moves independently, so the cache misses of the
  // scattered writes overlap (following the permutation's cycles in place
  // makes each miss wait for the last, and takes three times as long).
  BigArray<std::uint32_t> sorted;
  sorted.resize(cells_.size());
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t* from = &cells_[8 * c];
      std::uint32_t* row = &sorted[8 * std::size_t(to[c])];
      std::memcpy(row, from, 4 * sizeof(std::uint32_t));
      for (int i = 4; i < 8; ++i)
        row[i] = (to[from[i] >> 2] << 2) | (from[i] & 3u);
    }
  });
  cells_.swap(sorted);
}

} // namespace pcl_gamma
