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

/**
 * The boundary of the solid as an explicit, closed, oriented triangle
 * surface with adjacency, for the γ(c) augmentation: once a cell that is not
 * a Delaunay cell is removed, the solid is no longer a union of Delaunay
 * cells, so the boundary has to be kept on its own.
 *
 * Triangles are oriented outwards and never change: a carving step kills
 * triangles and appends new ones (ids are not reused). Edge e of a triangle
 * runs from its vertex e to vertex (e + 1) % 3.
 */
class Surface
{
public:
  using Triangle = std::array<std::uint32_t, 3>;
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /** From a closed oriented 2-manifold; false (and nothing built) if an edge
   * is not shared by exactly two oppositely oriented triangles, or there are
   * DirectedEdges::kMaxTriangles or more. */
  bool
  build(const std::vector<Triangle>& triangles, std::size_t num_points);

  const Triangle&
  triangle(std::uint32_t t) const
  {
    return tri_[t];
  }
  bool
  alive(std::uint32_t t) const
  {
    return alive_[t] != 0;
  }
  /** The triangle across edge \a e of \a t. */
  std::uint32_t
  neighbor(std::uint32_t t, int e) const
  {
    return nbr_[t][e];
  }
  std::size_t
  size() const
  {
    return tri_.size();
  }
  std::size_t
  numAlive() const
  {
    return alive_count_;
  }
  bool
  onSurface(std::uint32_t v) const
  {
    return around_[v] != kNone;
  }

  /** Visit the triangles around vertex \a v (which must be on the surface). */
  template <class F>
  void
  forEachAround(std::uint32_t v, F f) const
  {
    const std::uint32_t start = around_[v];
    std::uint32_t t = start;
    do {
      f(t);
      const int i = tri_[t][0] == v ? 0 : tri_[t][1] == v ? 1 : 2;
      t = nbr_[t][i]; // across the edge leaving v
    }
    while (t != start);
  }

  /** The vertex of the triangle across edge \a e of \a t that is not on that
   * edge. */
  std::uint32_t
  apexAcross(std::uint32_t t, int e) const
  {
    const Triangle& s = tri_[nbr_[t][e]];
    const std::uint32_t a = tri_[t][e], b = tri_[t][(e + 1) % 3];
    return s[0] != a && s[0] != b ? s[0] : s[1] != a && s[1] != b ? s[1] : s[2];
  }

  /** Is uv an edge of the surface? */
  bool
  hasEdge(std::uint32_t u, std::uint32_t v) const;

  /** Replace triangle \a t = abc by abd, bcd, cad (d a vertex inside the
   * solid, which joins the surface). Returns the three new ids. */
  std::array<std::uint32_t, 3>
  carveOneFace(std::uint32_t t, std::uint32_t d);

  /** Replace \a t = abc and its neighbour across edge \a e (ab), bad, by bcd
   * and cad: edge ab leaves the surface, cd joins it. Returns the new ids. */
  std::array<std::uint32_t, 2>
  carveTwoFace(std::uint32_t t, int e);

  /** The live triangles. */
  std::vector<Triangle>
  triangles() const;

private:
  std::uint32_t
  append(const Triangle& t);
  void
  kill(std::uint32_t t);
  /** Point the triangle across edge (u -> v) of \a outside_tri at \a t. */
  void
  relink(std::uint32_t outside_tri, std::uint32_t u, std::uint32_t v, std::uint32_t t);
  int
  edgeIndex(std::uint32_t t, std::uint32_t u, std::uint32_t v) const;

  std::vector<Triangle> tri_;
  std::vector<std::array<std::uint32_t, 3>> nbr_;
  std::vector<char> alive_;
  std::vector<std::uint32_t> around_; // per point: a live incident triangle, or kNone
  std::size_t alive_count_ = 0;
};

} // namespace detail
} // namespace pcl_gamma
