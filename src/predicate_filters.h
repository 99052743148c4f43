/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The floating-point filters of the predicates, inline so that the Delaunay
// code calls them without a function call. Each evaluates a determinant in
// Shewchuk's sign convention (translated so that the last point is the
// origin) and returns its sign, or kUndecided when the error bound does not
// separate it from zero. Valid for moderate coordinates only (see
// predicates_internal.h). Every file that includes this must be compiled with
// -ffp-contract=off (CMakeLists.txt sets it for the whole library).

#include <cmath>

namespace pcl_gamma
{
namespace predicates
{
namespace filters
{

// Error bounds of the filters: Shewchuk 1997, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", §4.2-4.4
// (ccwerrboundA, o3derrboundA, iccerrboundA, isperrboundA). Each bounds the
// absolute error of the floating-point determinant, evaluated in exactly the
// order used below, by the constant times the permanent (the same expression
// with every term replaced by its absolute value), when no operation
// overflows or underflows. eps = 2^-53, the unit roundoff of round-to-nearest.
inline constexpr double kEps = 0x1p-53;
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
inline constexpr double kIncircleBound = (10.0 + 96.0 * kEps) * kEps;
inline constexpr double kInsphereBound = (16.0 + 224.0 * kEps) * kEps;

// Filter result meaning "could not decide".
inline constexpr int kUndecided = 2;

inline int
signOf(double x)
{
  return (x > 0.0) - (x < 0.0);
}

inline int
orient2dFilter(const double* a, const double* b, const double* c)
{
  const double detleft = (a[0] - c[0]) * (b[1] - c[1]);
  const double detright = (a[1] - c[1]) * (b[0] - c[0]);
  const double det = detleft - detright;
  const double errbound = kOrient2dBound * (std::fabs(detleft) + std::fabs(detright));
  if (det > errbound || -det > errbound)
    return signOf(det);
  return kUndecided;
}

inline int
orient3dFilter(const double* a, const double* b, const double* c, const double* d)
{
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det =
      adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const double errbound = kOrient3dBound * permanent;
  if (det > errbound || -det > errbound)
    return signOf(det);
  return kUndecided;
}

inline int
incircleFilter(const double* a, const double* b, const double* c, const double* d)
{
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
      alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double errbound = kIncircleBound * permanent;
  if (det > errbound || -det > errbound)
    return signOf(det);
  return kUndecided;
}

inline int
insphereFilter(const double* a, const double* b, const double* c, const double* d,
               const double* e)
{
  const double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  const double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  const double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];

  const double aexbey = aex * bey, bexaey = bex * aey;
  const double bexcey = bex * cey, cexbey = cex * bey;
  const double cexdey = cex * dey, dexcey = dex * cey;
  const double dexaey = dex * aey, aexdey = aex * dey;
  const double aexcey = aex * cey, cexaey = cex * aey;
  const double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;

  const double abc = aez * bc - bez * ac + cez * ab;
  const double bcd = bez * cd - cez * bd + dez * bc;
  const double cda = cez * da + dez * ac + aez * cd;
  const double dab = dez * ab + aez * bd + bez * da;

  const double alift = aex * aex + aey * aey + aez * aez;
  const double blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez;
  const double dlift = dex * dex + dey * dey + dez * dez;

  const double det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);

  const double az = std::fabs(aez), bz = std::fabs(bez), cz = std::fabs(cez),
               dz = std::fabs(dez);
  const double pab = std::fabs(aexbey) + std::fabs(bexaey);
  const double pbc = std::fabs(bexcey) + std::fabs(cexbey);
  const double pcd = std::fabs(cexdey) + std::fabs(dexcey);
  const double pda = std::fabs(dexaey) + std::fabs(aexdey);
  const double pac = std::fabs(aexcey) + std::fabs(cexaey);
  const double pbd = std::fabs(bexdey) + std::fabs(dexbey);
  const double permanent = (pcd * bz + pbd * cz + pbc * dz) * alift +
                           (pda * cz + pac * dz + pcd * az) * blift +
                           (pab * dz + pbd * az + pda * bz) * clift +
                           (pbc * az + pac * bz + pab * cz) * dlift;
  const double errbound = kInsphereBound * permanent;
  if (det > errbound || -det > errbound)
    return signOf(det);
  return kUndecided;
}

} // namespace filters
} // namespace predicates
} // namespace pcl_gamma
