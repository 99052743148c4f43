/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "line_crossings.h"

#include <pcl_gamma/predicates.h>

#include <algorithm>

namespace pcl_gamma_test
{

/* Every triangle not incident to the point, after an exact bounding-box
 * test, against the open segment. */
std::vector<std::uint32_t>
countCrossed(const std::vector<double>& xyz,
             const std::vector<double>& viewpoints,
             const std::vector<Triangle>& triangles,
             std::size_t every)
{
  using pcl_gamma::predicates::orient3d;
  const bool one = viewpoints.size() == 3;
  std::vector<std::uint32_t> crossed;
  for (std::size_t i = 0; i < xyz.size() / 3; i += every) {
    const double* p = &xyz[3 * i];
    const double* q = one ? viewpoints.data() : &viewpoints[3 * i];
    for (const auto& t : triangles) {
      if (t[0] == i || t[1] == i || t[2] == i)
        continue;
      const double *a = &xyz[3 * t[0]], *b = &xyz[3 * t[1]], *c = &xyz[3 * t[2]];
      bool apart = false;
      for (int k = 0; k < 3 && !apart; ++k)
        apart = std::max({a[k], b[k], c[k]}) < std::min(p[k], q[k]) ||
                std::min({a[k], b[k], c[k]}) > std::max(p[k], q[k]);
      if (apart)
        continue;
      const int o1 = orient3d(a, b, c, p), o2 = orient3d(a, b, c, q);
      bool crosses = false;
      if (o1 == 0 && o2 == 0)
        crosses = true;
      else if (o1 != 0 && o2 != 0 && o1 != o2) {
        const int e1 = orient3d(p, q, a, b), e2 = orient3d(p, q, b, c), e3 = orient3d(p, q, c, a);
        crosses = (e1 >= 0 && e2 >= 0 && e3 >= 0) || (e1 <= 0 && e2 <= 0 && e3 <= 0);
      }
      if (crosses) {
        crossed.push_back(std::uint32_t(i));
        break;
      }
    }
  }
  return crossed;
}

} // namespace pcl_gamma_test
