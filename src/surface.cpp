/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "surface.h"

#include "directed_edges.h"

#include <algorithm>

namespace pcl_gamma
{
namespace detail
{

bool
Surface::build(const std::vector<Triangle>& triangles, std::size_t num_points)
{
  tri_ = triangles;
  nbr_.assign(tri_.size(), {kNone, kNone, kNone});
  alive_.assign(tri_.size(), 1);
  around_.assign(num_points, kNone);
  alive_count_ = tri_.size();
  for (std::uint32_t t = 0; t < tri_.size(); ++t)
    for (int e = 0; e < 3; ++e)
      around_[tri_[t][e]] = t;
  if (tri_.size() >= DirectedEdges::kMaxTriangles)
    return false;
  // The twin of u -> v is v -> u.
  const DirectedEdges edges(tri_);
  for (std::uint32_t u = 0; u < edges.numIds(); ++u)
    for (std::size_t e = edges.begin(u); e < edges.end(u); ++e) {
      if (e + 1 < edges.end(u) && edges.to(e) == edges.to(e + 1))
        return false; // the same directed edge twice
      const std::size_t twin = edges.find(edges.to(e), u);
      if (twin == DirectedEdges::kNone)
        return false;
      nbr_[edges.triangle(e)][edges.corner(e)] = edges.triangle(twin);
    }
  return true;
}

int
Surface::edgeIndex(std::uint32_t t, std::uint32_t u, std::uint32_t v) const
{
  for (int e = 0; e < 3; ++e)
    if (tri_[t][e] == u && tri_[t][(e + 1) % 3] == v)
      return e;
  return -1;
}

bool
Surface::hasEdge(std::uint32_t u, std::uint32_t v) const
{
  if (!onSurface(u))
    return false;
  bool found = false;
  forEachAround(u, [&](std::uint32_t t) {
    found = found || tri_[t][0] == v || tri_[t][1] == v || tri_[t][2] == v;
  });
  return found;
}

std::uint32_t
Surface::append(const Triangle& t)
{
  tri_.push_back(t);
  nbr_.push_back({kNone, kNone, kNone});
  alive_.push_back(1);
  ++alive_count_;
  return std::uint32_t(tri_.size() - 1);
}

void
Surface::kill(std::uint32_t t)
{
  alive_[t] = 0;
  --alive_count_;
}

void
Surface::relink(std::uint32_t outside_tri, std::uint32_t u, std::uint32_t v, std::uint32_t t)
{
  nbr_[outside_tri][edgeIndex(outside_tri, v, u)] = t;
}

std::array<std::uint32_t, 3>
Surface::carveOneFace(std::uint32_t t, std::uint32_t d)
{
  const Triangle old = tri_[t];
  const std::array<std::uint32_t, 3> out = nbr_[t];
  const std::uint32_t a = old[0], b = old[1], c = old[2];
  kill(t);
  const std::uint32_t t1 = append({a, b, d}), t2 = append({b, c, d}), t3 = append({c, a, d});
  nbr_[t1] = {out[0], t2, t3};
  nbr_[t2] = {out[1], t3, t1};
  nbr_[t3] = {out[2], t1, t2};
  relink(out[0], a, b, t1);
  relink(out[1], b, c, t2);
  relink(out[2], c, a, t3);
  around_[a] = t1;
  around_[b] = t2;
  around_[c] = t3;
  around_[d] = t1;
  return {t1, t2, t3};
}

std::array<std::uint32_t, 2>
Surface::carveTwoFace(std::uint32_t t, int e)
{
  const std::uint32_t g = nbr_[t][e];
  const std::uint32_t a = tri_[t][e], b = tri_[t][(e + 1) % 3], c = tri_[t][(e + 2) % 3];
  const int ge = edgeIndex(g, b, a);
  const std::uint32_t d = tri_[g][(ge + 2) % 3];
  const std::uint32_t nb_bc = nbr_[t][(e + 1) % 3], nb_ca = nbr_[t][(e + 2) % 3];
  const std::uint32_t nb_ad = nbr_[g][(ge + 1) % 3], nb_db = nbr_[g][(ge + 2) % 3];
  kill(t);
  kill(g);
  const std::uint32_t n1 = append({b, c, d}), n2 = append({c, a, d});
  nbr_[n1] = {nb_bc, n2, nb_db};
  nbr_[n2] = {nb_ca, nb_ad, n1};
  relink(nb_bc, b, c, n1);
  relink(nb_db, d, b, n1);
  relink(nb_ca, c, a, n2);
  relink(nb_ad, a, d, n2);
  around_[a] = n2;
  around_[b] = n1;
  around_[c] = n1;
  around_[d] = n1;
  return {n1, n2};
}

std::vector<Surface::Triangle>
Surface::triangles() const
{
  std::vector<Triangle> out;
  out.reserve(alive_count_);
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (alive_[t])
      out.push_back(tri_[t]);
  return out;
}

} // namespace detail
} // namespace pcl_gamma
