/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Is the surface around one vertex a disc? Shared by the constriction's set
// carving and the inflation's set filling, which ask it of a solid of
// Delaunay cells that is not yet the real one.

#include <pcl_gamma/delaunay3d.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** The cells around vertex v, from \a start (which holds v) across the faces
 * that hold v, entering only cells for which \a follow(c) is true (\a start
 * is always in). */
template <class Follow>
std::vector<std::uint32_t>
starOf(const Delaunay3D& dt, std::uint32_t v, std::uint32_t start, Follow follow)
{
  std::vector<std::uint32_t> star{start}, stack{start};
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    const int iv = dt.indexOf(c, v);
    for (int j = 0; j < 4; ++j) {
      if (j == iv)
        continue;
      const std::uint32_t n = dt.neighbor(c, j);
      if (follow(n) && std::find(star.begin(), star.end(), n) == star.end()) {
        star.push_back(n);
        stack.push_back(n);
      }
    }
  }
  return star;
}

/** With the cells for which \a solid(c) is true as the solid: is the link of
 * vertex v on its boundary (in the star of v, found from the cell \a start
 * around v) one cycle? An empty link means v is not on the surface; a
 * vertex whose link is two cycles is pinched. */
template <class Solid>
bool
linkIsOneCycle(const Delaunay3D& dt, std::uint32_t v, std::uint32_t start, Solid solid)
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> link; // edges x-y
  for (const std::uint32_t c : starOf(dt, v, start, [](std::uint32_t) { return true; })) {
    if (!solid(c))
      continue;
    const int at = dt.indexOf(c, v);
    for (int i = 0; i < 4; ++i)
      if (i != at && !solid(dt.neighbor(c, i))) {
        // The face opposite i contains v: its other two vertices are a link edge.
        std::uint32_t e[2], k = 0;
        for (int j = 0; j < 4; ++j)
          if (j != i && j != at)
            e[k++] = dt.vertex(c, j);
        link.emplace_back(e[0], e[1]);
      }
  }
  if (link.size() < 3)
    return false;
  // One cycle: every link vertex in exactly two edges, and one walk covers all.
  std::vector<std::uint32_t> ends;
  for (const auto& e : link)
    ends.insert(ends.end(), {e.first, e.second});
  std::sort(ends.begin(), ends.end());
  for (std::size_t k = 0; k < ends.size(); k += 2)
    if (ends[k] != ends[k + 1] || (k + 2 < ends.size() && ends[k + 2] == ends[k]))
      return false;
  std::size_t steps = 1;
  std::uint32_t at = link[0].second;
  std::vector<char> used(link.size(), 0);
  used[0] = 1;
  while (at != link[0].first) {
    bool moved = false;
    for (std::size_t k = 0; k < link.size() && !moved; ++k)
      if (!used[k] && (link[k].first == at || link[k].second == at)) {
        used[k] = 1;
        at = link[k].first == at ? link[k].second : link[k].first;
        moved = true;
        ++steps;
      }
    if (!moved)
      return false;
  }
  return steps == link.size();
}

} // namespace detail
} // namespace pcl_gamma
