/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "hull_check.h"

#include "directed_edges.h"

#include <algorithm>
#include <numeric>

namespace pcl_gamma
{
namespace detail
{

bool
isClosedSphere(const std::vector<std::array<std::uint32_t, 3>>& triangles, std::string* why)
{
  auto fail = [&](const std::string& reason) {
    if (why)
      *why = reason;
    return false;
  };
  for (const auto& t : triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return fail("degenerate triangle");
  const DirectedEdges edges(triangles);
  for (std::uint32_t u = 0; u < edges.numIds(); ++u)
    for (std::size_t e = edges.begin(u); e < edges.end(u); ++e) {
      if (e + 1 < edges.end(u) && edges.to(e) == edges.to(e + 1))
        return fail("a directed edge occurs twice");
      if (edges.find(edges.to(e), u) == DirectedEdges::kNone)
        return fail("an edge with one triangle: not closed");
    }

  // Around each vertex v the triangles (v, a, c) chain a -> c: one cycle
  // through all of v's edges, or the link is pinched.
  auto third = [&](std::size_t e) {
    return triangles[edges.triangle(e)][(edges.corner(e) + 2) % 3];
  };
  std::size_t vertices = 0;
  for (std::uint32_t v = 0; v < edges.numIds(); ++v) {
    const std::size_t degree = edges.end(v) - edges.begin(v);
    if (degree == 0)
      continue;
    const std::uint32_t start = edges.to(edges.begin(v));
    std::uint32_t a = start;
    std::size_t steps = 0;
    do {
      a = third(edges.find(v, a));
      ++steps;
    }
    while (a != start && steps <= degree);
    if (steps != degree)
      return fail("vertex " + std::to_string(v) + " has a pinched link");
    ++vertices;
  }

  // One connected component (union-find over the edges' end points).
  std::vector<std::uint32_t> parent(edges.numIds());
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&](std::uint32_t x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t components = vertices;
  for (std::uint32_t u = 0; u < edges.numIds(); ++u)
    for (std::size_t e = edges.begin(u); e < edges.end(u); ++e) {
      const std::uint32_t x = root(u), y = root(edges.to(e));
      if (x != y) {
        parent[x] = y;
        --components;
      }
    }
  if (components != 1)
    return fail(std::to_string(components) + " connected components");
  const long long euler = static_cast<long long>(vertices) -
                          static_cast<long long>(edges.size() / 2) +
                          static_cast<long long>(triangles.size());
  if (euler != 2)
    return fail("Euler characteristic " + std::to_string(euler) + ", expected 2");
  return true;
}

bool
isDisc(const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  const std::size_t nf = triangles.size();
  if (nf == 0)
    return false;
  struct Edge
  {
    std::uint32_t a, b, face;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles[f][k], b = triangles[f][(k + 1) % 3];
      if (a == b)
        return false;
      edges.push_back({std::min(a, b), std::max(a, b), std::uint32_t(f)});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  // Union-find of the triangles through their shared edges; the edges in one
  // triangle only (the rim) counted at their ends.
  std::vector<std::uint32_t> parent(nf);
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&](std::uint32_t f) {
    while (parent[f] != f)
      f = parent[f] = parent[parent[f]];
    return f;
  };
  std::vector<std::uint32_t> rim_ends;
  std::size_t unique_edges = 0, components = nf;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b)
      ++j;
    if (j - i > 2)
      return false;
    if (j - i == 2) {
      const std::uint32_t x = root(edges[i].face), y = root(edges[i + 1].face);
      if (x != y) {
        parent[x] = y;
        --components;
      }
    }
    else {
      rim_ends.push_back(edges[i].a);
      rim_ends.push_back(edges[i].b);
    }
    ++unique_edges;
    i = j;
  }
  if (components != 1)
    return false;
  std::sort(rim_ends.begin(), rim_ends.end());
  for (std::size_t i = 0; i < rim_ends.size();) {
    std::size_t j = i;
    while (j < rim_ends.size() && rim_ends[j] == rim_ends[i])
      ++j;
    if (j - i != 2)
      return false; // a vertex where the rim meets itself
    i = j;
  }
  std::vector<std::uint32_t> vertices;
  vertices.reserve(3 * nf);
  for (const auto& t : triangles)
    vertices.insert(vertices.end(), t.begin(), t.end());
  std::sort(vertices.begin(), vertices.end());
  const std::size_t nv =
      std::size_t(std::unique(vertices.begin(), vertices.end()) - vertices.begin());
  return long(nv) - long(unique_edges) + long(nf) == 1;
}

} // namespace detail
} // namespace pcl_gamma
