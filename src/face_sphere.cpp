/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The determinant of a nearly flat cell, for cellCircumsphere().

#include "face_sphere.h"

#include "predicates_dd.h"

namespace pcl_gamma
{
namespace detail
{

double
cellDeterminantDW(const double* a, const double* b, const double* c, const double* d, int k)
{
  using predicates::dd::DW;
  DW x[3][3];
  const double* p[3] = {b, c, d};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      x[i][j] = predicates::dd::difference(p[i][j], a[j]); // exact
      x[i][j].hi = timesPow2(x[i][j].hi, -k);
      x[i][j].lo = timesPow2(x[i][j].lo, -k);
    }
  const DW det = x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) -
                 x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
                 x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0]);
  return det.hi + det.lo;
}

} // namespace detail
} // namespace pcl_gamma
