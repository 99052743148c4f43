/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "hull_check.h"

#include "directed_edges.h"
#include "parallel.h"

#include <algorithm>
#include <numeric>

namespace pcl_gamma
{
namespace detail
{
namespace
{
constexpr std::uint32_t kNoVertex = 0xffffffffu;
} // namespace

bool
isClosedSphere(const std::vector<std::array<std::uint32_t, 3>>& triangles,
               std::string* why,
               unsigned threads)
{
  auto fail = [&](const std::string& reason) {
    if (why)
      *why = reason;
    return false;
  };
  for (const auto& t : triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return fail("degenerate triangle");
  if (triangles.size() >= DirectedEdges::kMaxTriangles)
    return fail("more triangles than the check can index");
  const DirectedEdges edges(triangles);
  // The per-vertex checks read only: each thread checks a range of vertices
  // up to its first failure, and the failure at the smallest vertex is the
  // one a single pass in vertex order would have met first.
  const std::size_t num_ids = edges.numIds();
  const unsigned parts = threadCount(threads);
  struct Failure
  {
    std::uint32_t vertex = kNoVertex;
    int reason = 0;
  };
  std::vector<Failure> failures(parts);
  auto firstFailure = [&]() {
    Failure first;
    for (const Failure& f : failures)
      if (f.vertex < first.vertex)
        first = f;
    return first;
  };
  parallelFor(num_ids, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    for (auto u = static_cast<std::uint32_t>(begin); u < end; ++u)
      for (std::size_t e = edges.begin(u); e < edges.end(u); ++e) {
        if (e + 1 < edges.end(u) && edges.to(e) == edges.to(e + 1)) {
          failures[t] = {u, 1};
          return;
        }
        if (edges.find(edges.to(e), u) == DirectedEdges::kNone) {
          failures[t] = {u, 2};
          return;
        }
      }
  });
  const Failure edge_failure = firstFailure();
  if (edge_failure.reason == 1)
    return fail("a directed edge occurs twice");
  if (edge_failure.reason == 2)
    return fail("an edge with one triangle: not closed");

  // Around each vertex v the triangles (v, a, c) chain a -> c: one cycle
  // through all of v's edges, or the link is pinched.
  auto third = [&](std::size_t e) {
    return triangles[edges.triangle(e)][(edges.corner(e) + 2) % 3];
  };
  std::vector<std::size_t> counted(parts, 0);
  parallelFor(num_ids, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    for (auto v = static_cast<std::uint32_t>(begin); v < end; ++v) {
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
      if (steps != degree) {
        failures[t] = {v, 3};
        return;
      }
      ++counted[t];
    }
  });
  const Failure link_failure = firstFailure();
  if (link_failure.reason == 3)
    return fail("vertex " + std::to_string(link_failure.vertex) + " has a pinched link");
  const std::size_t vertices = std::accumulate(counted.begin(), counted.end(), std::size_t(0));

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
