/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "hull_check.h"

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
  // Directed edges a -> b with the third vertex c of their triangle, sorted.
  struct Directed
  {
    std::uint32_t a, b, c;
    bool
    operator<(const Directed& o) const
    {
      return a != o.a ? a < o.a : b < o.b;
    }
  };
  std::vector<Directed> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      return fail("degenerate triangle");
    for (int k = 0; k < 3; ++k)
      edges.push_back({t[k], t[(k + 1) % 3], t[(k + 2) % 3]});
  }
  std::sort(edges.begin(), edges.end());
  auto find = [&](std::uint32_t a, std::uint32_t b) {
    const auto it = std::lower_bound(edges.begin(), edges.end(), Directed{a, b, 0});
    return it != edges.end() && it->a == a && it->b == b ? it : edges.end();
  };
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (edges[i].a == edges[i + 1].a && edges[i].b == edges[i + 1].b)
      return fail("a directed edge occurs twice");
  for (const Directed& e : edges)
    if (find(e.b, e.a) == edges.end())
      return fail("an edge with one triangle: not closed");

  // Around each vertex v the triangles (v, a, c) chain a -> c: one cycle
  // through all of v's edges, or the link is pinched.
  std::size_t vertices = 0;
  for (std::size_t lo = 0; lo < edges.size();) {
    std::size_t hi = lo;
    while (hi < edges.size() && edges[hi].a == edges[lo].a)
      ++hi;
    const std::uint32_t v = edges[lo].a;
    std::uint32_t a = edges[lo].b;
    std::size_t steps = 0;
    do {
      a = find(v, a)->c;
      ++steps;
    }
    while (a != edges[lo].b && steps <= hi - lo);
    if (steps != hi - lo)
      return fail("vertex " + std::to_string(v) + " has a pinched link");
    ++vertices;
    lo = hi;
  }

  // One connected component (union-find over the edges' end points).
  std::vector<std::uint32_t> ids;
  for (const Directed& e : edges)
    ids.push_back(e.a);
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto index = [&](std::uint32_t v) {
    return std::size_t(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin());
  };
  std::vector<std::size_t> parent(ids.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto root = [&](std::size_t x) {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t components = ids.size();
  for (const Directed& e : edges) {
    const std::size_t x = root(index(e.a)), y = root(index(e.b));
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

} // namespace detail
} // namespace pcl_gamma
