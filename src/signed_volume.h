/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl_gamma
{
namespace detail
{

/** Six times the signed volume of tetrahedron oabc, det[a-o; b-o; c-o], in
 * long double: the cube of coordinates near 1e+-150 leaves double's range.
 * For volumes, not decisions (orient3d is the exact sign). */
inline long double
sixSignedVolume(const double* o, const double* a, const double* b, const double* c)
{
  long double e[3][3];
  const double* p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      e[i][j] = static_cast<long double>(p[i][j]) - o[j];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

} // namespace detail
} // namespace pcl_gamma
