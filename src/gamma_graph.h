/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include "uniform_grid.h"

#include <pcl_gamma/delaunay3d.h>

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/**
 * Membership of triangles in γ(c) (DESIGN §1.1), asked for one triangle at
 * a time, so that only the triangles near the carving are ever built: a
 * triangle is in γ(c) when it is a Delaunay triangle or when no point lies
 * in its open lens. The candidates for the lens come from the point grid,
 * in a box around the triangle's diametral ball (every lens lies in it),
 * visited in rings from the circumcentre until a point is found in the
 * lens; floating-point bounds only skip points that are certainly outside,
 * and the lens test itself is exact.
 */
class GammaGraph
{
public:
  /** \a grid indexes the vertices (not the merged duplicates) of \a dt. */
  GammaGraph(const Delaunay3D& dt, const PointGrid& grid);

  bool
  contains(std::uint32_t u, std::uint32_t v, std::uint32_t w, double gamma_c);

  std::size_t delaunay_triangles = 0; ///< answers found in the tetrahedrization
  std::size_t lens_queries = 0;       ///< triangles whose lens was searched
  std::size_t lens_tests = 0;         ///< exact lens tests of single points

private:
  bool
  isDelaunayTriangle(std::uint32_t u, std::uint32_t v, std::uint32_t w);
  bool
  lensIsEmpty(std::uint32_t u, std::uint32_t v, std::uint32_t w, double gamma_c);

  struct Key
  {
    std::uint32_t a, b, c; // sorted
    bool
    operator==(const Key& o) const
    {
      return a == o.a && b == o.b && c == o.c;
    }
  };
  struct KeyHash
  {
    std::size_t
    operator()(const Key& k) const
    {
      std::uint64_t h = (std::uint64_t(k.a) << 32 | k.b) * 0x9E3779B97F4A7C15ull;
      return std::size_t(h ^ (std::uint64_t(k.c) * 0xC2B2AE3D27D4EB4Full) ^ (h >> 29));
    }
  };
  struct Known
  {
    signed char delaunay = -1; ///< -1: not asked yet
    bool lens_empty = false;
    double lens_c = 2.0; ///< the c lens_empty is for (2: none)
  };

  const Delaunay3D& dt_;
  const PointGrid& grid_;
  std::vector<std::uint32_t> incident_; // one cell per vertex
  std::vector<std::uint32_t> star_;     // scratch for the star of a vertex
  std::vector<std::uint32_t> seen_;     // per cell: stamp_ when in star_
  std::uint32_t stamp_ = 0;
  std::unordered_map<Key, Known, KeyHash> known_;
};

} // namespace detail
} // namespace pcl_gamma
