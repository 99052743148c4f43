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
  // Each cell's ranks, sorted: the first is its bucket, the rest order the
  // bucket, so that the order depends on the cells only, not on the order
  // the build made them in (a parallel build then gives the same result).
  auto ranksOf = [&](std::size_t c) {
    const std::uint32_t* w = &cells_[8 * c];
    std::array<std::uint32_t, 4> r;
    for (int i = 0; i < 4; ++i)
      r[i] = w[i] == kInfinite ? std::uint32_t(np) : rank[w[i]];
    std::sort(r.begin(), r.end());
    return r;
  };
  // Counting sort by the first rank (np + 1 buckets, the vertex at infinity
  // last), then each bucket by the rest. The cells go to their buckets with
  // their ranks, so the buckets' sorts read memory in order (the scattered
  // writes overlap; scattered reads would wait one by one).
  // On threads: each range of cells counts its own, and its cells go after
  // those of the ranges before it in each bucket, as in one pass in order.
  // Scratch: 4 numbers a cell (the rest, then the old id, per new place),
  // which later hold the new rows' vertices.
  BigArray<std::uint32_t> ranked;
  ranked.resize(4 * nc);
  const unsigned parts = std::min(threads, 8u);
  std::vector<std::vector<std::uint32_t>> next(parts);
  detail::parallelFor(nc, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    next[t].assign(np + 1, 0);
    for (std::size_t c = begin; c < end; ++c)
      ++next[t][ranksOf(c)[0]];
  });
  std::vector<std::uint32_t> start(np + 2, 0);
  {
    std::uint32_t sum = 0;
    for (std::size_t r = 0; r <= np; ++r) {
      start[r] = sum;
      for (std::vector<std::uint32_t>& counts : next)
        if (!counts.empty()) {
          const std::uint32_t count = counts[r];
          counts[r] = sum;
          sum += count;
        }
    }
    start[np + 1] = sum;
  }
  // place[c] packs the new position of each old index, 2 bits each: the
  // vertices in one even permutation (orientation kept), the smallest id
  // first, then the smallest of the other three.
  std::vector<std::uint8_t> place(nc);
  detail::parallelFor(nc, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::array<std::uint32_t, 4> r = ranksOf(c);
      std::uint32_t* to_place = &ranked[4 * std::size_t(next[t][r[0]]++)];
      std::copy(r.begin() + 1, r.end(), to_place);
      to_place[3] = static_cast<std::uint32_t>(c);
      const std::uint32_t* w = &cells_[8 * c];
      int a = 0;
      for (int i = 1; i < 4; ++i)
        if (w[i] < w[a])
          a = i;
      // The double transposition that brings a to the front, then the
      // rotation of the other three that brings their smallest next.
      int o[4] = {a, a ^ 1, a ^ 2, a ^ 3};
      int m = 1;
      for (int i = 2; i < 4; ++i)
        if (w[o[i]] < w[o[m]])
          m = i;
      if (m == 2)
        o[1] = a ^ 2, o[2] = a ^ 3, o[3] = a ^ 1;
      else if (m == 3)
        o[1] = a ^ 3, o[2] = a ^ 1, o[3] = a ^ 2;
      std::uint8_t packed = 0;
      for (int k = 0; k < 4; ++k)
        packed = std::uint8_t(packed | (k << (2 * o[k])));
      place[c] = packed;
    }
  });
  next = {};
  std::vector<std::uint32_t> to(nc);
  detail::parallelFor(np + 1, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    using Entry = std::array<std::uint32_t, 4>; // rest, then the old id
    for (std::size_t r = begin; r < end; ++r) {
      // Insertion sort: a bucket holds a few cells.
      std::uint32_t* b = &ranked[4 * std::size_t(start[r])];
      const std::size_t size = start[r + 1] - start[r];
      for (std::size_t i = 1; i < size; ++i) {
        Entry x;
        std::copy(b + 4 * i, b + 4 * i + 4, x.begin());
        std::size_t j = i;
        for (; j > 0 && std::lexicographical_compare(
                            x.begin(), x.begin() + 3, b + 4 * (j - 1), b + 4 * (j - 1) + 3);
             --j)
          std::copy(b + 4 * (j - 1), b + 4 * j, b + 4 * j);
        std::copy(x.begin(), x.end(), b + 4 * j);
      }
      for (std::size_t i = 0; i < size; ++i)
        to[b[4 * i + 3]] = static_cast<std::uint32_t>(start[r] + i);
    }
  });
  std::vector<std::uint32_t>().swap(start);
  auto newIndex = [&](std::uint32_t c, std::uint32_t i) { return (place[c] >> (2 * i)) & 3u; };
  // The rows move with half a row of scratch a cell, each half out of
  // place, so that the cache misses of the scattered writes overlap
  // (following the permutation's cycles in place makes each miss wait for
  // the last, and takes three times as long). First the new rows' vertices
  // into the scratch; then each row's new neighbours into its own vertex
  // half, which is free now; then those to the neighbour half of their new
  // row (all reads from first halves, all writes to second halves); last
  // the vertices back from the scratch.
  std::uint32_t* vertices = ranked.data();
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c)
      for (std::uint32_t i = 0; i < 4; ++i)
        vertices[4 * std::size_t(to[c]) + newIndex(std::uint32_t(c), i)] = cells_[8 * c + i];
  });
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c) {
      std::uint32_t* row = &cells_[8 * c];
      std::array<std::uint32_t, 4> neighbours;
      for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t n = row[4 + i] >> 2;
        neighbours[newIndex(std::uint32_t(c), i)] = (to[n] << 2) | newIndex(n, row[4 + i] & 3u);
      }
      std::copy(neighbours.begin(), neighbours.end(), row);
    }
  });
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c)
      std::copy(&cells_[8 * c], &cells_[8 * c] + 4, &cells_[8 * std::size_t(to[c]) + 4]);
  });
  detail::parallelFor(nc, threads, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t r = begin; r < end; ++r)
      std::copy(vertices + 4 * r, vertices + 4 * r + 4, &cells_[8 * r]);
  });
}

} // namespace pcl_gamma
