/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** The directed edges u -> v of a triangle set (edge k of triangle t runs
 * from its vertex k to vertex (k + 1) % 3), bucketed by u (a counting sort
 * over the vertex ids) and sorted by v within a bucket: finding an edge is a
 * short search in one bucket, not one over all edges, which matters for the
 * millions of lookups of a closedness check. At most kMaxTriangles - 1
 * triangles: an edge keeps its triangle's index and its corner in 32 bits,
 * so that it is 8 bytes (tens of millions of them on millions of points). */
class DirectedEdges
{
public:
  using Triangle = std::array<std::uint32_t, 3>;
  static constexpr std::size_t kNone = ~std::size_t(0);
  static constexpr std::size_t kMaxTriangles = std::size_t(1) << 30;

  explicit DirectedEdges(const std::vector<Triangle>& triangles);

  std::size_t
  size() const
  {
    return edges_.size();
  }
  /** One more than the largest vertex id (0 without triangles). */
  std::size_t
  numIds() const
  {
    return first_.size() - 1;
  }
  /** Edges from u are [begin(u), end(u)); none from an id above every vertex. */
  std::size_t
  begin(std::uint32_t u) const
  {
    return u + 1 < first_.size() ? first_[u] : edges_.size();
  }
  std::size_t
  end(std::uint32_t u) const
  {
    return u + 1 < first_.size() ? first_[u + 1] : edges_.size();
  }
  std::uint32_t
  to(std::size_t e) const
  {
    return edges_[e].to;
  }
  std::uint32_t
  triangle(std::size_t e) const
  {
    return edges_[e].tri_corner >> 2;
  }
  /** Which edge of its triangle \a e is (0, 1, 2). */
  int
  corner(std::size_t e) const
  {
    return int(edges_[e].tri_corner & 3u);
  }
  /** The first edge u -> v, or kNone. */
  std::size_t
  find(std::uint32_t u, std::uint32_t v) const;

private:
  struct Edge
  {
    std::uint32_t to;
    std::uint32_t tri_corner; ///< triangle << 2 | corner
  };
  std::vector<std::size_t> first_; // per vertex id, and one past the last
  std::vector<Edge> edges_;
};

} // namespace detail
} // namespace pcl_gamma
