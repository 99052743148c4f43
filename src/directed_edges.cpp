/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "directed_edges.h"

#include <algorithm>

namespace pcl_gamma
{
namespace detail
{

DirectedEdges::DirectedEdges(const std::vector<Triangle>& triangles)
{
  std::uint32_t max_id = 0;
  for (const Triangle& t : triangles)
    max_id = std::max({max_id, t[0], t[1], t[2]});
  first_.assign(triangles.empty() ? 1 : std::size_t(max_id) + 2, 0);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k)
      ++first_[std::size_t(t[k]) + 1];
  for (std::size_t i = 1; i < first_.size(); ++i)
    first_[i] += first_[i - 1];
  edges_.resize(3 * triangles.size());
  // first_[u] is u's fill position, which ends at the start of u + 1's
  // bucket; shifted back by one afterwards.
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k)
      edges_[first_[triangles[t][k]]++] = Edge{triangles[t][(k + 1) % 3], t << 2 | k};
  for (std::size_t u = first_.size() - 1; u > 0; --u)
    first_[u] = first_[u - 1];
  first_[0] = 0;
  for (std::size_t u = 0; u + 1 < first_.size(); ++u)
    std::sort(edges_.begin() + std::ptrdiff_t(first_[u]),
              edges_.begin() + std::ptrdiff_t(first_[u + 1]),
              [](const Edge& a, const Edge& b) { return a.to < b.to; });
}

std::size_t
DirectedEdges::find(std::uint32_t u, std::uint32_t v) const
{
  const auto lo = edges_.begin() + std::ptrdiff_t(begin(u));
  const auto hi = edges_.begin() + std::ptrdiff_t(end(u));
  const auto it =
      std::lower_bound(lo, hi, v, [](const Edge& e, std::uint32_t x) { return e.to < x; });
  return it != hi && it->to == v ? std::size_t(it - edges_.begin()) : kNone;
}

} // namespace detail
} // namespace pcl_gamma
