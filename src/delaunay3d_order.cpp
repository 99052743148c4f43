/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Delaunay3D::sortCells(): the cells renumbered for locality.

#include "parallel.h"
#include "spatial_sort.h"

#include <pcl_gamma/delaunay3d.h>

#include <algorithm>
#include <array>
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
  // Counting sort by the smallest rank: to[c] is the new id of cell c. The
  // counts are indexed by rank, np + 1 of them.
  std::vector<std::uint32_t> to(nc), from(nc);
  std::vector<std::uint32_t> start(np + 2, 0);
  for (std::size_t c = 0; c < nc; ++c)
    ++start[smallest(c) + 1];
  for (std::size_t r = 0; r <= np; ++r)
    start[r + 1] += start[r];
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < nc; ++c)
      from[next[smallest(c)]++] = static_cast<std::uint32_t>(c);
  }
  // Ties (the cells of one first vertex) by the rest of their ranks, so that
  // the order depends on the cells only, not on the order the build made
  // them in: a parallel build then gives the same result.
  auto ranks = [&](std::uint32_t c) {
    std::array<std::uint32_t, 4> r;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = cells_[8 * std::size_t(c) + i];
      r[i] = v == kInfinite ? std::uint32_t(np) : rank[v];
    }
    std::sort(r.begin(), r.end());
    return r;
  };
  detail::parallelFor(np + 1, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    std::vector<std::pair<std::array<std::uint32_t, 4>, std::uint32_t>> bucket;
    for (std::size_t r = begin; r < end; ++r) {
      if (start[r + 1] - start[r] < 2)
        continue;
      bucket.clear();
      for (std::uint32_t k = start[r]; k < start[r + 1]; ++k)
        bucket.emplace_back(ranks(from[k]), from[k]);
      std::sort(bucket.begin(), bucket.end());
      for (std::size_t k = 0; k < bucket.size(); ++k)
        from[start[r] + k] = bucket[k].second;
    }
  });
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t k = begin; k < end; ++k)
      to[from[k]] = static_cast<std::uint32_t>(k);
  });
  from.clear();
  from.shrink_to_fit();
  // Each cell's vertices in one even permutation (orientation kept): the
  // smallest id first, then the smallest of the other three. place[c] packs
  // the new position of each old index, 2 bits each.
  std::vector<std::uint8_t> place(nc);
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t* w = &cells_[8 * c];
      int a = 0;
      for (int i = 1; i < 4; ++i)
        if (w[i] < w[a])
          a = i;
      // The double transposition that brings a to the front, then the
      // rotation of the other three that brings their smallest next.
      int o[4] = {a, a ^ 1, a ^ 2, a ^ 3};
      int b = 1;
      for (int i = 2; i < 4; ++i)
        if (w[o[i]] < w[o[b]])
          b = i;
      if (b == 2)
        o[1] = a ^ 2, o[2] = a ^ 3, o[3] = a ^ 1;
      else if (b == 3)
        o[1] = a ^ 3, o[2] = a ^ 1, o[3] = a ^ 2;
      std::uint8_t packed = 0;
      for (int k = 0; k < 4; ++k)
        packed |= std::uint8_t(k << (2 * o[k]));
      place[c] = packed;
    }
  });
  auto newIndex = [&](std::uint32_t c, std::uint32_t i) { return (place[c] >> (2 * i)) & 3u; };
  // Out of place: every row moves independently, so the cache misses of the
  // scattered writes overlap (following the permutation's cycles in place
  // makes each miss wait for the last, and takes three times as long).
  BigArray<std::uint32_t> sorted;
  sorted.resize(cells_.size());
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::uint32_t* row = &cells_[8 * c];
      std::uint32_t* out = &sorted[8 * std::size_t(to[c])];
      for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t k = newIndex(std::uint32_t(c), i);
        const std::uint32_t n = row[4 + i] >> 2;
        out[k] = row[i];
        out[4 + k] = (to[n] << 2) | newIndex(n, row[4 + i] & 3u);
      }
    }
  });
  cells_.swap(sorted);
}

} // namespace pcl_gamma
