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
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// orient3d and insphere: (7 + 56u)u and (16 + 224u)u for a floating-point
// type F with unit roundoff u. The analysis holds for any binary format, so
// these filters also run in x87 extended precision (u = 2^-64) as a second
// stage.
struct BoundCoefficients
{
  double a, b; // bound = (a + b u) u
};
inline constexpr BoundCoefficients kOrient3dBoundBase{7.0, 56.0};
inline constexpr BoundCoefficients kInsphereBoundBase{16.0, 224.0};
// incircle (Shewchuk's iccerrboundA): (10 + 96u)u, also used in x87 precision.
inline constexpr BoundCoefficients kIncircleBoundBase{10.0, 96.0};

template <class F>
inline F
filterBound(BoundCoefficients k)
{
  const F u = std::numeric_limits<F>::epsilon() / 2;
  return (F(k.a) + F(k.b) * u) * u;
}

/** Is long double more precise than double here (x87 extended on x86)? */
inline constexpr bool kExtendedLongDouble = std::numeric_limits<long double>::digits > 53;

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

template <class F>
inline int
orient3dFilterT(const double* a, const double* b, const double* c, const double* d)
{
  const F adx = F(a[0]) - F(d[0]), bdx = F(b[0]) - F(d[0]), cdx = F(c[0]) - F(d[0]);
  const F ady = F(a[1]) - F(d[1]), bdy = F(b[1]) - F(d[1]), cdy = F(c[1]) - F(d[1]);
  const F adz = F(a[2]) - F(d[2]), bdz = F(b[2]) - F(d[2]), cdz = F(c[2]) - F(d[2]);
  const F bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const F cdxady = cdx * ady, adxcdy = adx * cdy;
  const F adxbdy = adx * bdy, bdxady = bdx * ady;
  const F det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const F permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                      (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                      (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  const F errbound = filterBound<F>(kOrient3dBoundBase) * permanent;
  if (det > errbound || -det > errbound)
    return det > F(0) ? 1 : -1;
  return kUndecided;
}

/** The filter in double. */
inline int
orient3dFilter(const double* a, const double* b, const double* c, const double* d)
{
  return orient3dFilterT<double>(a, b, c, d);
}

template <class F>
inline int
incircleFilterT(const double* a, const double* b, const double* c, const double* d)
{
  const F adx = F(a[0]) - F(d[0]), bdx = F(b[0]) - F(d[0]), cdx = F(c[0]) - F(d[0]);
  const F ady = F(a[1]) - F(d[1]), bdy = F(b[1]) - F(d[1]), cdy = F(c[1]) - F(d[1]);
  const F bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const F cdxady = cdx * ady, adxcdy = adx * cdy;
  const F adxbdy = adx * bdy, bdxady = bdx * ady;
  const F alift = adx * adx + ady * ady;
  const F blift = bdx * bdx + bdy * bdy;
  const F clift = cdx * cdx + cdy * cdy;
  const F det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const F permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                      (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                      (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const F errbound = filterBound<F>(kIncircleBoundBase) * permanent;
  if (det > errbound || -det > errbound)
    return det > F(0) ? 1 : -1;
  return kUndecided;
}

/** The filter in double. */
inline int
incircleFilter(const double* a, const double* b, const double* c, const double* d)
{
  return incircleFilterT<double>(a, b, c, d);
}

/** The lifts x^2 + y^2 + z^2 of the four differences. */
template <class F>
inline void
insphereLifts(const F (&x)[4], const F (&y)[4], const F (&z)[4], F (&lift)[4])
{
  for (int i = 0; i < 4; ++i)
    lift[i] = x[i] * x[i] + y[i] * y[i] + z[i] * z[i];
}

/** The insphere determinant from the differences (a - e, b - e, c - e,
 * d - e) in each coordinate and their lifts, in Shewchuk's order of
 * operations, which the filters' error bounds are worked out for. */
template <class F>
inline F
insphereDeterminant(const F (&x)[4], const F (&y)[4], const F (&z)[4], const F (&lift)[4])
{
  const F ab = x[0] * y[1] - x[1] * y[0], bc = x[1] * y[2] - x[2] * y[1];
  const F cd = x[2] * y[3] - x[3] * y[2], da = x[3] * y[0] - x[0] * y[3];
  const F ac = x[0] * y[2] - x[2] * y[0], bd = x[1] * y[3] - x[3] * y[1];
  const F abc = z[0] * bc - z[1] * ac + z[2] * ab;
  const F bcd = z[1] * cd - z[2] * bd + z[3] * bc;
  const F cda = z[2] * da + z[3] * ac + z[0] * cd;
  const F dab = z[3] * ab + z[0] * bd + z[1] * da;
  return (lift[3] * abc - lift[2] * dab) + (lift[1] * cda - lift[0] * bcd);
}

template <class F>
inline int
insphereFilterT(const double* a, const double* b, const double* c, const double* d, const double* e)
{
  const double* p[4] = {a, b, c, d};
  F x[4], y[4], z[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = F(p[i][0]) - F(e[0]);
    y[i] = F(p[i][1]) - F(e[1]);
    z[i] = F(p[i][2]) - F(e[2]);
  }
  F lift[4];
  insphereLifts(x, y, z, lift);
  const F det = insphereDeterminant(x, y, z, lift);

  // The permanent: the determinant's expansion with each product replaced by
  // its absolute value.
  auto pair = [&](int i, int j) { return std::fabs(x[i] * y[j]) + std::fabs(x[j] * y[i]); };
  const F pab = pair(0, 1), pbc = pair(1, 2), pcd = pair(2, 3);
  const F pda = pair(3, 0), pac = pair(0, 2), pbd = pair(1, 3);
  const F az = std::fabs(z[0]), bz = std::fabs(z[1]), cz = std::fabs(z[2]), dz = std::fabs(z[3]);
  const F permanent =
      (pcd * bz + pbd * cz + pbc * dz) * lift[0] + (pda * cz + pac * dz + pcd * az) * lift[1] +
      (pab * dz + pbd * az + pda * bz) * lift[2] + (pbc * az + pac * bz + pab * cz) * lift[3];
  const F errbound = filterBound<F>(kInsphereBoundBase) * permanent;
  if (det > errbound || -det > errbound)
    return det > F(0) ? 1 : -1;
  return kUndecided;
}

/** The filter in double. */
inline int
insphereFilter(const double* a, const double* b, const double* c, const double* d, const double* e)
{
  return insphereFilterT<double>(a, b, c, d, e);
}

// The max-bound filter's constant: 24 times insphere's (16 + 224u)u, with
// room for the roundings of the bound itself (see insphereMaxBoundDeterminantScalar).
inline constexpr double kInsphereMaxBound = 24.0 * (16.0 + 224.0 * kEps) * kEps * (1.0 + 0x1p-40);

/** The max-bound filters' answer from a determinant and its error bound. */
inline int
maxBoundSign(double det, double errbound)
{
  if (std::fabs(det) > errbound) // one branch, taken nearly always
    return det > 0.0 ? 1 : -1;
  return kUndecided;
}

/**
 * The insphere determinant with a cheaper error bound, for the Delaunay build's
 * many conflict tests: the permanent is replaced by an upper bound, 24 L X Y Z,
 * where X, Y, Z are the largest differences in each coordinate and
 * L = X^2 + Y^2 + Z^2. Every term of the permanent is a product of an xy
 * pair, a z and a lift, each at most the same product of these maxima, and
 * rounding is monotone, so the floating-point permanent is at most 24 L X Y Z
 * up to a few roundings, which the factor (1 + 2^-40) covers. The sign of
 * the determinant is certain when its magnitude exceeds \a errbound.
 */
inline double
insphereMaxBoundDeterminantScalar(const double* a,
                                  const double* b,
                                  const double* c,
                                  const double* d,
                                  const double* e,
                                  double& errbound)
{
  const double* p[4] = {a, b, c, d};
  double x[4], y[4], z[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i][0] - e[0];
    y[i] = p[i][1] - e[1];
    z[i] = p[i][2] - e[2];
  }
  double lifts[4];
  insphereLifts(x, y, z, lifts);
  const double det = insphereDeterminant(x, y, z, lifts);
  auto largest = [](const double(&v)[4]) {
    double m = 0.0;
    for (const double u : v)
      m = std::fabs(u) > m ? std::fabs(u) : m;
    return m;
  };
  const double mx = largest(x), my = largest(y), mz = largest(z);
  const double lift = mx * mx + my * my + mz * mz;
  errbound = kInsphereMaxBound * ((mx * my * mz) * lift);
  return det;
}

/** The insphere filter with the max bound: it decides less often than
 * insphereFilter() on near-degenerate input, never differently. */
inline int
insphereFilterMaxBoundScalar(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  double errbound;
  const double det = insphereMaxBoundDeterminantScalar(a, b, c, d, e, errbound);
  return maxBoundSign(det, errbound);
}

/** insphereMaxBoundDeterminantScalar() two lanes at a time where there is
 * SSE2: each lane does exactly the scalar version's operations in its order,
 * so the two give the same value (test_predicate_stages checks it). Callers
 * may take the sign as data rather than branch on it. */
inline double
insphereMaxBoundDeterminant(const double* a,
                            const double* b,
                            const double* c,
                            const double* d,
                            const double* e,
                            double& errbound)
{
#if defined(__SSE2__)
  // Rows a, b (lanes 0, 1) and c, d, one register per coordinate.
  const __m128d x0 = _mm_sub_pd(_mm_set_pd(b[0], a[0]), _mm_set1_pd(e[0]));
  const __m128d x1 = _mm_sub_pd(_mm_set_pd(d[0], c[0]), _mm_set1_pd(e[0]));
  const __m128d y0 = _mm_sub_pd(_mm_set_pd(b[1], a[1]), _mm_set1_pd(e[1]));
  const __m128d y1 = _mm_sub_pd(_mm_set_pd(d[1], c[1]), _mm_set1_pd(e[1]));
  const __m128d z0 = _mm_sub_pd(_mm_set_pd(b[2], a[2]), _mm_set1_pd(e[2]));
  const __m128d z1 = _mm_sub_pd(_mm_set_pd(d[2], c[2]), _mm_set1_pd(e[2]));
  auto swap = [](__m128d v) { return _mm_shuffle_pd(v, v, 1); };
  const __m128d xl = _mm_unpacklo_pd(x0, x1), xh = _mm_unpackhi_pd(x0, x1); // (a, c), (b, d)
  const __m128d yl = _mm_unpacklo_pd(y0, y1), yh = _mm_unpackhi_pd(y0, y1);
  // (ab, cd), (bc, da), (ac, bd)
  const __m128d abcd = _mm_sub_pd(_mm_mul_pd(xl, yh), _mm_mul_pd(xh, yl));
  const __m128d bcda = _mm_sub_pd(_mm_mul_pd(xh, swap(yl)), _mm_mul_pd(swap(xl), yh));
  const __m128d acbd = _mm_sub_pd(_mm_mul_pd(x0, y1), _mm_mul_pd(x1, y0));
  // (abc, bcd) = (aez, bez) (bc, cd) - (bez, cez) (ac, bd) + (cez, dez) (ab, bc)
  const __m128d t1 = _mm_add_pd(_mm_sub_pd(_mm_mul_pd(z0, _mm_shuffle_pd(bcda, abcd, 2)),
                                           _mm_mul_pd(_mm_shuffle_pd(z0, z1, 1), acbd)),
                                _mm_mul_pd(z1, _mm_unpacklo_pd(abcd, bcda)));
  // (cda, dab) = (cez, dez) (da, ab) + (dez, aez) (ac, bd) + (aez, bez) (cd, da)
  const __m128d t2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(z1, _mm_shuffle_pd(bcda, abcd, 1)),
                                           _mm_mul_pd(_mm_shuffle_pd(z1, z0, 1), acbd)),
                                _mm_mul_pd(z0, _mm_unpackhi_pd(abcd, bcda)));
  const __m128d l01 =
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(x0, x0), _mm_mul_pd(y0, y0)), _mm_mul_pd(z0, z0));
  const __m128d l23 =
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(x1, x1), _mm_mul_pd(y1, y1)), _mm_mul_pd(z1, z1));
  // (dlift abc - clift dab, blift cda - alift bcd), then the sum of the two.
  const __m128d u = _mm_sub_pd(_mm_mul_pd(_mm_unpackhi_pd(l23, l01), _mm_unpacklo_pd(t1, t2)),
                               _mm_mul_pd(_mm_unpacklo_pd(l23, l01), _mm_unpackhi_pd(t2, t1)));
  const double det = _mm_cvtsd_f64(_mm_add_sd(u, swap(u)));

  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d mx = _mm_max_pd(_mm_andnot_pd(sign, x0), _mm_andnot_pd(sign, x1));
  const __m128d my = _mm_max_pd(_mm_andnot_pd(sign, y0), _mm_andnot_pd(sign, y1));
  const __m128d mz = _mm_max_pd(_mm_andnot_pd(sign, z0), _mm_andnot_pd(sign, z1));
  const double x = _mm_cvtsd_f64(_mm_max_sd(mx, swap(mx)));
  const double y = _mm_cvtsd_f64(_mm_max_sd(my, swap(my)));
  const double z = _mm_cvtsd_f64(_mm_max_sd(mz, swap(mz)));
  const double lift = x * x + y * y + z * z;
  errbound = kInsphereMaxBound * ((x * y * z) * lift);
  return det;
#else
  return insphereMaxBoundDeterminantScalar(a, b, c, d, e, errbound);
#endif
}

/** insphereFilterMaxBoundScalar()'s answer, two lanes at a time. */
inline int
insphereFilterMaxBound(
    const double* a, const double* b, const double* c, const double* d, const double* e)
{
  double errbound;
  const double det = insphereMaxBoundDeterminant(a, b, c, d, e, errbound);
  return maxBoundSign(det, errbound);
}

} // namespace filters
} // namespace predicates
} // namespace pcl_gamma
