/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Exact predicates (DESIGN §2). Three stages, tried in order:
//  1. a floating-point filter with a proven error bound;
//  2. expansion arithmetic on the exact coordinate differences;
//  3. big integers, for inputs outside the range where 1 and 2 are valid.
//
// Internally every determinant is written as in Shewchuk (1997), translated
// so that the last point is the origin; the public sign conventions
// (predicates.h) are obtained by negating orient3d and insphere.
//
// Compile with -ffp-contract=off (see CMakeLists.txt).

#include "exact_integers.h"
#include "expansion.h"
#include "predicates_dd.h"
#include "predicates_internal.h"

#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcl_gamma
{
namespace predicates
{
namespace
{

using detail::isModerate;
using pcl_gamma::detail::BigInt;
using pcl_gamma::detail::Expansion;
using pcl_gamma::detail::toBigIntDifferences;

using filters::kUndecided;
using filters::signOf;

template <int N>
inline int
signOf(const Expansion<N>& x)
{
  return x.sign();
}
inline int
signOf(const BigInt& x)
{
  return x.sign();
}

// ---------------------------------------------------------------------------
// The determinants, generic in the number type. Arguments are coordinate
// differences to the last point. Used with Expansion<1> (exact differences),
// Expansion<2> (differences with a rounding tail) and BigInt.

template <class T>
auto
orient2dDet(const T& adx, const T& ady, const T& bdx, const T& bdy)
{
  return adx * bdy - ady * bdx;
}

template <class T>
auto
orient3dDet(const T* a, const T* b, const T* c)
{
  return a[2] * (b[0] * c[1] - c[0] * b[1]) + b[2] * (c[0] * a[1] - a[0] * c[1]) +
         c[2] * (a[0] * b[1] - b[0] * a[1]);
}

// lift of each row given separately: 2D incircle uses u^2 + v^2, the co-planar
// 3D incircle uses the full squared distance.
template <class T, class L>
auto
incircleDet(const T* a, const T* b, const T* c, const L& alift, const L& blift, const L& clift)
{
  return alift * (b[0] * c[1] - c[0] * b[1]) + blift * (c[0] * a[1] - a[0] * c[1]) +
         clift * (a[0] * b[1] - b[0] * a[1]);
}

template <class T>
auto
insphereDet(const T* a, const T* b, const T* c, const T* d)
{
  const auto ab = a[0] * b[1] - b[0] * a[1];
  const auto bc = b[0] * c[1] - c[0] * b[1];
  const auto cd = c[0] * d[1] - d[0] * c[1];
  const auto da = d[0] * a[1] - a[0] * d[1];
  const auto ac = a[0] * c[1] - c[0] * a[1];
  const auto bd = b[0] * d[1] - d[0] * b[1];
  const auto abc = a[2] * bc - b[2] * ac + c[2] * ab;
  const auto bcd = b[2] * cd - c[2] * bd + d[2] * bc;
  const auto cda = c[2] * da + d[2] * ac + a[2] * cd;
  const auto dab = d[2] * ab + a[2] * bd + b[2] * da;
  const auto alift = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  const auto blift = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  const auto clift = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
  const auto dlift = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  return (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
}

// ---------------------------------------------------------------------------
// Exact differences.

/** dst[k][j] = pts[k][j] - pivot[j] as 2-component expansions; returns true
 * when every difference is exact in one double (the tail is zero). */
template <int K, int Dim>
bool
differences(const double* const (&pts)[K],
            const double* pivot,
            double (&head)[K][Dim],
            double (&tail)[K][Dim])
{
  bool exact = true;
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j) {
      pcl_gamma::detail::twoSum(pts[k][j], -pivot[j], head[k][j], tail[k][j]);
      exact &= tail[k][j] == 0.0;
    }
  return exact;
}

/** True when the exact differences h are integer multiples of one power of
 * two q with every |h| / q < bound. For bounds chosen per determinant (see the
 * callers) every intermediate value is then an integer multiple of a power of
 * q below 2^53, so plain double evaluation is exact: the common case of
 * lattice input (grids, voxel centres) that ties exactly. */
template <int K, int Dim>
bool
smallLattice(const double (&h)[K][Dim], double bound)
{
  double m = 0.0;
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j)
      m = std::max(m, std::fabs(h[k][j]));
  if (m == 0.0)
    return true;
  int e;
  std::frexp(m, &e);                          // m < 2^e
  const double inv_q = std::ldexp(bound, -e); // 1/q = bound / 2^e, a power of two
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j) {
      const double x = h[k][j] * inv_q; // exact: scaling by a power of two
      if (std::trunc(x) != x)
        return false;
    }
  return true;
}

// Bounds for smallLattice: with |differences| < B (integers), the largest
// partial sum of each determinant as written below is at most
// orient2d 2B^2, orient3d 6B^3, incircle 12B^4, co-planar incircle 18B^4,
// insphere 72B^5; each stays below 2^53 with these B.
constexpr double kLatticeOrient2d = 0x1p25;
constexpr double kLatticeOrient3d = 0x1p16;
constexpr double kLatticeIncircle = 0x1p12;
constexpr double kLatticeInsphere = 0x1p9;

template <int K, int Dim>
void
toExpansion1(const double (&head)[K][Dim], Expansion<1> (&out)[K][Dim])
{
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j)
      out[k][j] = Expansion<1>(head[k][j]);
}

template <int K, int Dim>
void
toExpansion2(const double (&head)[K][Dim],
             const double (&tail)[K][Dim],
             Expansion<2> (&out)[K][Dim])
{
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j) {
      Expansion<2>& e = out[k][j];
      e.n = 0;
      if (tail[k][j] != 0.0)
        e.c[e.n++] = tail[k][j];
      if (head[k][j] != 0.0)
        e.c[e.n++] = head[k][j];
    }
}

template <int K, int Dim>
bool
allModeratePoints(const double* const (&pts)[K], const double* pivot)
{
  bool ok = true;
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < Dim; ++j)
      ok &= isModerate(pts[k][j]);
  for (int j = 0; j < Dim; ++j)
    ok &= isModerate(pivot[j]);
  return ok;
}

// ---------------------------------------------------------------------------
// Exact stages, in Shewchuk's sign convention.

int
orient2dExactRaw(const double* a, const double* b, const double* c, ExactMethod m)
{
  const double* const pts[2] = {a, b};
  if (m == ExactMethod::Expansion && allModeratePoints<2, 2>(pts, c)) {
    double h[2][2], t[2][2];
    if (differences(pts, c, h, t)) {
      if (smallLattice(h, kLatticeOrient2d))
        return signOf(orient2dDet(h[0][0], h[0][1], h[1][0], h[1][1]));
      Expansion<1> e[2][2];
      toExpansion1(h, e);
      return signOf(orient2dDet(e[0][0], e[0][1], e[1][0], e[1][1]));
    }
    Expansion<2> e[2][2];
    toExpansion2(h, t, e);
    return signOf(orient2dDet(e[0][0], e[0][1], e[1][0], e[1][1]));
  }
  BigInt d[2][2];
  toBigIntDifferences(pts, c, d);
  return signOf(orient2dDet(d[0][0], d[0][1], d[1][0], d[1][1]));
}

int
orient3dExactRaw(const double* a, const double* b, const double* c, const double* d, ExactMethod m)
{
  const double* const pts[3] = {a, b, c};
  if (m == ExactMethod::Expansion && allModeratePoints<3, 3>(pts, d)) {
    double h[3][3], t[3][3];
    if (differences(pts, d, h, t)) {
      if (smallLattice(h, kLatticeOrient3d))
        return signOf(orient3dDet(h[0], h[1], h[2]));
      Expansion<1> e[3][3];
      toExpansion1(h, e);
      return signOf(orient3dDet(e[0], e[1], e[2]));
    }
    Expansion<2> e[3][3];
    toExpansion2(h, t, e);
    return signOf(orient3dDet(e[0], e[1], e[2]));
  }
  BigInt x[3][3];
  toBigIntDifferences(pts, d, x);
  return signOf(orient3dDet(x[0], x[1], x[2]));
}

template <class T>
int
incircleSign(const T (&x)[3][2])
{
  const auto la = x[0][0] * x[0][0] + x[0][1] * x[0][1];
  const auto lb = x[1][0] * x[1][0] + x[1][1] * x[1][1];
  const auto lc = x[2][0] * x[2][0] + x[2][1] * x[2][1];
  return signOf(incircleDet(x[0], x[1], x[2], la, lb, lc));
}

int
incircleExactRaw(const double* a, const double* b, const double* c, const double* d, ExactMethod m)
{
  const double* const pts[3] = {a, b, c};
  if (m == ExactMethod::Expansion && allModeratePoints<3, 2>(pts, d)) {
    double h[3][2], t[3][2];
    if (differences(pts, d, h, t)) {
      if (smallLattice(h, kLatticeIncircle))
        return incircleSign(h);
      Expansion<1> e[3][2];
      toExpansion1(h, e);
      return incircleSign(e);
    }
    Expansion<2> e[3][2];
    toExpansion2(h, t, e);
    return incircleSign(e);
  }
  BigInt x[3][2];
  toBigIntDifferences(pts, d, x);
  return incircleSign(x);
}

int
insphereExactRaw(const double* a,
                 const double* b,
                 const double* c,
                 const double* d,
                 const double* e,
                 ExactMethod m)
{
  const double* const pts[4] = {a, b, c, d};
  if (m == ExactMethod::Expansion && allModeratePoints<4, 3>(pts, e)) {
    double h[4][3], t[4][3];
    // With rounding tails the worst-case expansion would need ~300 KB of
    // stack; such inputs (rare: filter failed and differences inexact) use
    // big integers instead.
    if (differences(pts, e, h, t)) {
      if (smallLattice(h, kLatticeInsphere))
        return signOf(insphereDet(h[0], h[1], h[2], h[3]));
      Expansion<1> x[4][3];
      toExpansion1(h, x);
      return signOf(insphereDet(x[0], x[1], x[2], x[3]));
    }
  }
  BigInt x[4][3];
  toBigIntDifferences(pts, e, x);
  return signOf(insphereDet(x[0], x[1], x[2], x[3]));
}

/** Axis to drop so that the projection of triangle abc is not degenerate, and
 * the sign of that projection's orientation; axis -1 when abc is co-linear. */
void
projectionAxis(const double* a, const double* b, const double* c, int& axis, int& sign)
{
  for (int k = 2; k >= 0; --k) {
    const int u = (k + 1) % 3, v = (k + 2) % 3;
    const double pa[2] = {a[u], a[v]}, pb[2] = {b[u], b[v]}, pc[2] = {c[u], c[v]};
    const int s = orient2d(pa, pb, pc);
    if (s != 0) {
      axis = k;
      sign = s;
      return;
    }
  }
  axis = -1;
  sign = 0;
}

template <class T>
int
coplanarIncircleSign(const T (&x)[3][3], int axis)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const T p[3][2] = {{x[0][u], x[0][v]}, {x[1][u], x[1][v]}, {x[2][u], x[2][v]}};
  const auto la = x[0][0] * x[0][0] + x[0][1] * x[0][1] + x[0][2] * x[0][2];
  const auto lb = x[1][0] * x[1][0] + x[1][1] * x[1][1] + x[1][2] * x[1][2];
  const auto lc = x[2][0] * x[2][0] + x[2][1] * x[2][1] + x[2][2] * x[2][2];
  return signOf(incircleDet(p[0], p[1], p[2], la, lb, lc));
}

/** Sign of the projected incircle determinant with the 3D lift (see
 * coplanarIncircle): co-planarity makes it the in-circle test of the plane,
 * up to the orientation of the projection. */
int
coplanarIncircleDetSign(
    const double* a, const double* b, const double* c, const double* d, int axis, ExactMethod m)
{
  const double* const pts[3] = {a, b, c};
  if (m == ExactMethod::Expansion && allModeratePoints<3, 3>(pts, d)) {
    double h[3][3], t[3][3];
    if (differences(pts, d, h, t)) {
      if (smallLattice(h, kLatticeIncircle))
        return coplanarIncircleSign(h, axis);
      Expansion<1> x[3][3];
      toExpansion1(h, x);
      return coplanarIncircleSign(x, axis);
    }
    Expansion<2> x[3][3];
    toExpansion2(h, t, x);
    return coplanarIncircleSign(x, axis);
  }
  BigInt x[3][3];
  toBigIntDifferences(pts, d, x);
  return coplanarIncircleSign(x, axis);
}

} // namespace

// ---------------------------------------------------------------------------
// Exact stages behind the inline filters of predicates_internal.h.

namespace detail
{

// Order after the first filter failed: exact double evaluation for small
// lattices (exact ties are the common failure there), then the double-word
// filter (near ties), then the exact stages.

int
orient3dExactShewchuk(const double* a, const double* b, const double* c, const double* d)
{
  const double* const pts[3] = {a, b, c};
  double h[3][3], t[3][3];
  if (differences(pts, d, h, t) && smallLattice(h, kLatticeOrient3d))
    return signOf(orient3dDet(h[0], h[1], h[2]));
  if (filters::kExtendedLongDouble) {
    const int s = filters::orient3dFilterT<long double>(a, b, c, d);
    if (s != kUndecided)
      return s;
  }
  const int s = dd::orient3dDW(a, b, c, d);
  if (s != dd::kUndecided)
    return s;
  return orient3dExactRaw(a, b, c, d, ExactMethod::Expansion);
}

int
insphereExactShewchuk(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const double* const pts[4] = {a, b, c, d};
  double h[4][3], t[4][3];
  if (differences(pts, e, h, t) && smallLattice(h, kLatticeInsphere))
    return signOf(insphereDet(h[0], h[1], h[2], h[3]));
  if (filters::kExtendedLongDouble) {
    const int s = filters::insphereFilterT<long double>(a, b, c, d, e);
    if (s != kUndecided)
      return s;
  }
  const int s = dd::insphereDW(a, b, c, d, e);
  if (s != dd::kUndecided)
    return s;
  return insphereExactRaw(a, b, c, d, e, ExactMethod::Expansion);
}

} // namespace detail

// ---------------------------------------------------------------------------
// Public predicates. The filters are used only for moderate coordinates (see
// isModerate); otherwise the exact stages decide alone.

int
orient2d(const double* a, const double* b, const double* c)
{
  if (isModerate(a[0]) && isModerate(a[1]) && isModerate(b[0]) && isModerate(b[1]) &&
      isModerate(c[0]) && isModerate(c[1])) {
    const int s = filters::orient2dFilter(a, b, c);
    if (s != kUndecided)
      return s;
  }
  return orient2dExactRaw(a, b, c, ExactMethod::Expansion);
}

int
orient3d(const double* a, const double* b, const double* c, const double* d)
{
  const double* const pts[3] = {a, b, c};
  if (allModeratePoints<3, 3>(pts, d))
    return detail::orient3dModerate(a, b, c, d);
  return -orient3dExactRaw(a, b, c, d, ExactMethod::Expansion);
}

int
incircle(const double* a, const double* b, const double* c, const double* d)
{
  const double* const pts[3] = {a, b, c};
  if (allModeratePoints<3, 2>(pts, d)) {
    const int s = filters::incircleFilter(a, b, c, d);
    if (s != kUndecided)
      return s;
  }
  return incircleExactRaw(a, b, c, d, ExactMethod::Expansion);
}

int
insphere(const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const double* const pts[4] = {a, b, c, d};
  if (allModeratePoints<4, 3>(pts, e))
    return detail::insphereModerate(a, b, c, d, e);
  return -insphereExactRaw(a, b, c, d, e, ExactMethod::Expansion);
}

int
coplanarIncircle(const double* a, const double* b, const double* c, const double* d)
{
  return coplanarIncircleExact(a, b, c, d, ExactMethod::Expansion);
}

bool
collinear3d(const double* a, const double* b, const double* c)
{
  int axis, sign;
  projectionAxis(a, b, c, axis, sign);
  return axis < 0;
}

int
orient2dExact(const double* a, const double* b, const double* c, ExactMethod m)
{
  return orient2dExactRaw(a, b, c, m);
}

int
orient3dExact(const double* a, const double* b, const double* c, const double* d, ExactMethod m)
{
  return -orient3dExactRaw(a, b, c, d, m);
}

int
incircleExact(const double* a, const double* b, const double* c, const double* d, ExactMethod m)
{
  return incircleExactRaw(a, b, c, d, m);
}

int
insphereExact(const double* a,
              const double* b,
              const double* c,
              const double* d,
              const double* e,
              ExactMethod m)
{
  return -insphereExactRaw(a, b, c, d, e, m);
}

int
coplanarIncircleExact(
    const double* a, const double* b, const double* c, const double* d, ExactMethod m)
{
  int axis, sign;
  projectionAxis(a, b, c, axis, sign);
  if (axis < 0)
    return 0;
  return sign * coplanarIncircleDetSign(a, b, c, d, axis, m);
}

// ---------------------------------------------------------------------------
// Symbolic perturbation. The lifted coordinate w_i = |p_i|^2 of point i becomes
// w_i + eps_i, with eps of a larger id infinitely larger than eps of a smaller
// id. The determinant is linear in the lifted column, so a zero determinant
// becomes sum_i eps_i * C_i, C_i the cofactor of w_i; its sign is that of the
// first non-zero C_i in decreasing id order. The cofactors are orientations
// of the other points, with the signs written below (row i of the matrix
// [x y (z) w 1], 1-based: (-1)^(i + column of w)).

namespace
{

/** Is point p lexicographically greater than point q (Dim coordinates)? */
template <int Dim>
bool
lexGreater(const double* p, const double* q)
{
  for (int j = 0; j < Dim; ++j)
    if (p[j] != q[j])
      return p[j] > q[j];
  return false;
}

/** Positions 0..N-1 in decreasing order of the perturbation's priority. */
template <int N, class Greater>
void
byPriority(int (&order)[N], Greater greater)
{
  for (int i = 0; i < N; ++i)
    order[i] = i;
  std::sort(order, order + N, greater);
}

/** The perturbed insphere sign once the exact one is 0 (see above). Points
 * are taken in priority order by repeated selection: the first one usually
 * decides, so a full sort would be wasted. */
template <class Greater>
int
insphereTieBreak(const double* const (&p)[5], Greater greater)
{
  const bool moderate = detail::allModerate(p[0], 3) && detail::allModerate(p[1], 3) &&
                        detail::allModerate(p[2], 3) && detail::allModerate(p[3], 3) &&
                        detail::allModerate(p[4], 3);
  bool used[5] = {false, false, false, false, false};
  for (int round = 0; round < 5; ++round) {
    int i = -1;
    for (int j = 0; j < 5; ++j)
      if (!used[j] && (i < 0 || greater(j, i)))
        i = j;
    used[i] = true;
    const double* q[4];
    int m = 0;
    for (int j = 0; j < 5; ++j)
      if (j != i)
        q[m++] = p[j];
    const int o = moderate ? detail::orient3dModerate(q[0], q[1], q[2], q[3])
                           : orient3d(q[0], q[1], q[2], q[3]);
    // Ours is -det[x y z w 1]; the minor is the Shewchuk orientation, i.e.
    // -orient3d; the cofactor sign is (-1)^(i+1+4). Together: (-1)^(i+1).
    if (o != 0)
      return (i % 2 == 0) ? -o : o;
  }
  return 0;
}

/** The perturbed 2D incircle determinant sign once the exact one is 0, on
 * 2D points. */
template <class Greater>
int
incircleTieBreak(const double* const (&p)[4], Greater greater)
{
  int order[4];
  byPriority(order, greater);
  for (const int i : order) {
    const double* q[3];
    int m = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i)
        q[m++] = p[j];
    const int o = orient2d(q[0], q[1], q[2]);
    // det[x y w 1]: cofactor sign (-1)^(i+1+3), minor = orient2d.
    if (o != 0)
      return (i % 2 == 0) ? o : -o;
  }
  return 0;
}

template <class Greater>
int
coplanarIncirclePerturbedBy(const double* const (&p)[4], Greater greater)
{
  int axis, sign;
  projectionAxis(p[0], p[1], p[2], axis, sign);
  if (axis < 0)
    return 0;
  const int s =
      sign * coplanarIncircleDetSign(p[0], p[1], p[2], p[3], axis, ExactMethod::Expansion);
  if (s != 0)
    return s;
  // The 3D perturbation restricted to the common plane: the 2D rule in the
  // projection, made orientation-independent like coplanarIncircle.
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double q[4][2] = {
      {p[0][u], p[0][v]}, {p[1][u], p[1][v]}, {p[2][u], p[2][v]}, {p[3][u], p[3][v]}};
  const double* const qp[4] = {q[0], q[1], q[2], q[3]};
  return sign * incircleTieBreak(qp, greater);
}

} // namespace

int
inspherePerturbed(const double* a,
                  const double* b,
                  const double* c,
                  const double* d,
                  const double* e,
                  std::uint32_t ia,
                  std::uint32_t ib,
                  std::uint32_t ic,
                  std::uint32_t id,
                  std::uint32_t ie)
{
  const int s = insphere(a, b, c, d, e);
  if (s != 0)
    return s;
  const double* const p[5] = {a, b, c, d, e};
  const std::uint32_t ids[5] = {ia, ib, ic, id, ie};
  return insphereTieBreak(p, [&](int x, int y) { return ids[x] > ids[y]; });
}

int
inspherePerturbedLex(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const int s = insphere(a, b, c, d, e);
  if (s != 0)
    return s;
  return detail::insphereTieBreakLex(a, b, c, d, e);
}

int
detail::insphereTieBreakLex(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const double* const p[5] = {a, b, c, d, e};
  return insphereTieBreak(p, [&](int x, int y) { return lexGreater<3>(p[x], p[y]); });
}

int
incirclePerturbed(const double* a,
                  const double* b,
                  const double* c,
                  const double* d,
                  std::uint32_t ia,
                  std::uint32_t ib,
                  std::uint32_t ic,
                  std::uint32_t id)
{
  const int s = incircle(a, b, c, d);
  if (s != 0)
    return s;
  const double* const p[4] = {a, b, c, d};
  const std::uint32_t ids[4] = {ia, ib, ic, id};
  return incircleTieBreak(p, [&](int x, int y) { return ids[x] > ids[y]; });
}

int
incirclePerturbedLex(const double* a, const double* b, const double* c, const double* d)
{
  const int s = incircle(a, b, c, d);
  if (s != 0)
    return s;
  const double* const p[4] = {a, b, c, d};
  return incircleTieBreak(p, [&](int x, int y) { return lexGreater<2>(p[x], p[y]); });
}

int
coplanarIncirclePerturbed(const double* a,
                          const double* b,
                          const double* c,
                          const double* d,
                          std::uint32_t ia,
                          std::uint32_t ib,
                          std::uint32_t ic,
                          std::uint32_t id)
{
  const double* const p[4] = {a, b, c, d};
  const std::uint32_t ids[4] = {ia, ib, ic, id};
  return coplanarIncirclePerturbedBy(p, [&](int x, int y) { return ids[x] > ids[y]; });
}

int
coplanarIncirclePerturbedLex(const double* a, const double* b, const double* c, const double* d)
{
  const double* const p[4] = {a, b, c, d};
  return coplanarIncirclePerturbedBy(p, [&](int x, int y) { return lexGreater<3>(p[x], p[y]); });
}

} // namespace predicates
} // namespace pcl_gamma
