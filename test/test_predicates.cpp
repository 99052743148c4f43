/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */

/**
 * \file test_predicates.cpp
 * \brief Tests of the exact geometric predicates against an independent reference.
 *
 * The reference converts every double exactly to a boost::multiprecision::cpp_rational, builds
 * the full (untranslated) matrix and takes the sign of its determinant; it shares no code and
 * no formula with src/predicates.cpp. For speed the bulk of the checks use detSign(): each
 * column is scaled by a power of two that makes it integral (exact, sign-preserving) and
 * fraction-free Gaussian elimination (Bareiss) runs on big integers. Reference.* proves that
 * detSign agrees with fraction-exact rational Gaussian elimination (detGauss) and Laplace
 * expansion (detLaplace), and that the in-sphere signs agree with exact circumcentres.
 * Every predicate is checked in its adaptive form and in both exact stages
 * (ExactMethod::Expansion and ExactMethod::BigInteger). All random inputs use fixed seeds.
 *
 * Sign conventions of the reference (rows of the matrices are the points, in argument order):
 *   orient2d(a,b,c)         = +sign det [x y 1]
 *   orient3d(a,b,c,d)       = -sign det [x y z 1]
 *   incircle(a,b,c,d)       = +sign det [x y w 1],   w = x^2 + y^2
 *   insphere(a,b,c,d,e)     = -sign det [x y z w 1], w = x^2 + y^2 + z^2
 *   coplanarIncircle        = sign det [u v w 1] * orient2d(u,v of a,b,c), where (u,v) is any
 *                             coordinate projection in which abc is not degenerate and w is the
 *                             full 3D |p|^2.
 * Derivation (checked by Reference.SignConventionsOnSimpleExamples):
 *   - det [x y 1]: subtract row a from rows b, c and expand along the last column (entry
 *     (1,3), cofactor sign +) -> det[b-a; c-a]: the header's orient2d.
 *   - det [x y z 1]: same reduction, entry (1,4) has cofactor sign (-1)^(1+4) = -1 ->
 *     -det[b-a; c-a; d-a]. Example: a=0, b=e1, c=e2, d=e3 gives det4 = -1, orient3d = +1.
 *   - incircle: a=(1,0), b=(0,1), c=(-1,0) (orient2d = +2, counter-clockwise), d=(0,0) is
 *     inside the unit circle; det4 [x y w 1] = 2 > 0, so incircle = +sign det4.
 *   - insphere: a=0, b=e1, c=e2, d=e3 (orient3d = +1), e=(1/2,1/2,1/2) is the centre of
 *     their sphere; det5 [x y z w 1] = -3/4 < 0, so insphere = -sign det5.
 * Perturbation (simulation of simplicity on the lifting map): w_i -> w_i + eps_i with the
 * largest id dominant. The determinant is linear in the lifted column, so the perturbed
 * determinant is det + sum_i eps_i C_i (C_i = cofactor of row i's lifted entry) and its sign
 * is sign(det), else the sign of C_i for the largest id with C_i != 0, and so on. The
 * predicate's sign factor (-1 for insphere, orient2d of the projection for coplanar) is
 * applied on top.
 */

#include "cpp_int.h"

#include <pcl_gamma/predicates.h>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{

namespace pr = pcl_gamma::predicates;

using Rational = boost::multiprecision::cpp_rational;
using BigInt = boost::multiprecision::cpp_int;
using RMatrix = std::vector<std::vector<Rational>>;
using Ids = std::vector<std::uint32_t>;
using Rng = std::mt19937_64;

std::size_t g_total_checks = 0;

// ---------------------------------------------------------------------------------------------
// Exact reference
// ---------------------------------------------------------------------------------------------

/** Exact conversion: x = m * 2^e with |m| < 2^53 an integer. */
Rational
toRational(double x)
{
  if (x == 0.0)
    return Rational(0);
  int e = 0;
  const double frac = std::frexp(x, &e); // x = frac * 2^e, 0.5 <= |frac| < 1
  const auto mant = static_cast<std::int64_t>(std::ldexp(frac, 53));
  e -= 53;
  BigInt num = mant < 0 ? BigInt(-mant) : BigInt(mant);
  Rational r;
  if (e >= 0)
    r = Rational(BigInt(num << e));
  else
    r = Rational(num, BigInt(BigInt(1) << -e));
  return mant < 0 ? Rational(-r) : r;
}

int
signOf(const Rational& r)
{
  return r.sign() > 0 ? 1 : (r.sign() < 0 ? -1 : 0);
}

/** Determinant by fraction-exact Gaussian elimination with row exchanges. */
Rational
detGauss(RMatrix m)
{
  const std::size_t n = m.size();
  for (const auto& row : m)
    if (row.size() != n)
      throw std::invalid_argument("detGauss: matrix is not square");
  Rational result = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    while (p < n && m[p][k] == 0)
      ++p;
    if (p == n)
      return Rational(0);
    if (p != k) {
      std::swap(m[p], m[k]);
      result = -result;
    }
    result *= m[k][k];
    for (std::size_t i = k + 1; i < n; ++i) {
      if (m[i][k] == 0)
        continue;
      const Rational f = m[i][k] / m[k][k];
      for (std::size_t j = k + 1; j < n; ++j)
        m[i][j] -= f * m[k][j];
    }
  }
  return result;
}

/**
 * Exact sign of det(m), fast: every column is multiplied by the power of two that makes it
 * integral (all entries are dyadic rationals; a positive factor keeps the sign), then
 * fraction-free Gaussian elimination (Bareiss) runs on big integers. Cross-checked against
 * detGauss and detLaplace in Reference.DeterminantMethodsAndCircumcentreAgree.
 */
int
detSign(const RMatrix& m)
{
  namespace mp = boost::multiprecision;
  const std::size_t n = m.size();
  std::vector<std::vector<BigInt>> a(n, std::vector<BigInt>(n));
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t shift = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (m[i].size() != n)
        throw std::invalid_argument("detSign: matrix is not square");
      const BigInt den = mp::denominator(m[i][j]);
      if ((den & (den - 1)) != 0)
        throw std::invalid_argument("detSign: entry is not a dyadic rational");
      shift = std::max(shift, static_cast<std::size_t>(mp::msb(den)));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const BigInt num = mp::numerator(m[i][j]);
      const std::size_t den_bits = mp::msb(BigInt(mp::denominator(m[i][j])));
      a[i][j] = num < 0 ? BigInt(-(BigInt(-num) << (shift - den_bits)))
                        : BigInt(num << (shift - den_bits));
    }
  }
  int sign = 1;
  BigInt prev = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t p = k;
    while (p < n && a[p][k] == 0)
      ++p;
    if (p == n)
      return 0;
    if (p != k) {
      std::swap(a[p], a[k]);
      sign = -sign;
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j)
        a[i][j] = BigInt(a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev; // exact division
      a[i][k] = 0;
    }
    prev = a[k][k];
  }
  return a[n - 1][n - 1] < 0 ? -sign : sign;
}

RMatrix
minorOf(const RMatrix& m, std::size_t row, std::size_t col)
{
  RMatrix out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (i == row)
      continue;
    std::vector<Rational> r;
    for (std::size_t j = 0; j < m[i].size(); ++j)
      if (j != col)
        r.push_back(m[i][j]);
    out.push_back(std::move(r));
  }
  return out;
}

/** Determinant by Laplace expansion along the first row (used to validate detGauss). */
Rational
detLaplace(const RMatrix& m)
{
  if (m.size() == 1)
    return m[0][0];
  Rational sum = 0;
  for (std::size_t j = 0; j < m.size(); ++j) {
    if (m[0][j] == 0)
      continue;
    const Rational term = m[0][j] * detLaplace(minorOf(m, 0, j));
    if (j % 2 == 0)
      sum += term;
    else
      sum -= term;
  }
  return sum;
}

/** n points of dimension dim, stored contiguously (the layout the predicates expect). */
struct Config
{
  std::size_t dim = 3;
  std::vector<double> c;

  std::size_t
  size() const
  {
    return c.size() / dim;
  }
  const double*
  p(std::size_t i) const
  {
    return c.data() + i * dim;
  }
  double*
  p(std::size_t i)
  {
    return c.data() + i * dim;
  }
  void
  swapPoints(std::size_t i, std::size_t j)
  {
    for (std::size_t k = 0; k < dim; ++k)
      std::swap(c[i * dim + k], c[j * dim + k]);
  }
};

Rational
squaredNorm(const double* p, std::size_t dim)
{
  Rational s = 0;
  for (std::size_t k = 0; k < dim; ++k) {
    const Rational x = toRational(p[k]);
    s += x * x;
  }
  return s;
}

/** Rows [coords (w) 1] of the first dim + 1 (or, lifted, dim + 2) points, untranslated. */
RMatrix
pointMatrix(const Config& cf, bool lifted)
{
  RMatrix m;
  const std::size_t n = cf.dim + (lifted ? 2 : 1);
  if (cf.size() < n)
    throw std::invalid_argument("pointMatrix: too few points");
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Rational> row;
    for (std::size_t k = 0; k < cf.dim; ++k)
      row.push_back(toRational(cf.p(i)[k]));
    if (lifted)
      row.push_back(squaredNorm(cf.p(i), cf.dim));
    row.push_back(Rational(1));
    m.push_back(std::move(row));
  }
  return m;
}

/** Sign of det(m) after w_i += eps_i in column col (eps of the largest id dominates). */
int
perturbedDetSign(const RMatrix& m, std::size_t col, const Ids& ids)
{
  const int s = detSign(m);
  if (s != 0)
    return s;
  std::vector<std::size_t> order(m.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(
      order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return ids[x] > ids[y]; });
  for (const std::size_t i : order) {
    const int minor_sign = detSign(minorOf(m, i, col));
    if (minor_sign != 0)
      return (i + col) % 2 == 0 ? minor_sign : -minor_sign;
  }
  return 0;
}

/** orient2d (3 points in 2D) or orient3d (4 points in 3D). */
int
refOrient(const Config& cf)
{
  const int s = detSign(pointMatrix(cf, false));
  return cf.dim == 2 ? s : -s;
}

/** incircle (4 points in 2D) or insphere (5 points in 3D). */
int
refInSphere(const Config& cf)
{
  const int s = detSign(pointMatrix(cf, true));
  return cf.dim == 2 ? s : -s;
}

int
refInSpherePerturbed(const Config& cf, const Ids& ids)
{
  const int s = perturbedDetSign(pointMatrix(cf, true), cf.dim, ids);
  return cf.dim == 2 ? s : -s;
}

/** Projection of 4 coplanar 3D points dropping axis `drop`, with the full 3D |p|^2. */
RMatrix
projectedLiftedMatrix(const Config& cf, std::size_t drop)
{
  RMatrix m;
  for (std::size_t i = 0; i < cf.size(); ++i) {
    std::vector<Rational> row;
    for (std::size_t k = 0; k < 3; ++k)
      if (k != drop)
        row.push_back(toRational(cf.p(i)[k]));
    row.push_back(squaredNorm(cf.p(i), 3));
    row.push_back(Rational(1));
    m.push_back(std::move(row));
  }
  return m;
}

int
projectedOrient(const RMatrix& lifted)
{
  RMatrix m;
  for (std::size_t i = 0; i < 3; ++i)
    m.push_back({lifted[i][0], lifted[i][1], Rational(1)});
  return detSign(m);
}

/**
 * coplanarIncircle reference: evaluated in every projection where abc is not degenerate; all
 * of them must agree (a self-check of the reference), which is asserted by the caller through
 * *consistent.
 */
int
refCoplanarIncircleImpl(const Config& cf, const Ids* ids, bool* consistent)
{
  int result = 2;
  *consistent = true;
  for (std::size_t drop = 0; drop < 3; ++drop) {
    const RMatrix m = projectedLiftedMatrix(cf, drop);
    const int o = projectedOrient(m);
    if (o == 0)
      continue;
    const int s = ids ? perturbedDetSign(m, 2, *ids) : detSign(m);
    if (result != 2 && result != o * s)
      *consistent = false;
    result = o * s;
  }
  return result;
}

int
refCoplanarIncircle(const Config& cf)
{
  bool consistent = true;
  const int r = refCoplanarIncircleImpl(cf, nullptr, &consistent);
  EXPECT_TRUE(consistent) << "reference projections disagree";
  EXPECT_NE(r, 2) << "abc is co-linear";
  return r;
}

int
refCoplanarIncirclePerturbed(const Config& cf, const Ids& ids)
{
  bool consistent = true;
  const int r = refCoplanarIncircleImpl(cf, &ids, &consistent);
  EXPECT_TRUE(consistent) << "reference projections disagree";
  EXPECT_NE(r, 2) << "abc is co-linear";
  return r;
}

bool
refCoplanar(const Config& cf)
{
  return detSign(pointMatrix(cf, false)) == 0;
}

bool
refCollinear3d(const Config& cf)
{
  std::array<Rational, 3> u, v;
  for (std::size_t k = 0; k < 3; ++k) {
    u[k] = toRational(cf.p(1)[k]) - toRational(cf.p(0)[k]);
    v[k] = toRational(cf.p(2)[k]) - toRational(cf.p(0)[k]);
  }
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
         u[0] * v[1] - u[1] * v[0] == 0;
}

/** Solves a x = b exactly by Cramer's rule; a must be non-singular. */
std::vector<Rational>
solve(const RMatrix& a, const std::vector<Rational>& b)
{
  const Rational d = detGauss(a);
  std::vector<Rational> x;
  for (std::size_t j = 0; j < a.size(); ++j) {
    RMatrix aj = a;
    for (std::size_t i = 0; i < a.size(); ++i)
      aj[i][j] = b[i];
    x.push_back(detGauss(aj) / d);
  }
  return x;
}

std::vector<Rational>
rationalPoint(const double* p, std::size_t dim)
{
  std::vector<Rational> r;
  for (std::size_t k = 0; k < dim; ++k)
    r.push_back(toRational(p[k]));
  return r;
}

Rational
dist2(const std::vector<Rational>& x, const std::vector<Rational>& y)
{
  Rational s = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    s += (x[k] - y[k]) * (x[k] - y[k]);
  return s;
}

/** Geometric incircle / insphere: exact circumcentre, squared distances, translated orient. */
int
geoInSphere(const Config& cf)
{
  const std::size_t dim = cf.dim;
  const std::vector<Rational> a = rationalPoint(cf.p(0), dim);
  RMatrix sys, diff;
  std::vector<Rational> rhs;
  for (std::size_t i = 1; i <= dim; ++i) {
    const std::vector<Rational> q = rationalPoint(cf.p(i), dim);
    std::vector<Rational> row, drow;
    for (std::size_t k = 0; k < dim; ++k) {
      row.push_back(2 * (q[k] - a[k]));
      drow.push_back(q[k] - a[k]);
    }
    sys.push_back(row);
    diff.push_back(drow);
    rhs.push_back(squaredNorm(cf.p(i), dim) - squaredNorm(cf.p(0), dim));
  }
  const int orientation = signOf(detGauss(diff)); // det[b-a; c-a; (d-a)]
  if (orientation == 0)
    return 0;
  const std::vector<Rational> centre = solve(sys, rhs);
  const std::vector<Rational> query = rationalPoint(cf.p(dim + 1), dim);
  return orientation * signOf(dist2(centre, a) - dist2(centre, query));
}

/** Geometric coplanarIncircle: exact 3D circumcentre of abc (in its plane). */
int
geoCoplanarIncircle(const Config& cf)
{
  const std::vector<Rational> a = rationalPoint(cf.p(0), 3);
  const std::vector<Rational> b = rationalPoint(cf.p(1), 3);
  const std::vector<Rational> c = rationalPoint(cf.p(2), 3);
  const std::vector<Rational> d = rationalPoint(cf.p(3), 3);
  std::vector<Rational> u(3), v(3), n(3);
  for (std::size_t k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
  }
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  RMatrix sys = {{2 * u[0], 2 * u[1], 2 * u[2]}, {2 * v[0], 2 * v[1], 2 * v[2]}, n};
  std::vector<Rational> rhs = {squaredNorm(cf.p(1), 3) - squaredNorm(cf.p(0), 3),
                               squaredNorm(cf.p(2), 3) - squaredNorm(cf.p(0), 3),
                               n[0] * a[0] + n[1] * a[1] + n[2] * a[2]};
  const std::vector<Rational> centre = solve(sys, rhs);
  return signOf(dist2(centre, a) - dist2(centre, d));
}

// ---------------------------------------------------------------------------------------------
// Calling the predicates
// ---------------------------------------------------------------------------------------------

enum class Stage
{
  Adaptive,
  Expansion,
  BigInteger
};
constexpr std::array<Stage, 3> kStages = {Stage::Adaptive, Stage::Expansion, Stage::BigInteger};

const char*
stageName(Stage s)
{
  switch (s) {
  case Stage::Adaptive:
    return "adaptive";
  case Stage::Expansion:
    return "Exact(Expansion)";
  case Stage::BigInteger:
    return "Exact(BigInteger)";
  }
  return "?";
}

pr::ExactMethod
methodOf(Stage s)
{
  return s == Stage::Expansion ? pr::ExactMethod::Expansion : pr::ExactMethod::BigInteger;
}

int
callOrient(const Config& cf, Stage s)
{
  if (cf.dim == 2) {
    if (s == Stage::Adaptive)
      return pr::orient2d(cf.p(0), cf.p(1), cf.p(2));
    return pr::orient2dExact(cf.p(0), cf.p(1), cf.p(2), methodOf(s));
  }
  if (s == Stage::Adaptive)
    return pr::orient3d(cf.p(0), cf.p(1), cf.p(2), cf.p(3));
  return pr::orient3dExact(cf.p(0), cf.p(1), cf.p(2), cf.p(3), methodOf(s));
}

int
callInSphere(const Config& cf, Stage s)
{
  if (cf.dim == 2) {
    if (s == Stage::Adaptive)
      return pr::incircle(cf.p(0), cf.p(1), cf.p(2), cf.p(3));
    return pr::incircleExact(cf.p(0), cf.p(1), cf.p(2), cf.p(3), methodOf(s));
  }
  if (s == Stage::Adaptive)
    return pr::insphere(cf.p(0), cf.p(1), cf.p(2), cf.p(3), cf.p(4));
  return pr::insphereExact(cf.p(0), cf.p(1), cf.p(2), cf.p(3), cf.p(4), methodOf(s));
}

int
callCoplanar(const Config& cf, Stage s)
{
  if (s == Stage::Adaptive)
    return pr::coplanarIncircle(cf.p(0), cf.p(1), cf.p(2), cf.p(3));
  return pr::coplanarIncircleExact(cf.p(0), cf.p(1), cf.p(2), cf.p(3), methodOf(s));
}

int
callInSpherePerturbed(const Config& cf, const Ids& id)
{
  if (cf.dim == 2)
    return pr::incirclePerturbed(cf.p(0), cf.p(1), cf.p(2), cf.p(3), id[0], id[1], id[2], id[3]);
  return pr::inspherePerturbed(
      cf.p(0), cf.p(1), cf.p(2), cf.p(3), cf.p(4), id[0], id[1], id[2], id[3], id[4]);
}

int
callCoplanarPerturbed(const Config& cf, const Ids& id)
{
  return pr::coplanarIncirclePerturbed(
      cf.p(0), cf.p(1), cf.p(2), cf.p(3), id[0], id[1], id[2], id[3]);
}

// ---------------------------------------------------------------------------------------------
// Reporting
// ---------------------------------------------------------------------------------------------

std::string
describe(const Config& cf, const Ids* ids)
{
  std::string out;
  char buf[128];
  for (std::size_t i = 0; i < cf.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "  p%zu = (", i);
    out += buf;
    for (std::size_t k = 0; k < cf.dim; ++k) {
      std::snprintf(buf, sizeof(buf), "%s%a", k ? ", " : "", cf.p(i)[k]);
      out += buf;
    }
    out += ")";
    if (ids) {
      std::snprintf(buf, sizeof(buf), "  id = %u", static_cast<unsigned>((*ids)[i]));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

/** Counts checks and mismatches; reports the first few mismatches with hex-float inputs. */
class Checker
{
public:
  explicit Checker(std::string name, bool quiet = false) : name_(std::move(name)), quiet_(quiet) {}
  Checker(const Checker&) = delete;
  Checker&
  operator=(const Checker&) = delete;
  ~Checker()
  {
    if (!quiet_)
      g_total_checks += checks_;
    if (!quiet_)
      std::printf(
          "[  checks  ] %s: %zu checks, %zu mismatches\n", name_.c_str(), checks_, failures_);
  }

  void
  expect(const std::string& what, int got, int expected, const Config& cf, const Ids* ids = nullptr)
  {
    ++checks_;
    if (got == expected)
      return;
    ++failures_;
    if (!quiet_ && failures_ <= kMaxReports)
      ADD_FAILURE() << name_ << ": " << what << " mismatch: expected " << expected << ", got "
                    << got << "\n"
                    << describe(cf, ids);
  }

  void
  expectTrue(const std::string& what, bool ok, const Config& cf, const Ids* ids = nullptr)
  {
    expect(what, ok ? 1 : 0, 1, cf, ids);
  }

  std::size_t
  checks() const
  {
    return checks_;
  }
  std::size_t
  failures() const
  {
    return failures_;
  }

private:
  static constexpr std::size_t kMaxReports = 8;
  std::string name_;
  bool quiet_;
  std::size_t checks_ = 0;
  std::size_t failures_ = 0;
};

/** Checks orient2d/orient3d in all stages against `expected`. */
void
checkOrient(Checker& ck, const Config& cf, int expected)
{
  for (const Stage s : kStages)
    ck.expect(std::string(cf.dim == 2 ? "orient2d " : "orient3d ") + stageName(s),
              callOrient(cf, s),
              expected,
              cf);
}

/** Checks incircle/insphere in all stages, and the perturbed form when it must agree. */
void
checkInSphere(Checker& ck, const Config& cf, int expected, const Ids* ids = nullptr)
{
  const std::string name = cf.dim == 2 ? "incircle " : "insphere ";
  for (const Stage s : kStages)
    ck.expect(name + stageName(s), callInSphere(cf, s), expected, cf);
  if (ids && expected != 0)
    ck.expect(
        name + "perturbed (non-degenerate)", callInSpherePerturbed(cf, *ids), expected, cf, ids);
}

void
checkCoplanar(Checker& ck, const Config& cf, int expected, const Ids* ids = nullptr)
{
  for (const Stage s : kStages)
    ck.expect(std::string("coplanarIncircle ") + stageName(s), callCoplanar(cf, s), expected, cf);
  if (ids && expected != 0)
    ck.expect("coplanarIncirclePerturbed (non-degenerate)",
              callCoplanarPerturbed(cf, *ids),
              expected,
              cf,
              ids);
}

// ---------------------------------------------------------------------------------------------
// Generators
// ---------------------------------------------------------------------------------------------

int
randInt(Rng& g, int lo, int hi)
{
  return std::uniform_int_distribution<int>(lo, hi)(g);
}

std::int64_t
randI64(Rng& g, std::int64_t bound)
{
  return std::uniform_int_distribution<std::int64_t>(-bound, bound)(g);
}

double
uniform11(Rng& g)
{
  return std::uniform_real_distribution<double>(-1.0, 1.0)(g);
}

/** Random sign, full 53-bit mantissa, binary exponent in [lo, hi]. */
double
randomExp(Rng& g, int lo, int hi)
{
  const double m = std::uniform_real_distribution<double>(0.5, 1.0)(g);
  return std::ldexp(randInt(g, 0, 1) ? m : -m, randInt(g, lo, hi));
}

/** Random integer-valued double with |x| <= 2^bits. */
double
randInteger(Rng& g, int bits)
{
  return static_cast<double>(randI64(g, std::int64_t{1} << bits));
}

Ids
randomIds(Rng& g, std::size_t n)
{
  Ids ids;
  while (ids.size() < n) {
    // Mix small ids and ids close to the top of the range.
    std::uint32_t v = static_cast<std::uint32_t>(g());
    if (g() % 4 == 0)
      v = static_cast<std::uint32_t>(g() % 16);
    if (std::find(ids.begin(), ids.end(), v) == ids.end())
      ids.push_back(v);
  }
  return ids;
}

/** Uniform in [-1, 1], or (random_exponents) binary exponents in [-erange, erange]. */
Config
randomConfig(Rng& g, std::size_t dim, std::size_t n, bool random_exponents, int erange = 40)
{
  Config cf;
  cf.dim = dim;
  for (std::size_t i = 0; i < dim * n; ++i)
    cf.c.push_back(random_exponents ? randomExp(g, -erange, erange) : uniform11(g));
  return cf;
}

/** Moves one coordinate of one random point by 1..3 ulps in a random direction. */
void
nudge(Rng& g, Config& cf, std::size_t point, std::size_t coord)
{
  const int ulps = randInt(g, 1, 3);
  const double dir = randInt(g, 0, 1) ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity();
  double& x = cf.p(point)[coord];
  for (int i = 0; i < ulps; ++i)
    x = std::nextafter(x, dir);
}

void
nudgeRandom(Rng& g, Config& cf)
{
  nudge(g,
        cf,
        static_cast<std::size_t>(randInt(g, 0, static_cast<int>(cf.size()) - 1)),
        static_cast<std::size_t>(randInt(g, 0, static_cast<int>(cf.dim) - 1)));
}

/** Scales all coordinates by 2^k; false when that is not exact (leaves cf unchanged). */
bool
scaleExactly(Config& cf, int k)
{
  std::vector<double> out;
  for (const double x : cf.c) {
    const double y = std::ldexp(x, k);
    if (x != 0.0 && (!std::isnormal(y) || std::ldexp(y, -k) != x))
      return false;
    out.push_back(y);
  }
  cf.c = out;
  return true;
}

/** Integer points on the circle x^2 + y^2 = r^2. */
std::vector<std::array<int, 2>>
circlePoints(int r)
{
  std::vector<std::array<int, 2>> pts;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      if (x * x + y * y == r * r)
        pts.push_back({x, y});
  return pts;
}

/** Integer points on the sphere x^2 + y^2 + z^2 = r^2. */
std::vector<std::array<int, 3>>
spherePoints(int r)
{
  std::vector<std::array<int, 3>> pts;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (x * x + y * y + z * z == r * r)
          pts.push_back({x, y, z});
  return pts;
}

/** Integer points with 2 x^2 + y^2 = n: a circle in the plane z = x, seen from above. */
std::vector<std::array<int, 2>>
ellipsePoints(int n)
{
  std::vector<std::array<int, 2>> pts;
  for (int x = -200; x <= 200; ++x)
    for (int y = -200; y <= 200; ++y)
      if (2 * x * x + y * y == n)
        pts.push_back({x, y});
  return pts;
}

/** k distinct random indices below n. */
std::vector<std::size_t>
pick(Rng& g, std::size_t n, std::size_t k)
{
  std::vector<std::size_t> out;
  while (out.size() < k) {
    const std::size_t v = static_cast<std::size_t>(g() % n);
    if (std::find(out.begin(), out.end(), v) == out.end())
      out.push_back(v);
  }
  return out;
}

/** Exactly collinear (dim 2: 3 points) or coplanar (dim 3: 4 points) integer configuration. */
Config
degenerateOrientConfig(Rng& g, std::size_t dim, int base_bits, int dir_bits)
{
  Config cf;
  cf.dim = dim;
  std::vector<double> a(dim), d1(dim), d2(dim);
  for (std::size_t k = 0; k < dim; ++k) {
    a[k] = randInteger(g, base_bits);
    d1[k] = randInteger(g, dir_bits);
    d2[k] = randInteger(g, dir_bits);
  }
  const std::size_t n = dim + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = i == 0 ? 0.0 : static_cast<double>(randInt(g, -8, 8));
    const double t = i == 0 || dim == 2 ? 0.0 : static_cast<double>(randInt(g, -8, 8));
    for (std::size_t k = 0; k < dim; ++k)
      cf.c.push_back(a[k] + s * d1[k] + t * d2[k]);
  }
  return cf;
}

/**
 * 4 (dim 2) or 5 (dim 3) distinct lattice points on one circle / sphere, translated: the
 * circle of radius 1105 (108 points), the spheres of radius 3 (30 points, (1,2,2)-type) and 21
 * (270 points), and the 8 corners of a unit cube.
 */
Config
cosphericalConfig(Rng& g, std::size_t dim, int offset_bits)
{
  static const std::vector<std::array<int, 2>> circle = circlePoints(1105);
  static const std::vector<std::array<int, 3>> sphere = spherePoints(21);
  static const std::vector<std::array<int, 3>> sphere3 = spherePoints(3); // (1,2,2)-type
  static const std::vector<std::array<int, 3>> cube = {
      {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  Config cf;
  cf.dim = dim;
  std::vector<double> off(dim);
  for (std::size_t k = 0; k < dim; ++k)
    off[k] = randInteger(g, offset_bits);
  if (dim == 2) {
    for (const std::size_t i : pick(g, circle.size(), 4))
      for (std::size_t k = 0; k < 2; ++k)
        cf.c.push_back(off[k] + circle[i][k]);
  }
  else {
    const std::uint64_t which = g() % 4;
    const auto& pts = which == 0 ? cube : (which == 1 ? sphere3 : sphere);
    for (const std::size_t i : pick(g, pts.size(), 5))
      for (std::size_t k = 0; k < 3; ++k)
        cf.c.push_back(off[k] + pts[i][k]);
  }
  return cf;
}

/** 4 coplanar co-circular 3D lattice points (tilted frames or horizontal plane). */
Config
cocircular3dConfig(Rng& g, int offset_bits)
{
  static const std::vector<std::array<int, 2>> circle = circlePoints(65);
  static const std::vector<std::array<int, 2>> ellipse = ellipsePoints(31977);
  // Orthogonal integer frames with equal lengths (3 and 7), and the plane z = 0.
  static const int frames[3][2][3] = {
      {{1, 2, 2}, {2, 1, -2}}, {{2, 3, 6}, {3, -6, 2}}, {{1, 0, 0}, {0, 1, 0}}};
  Config cf;
  cf.dim = 3;
  std::array<double, 3> off;
  for (double& o : off)
    o = randInteger(g, offset_bits);
  const int kind = randInt(g, 0, 3);
  if (kind < 3) {
    const auto& f = frames[kind];
    for (const std::size_t i : pick(g, circle.size(), 4))
      for (std::size_t k = 0; k < 3; ++k)
        cf.c.push_back(off[k] + circle[i][0] * f[0][k] + circle[i][1] * f[1][k]);
  }
  else {
    // Plane z = x: in-plane squared distance 2 dx^2 + dy^2.
    for (const std::size_t i : pick(g, ellipse.size(), 4)) {
      cf.c.push_back(off[0] + ellipse[i][0]);
      cf.c.push_back(off[1] + ellipse[i][1]);
      cf.c.push_back(off[0] + ellipse[i][0]);
    }
  }
  return cf;
}

/**
 * Applies an exact similarity to an integer configuration: every point is multiplied by an
 * integer matrix equal to N times a rotation (from a Gaussian integer a + bi in 2D, N = a^2 +
 * b^2; from a quaternion (a, b, c, d) in 3D, N = a^2 + b^2 + c^2 + d^2; components up to
 * 2^bits), then a common integer offset of up to offset_bits bits is added. Co-circularity,
 * co-sphericity and coplanarity survive, but the coordinates become large integers in
 * general position, so that cheap exact shortcuts (small-lattice arithmetic, double-word
 * filters) cannot decide by accident. Returns false (cf unchanged) if not exact.
 */
bool
applySimilarity(Rng& g, Config& cf, int bits, int offset_bits)
{
  if (bits > 14 + (cf.dim == 2 ? 6 : 0))
    return false;
  const std::int64_t lim = std::int64_t{1} << bits;
  std::int64_t a = 0, b = 0, c = 0, d = 0;
  while (a == 0 && b == 0 && c == 0 && d == 0) {
    a = randI64(g, lim);
    b = randI64(g, lim);
    if (cf.dim == 3) {
      c = randI64(g, lim);
      d = randI64(g, lim);
    }
  }
  std::int64_t m[3][3] = {{a, -b, 0}, {b, a, 0}, {0, 0, 0}};
  if (cf.dim == 3) {
    const std::int64_t q[3][3] = {
        {a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
        {2 * (b * c + a * d), a * a - b * b + c * c - d * d, 2 * (c * d - a * b)},
        {2 * (b * d - a * c), 2 * (c * d + a * b), a * a - b * b - c * c + d * d}};
    std::copy(&q[0][0], &q[0][0] + 9, &m[0][0]);
  }
  std::int64_t off[3] = {0, 0, 0};
  for (std::size_t k = 0; k < cf.dim; ++k)
    off[k] = randI64(g, std::int64_t{1} << offset_bits);
  Config out = cf;
  for (std::size_t i = 0; i < cf.size(); ++i)
    for (std::size_t r = 0; r < cf.dim; ++r) {
      std::int64_t sum = off[r];
      for (std::size_t k = 0; k < cf.dim; ++k) {
        const double x = cf.p(i)[k];
        if (std::floor(x) != x || std::fabs(x) > 0x1p20)
          return false;
        sum += m[r][k] * static_cast<std::int64_t>(x);
      }
      if (sum > (std::int64_t{1} << 53) || -sum > (std::int64_t{1} << 53))
        return false;
      out.p(i)[r] = static_cast<double>(sum);
    }
  cf = out;
  return true;
}

/** A co-circular (dim 2) or co-spherical (dim 3) lattice under a random big similarity. */
Config
rotatedCosphericalConfig(Rng& g, std::size_t dim)
{
  Config cf = cosphericalConfig(g, dim, 0);
  const int bits = randInt(g, 1, dim == 2 ? 20 : 14);
  applySimilarity(g, cf, bits, randInt(g, 0, 40 - bits));
  return cf;
}

/** Random exactly coplanar 3D configuration of 4 points, in one of several planes. */
Config
randomCoplanarConfig(Rng& g, bool random_exponents, int erange = 40)
{
  Config cf;
  cf.dim = 3;
  const int kind = randInt(g, 0, 3);
  auto coord = [&]() { return random_exponents ? randomExp(g, -erange, erange) : uniform11(g); };
  const double zc = coord();
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = coord();
    const double y = coord();
    if (kind == 0) { // plane z = x
      cf.c.insert(cf.c.end(), {x, y, x});
    }
    else if (kind == 1) { // plane z = const
      cf.c.insert(cf.c.end(), {x, y, zc});
    }
    else if (kind == 2) { // plane x = y (different projection)
      cf.c.insert(cf.c.end(), {y, y, x});
    }
    else { // tilted integer frame: o + s (1,2,2) + t (2,1,-2), exact
      const double s = randInteger(g, erange - 3), t = randInteger(g, erange - 3);
      cf.c.insert(cf.c.end(), {s + 2 * t, 2 * s + t, 2 * s - 2 * t});
    }
  }
  return cf;
}

/** Permutes coordinate axes of a 3D configuration (an isometry). */
void
permuteAxes(Config& cf, int perm)
{
  static const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}};
  for (std::size_t i = 0; i < cf.size(); ++i) {
    const std::array<double, 3> q = {cf.p(i)[0], cf.p(i)[1], cf.p(i)[2]};
    for (std::size_t k = 0; k < 3; ++k)
      cf.p(i)[k] = q[static_cast<std::size_t>(perms[perm][k])];
  }
}

/**
 * Co-circular lattice points in the plane z = x, translated, scaled by 2^scale, then one
 * point moved by 1..3 ulps within the plane (x and z together, or y), and the axes permuted.
 */
Config
nearCocircularInPlane(Rng& g, int offset_bits, int scale)
{
  static const std::vector<std::array<int, 2>> ellipse = ellipsePoints(31977);
  Config cf;
  cf.dim = 3;
  const double ox = randInteger(g, offset_bits), oy = randInteger(g, offset_bits);
  for (const std::size_t i : pick(g, ellipse.size(), 4)) {
    const double x = ox + ellipse[i][0];
    cf.c.insert(cf.c.end(), {x, oy + ellipse[i][1], x});
  }
  scaleExactly(cf, scale);
  const std::size_t pt = static_cast<std::size_t>(randInt(g, 0, 3));
  if (randInt(g, 0, 1)) {
    nudge(g, cf, pt, 0);
    cf.p(pt)[2] = cf.p(pt)[0];
  }
  else {
    nudge(g, cf, pt, 1);
  }
  permuteAxes(cf, randInt(g, 0, 5));
  return cf;
}

/** Maps integer lattice coordinates n to B + n * ulp(B), B ~ 2^664 or 2^-664 per axis. */
Config
toTinyBox(Rng& g, const Config& lattice)
{
  const std::size_t dim = lattice.dim;
  const int e = randInt(g, 0, 1) ? 664 : -664;
  std::vector<double> base(dim);
  for (std::size_t k = 0; k < dim; ++k) {
    const double m = std::uniform_real_distribution<double>(1.25, 1.75)(g);
    base[k] = std::ldexp(randInt(g, 0, 1) ? m : -m, e);
  }
  const double ulp = std::ldexp(1.0, e - 52); // the same on every axis: an exact similarity
  Config cf = lattice;
  for (std::size_t i = 0; i < cf.size(); ++i)
    for (std::size_t k = 0; k < dim; ++k)
      cf.p(i)[k] = base[k] + lattice.p(i)[k] * ulp;
  return cf;
}

// ---------------------------------------------------------------------------------------------
// Reference self-tests
// ---------------------------------------------------------------------------------------------

Config
make(std::size_t dim, std::vector<double> c)
{
  Config cf;
  cf.dim = dim;
  cf.c = std::move(c);
  return cf;
}

// Proves the reference's sign conventions on hand-computed examples (see the file comment),
// and that the predicates use the same conventions.
TEST(Reference, SignConventionsOnSimpleExamples)
{
  const Config tri = make(2, {1, 0, 0, 1, -1, 0});
  EXPECT_EQ(detGauss(pointMatrix(tri, false)), Rational(2));
  EXPECT_EQ(refOrient(tri), 1);
  EXPECT_EQ(pr::orient2d(tri.p(0), tri.p(1), tri.p(2)), 1);

  const Config circ = make(2, {1, 0, 0, 1, -1, 0, 0, 0});
  EXPECT_EQ(detGauss(pointMatrix(circ, true)), Rational(2));
  EXPECT_EQ(refInSphere(circ), 1);
  EXPECT_EQ(geoInSphere(circ), 1);
  EXPECT_EQ(pr::incircle(circ.p(0), circ.p(1), circ.p(2), circ.p(3)), 1);

  const Config tet = make(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  EXPECT_EQ(detGauss(pointMatrix(tet, false)), Rational(-1));
  EXPECT_EQ(refOrient(tet), 1);
  EXPECT_EQ(pr::orient3d(tet.p(0), tet.p(1), tet.p(2), tet.p(3)), 1);

  const Config sph = make(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.5, 0.5});
  EXPECT_EQ(detGauss(pointMatrix(sph, true)), Rational(-3) / 4);
  EXPECT_EQ(refInSphere(sph), 1);
  EXPECT_EQ(geoInSphere(sph), 1);
  EXPECT_EQ(pr::insphere(sph.p(0), sph.p(1), sph.p(2), sph.p(3), sph.p(4)), 1);
  const Config far = make(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 2, 2, 2});
  EXPECT_EQ(refInSphere(far), -1);
  EXPECT_EQ(pr::insphere(far.p(0), far.p(1), far.p(2), far.p(3), far.p(4)), -1);

  // Unit circle in the tilted plane spanned by (1,2,2)/3, (2,1,-2)/3; centre inside, 2 outside.
  const Config cop = make(3, {1, 2, 2, 2, 1, -2, -1, -2, -2, 0, 0, 0});
  EXPECT_EQ(refCoplanarIncircle(cop), 1);
  EXPECT_EQ(geoCoplanarIncircle(cop), 1);
  EXPECT_EQ(pr::coplanarIncircle(cop.p(0), cop.p(1), cop.p(2), cop.p(3)), 1);
  const Config cop_out = make(3, {1, 2, 2, 2, 1, -2, -1, -2, -2, 4, 2, -4});
  EXPECT_EQ(refCoplanarIncircle(cop_out), -1);
  EXPECT_EQ(pr::coplanarIncircle(cop_out.p(0), cop_out.p(1), cop_out.p(2), cop_out.p(3)), -1);

  // toRational is exact: it round-trips through the integer mantissa for odd cases.
  EXPECT_EQ(toRational(0.1), Rational(BigInt(3602879701896397), BigInt(1) << 55));
  EXPECT_EQ(toRational(-std::ldexp(1.0, -1074)), -Rational(BigInt(1), BigInt(BigInt(1) << 1074)));
  EXPECT_EQ(toRational(std::ldexp(1.0, 1000)), Rational(BigInt(BigInt(1) << 1000)));
}

/** sign(detGauss) == detSign == sign(detLaplace), and detGauss == detLaplace exactly. */
void
expectDeterminantsAgree(const RMatrix& m, const Config& cf)
{
  const Rational gauss = detGauss(m);
  ASSERT_EQ(gauss, detLaplace(m)) << describe(cf, nullptr);
  ASSERT_EQ(signOf(gauss), detSign(m)) << describe(cf, nullptr);
}

// Proves the reference is self-consistent: the fast Bareiss sign, rational Gaussian
// elimination and Laplace expansion agree (also with coordinates from 2^-1000 to 2^1000 and
// on degenerate matrices), and the determinant-based incircle/insphere/coplanar signs equal
// the signs obtained from the exact circumcentre and squared distances.
TEST(Reference, DeterminantMethodsAndCircumcentreAgree)
{
  Rng g(11);
  for (int it = 0; it < 100; ++it) {
    const bool rexp = it % 2 == 1;
    const Config c3 = randomConfig(g, 3, 5, rexp);
    expectDeterminantsAgree(pointMatrix(c3, true), c3);
    expectDeterminantsAgree(pointMatrix(c3, false), c3);
    ASSERT_EQ(refInSphere(c3), geoInSphere(c3)) << describe(c3, nullptr);
    const Config c2 = randomConfig(g, 2, 4, rexp);
    expectDeterminantsAgree(pointMatrix(c2, true), c2);
    expectDeterminantsAgree(pointMatrix(c2, false), c2);
    ASSERT_EQ(refInSphere(c2), geoInSphere(c2)) << describe(c2, nullptr);
    if (it < 12) {
      const Config e3 = randomConfig(g, 3, 5, true, 1000);
      expectDeterminantsAgree(pointMatrix(e3, true), e3);
      ASSERT_EQ(refInSphere(e3), geoInSphere(e3)) << describe(e3, nullptr);
      const Config d3 = cosphericalConfig(g, 3, 40);
      expectDeterminantsAgree(pointMatrix(d3, true), d3);
      expectDeterminantsAgree(pointMatrix(d3, false), d3);
      const Config d2 = degenerateOrientConfig(g, 3, 40, 30);
      expectDeterminantsAgree(pointMatrix(d2, false), d2);
    }
    const Config cp = randomCoplanarConfig(g, rexp);
    ASSERT_TRUE(refCoplanar(cp));
    ASSERT_EQ(refCoplanarIncircle(cp), geoCoplanarIncircle(cp)) << describe(cp, nullptr);
  }
  for (int it = 0; it < 60; ++it) {
    const Config cs = cosphericalConfig(g, 3, 20);
    if (refOrient(cs) != 0) {
      ASSERT_EQ(geoInSphere(cs), 0);
    }
    ASSERT_EQ(refInSphere(cs), 0);
    const Config rs = rotatedCosphericalConfig(g, 3);
    ASSERT_EQ(refInSphere(rs), 0) << describe(rs, nullptr);
    const Config rc = rotatedCosphericalConfig(g, 2);
    ASSERT_EQ(refInSphere(rc), 0) << describe(rc, nullptr);
    Config cc = cocircular3dConfig(g, 0);
    ASSERT_TRUE(applySimilarity(g, cc, 10, 20));
    ASSERT_TRUE(refCoplanar(cc));
    ASSERT_EQ(geoCoplanarIncircle(cc), 0);
    ASSERT_EQ(refCoplanarIncircle(cc), 0);
  }
}

// ---------------------------------------------------------------------------------------------
// 1. Random inputs
// ---------------------------------------------------------------------------------------------

// Orient2d/3d agree with the rational reference on uniform and random-exponent points.
TEST(Orient2d, MatchesRationalOnRandom)
{
  Rng g(101);
  Checker ck("Orient2d.MatchesRationalOnRandom");
  for (int it = 0; it < 4000; ++it) {
    const Config cf = randomConfig(g, 2, 3, it % 2 == 1);
    checkOrient(ck, cf, refOrient(cf));
  }
}

TEST(Orient3d, MatchesRationalOnRandom)
{
  Rng g(102);
  Checker ck("Orient3d.MatchesRationalOnRandom");
  for (int it = 0; it < 4000; ++it) {
    const Config cf = randomConfig(g, 3, 4, it % 2 == 1);
    checkOrient(ck, cf, refOrient(cf));
  }
}

// Incircle (and incirclePerturbed, which must agree when not degenerate) on random points.
TEST(Incircle, MatchesRationalOnRandom)
{
  Rng g(103);
  Checker ck("Incircle.MatchesRationalOnRandom");
  for (int it = 0; it < 3000; ++it) {
    const Config cf = randomConfig(g, 2, 4, it % 2 == 1);
    const Ids ids = randomIds(g, 4);
    checkInSphere(ck, cf, refInSphere(cf), &ids);
  }
}

TEST(Insphere, MatchesRationalOnRandom)
{
  Rng g(104);
  Checker ck("Insphere.MatchesRationalOnRandom");
  for (int it = 0; it < 3000; ++it) {
    const Config cf = randomConfig(g, 3, 5, it % 2 == 1);
    const Ids ids = randomIds(g, 5);
    checkInSphere(ck, cf, refInSphere(cf), &ids);
  }
}

// Exactly coplanar random points in several planes (z = x, z = c, x = y, tilted lattice).
TEST(CoplanarIncircle, MatchesRationalOnRandom)
{
  Rng g(105);
  Checker ck("CoplanarIncircle.MatchesRationalOnRandom");
  for (int it = 0; it < 3000; ++it) {
    const Config cf = randomCoplanarConfig(g, it % 2 == 1);
    const Ids ids = randomIds(g, 4);
    checkCoplanar(ck, cf, refCoplanarIncircle(cf), &ids);
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Near-degenerate inputs: exact degeneracy moved by 1..3 ulps, or rounded constructions
// ---------------------------------------------------------------------------------------------

// Shewchuk's classic orient2d plot: a on a 2^-53 grid near (1/2, 1/2), b = (12,12),
// c = (24,24). Collinear exactly on the diagonal of the grid.
TEST(Orient2d, MatchesRationalOnShewchukGrid)
{
  Checker ck("Orient2d.MatchesRationalOnShewchukGrid");
  const double u = std::ldexp(1.0, -53);
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 48; ++j) {
      const Config cf = make(2, {0.5 + i * u, 0.5 + j * u, 12, 12, 24, 24});
      const int expected = refOrient(cf);
      ck.expect("grid reference", expected == 0, i == j, cf);
      checkOrient(ck, cf, expected);
    }
}

TEST(Orient2d, MatchesRationalOnNearDegenerate)
{
  Rng g(201);
  Checker ck("Orient2d.MatchesRationalOnNearDegenerate");
  for (int it = 0; it < 2000; ++it) {
    Config cf;
    if (it % 3 == 2) {
      // c rounded onto the line ab.
      cf = randomConfig(g, 2, 3, it % 2 == 0);
      const double t = uniform11(g) * 4;
      for (std::size_t k = 0; k < 2; ++k)
        cf.p(2)[k] = cf.p(0)[k] + t * (cf.p(1)[k] - cf.p(0)[k]);
    }
    else {
      cf = degenerateOrientConfig(g, 2, randInt(g, 0, 48), randInt(g, 1, 44));
      scaleExactly(cf, randInt(g, -60, 60));
      nudgeRandom(g, cf);
    }
    checkOrient(ck, cf, refOrient(cf));
  }
}

TEST(Orient3d, MatchesRationalOnNearDegenerate)
{
  Rng g(202);
  Checker ck("Orient3d.MatchesRationalOnNearDegenerate");
  for (int it = 0; it < 2000; ++it) {
    Config cf;
    if (it % 3 == 2) {
      // d rounded onto the plane abc.
      cf = randomConfig(g, 3, 4, it % 2 == 0);
      const double s = uniform11(g) * 4, t = uniform11(g) * 4;
      for (std::size_t k = 0; k < 3; ++k)
        cf.p(3)[k] = cf.p(0)[k] + s * (cf.p(1)[k] - cf.p(0)[k]) + t * (cf.p(2)[k] - cf.p(0)[k]);
    }
    else {
      cf = degenerateOrientConfig(g, 3, randInt(g, 0, 46), randInt(g, 1, 40));
      scaleExactly(cf, randInt(g, -60, 60));
      nudgeRandom(g, cf);
    }
    checkOrient(ck, cf, refOrient(cf));
  }
}

TEST(Incircle, MatchesRationalOnNearDegenerate)
{
  Rng g(203);
  Checker ck("Incircle.MatchesRationalOnNearDegenerate");
  for (int it = 0; it < 2000; ++it) {
    Config cf;
    if (it % 3 == 2) {
      // All four points rounded onto one circle (centre (cx, cy), radius r).
      cf = make(2, std::vector<double>(8));
      const double r = std::ldexp(1.0, randInt(g, -20, 20));
      const double cx = uniform11(g) * 1e3, cy = uniform11(g) * 1e3;
      for (std::size_t i = 0; i < 4; ++i) {
        const double th = uniform11(g) * 3.14159;
        cf.p(i)[0] = cx + r * std::cos(th);
        cf.p(i)[1] = cy + r * std::sin(th);
      }
    }
    else {
      cf =
          it % 3 == 1 ? rotatedCosphericalConfig(g, 2) : cosphericalConfig(g, 2, randInt(g, 0, 40));
      scaleExactly(cf, randInt(g, -60, 60));
      nudgeRandom(g, cf);
    }
    const Ids ids = randomIds(g, 4);
    checkInSphere(ck, cf, refInSphere(cf), &ids);
  }
}

TEST(Insphere, MatchesRationalOnNearDegenerate)
{
  Rng g(204);
  Checker ck("Insphere.MatchesRationalOnNearDegenerate");
  for (int it = 0; it < 2000; ++it) {
    Config cf;
    if (it % 3 == 2) {
      // All five points rounded onto one sphere.
      cf = make(3, std::vector<double>(15));
      const double r = std::ldexp(1.0, randInt(g, -20, 20));
      const double cx = uniform11(g) * 1e3, cy = uniform11(g) * 1e3, cz = uniform11(g);
      for (std::size_t i = 0; i < 5; ++i) {
        const double th = uniform11(g) * 3.14159, ph = uniform11(g) * 1.5;
        cf.p(i)[0] = cx + r * std::cos(th) * std::cos(ph);
        cf.p(i)[1] = cy + r * std::sin(th) * std::cos(ph);
        cf.p(i)[2] = cz + r * std::sin(ph);
      }
    }
    else {
      cf =
          it % 3 == 1 ? rotatedCosphericalConfig(g, 3) : cosphericalConfig(g, 3, randInt(g, 0, 40));
      scaleExactly(cf, randInt(g, -60, 60));
      nudgeRandom(g, cf);
    }
    const Ids ids = randomIds(g, 5);
    checkInSphere(ck, cf, refInSphere(cf), &ids);
  }
}

// Co-circular points in the plane z = x (or an axis permutation of it), moved within the
// plane by 1..3 ulps so that the four points stay exactly coplanar.
TEST(CoplanarIncircle, MatchesRationalOnNearDegenerate)
{
  Rng g(205);
  Checker ck("CoplanarIncircle.MatchesRationalOnNearDegenerate");
  int done = 0;
  while (done < 2000) {
    Config cf = nearCocircularInPlane(g, randInt(g, 0, 40), randInt(g, -60, 60));
    if (!refCoplanar(cf) || refCollinear3d(cf))
      continue;
    const Ids ids = randomIds(g, 4);
    checkCoplanar(ck, cf, refCoplanarIncircle(cf), &ids);
    ++done;
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Exactly degenerate lattices: unperturbed results are 0, perturbed ones follow the rule
// ---------------------------------------------------------------------------------------------

TEST(Orient2d, ZeroOnCollinearLattice)
{
  Rng g(301);
  Checker ck("Orient2d.ZeroOnCollinearLattice");
  for (int it = 0; it < 1000; ++it) {
    Config cf = degenerateOrientConfig(g, 2, randInt(g, 0, 48), randInt(g, 0, 44));
    scaleExactly(cf, randInt(g, -60, 60));
    ck.expect("reference", refOrient(cf), 0, cf);
    checkOrient(ck, cf, 0);
  }
}

TEST(Orient3d, ZeroOnCoplanarLattice)
{
  Rng g(302);
  Checker ck("Orient3d.ZeroOnCoplanarLattice");
  for (int it = 0; it < 1000; ++it) {
    Config cf = degenerateOrientConfig(g, 3, randInt(g, 0, 46), randInt(g, 0, 40));
    scaleExactly(cf, randInt(g, -60, 60));
    ck.expect("reference", refOrient(cf), 0, cf);
    checkOrient(ck, cf, 0);
  }
}

/** Degenerate in-sphere check: all stages 0, perturbed result nonzero and as the reference. */
void
checkDegenerateInSphere(Checker& ck, const Config& cf, const Ids& ids)
{
  ck.expect("reference", refInSphere(cf), 0, cf);
  checkInSphere(ck, cf, 0);
  const int expected = refInSpherePerturbed(cf, ids);
  const int got = callInSpherePerturbed(cf, ids);
  ck.expect(cf.dim == 2 ? "incirclePerturbed" : "inspherePerturbed", got, expected, cf, &ids);
  ck.expectTrue("perturbed result nonzero", got != 0, cf, &ids);
}

// Distinct lattice points on the circle of radius 1105 (108 points), translated, and (every
// other case) mapped by a big exact similarity (a Gaussian-integer rotation and scaling).
TEST(Incircle, ZeroAndPerturbedRuleOnCocircularLattice)
{
  Rng g(303);
  Checker ck("Incircle.ZeroAndPerturbedRuleOnCocircularLattice");
  for (int it = 0; it < 1500; ++it) {
    Config cf =
        it % 2 ? rotatedCosphericalConfig(g, 2) : cosphericalConfig(g, 2, randInt(g, 0, 40));
    scaleExactly(cf, randInt(g, -60, 60));
    checkDegenerateInSphere(ck, cf, randomIds(g, 4));
  }
}

// Lattice points on the spheres of radius 3 and 21 and the 8 corners of a unit cube, and
// (every other case) the same mapped by a big exact similarity (a quaternion rotation and
// scaling). Quintuples that are entirely coplanar are excluded here (see the next test).
TEST(Insphere, ZeroAndPerturbedRuleOnCosphericalLattice)
{
  Rng g(304);
  Checker ck("Insphere.ZeroAndPerturbedRuleOnCosphericalLattice");
  int done = 0;
  while (done < 1500) {
    Config cf =
        done % 2 ? rotatedCosphericalConfig(g, 3) : cosphericalConfig(g, 3, randInt(g, 0, 40));
    scaleExactly(cf, randInt(g, -60, 60));
    const Ids ids = randomIds(g, 5);
    if (refInSpherePerturbed(cf, ids) == 0)
      continue; // all five coplanar
    checkDegenerateInSphere(ck, cf, ids);
    ++done;
  }
}

// Five co-spherical points that are also all coplanar (on one circle of the sphere): the
// perturbed determinant is identically zero (all cofactors vanish), so the rule gives 0.
TEST(Insphere, PerturbedRuleOnFiveCoplanarCocircularPoints)
{
  Checker ck("Insphere.PerturbedRuleOnFiveCoplanarCocircularPoints");
  const std::vector<std::array<int, 2>> circle = circlePoints(65);
  Rng g(305);
  for (int it = 0; it < 50; ++it) {
    Config cf;
    cf.dim = 3;
    for (const std::size_t i : pick(g, circle.size(), 5))
      cf.c.insert(cf.c.end(), {1.0 * circle[i][0], 1.0 * circle[i][1], 7.0});
    const Ids ids = randomIds(g, 5);
    ck.expect("reference", refInSpherePerturbed(cf, ids), 0, cf, &ids);
    checkInSphere(ck, cf, 0);
    ck.expect("inspherePerturbed", callInSpherePerturbed(cf, ids), 0, cf, &ids);
  }
}

// Co-circular lattice points in tilted integer frames, the plane z = x and z = 0, translated,
// and (every other case) mapped by a big exact 3D similarity; axes permuted.
TEST(CoplanarIncircle, ZeroAndPerturbedRuleOnCocircularLattice)
{
  Rng g(306);
  Checker ck("CoplanarIncircle.ZeroAndPerturbedRuleOnCocircularLattice");
  for (int it = 0; it < 1500; ++it) {
    Config cf = cocircular3dConfig(g, it % 2 ? 0 : randInt(g, 0, 40));
    if (it % 2) {
      const int bits = randInt(g, 1, 12);
      applySimilarity(g, cf, bits, randInt(g, 0, 36 - bits));
    }
    scaleExactly(cf, randInt(g, -60, 60));
    permuteAxes(cf, randInt(g, 0, 5));
    const Ids ids = randomIds(g, 4);
    ck.expect("reference", refCoplanarIncircle(cf), 0, cf);
    checkCoplanar(ck, cf, 0);
    const int expected = refCoplanarIncirclePerturbed(cf, ids);
    const int got = callCoplanarPerturbed(cf, ids);
    ck.expect("coplanarIncirclePerturbed", got, expected, cf, &ids);
    ck.expectTrue("perturbed result nonzero", got != 0, cf, &ids);
  }
}

// Consequence of the rule: a co-spherical query point whose id is the largest is outside
// (-1) when the others are positively oriented (and for coplanarIncircle: always).
TEST(PerturbedPredicates, QueryWithLargestIdIsOutside)
{
  Rng g(307);
  Checker ck("PerturbedPredicates.QueryWithLargestIdIsOutside");
  int done = 0;
  while (done < 500) {
    Config cf = cosphericalConfig(g, 3, randInt(g, 0, 30));
    const int o = refOrient(cf);
    if (o == 0)
      continue;
    if (o < 0)
      cf.swapPoints(0, 1);
    Ids ids = randomIds(g, 5);
    std::sort(ids.begin(), ids.end());
    std::shuffle(ids.begin(), ids.begin() + 4, g);
    ck.expect("inspherePerturbed", callInSpherePerturbed(cf, ids), -1, cf, &ids);
    ++done;
  }
  for (int it = 0; it < 500; ++it) {
    Config cf = cosphericalConfig(g, 2, randInt(g, 0, 30));
    if (refOrient(cf) < 0)
      cf.swapPoints(0, 1);
    Ids ids = randomIds(g, 4);
    std::sort(ids.begin(), ids.end());
    std::shuffle(ids.begin(), ids.begin() + 3, g);
    ck.expect("incirclePerturbed", callInSpherePerturbed(cf, ids), -1, cf, &ids);
  }
  for (int it = 0; it < 500; ++it) {
    const Config cf = cocircular3dConfig(g, randInt(g, 0, 30));
    Ids ids = randomIds(g, 4);
    std::sort(ids.begin(), ids.end());
    std::shuffle(ids.begin(), ids.begin() + 3, g);
    ck.expect("coplanarIncirclePerturbed", callCoplanarPerturbed(cf, ids), -1, cf, &ids);
  }
}

// In a horizontal plane the 3D lifted coordinate differs from the 2D one by a constant, so
// coplanarIncirclePerturbed must equal incirclePerturbed times orient2d(a, b, c).
TEST(CoplanarIncirclePerturbed, AgreesWithIncirclePerturbedInHorizontalPlane)
{
  Rng g(308);
  Checker ck("CoplanarIncirclePerturbed.AgreesWithIncirclePerturbedInHorizontalPlane");
  for (int it = 0; it < 1000; ++it) {
    const Config c2 = cosphericalConfig(g, 2, randInt(g, 0, 30));
    Config c3;
    c3.dim = 3;
    const double z = randInteger(g, 20);
    for (std::size_t i = 0; i < 4; ++i)
      c3.c.insert(c3.c.end(), {c2.p(i)[0], c2.p(i)[1], z});
    const Ids ids = randomIds(g, 4);
    const int o = pr::orient2d(c2.p(0), c2.p(1), c2.p(2));
    ck.expect("coplanarIncirclePerturbed vs incirclePerturbed",
              callCoplanarPerturbed(c3, ids),
              o * callInSpherePerturbed(c2, ids),
              c3,
              &ids);
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Extreme magnitudes (1e-300 .. 1e+300)
// ---------------------------------------------------------------------------------------------

/** What one configuration should give, computed once on the unscaled input. */
struct Expected
{
  Config cf;
  Ids ids;
  int sign = 0;
  int perturbed = 0;
};

enum class Pred
{
  Orient,
  InSphere,
  Coplanar
};

int
callPred(Pred p, const Config& cf, Stage s)
{
  if (p == Pred::Orient)
    return callOrient(cf, s);
  if (p == Pred::InSphere)
    return callInSphere(cf, s);
  return callCoplanar(cf, s);
}

int
callPerturbed(Pred p, const Config& cf, const Ids& ids)
{
  return p == Pred::InSphere ? callInSpherePerturbed(cf, ids) : callCoplanarPerturbed(cf, ids);
}

int
refPred(Pred p, const Config& cf)
{
  if (p == Pred::Orient)
    return refOrient(cf);
  if (p == Pred::InSphere)
    return refInSphere(cf);
  return refCoplanarIncircle(cf);
}

int
refPerturbed(Pred p, const Config& cf, const Ids& ids)
{
  return p == Pred::InSphere ? refInSpherePerturbed(cf, ids)
                             : refCoplanarIncirclePerturbed(cf, ids);
}

std::string
predName(Pred p, std::size_t dim)
{
  if (p == Pred::Orient)
    return dim == 2 ? "orient2d" : "orient3d";
  if (p == Pred::InSphere)
    return dim == 2 ? "incircle" : "insphere";
  return "coplanarIncircle";
}

/**
 * Base configurations with coordinates of magnitude in [2^-30, 2^30] (or 0): random, exactly
 * degenerate and near-degenerate, so that scaling by 2^k, |k| <= 990, stays exact.
 */
std::vector<Expected>
scalingBases(Rng& g, Pred p, std::size_t dim, int count)
{
  std::vector<Expected> out;
  while (static_cast<int>(out.size()) < count) {
    Expected e;
    const int kind = static_cast<int>(out.size()) % 3; // random, degenerate, near-degenerate
    if (p == Pred::Orient) {
      e.cf = kind == 0 ? randomConfig(g, dim, dim + 1, true, 28)
                       : degenerateOrientConfig(g, dim, 24, 16);
    }
    else if (p == Pred::InSphere) {
      e.cf = kind == 0 ? randomConfig(g, dim, dim + 2, true, 28) : cosphericalConfig(g, dim, 20);
    }
    else {
      e.cf = kind == 0 ? randomCoplanarConfig(g, true, 28)
                       : (kind == 1 ? cocircular3dConfig(g, 20) : nearCocircularInPlane(g, 20, 0));
    }
    if (kind == 2 && p != Pred::Coplanar)
      nudgeRandom(g, e.cf);
    bool ok = true;
    for (const double x : e.cf.c)
      ok = ok && (x == 0.0 || (std::fabs(x) >= 0x1p-30 && std::fabs(x) <= 0x1p30));
    if (!ok)
      continue;
    e.sign = refPred(p, e.cf);
    if (p != Pred::Orient) {
      e.ids = randomIds(g, e.cf.size());
      e.perturbed = refPerturbed(p, e.cf, e.ids);
    }
    out.push_back(std::move(e));
  }
  return out;
}

// Scaling a whole configuration by 2^k (k = -990 .. 990) is exact and keeps every sign; the
// result must equal the unscaled reference; the reference itself is recomputed on the
// scaled input at the extreme ends to show it handles them.
void
runScalingTest(Pred p, std::size_t dim, std::uint64_t seed, const std::string& name)
{
  Rng g(seed);
  Checker ck(name);
  const std::vector<Expected> bases = scalingBases(g, p, dim, 24);
  for (const Expected& e : bases) {
    for (int k = -990; k <= 990; k += 45) {
      Config cf = e.cf;
      ASSERT_TRUE(scaleExactly(cf, k));
      for (const Stage s : kStages)
        ck.expect(predName(p, dim) + " " + stageName(s) + " scaled 2^" + std::to_string(k),
                  callPred(p, cf, s),
                  e.sign,
                  cf);
      if (p != Pred::Orient)
        ck.expect(predName(p, dim) + "Perturbed scaled 2^" + std::to_string(k),
                  callPerturbed(p, cf, e.ids),
                  e.perturbed,
                  cf,
                  &e.ids);
      if (std::abs(k) == 990) {
        ck.expect("reference on scaled input", refPred(p, cf), e.sign, cf);
        if (p != Pred::Orient)
          ck.expect("perturbed reference on scaled input",
                    refPerturbed(p, cf, e.ids),
                    e.perturbed,
                    cf,
                    &e.ids);
      }
    }
  }
}

TEST(Orient2d, ScalingBy2PowKeepsSign)
{
  runScalingTest(Pred::Orient, 2, 401, "Orient2d.ScalingBy2PowKeepsSign");
}
TEST(Orient3d, ScalingBy2PowKeepsSign)
{
  runScalingTest(Pred::Orient, 3, 402, "Orient3d.ScalingBy2PowKeepsSign");
}
TEST(Incircle, ScalingBy2PowKeepsSign)
{
  runScalingTest(Pred::InSphere, 2, 403, "Incircle.ScalingBy2PowKeepsSign");
}
TEST(Insphere, ScalingBy2PowKeepsSign)
{
  runScalingTest(Pred::InSphere, 3, 404, "Insphere.ScalingBy2PowKeepsSign");
}
TEST(CoplanarIncircle, ScalingBy2PowKeepsSign)
{
  runScalingTest(Pred::Coplanar, 3, 405, "CoplanarIncircle.ScalingBy2PowKeepsSign");
}

/**
 * Extreme configurations: (0) every coordinate with a random exponent in [-1000, 1000];
 * (1) one point near 1e+200, the others near 1e-200; (2) points in a tiny box far from the
 * origin: B + i * ulp(B) with B ~ 1e+200 or 1e-200, small integer i (with exact lattice
 * degeneracies); (3) one point far away, others in such a tiny box.
 */
Config
extremeConfig(Rng& g, Pred p, std::size_t dim, int kind)
{
  const std::size_t n = p == Pred::Orient ? dim + 1 : (p == Pred::InSphere ? dim + 2 : 4);
  Config cf;
  cf.dim = dim;
  const int big = randInt(g, 600, 1000), small = -randInt(g, 600, 1000);
  std::vector<double> base(dim), ulp(dim);
  for (std::size_t k = 0; k < dim; ++k) {
    const double m = std::uniform_real_distribution<double>(1.25, 1.75)(g);
    base[k] = std::ldexp(randInt(g, 0, 1) ? m : -m, randInt(g, 0, 1) ? 664 : -664);
    ulp[k] = std::nextafter(std::fabs(base[k]), 1e308) - std::fabs(base[k]);
  }
  auto coord = [&](std::size_t i, std::size_t k) -> double {
    switch (kind) {
    case 0:
      return randomExp(g, -1000, 1000);
    case 1:
      return i == 0 ? randomExp(g, big - 60, big) : randomExp(g, small, small + 60);
    case 3:
      if (i == n - 1)
        return randomExp(g, big - 60, big);
      [[fallthrough]];
    default:
      return base[k] + randInt(g, -6, 6) * ulp[k];
    }
  };
  if (p != Pred::Coplanar) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < dim; ++k)
        cf.c.push_back(coord(i, k));
    return cf;
  }
  // Coplanar: plane z = const for kind 0, else plane z = x; both exactly coplanar.
  const double zc = coord(0, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = coord(i, 0), y = coord(i, 1);
    cf.c.insert(cf.c.end(), {x, y, kind == 0 ? zc : x});
  }
  return cf;
}

/** Exact lattice degeneracies in a tiny box around a huge or tiny base point. */
Config
tinyBoxDegenerate(Rng& g, Pred p, std::size_t dim)
{
  if (p == Pred::Orient)
    return toTinyBox(g, degenerateOrientConfig(g, dim, 3, 3));
  if (p == Pred::InSphere)
    return toTinyBox(g, cosphericalConfig(g, dim, 0));
  return toTinyBox(g, cocircular3dConfig(g, 0));
}

void
runExtremeTest(Pred p, std::size_t dim, std::uint64_t seed, const std::string& name, int count)
{
  Rng g(seed);
  Checker ck(name);
  for (int it = 0; it < count; ++it) {
    const int kind = it % 5;
    const Config cf = kind == 4 ? tinyBoxDegenerate(g, p, dim) : extremeConfig(g, p, dim, kind);
    if (p == Pred::Coplanar && (!refCoplanar(cf) || refCollinear3d(cf)))
      continue; // the tiny box may make abc co-linear; coplanarIncircle needs a triangle
    const int expected = refPred(p, cf);
    if (kind == 4)
      ck.expect("lattice reference", expected, 0, cf);
    for (const Stage s : kStages)
      ck.expect(predName(p, dim) + " " + stageName(s), callPred(p, cf, s), expected, cf);
    if (p != Pred::Orient) {
      const Ids ids = randomIds(g, cf.size());
      const int pexp = refPerturbed(p, cf, ids);
      ck.expect(predName(p, dim) + "Perturbed", callPerturbed(p, cf, ids), pexp, cf, &ids);
    }
  }
}

TEST(Orient2d, MatchesRationalOnExtremeMagnitudes)
{
  runExtremeTest(Pred::Orient, 2, 501, "Orient2d.MatchesRationalOnExtremeMagnitudes", 600);
}
TEST(Orient3d, MatchesRationalOnExtremeMagnitudes)
{
  runExtremeTest(Pred::Orient, 3, 502, "Orient3d.MatchesRationalOnExtremeMagnitudes", 600);
}
TEST(Incircle, MatchesRationalOnExtremeMagnitudes)
{
  runExtremeTest(Pred::InSphere, 2, 503, "Incircle.MatchesRationalOnExtremeMagnitudes", 600);
}
TEST(Insphere, MatchesRationalOnExtremeMagnitudes)
{
  runExtremeTest(Pred::InSphere, 3, 504, "Insphere.MatchesRationalOnExtremeMagnitudes", 600);
}
TEST(CoplanarIncircle, MatchesRationalOnExtremeMagnitudes)
{
  runExtremeTest(
      Pred::Coplanar, 3, 505, "CoplanarIncircle.MatchesRationalOnExtremeMagnitudes", 600);
}

// The header promises the exact sign for any finite double: subnormal coordinates included.
TEST(Predicates, MatchesRationalWithSubnormalCoordinates)
{
  Rng g(506);
  Checker ck("Predicates.MatchesRationalWithSubnormalCoordinates");
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (int it = 0; it < 200; ++it) {
    auto coord = [&]() -> double {
      const int r = randInt(g, 0, 3);
      if (r == 0)
        return randInt(g, -16, 16) * tiny;
      if (r == 1)
        return randomExp(g, -1074, -1022);
      return randomExp(g, -1060, -1000);
    };
    Config c2, c3;
    c2.dim = 2;
    c3.dim = 3;
    for (int i = 0; i < 8; ++i)
      c2.c.push_back(coord());
    for (int i = 0; i < 15; ++i)
      c3.c.push_back(coord());
    Config o2 = c2, o3 = c3;
    o2.c.resize(6);
    o3.c.resize(12);
    checkOrient(ck, o2, refOrient(o2));
    checkOrient(ck, o3, refOrient(o3));
    checkInSphere(ck, c2, refInSphere(c2));
    checkInSphere(ck, c3, refInSphere(c3));
    Config cp = o3; // plane z = x
    for (std::size_t i = 0; i < 4; ++i)
      cp.p(i)[2] = cp.p(i)[0];
    if (!refCollinear3d(cp))
      checkCoplanar(ck, cp, refCoplanarIncircle(cp));
  }
}

// ---------------------------------------------------------------------------------------------
// 5. Symmetry
// ---------------------------------------------------------------------------------------------

// Every transposition of two points flips orient2d/3d, incircle and insphere.
TEST(Predicates, SwappingTwoPointsFlipsSign)
{
  Rng g(601);
  Checker ck("Predicates.SwappingTwoPointsFlipsSign");
  for (int it = 0; it < 300; ++it) {
    for (std::size_t dim = 2; dim <= 3; ++dim) {
      std::vector<std::pair<Pred, Config>> cases;
      const bool degenerate = it % 3 == 0;
      cases.emplace_back(Pred::Orient,
                         degenerate ? degenerateOrientConfig(g, dim, 20, 10)
                                    : randomConfig(g, dim, dim + 1, it % 2 == 0));
      Config sph = degenerate ? cosphericalConfig(g, dim, 20) : randomConfig(g, dim, dim + 2, true);
      if (it % 3 == 1)
        nudgeRandom(g, sph);
      cases.emplace_back(Pred::InSphere, sph);
      for (const auto& pc : cases) {
        const Config& cf = pc.second;
        const int s0 = callPred(pc.first, cf, Stage::Adaptive);
        for (std::size_t i = 0; i < cf.size(); ++i)
          for (std::size_t j = i + 1; j < cf.size(); ++j) {
            Config sw = cf;
            sw.swapPoints(i, j);
            for (const Stage s : kStages)
              ck.expect(predName(pc.first, dim) + " swapped " + stageName(s),
                        callPred(pc.first, sw, s),
                        -s0,
                        sw);
          }
      }
    }
  }
}

// Perturbed predicates flip when two points are swapped together with their ids, on
// degenerate inputs where the perturbation decides; coplanarIncirclePerturbed is invariant
// under permutations of a, b, c (with ids), as is coplanarIncircle.
TEST(Predicates, PerturbedSwapWithIdsFlipsSign)
{
  Rng g(602);
  Checker ck("Predicates.PerturbedSwapWithIdsFlipsSign");
  for (int it = 0; it < 300; ++it) {
    for (std::size_t dim = 2; dim <= 3; ++dim) {
      const Config cf = cosphericalConfig(g, dim, 20);
      const Ids ids = randomIds(g, cf.size());
      const int s0 = callInSpherePerturbed(cf, ids);
      for (std::size_t i = 0; i < cf.size(); ++i)
        for (std::size_t j = i + 1; j < cf.size(); ++j) {
          Config sw = cf;
          Ids swid = ids;
          sw.swapPoints(i, j);
          std::swap(swid[i], swid[j]);
          ck.expect(predName(Pred::InSphere, dim) + "Perturbed swapped with ids",
                    callInSpherePerturbed(sw, swid),
                    -s0,
                    sw,
                    &swid);
        }
    }
    const Config cc = it % 2 ? cocircular3dConfig(g, 20) : randomCoplanarConfig(g, true);
    const Ids ids = randomIds(g, 4);
    const int p0 = callCoplanarPerturbed(cc, ids);
    const int u0 = callCoplanar(cc, Stage::Adaptive);
    std::array<std::size_t, 3> perm = {0, 1, 2};
    while (std::next_permutation(perm.begin(), perm.end())) {
      Config pc = cc;
      Ids pid = ids;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t k = 0; k < 3; ++k)
          pc.p(i)[k] = cc.p(perm[i])[k];
        pid[i] = ids[perm[i]];
      }
      ck.expect("coplanarIncirclePerturbed abc permuted with ids",
                callCoplanarPerturbed(pc, pid),
                p0,
                pc,
                &pid);
      for (const Stage s : kStages)
        ck.expect(std::string("coplanarIncircle abc permuted ") + stageName(s),
                  callCoplanar(pc, s),
                  u0,
                  pc);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 6. collinear3d
// ---------------------------------------------------------------------------------------------

// Exactly collinear integer points (true), the same moved by 1..3 ulps, random points,
// duplicated points, and extreme magnitudes; the rational cross product decides.
TEST(Collinear3d, MatchesRationalOnCollinearAndUlpOff)
{
  Rng g(701);
  Checker ck("Collinear3d.MatchesRationalOnCollinearAndUlpOff");
  auto check = [&](const Config& cf) {
    ck.expect("collinear3d",
              pr::collinear3d(cf.p(0), cf.p(1), cf.p(2)) ? 1 : 0,
              refCollinear3d(cf) ? 1 : 0,
              cf);
  };
  for (int it = 0; it < 3000; ++it) {
    Config cf;
    cf.dim = 3;
    std::array<double, 3> a, d;
    const int abits = randInt(g, 0, 48), dbits = randInt(g, 0, 44);
    for (std::size_t k = 0; k < 3; ++k) {
      a[k] = randInteger(g, abits);
      d[k] = randInteger(g, dbits);
    }
    for (int i = 0; i < 3; ++i) {
      const double t = static_cast<double>(i == 0 ? 0 : randInt(g, -8, 8));
      for (std::size_t k = 0; k < 3; ++k)
        cf.c.push_back(a[k] + t * d[k]);
    }
    const int k2 = randInt(g, -990, 990);
    if (it % 4 == 3)
      scaleExactly(cf, k2); // leaves cf unchanged when the scaling is not exact
    ck.expect("reference collinear", refCollinear3d(cf) ? 1 : 0, 1, cf);
    check(cf);
    Config off = cf;
    nudgeRandom(g, off);
    check(off);
    if (it % 10 == 0) {
      check(randomConfig(g, 3, 3, it % 20 == 0));
      Config dup = randomConfig(g, 3, 3, true);
      for (std::size_t k = 0; k < 3; ++k)
        dup.p(2)[k] = dup.p(0)[k];
      ck.expect("duplicate points", pr::collinear3d(dup.p(0), dup.p(1), dup.p(2)) ? 1 : 0, 1, dup);
      check(extremeConfig(g, Pred::Orient, 3, it % 40 == 0 ? 0 : 1));
    }
  }
  // Tiny differences of huge (or tiny) numbers: B + (a + t d) * ulp(B), exactly collinear.
  for (int it = 0; it < 300; ++it) {
    Config lattice = degenerateOrientConfig(g, 3, 4, 3);
    for (std::size_t k = 0; k < 3; ++k) { // make the three points collinear: c = a + 2 (b - a)
      lattice.p(2)[k] = 2 * lattice.p(1)[k] - lattice.p(0)[k];
    }
    lattice.c.resize(9);
    Config cf = toTinyBox(g, lattice);
    ck.expect("reference collinear (tiny box)", refCollinear3d(cf) ? 1 : 0, 1, cf);
    check(cf);
    nudgeRandom(g, cf);
    check(cf);
  }
}

// ---------------------------------------------------------------------------------------------
// 7. The harness can fail
// ---------------------------------------------------------------------------------------------

// Deliberately compares orient3d with a NEGATED reference: the checker must report a failure,
// and every non-degenerate random case must count as a mismatch. This shows that the
// comparisons above are not vacuous.
TEST(HarnessSelfTest, DetectsDeliberatelyWrongReference)
{
  Rng g(801);
  const Config cf = randomConfig(g, 3, 4, false);
  EXPECT_NONFATAL_FAILURE(
      {
        Checker ck("HarnessSelfTest (expected to fail once)");
        ck.expect(
            "orient3d vs negated reference", callOrient(cf, Stage::Adaptive), -refOrient(cf), cf);
      },
      "orient3d vs negated reference mismatch");

  Checker quiet("HarnessSelfTest.quiet", true);
  int nonzero = 0;
  for (int it = 0; it < 300; ++it) {
    const Config c = randomConfig(g, 3, 5, it % 2 == 0);
    const int wrong = -refInSphere(c);
    nonzero += wrong != 0 ? 1 : 0;
    for (const Stage s : kStages)
      quiet.expect("insphere vs negated reference", callInSphere(c, s), wrong, c);
  }
  EXPECT_EQ(nonzero, 300);
  EXPECT_EQ(quiet.failures(), quiet.checks());
  EXPECT_EQ(quiet.checks(), 900u);
}

class TotalReport : public ::testing::Environment
{
public:
  void
  TearDown() override
  {
    std::printf("[  checks  ] total: %zu predicate checks\n", g_total_checks);
  }
};

[[maybe_unused]] ::testing::Environment* const g_total_report =
    ::testing::AddGlobalTestEnvironment(new TotalReport);

} // namespace
