/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The gamma-indicator, the paper's greedy key (DESIGN §1.2), from the
// circumsphere of the cell seen from its face (face_sphere.h).

#include "face_sphere.h"

#include <pcl_gamma/constriction.h>

#include <cmath>

namespace pcl_gamma
{

double
gammaIndicator(const double* a, const double* b, const double* c, const double* d)
{
  const detail::FaceSphere f = detail::faceSphere(a, b, c, d);
  if (!f.valid)
    return 0.0; // no circle, no ranking information
  // With h = q / (2t) and R^2 = r^2 + h^2:
  //   r / R = r / sqrt(r^2 + h^2) = 2 r t / sqrt(4 r^2 t^2 + q^2).
  const double rt2 = 2.0 * std::sqrt(f.r2) * f.t;
  const double denom = std::sqrt(rt2 * rt2 + f.q * f.q);
  if (!(denom > 0.0))
    return 0.0; // d on the circumcircle of abc, in its plane
  const double magnitude = 1.0 - rt2 / denom;
  return f.q > 0.0 ? magnitude : (f.q < 0.0 ? -magnitude : 0.0);
}

} // namespace pcl_gamma
