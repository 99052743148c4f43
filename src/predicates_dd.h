/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// A second filter between the floating-point filter and the exact stages:
// orient3d and insphere evaluated in double-word ("double-double") arithmetic
// on the exact coordinate differences. Near-degenerate input (points nearly
// co-spherical to the last bit) fails the first filter often; almost all of
// it is decided here at a small fraction of the cost of exact arithmetic.
//
// Error bound. Differences are exact (TwoSum). Each double-word operation has
// a relative error of at most 7u^2 for a product (Joldes, Muller & Popescu
// 2017, "Tight and rigorous error bounds for basic building blocks of
// double-word arithmetic", DWTimesDW1, no FMA) and 3u^2 / (1 - 4u) for a sum
// (AccurateDWPlusDW), u = 2^-53. For an expression tree of + and * whose
// longest path has D operations, the computed value differs from the exact
// one by at most ((1 + 8u^2)^D - 1) times the permanent (the same expression
// on absolute values), i.e. below 8.1 D u^2 P. insphere has D = 8, orient3d
// D = 5. The permanent is computed in double, with a relative error below
// 20u; the bounds below take 128u^2 and 64u^2, more than twice what is
// needed. Valid for moderate coordinates (no overflow or underflow), like the
// first filter. Must be compiled with -ffp-contract=off.

#include "expansion.h"

#include <cmath>

namespace pcl_gamma
{
namespace predicates
{
namespace dd
{

struct DW
{
  double hi, lo;
};

[[gnu::always_inline]] inline DW
difference(double a, double b)
{
  DW r;
  pcl_gamma::detail::twoSum(a, -b, r.hi, r.lo);
  return r;
}

[[gnu::always_inline]] inline DW
operator*(const DW& x, const DW& y)
{
  double ch, cl1;
  pcl_gamma::detail::twoProduct(x.hi, y.hi, ch, cl1);
  const double cl3 = cl1 + (x.hi * y.lo + x.lo * y.hi);
  DW z;
  pcl_gamma::detail::fastTwoSum(ch, cl3, z.hi, z.lo);
  return z;
}

[[gnu::always_inline]] inline DW
operator+(const DW& x, const DW& y)
{
  double sh, sl, th, tl, vh, vl;
  pcl_gamma::detail::twoSum(x.hi, y.hi, sh, sl);
  pcl_gamma::detail::twoSum(x.lo, y.lo, th, tl);
  pcl_gamma::detail::fastTwoSum(sh, sl + th, vh, vl);
  DW z;
  pcl_gamma::detail::fastTwoSum(vh, tl + vl, z.hi, z.lo);
  return z;
}

[[gnu::always_inline]] inline DW
operator-(const DW& x)
{
  return DW{-x.hi, -x.lo};
}

[[gnu::always_inline]] inline DW
operator-(const DW& x, const DW& y)
{
  return x + (-y);
}

inline double
absHi(const DW& x)
{
  return std::fabs(x.hi) + std::fabs(x.lo);
}

constexpr double kU2 = 0x1p-106;
constexpr double kOrient3dBound = 64.0 * kU2;
constexpr double kInsphereBound = 128.0 * kU2;
constexpr int kUndecided = 2;

inline int
decide(const DW& det, double errbound)
{
  // |hi + lo| >= |hi| (1 - u): compare with a margin.
  if (std::fabs(det.hi) * (1.0 - 0x1p-50) > errbound)
    return det.hi > 0.0 ? 1 : -1;
  return kUndecided;
}

/** Shewchuk-convention orient3d (pivot d), or kUndecided. */
inline int
orient3dDW(const double* a, const double* b, const double* c, const double* d)
{
  DW x[3][3];
  const double* p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      x[k][j] = difference(p[k][j], d[j]);
  const DW m0 = x[1][0] * x[2][1] - x[2][0] * x[1][1];
  const DW m1 = x[2][0] * x[0][1] - x[0][0] * x[2][1];
  const DW m2 = x[0][0] * x[1][1] - x[1][0] * x[0][1];
  const DW det = x[0][2] * m0 + x[1][2] * m1 + x[2][2] * m2;
  auto pm = [&](int i, int j) {
    return absHi(x[i][0]) * absHi(x[j][1]) + absHi(x[j][0]) * absHi(x[i][1]);
  };
  const double permanent =
      absHi(x[0][2]) * pm(1, 2) + absHi(x[1][2]) * pm(2, 0) + absHi(x[2][2]) * pm(0, 1);
  return decide(det, kOrient3dBound * permanent);
}

/** Shewchuk-convention insphere (pivot e), or kUndecided. */
inline int
insphereDW(const double* a, const double* b, const double* c, const double* d, const double* e)
{
  DW x[4][3];
  const double* p[4] = {a, b, c, d};
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j)
      x[k][j] = difference(p[k][j], e[j]);
  auto minor2 = [&](int i, int j) { return x[i][0] * x[j][1] - x[j][0] * x[i][1]; };
  const DW ab = minor2(0, 1), bc = minor2(1, 2), cd = minor2(2, 3);
  const DW da = minor2(3, 0), ac = minor2(0, 2), bd = minor2(1, 3);
  const DW abc = x[0][2] * bc - x[1][2] * ac + x[2][2] * ab;
  const DW bcd = x[1][2] * cd - x[2][2] * bd + x[3][2] * bc;
  const DW cda = x[2][2] * da + x[3][2] * ac + x[0][2] * cd;
  const DW dab = x[3][2] * ab + x[0][2] * bd + x[1][2] * da;
  auto lift = [&](int i) { return x[i][0] * x[i][0] + x[i][1] * x[i][1] + x[i][2] * x[i][2]; };
  const DW det = (lift(3) * abc - lift(2) * dab) + (lift(1) * cda - lift(0) * bcd);

  double ax[4][3];
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j)
      ax[k][j] = absHi(x[k][j]);
  auto pm = [&](int i, int j) { return ax[i][0] * ax[j][1] + ax[j][0] * ax[i][1]; };
  auto pl = [&](int i) { return ax[i][0] * ax[i][0] + ax[i][1] * ax[i][1] + ax[i][2] * ax[i][2]; };
  const double pab = pm(0, 1), pbc = pm(1, 2), pcd = pm(2, 3), pda = pm(3, 0), pac = pm(0, 2),
               pbd = pm(1, 3);
  const double pabc = ax[0][2] * pbc + ax[1][2] * pac + ax[2][2] * pab;
  const double pbcd = ax[1][2] * pcd + ax[2][2] * pbd + ax[3][2] * pbc;
  const double pcda = ax[2][2] * pda + ax[3][2] * pac + ax[0][2] * pcd;
  const double pdab = ax[3][2] * pab + ax[0][2] * pbd + ax[1][2] * pda;
  const double permanent = pl(3) * pabc + pl(2) * pdab + pl(1) * pcda + pl(0) * pbcd;
  return decide(det, kInsphereBound * permanent);
}

} // namespace dd
} // namespace predicates
} // namespace pcl_gamma
