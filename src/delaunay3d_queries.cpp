/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Queries on a built Delaunay3D, and validate().

#include "cell_faces.h"
#include "delaunay3d_conflict.h"
#include "parallel.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <sstream>

namespace pcl_gamma
{

using detail::kFaceTowards;

std::size_t
Delaunay3D::numFiniteCells() const
{
  std::size_t n = 0;
  for (std::uint32_t c = 0; c < numCells(); ++c)
    n += !isInfinite(c);
  return n;
}

std::uint32_t
Delaunay3D::representative(std::uint32_t v) const
{
  const auto it =
      std::lower_bound(duplicates_.begin(), duplicates_.end(), std::make_pair(v, std::uint32_t(0)));
  if (it != duplicates_.end() && it->first == v)
    return it->second;
  return v;
}

std::vector<std::uint32_t>
Delaunay3D::incidentCells() const
{
  std::vector<std::uint32_t> cell(numPoints(), kNone);
  for (std::uint32_t c = 0; c < numCells(); ++c)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = vertex(c, i);
      if (v != kInfinite)
        cell[v] = c;
    }
  return cell;
}

std::vector<std::pair<std::uint32_t, int>>
Delaunay3D::hullFaces(unsigned threads) const
{
  // Each range of cells keeps its own, joined in range order.
  const unsigned parts = std::min(detail::threadCount(threads), 8u);
  std::vector<std::vector<std::pair<std::uint32_t, int>>> found(parts);
  detail::parallelFor(numCells(), parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
      const int k = infiniteIndex(c);
      if (k >= 0)
        found[t].emplace_back(c, k);
    }
  });
  std::vector<std::pair<std::uint32_t, int>> faces = std::move(found[0]);
  for (unsigned t = 1; t < parts; ++t)
    faces.insert(faces.end(), found[t].begin(), found[t].end());
  return faces;
}

void
Delaunay3D::hullTriangle(std::uint32_t c, std::uint32_t out[3]) const
{
  // kInfinite acts as a point beyond the face: the face oriented towards it
  // has its normal pointing out of the hull.
  const int k = infiniteIndex(c);
  for (int j = 0; j < 3; ++j)
    out[j] = vertex(c, kFaceTowards[k < 0 ? 3 : k][j]);
}

std::vector<std::uint32_t>
Delaunay3D::cellsAroundEdge(std::uint32_t c, int i, int j) const
{
  std::vector<std::uint32_t> ring;
  anyCellAroundEdge(c, i, j, [&](std::uint32_t cell) {
    ring.push_back(cell);
    return false;
  });
  return ring;
}

std::size_t
Delaunay3D::memoryBytes() const
{
  return sizeof(*this) + coords_.capacity() * sizeof(double) +
         cells_.capacity() * sizeof(std::uint32_t) +
         duplicates_.capacity() * sizeof(duplicates_[0]) + status_.message.capacity();
}

bool
Delaunay3D::validate(std::string* why) const
{
  auto failure = [&](const std::string& reason) {
    if (why)
      *why = reason;
    return false;
  };
  if (!status_.ok())
    return failure("not built: " + status_.message);
  const std::size_t nc = numCells();
  const std::size_t np = numPoints();
  if (cells_.size() % 8 != 0)
    return failure("cell array size is not a multiple of 8");
  detail::ConflictTest test(coords_.data(), np);

  std::vector<char> is_vertex(np, 0);
  std::vector<std::uint64_t> edges;
  edges.reserve(6 * nc);
  for (std::uint32_t c = 0; c < nc; ++c) {
    std::ostringstream where;
    where << "cell " << c << ": ";
    int infinite = 0;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = vertex(c, i);
      if (v == kInfinite) {
        ++infinite;
        continue;
      }
      if (v >= np)
        return failure(where.str() + "vertex id out of range");
      is_vertex[v] = 1;
      for (int j = 0; j < i; ++j)
        if (vertex(c, j) == v)
          return failure(where.str() + "repeated vertex");
    }
    if (infinite > 1)
      return failure(where.str() + "more than one infinite vertex");
    if (infinite == 0 && predicates::orient3d(point(vertex(c, 0)),
                                              point(vertex(c, 1)),
                                              point(vertex(c, 2)),
                                              point(vertex(c, 3))) <= 0)
      return failure(where.str() + "finite cell not positively oriented");
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = neighbor(c, i);
      const int j = mirrorIndex(c, i);
      if (n >= nc)
        return failure(where.str() + "neighbour out of range");
      if (neighbor(n, j) != c || mirrorIndex(n, j) != i)
        return failure(where.str() + "neighbour relation not symmetric");
      // The shared face: the same three vertices on both sides.
      int shared = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          shared += a != i && b != j && vertex(c, a) == vertex(n, b);
      if (shared != 3)
        return failure(where.str() + "neighbours do not share a face");
      // Local Delaunay: the opposite vertex is not in conflict with c. Across
      // every face this implies the global empty-sphere property.
      const std::uint32_t q = vertex(n, j);
      if (q != kInfinite && test.inConflict(&cells_[8 * std::size_t(c)], q))
        return failure(where.str() + "vertex " + std::to_string(q) +
                       " of a neighbour is inside the circumsphere");
      for (int a = i + 1; a < 4; ++a) {
        std::uint32_t x = vertex(c, i), y = vertex(c, a);
        if (x > y)
          std::swap(x, y);
        edges.push_back((std::uint64_t(x) << 32) | y);
      }
    }
  }

  // Every distinct point is a vertex; every duplicate maps to an equal one.
  std::size_t vertices = 0;
  for (std::size_t v = 0; v < np; ++v)
    vertices += is_vertex[v];
  if (vertices != num_vertices_)
    return failure("vertex count " + std::to_string(vertices) + " differs from " +
                   std::to_string(num_vertices_) + " inserted");
  if (vertices + duplicates_.size() != np)
    return failure("some input point is neither a vertex nor a merged duplicate");
  for (const auto& d : duplicates_) {
    if (d.first >= np || d.second >= np || is_vertex[d.first] || !is_vertex[d.second])
      return failure("duplicate " + std::to_string(d.first) + " has no valid representative");
    const double *p = point(d.first), *q = point(d.second);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2] || d.second > d.first)
      return failure("duplicate " + std::to_string(d.first) +
                     " is not merged into the first equal point");
  }

  // Euler: the cells with the infinite vertex triangulate the 3-sphere, so
  // V - E + F - C = 0 with F = 2C (every face shared by two cells).
  std::sort(edges.begin(), edges.end());
  const std::size_t ne = std::size_t(std::unique(edges.begin(), edges.end()) - edges.begin());
  const long long euler = static_cast<long long>(vertices + 1) - static_cast<long long>(ne) +
                          static_cast<long long>(2 * nc) - static_cast<long long>(nc);
  if (euler != 0)
    return failure("Euler characteristic of the 3-sphere triangulation is " +
                   std::to_string(euler) + ", expected 0");

  // The hull: a closed, consistently oriented 2-manifold of Euler
  // characteristic 2. Each directed hull edge must occur exactly once.
  std::vector<std::uint64_t> directed;
  std::vector<char> on_hull(np, 0);
  std::size_t hull_faces = 0;
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (!isInfinite(c))
      continue;
    ++hull_faces;
    std::uint32_t t[3];
    hullTriangle(c, t);
    for (int k = 0; k < 3; ++k) {
      on_hull[t[k]] = 1;
      directed.push_back((std::uint64_t(t[k]) << 32) | t[(k + 1) % 3]);
    }
  }
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end())
    return failure("a directed hull edge occurs twice: hull not consistently oriented");
  for (const std::uint64_t e : directed) {
    const std::uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(directed.begin(), directed.end(), reverse))
      return failure("a hull edge has no opposite: hull not closed");
  }
  std::size_t hull_vertices = 0;
  for (const char h : on_hull)
    hull_vertices += h;
  const long long hull_euler = static_cast<long long>(hull_vertices) -
                               static_cast<long long>(directed.size() / 2) +
                               static_cast<long long>(hull_faces);
  if (hull_euler != 2)
    return failure("hull Euler characteristic is " + std::to_string(hull_euler) + ", expected 2");
  return true;
}

} // namespace pcl_gamma
