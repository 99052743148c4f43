/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */

// Tests of pcl_gamma::Delaunay3D: validity on random, degenerate and real inputs; agreement
// with an exact brute-force reference (DESIGN §2); structure accessors; bad input (DESIGN §4);
// determinism. Heavy cases have "Heavy" in their name, so that slow configurations (sanitizers)
// can drop them with --gtest_filter=-*Heavy*. All random inputs use fixed seeds.

#include "cpp_int.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace
{

using pcl_gamma::Delaunay3D;
using pcl_gamma::DelaunayStatus;
using Code = DelaunayStatus::Code;
using Points = std::vector<double>;
using Cell = std::array<std::uint32_t, 4>;
using Tri = std::array<std::uint32_t, 3>;
using BigInt = boost::multiprecision::cpp_int;
/** \brief Fixed-width integers for the brute-force reference: no heap allocation, so much faster
 * (also under sanitizers); "checked" throws on overflow instead of wrapping, so a result is exact
 * or the test fails. */
using ExactInt = boost::multiprecision::number<
    boost::multiprecision::cpp_int_backend<1024,
                                           1024,
                                           boost::multiprecision::signed_magnitude,
                                           boost::multiprecision::checked,
                                           void>>;
using Rational = boost::multiprecision::cpp_rational;

constexpr std::uint32_t kInf = Delaunay3D::kInfinite;
constexpr std::uint32_t kNone = Delaunay3D::kNone;
constexpr double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// Inputs

/** \brief splitmix64 with our own distributions: the same numbers with every standard library
 * (std::uniform_real_distribution and std::shuffle are implementation-defined). */
class Rng
{
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t
  next()
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

  /** \brief Uniform in [0, 1): a random multiple of 2^-53. */
  double
  uniform()
  {
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
  }

  double
  uniform(double lo, double hi)
  {
    return lo + (hi - lo) * uniform();
  }

  /** \brief Standard normal (Box-Muller). */
  double
  gaussian()
  {
    const double u1 = 1.0 - uniform(); // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

  std::size_t
  below(std::size_t n)
  {
    return static_cast<std::size_t>(next() % n);
  }

private:
  std::uint64_t state_;
};

void
addPoint(Points& xyz, double x, double y, double z)
{
  xyz.push_back(x);
  xyz.push_back(y);
  xyz.push_back(z);
}

std::size_t
numPointsOf(const Points& xyz)
{
  return xyz.size() / 3;
}

Points
randomCube(std::size_t n, std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz;
  for (std::size_t i = 0; i < n; ++i)
    addPoint(xyz, rng.uniform(), rng.uniform(), rng.uniform());
  return xyz;
}

/** \brief Random unit vector (not exactly unit: rounded). */
void
randomDirection(Rng& rng, double& x, double& y, double& z)
{
  double len = 0.0;
  do {
    x = rng.gaussian();
    y = rng.gaussian();
    z = rng.gaussian();
    len = std::sqrt(x * x + y * y + z * z);
  }
  while (len < 1e-3);
  x /= len;
  y /= len;
  z /= len;
}

Points
sphereWithNoise(std::size_t n, std::uint64_t seed, double noise)
{
  Rng rng(seed);
  Points xyz;
  for (std::size_t i = 0; i < n; ++i) {
    double x, y, z;
    randomDirection(rng, x, y, z);
    const double r = 1.0 + noise * rng.uniform(-1.0, 1.0);
    addPoint(xyz, r * x, r * y, r * z);
  }
  return xyz;
}

/** \brief x / |x| for Gaussian x: on the unit sphere up to rounding, so nearly co-spherical. */
Points
normalisedSphere(std::size_t n, std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz;
  for (std::size_t i = 0; i < n; ++i) {
    double x, y, z;
    randomDirection(rng, x, y, z);
    addPoint(xyz, x, y, z);
  }
  return xyz;
}

/** \brief Dense Gaussian blobs plus a sparse uniform background. */
Points
clustered(std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz;
  for (int blob = 0; blob < 6; ++blob) {
    const double cx = rng.uniform(), cy = rng.uniform(), cz = rng.uniform();
    const double sigma = (blob % 2 == 0) ? 1e-3 : 1e-5;
    for (int i = 0; i < 400; ++i)
      addPoint(xyz,
               cx + sigma * rng.gaussian(),
               cy + sigma * rng.gaussian(),
               cz + sigma * rng.gaussian());
  }
  for (int i = 0; i < 300; ++i)
    addPoint(xyz, rng.uniform(), rng.uniform(), rng.uniform());
  return xyz;
}

/** \brief All integer points of [0, k)^3. */
Points
grid(int k)
{
  Points xyz;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < k; ++l)
        addPoint(xyz, i, j, l);
  return xyz;
}

/** \brief The integer points of [0, k]^3 that lie on the boundary of the cube. */
Points
cubeSurface(int k)
{
  Points xyz;
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j)
      for (int l = 0; l <= k; ++l)
        if (i == 0 || i == k || j == 0 || j == k || l == 0 || l == k)
          addPoint(xyz, i, j, l);
  return xyz;
}

/** \brief Points with z = 1e-12 * random plus four points well off that plane. */
Points
nearlyCoplanar(std::size_t n, std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz;
  for (std::size_t i = 0; i < n; ++i)
    addPoint(xyz, rng.uniform(), rng.uniform(), 1e-12 * rng.uniform());
  addPoint(xyz, 0.5, 0.5, 1.0);
  addPoint(xyz, 0.25, 0.75, -1.0);
  addPoint(xyz, -1.0, -1.0, 0.5);
  addPoint(xyz, 2.0, 2.0, -0.5);
  return xyz;
}

/** \brief Random points on the planes z = 0, 1, ..., planes - 1. */
Points
parallelPlanes(int planes, std::size_t per_plane, std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz;
  for (int p = 0; p < planes; ++p)
    for (std::size_t i = 0; i < per_plane; ++i)
      addPoint(xyz, rng.uniform(), rng.uniform(), p);
  return xyz;
}

/** \brief All integer points with x^2 + y^2 + z^2 = r^2: exactly co-spherical. */
Points
integerSphere(int r)
{
  Points xyz;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y) {
      const long long z2 = static_cast<long long>(r) * r - static_cast<long long>(x) * x -
                           static_cast<long long>(y) * y;
      if (z2 < 0)
        continue;
      long long z = static_cast<long long>(std::llround(std::sqrt(static_cast<double>(z2))));
      while (z * z > z2)
        --z;
      while ((z + 1) * (z + 1) <= z2)
        ++z;
      if (z * z != z2)
        continue;
      addPoint(xyz, x, y, static_cast<double>(z));
      if (z != 0)
        addPoint(xyz, x, y, static_cast<double>(-z));
    }
  return xyz;
}

Points
scaled(const Points& xyz, int exponent)
{
  Points out(xyz);
  for (double& v : out)
    v = std::ldexp(v, exponent);
  return out;
}

Points
permuted(const Points& xyz, const std::vector<std::uint32_t>& perm)
{
  Points out;
  for (std::uint32_t i : perm)
    addPoint(out, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  return out;
}

std::vector<std::uint32_t>
randomPermutation(std::size_t n, std::uint64_t seed)
{
  std::vector<std::uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  Rng rng(seed);
  for (std::size_t i = n; i > 1; --i)
    std::swap(perm[i - 1], perm[rng.below(i)]);
  return perm;
}

std::string
testDataPath(const std::string& name)
{
  return std::string(PCL_GAMMA_TEST_DATA_DIR) + "/" + name;
}

std::string
sharedDataPath(const std::string& name)
{
  return std::string(PCL_GAMMA_SHARED_DATA_DIR) + "/" + name;
}

bool
fileExists(const std::string& path)
{
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

const char*
codeName(Code code)
{
  switch (code) {
  case Code::Ok:
    return "Ok";
  case Code::TooFewPoints:
    return "TooFewPoints";
  case Code::NonFinite:
    return "NonFinite";
  case Code::AllCollinear:
    return "AllCollinear";
  case Code::AllCoplanar:
    return "AllCoplanar";
  case Code::TooManyPoints:
    return "TooManyPoints";
  case Code::NotBuilt:
    return "NotBuilt";
  }
  return "(unknown code)";
}

// ------------------------------------------------------------------------------------------------
// Independent bookkeeping

/** \brief For each point, the first point with equal coordinates (computed without the library;
 * -0.0 equals 0.0, as for the geometry). */
std::vector<std::uint32_t>
firstOccurrence(const Points& xyz)
{
  const std::size_t n = numPointsOf(xyz);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  const auto key = [&xyz](std::uint32_t i) {
    return std::make_tuple(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  };
  std::stable_sort(order.begin(), order.end(), [&key](std::uint32_t a, std::uint32_t b) {
    return key(a) < key(b);
  });
  std::vector<std::uint32_t> rep(n);
  for (std::size_t k = 0; k < n;) {
    std::size_t end = k + 1;
    while (end < n && key(order[end]) == key(order[k]))
      ++end;
    for (std::size_t m = k; m < end; ++m)
      rep[order[m]] = order[k]; // stable sort: order[k] is the smallest index of its group
    k = end;
  }
  return rep;
}

std::size_t
countDistinct(const std::vector<std::uint32_t>& rep)
{
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < rep.size(); ++i)
    distinct += (rep[i] == i) ? 1 : 0;
  return distinct;
}

std::vector<Cell>
finiteCells(const Delaunay3D& dt, const std::vector<std::uint32_t>* relabel = nullptr)
{
  std::vector<Cell> cells;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    if (dt.isInfinite(c))
      continue;
    Cell q;
    for (int i = 0; i < 4; ++i)
      q[i] = relabel ? (*relabel)[dt.vertex(c, i)] : dt.vertex(c, i);
    std::sort(q.begin(), q.end());
    cells.push_back(q);
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

std::vector<Tri>
hullTriangles(const Delaunay3D& dt)
{
  std::vector<Tri> tris;
  for (const auto& face : dt.hullFaces()) {
    Tri t;
    dt.hullTriangle(face.first, t.data());
    std::sort(t.begin(), t.end());
    tris.push_back(t);
  }
  std::sort(tris.begin(), tris.end());
  return tris;
}

std::uint64_t
edgeKey(std::uint32_t a, std::uint32_t b)
{
  if (a > b)
    std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/** \brief Checks what every successful build must satisfy: status, validate(), one vertex per
 * distinct point and the duplicate bookkeeping, all against an independent count. */
void
expectValidDelaunay(const Delaunay3D& dt, const Points& xyz)
{
  const std::size_t n = numPointsOf(xyz);
  ASSERT_TRUE(dt.status().ok()) << codeName(dt.status().code) << ": " << dt.status().message;
  EXPECT_TRUE(dt.status().message.empty()) << dt.status().message;
  std::string why;
  EXPECT_TRUE(dt.validate(&why)) << why;

  const std::vector<std::uint32_t> rep = firstOccurrence(xyz);
  const std::size_t distinct = countDistinct(rep);
  EXPECT_EQ(dt.numPoints(), n);
  EXPECT_EQ(dt.status().points, n);
  EXPECT_EQ(dt.numVertices(), distinct);
  EXPECT_EQ(dt.status().duplicates, n - distinct);
  ASSERT_EQ(dt.duplicates().size(), n - distinct);

  std::size_t bad_rep = 0;
  std::uint32_t first_bad = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (dt.representative(v) != rep[v] && bad_rep++ == 0)
      first_bad = v;
  EXPECT_EQ(bad_rep, 0u) << "first wrong representative: point " << first_bad << " -> "
                         << dt.representative(first_bad) << ", expected " << rep[first_bad];
  std::uint32_t previous = 0;
  for (std::size_t k = 0; k < dt.duplicates().size(); ++k) {
    const auto& dup = dt.duplicates()[k];
    ASSERT_LT(dup.first, n);
    ASSERT_LT(dup.second, dup.first) << "a duplicate merges into an earlier point";
    EXPECT_EQ(dup.second, rep[dup.first]);
    EXPECT_TRUE(k == 0 || dup.first > previous) << "duplicates() is in input order";
    previous = dup.first;
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(dt.point(dup.first)[i], dt.point(dup.second)[i]);
  }

  // Every distinct point appears in a cell, no duplicate does, and ids are in range.
  EXPECT_EQ(dt.numCells(), dt.numFiniteCells() + dt.numHullFaces());
  EXPECT_GT(dt.numFiniteCells(), 0u);
  std::vector<char> seen(n, 0);
  std::size_t infinite_cells = 0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    infinite_cells += dt.isInfinite(c) ? 1 : 0;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = dt.vertex(c, i);
      if (v == kInf)
        continue;
      ASSERT_LT(v, n) << "cell " << c;
      seen[v] = 1;
    }
  }
  EXPECT_EQ(infinite_cells, dt.numHullFaces());
  std::size_t missing = 0, merged_used = 0;
  for (std::uint32_t v = 0; v < n; ++v) {
    missing += (rep[v] == v && !seen[v]) ? 1 : 0;
    merged_used += (rep[v] != v && seen[v]) ? 1 : 0;
  }
  EXPECT_EQ(missing, 0u) << "distinct points that are not vertices";
  EXPECT_EQ(merged_used, 0u) << "merged duplicates used as vertices";
}

void
buildAndCheck(const Points& xyz, Delaunay3D& dt)
{
  EXPECT_TRUE(dt.build(xyz)) << codeName(dt.status().code) << ": " << dt.status().message;
  expectValidDelaunay(dt, xyz);
}

void
buildAndCheck(const Points& xyz)
{
  Delaunay3D dt;
  buildAndCheck(xyz, dt);
}

// ------------------------------------------------------------------------------------------------
// Exact reference, independent of the library's predicates

template <class Num>
int
sgn(const Num& v)
{
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

/** \brief x == m * 2^e exactly, with m odd (or m = 0). */
void
splitDouble(double x, std::int64_t& m, int& e)
{
  m = 0;
  e = 0;
  if (x == 0.0)
    return;
  int ex = 0;
  const double f = std::frexp(x, &ex); // x = f * 2^ex, 0.5 <= |f| < 1, exact
  m = static_cast<std::int64_t>(std::ldexp(f, 53));
  e = ex - 53;
  while (m % 2 == 0) {
    m /= 2;
    ++e;
  }
}

BigInt
powerOfTwo(int e)
{
  return BigInt(1) << static_cast<unsigned>(e);
}

/** \brief The coordinates as exact rationals. */
std::vector<Rational>
rationalCoordinates(const Points& xyz)
{
  std::vector<Rational> out;
  for (double v : xyz) {
    std::int64_t m;
    int e;
    splitDouble(v, m, e);
    Rational q = Rational(BigInt(m));
    if (e >= 0)
      q *= Rational(powerOfTwo(e));
    else
      q /= Rational(powerOfTwo(-e));
    out.push_back(q);
  }
  return out;
}

/** \brief The coordinates times their common denominator 2^-emin: integers, so that integer
 * arithmetic on them is exact rational arithmetic (and much faster than cpp_rational). */
template <class Int = ExactInt>
std::vector<Int>
integerCoordinates(const Points& xyz)
{
  int emin = std::numeric_limits<int>::max();
  for (double v : xyz) {
    std::int64_t m;
    int e;
    splitDouble(v, m, e);
    if (m != 0)
      emin = std::min(emin, e);
  }
  std::vector<Int> out;
  for (double v : xyz) {
    std::int64_t m;
    int e;
    splitDouble(v, m, e);
    out.push_back(m == 0 ? Int(0) : Int(Int(m) * (Int(1) << static_cast<unsigned>(e - emin))));
  }
  return out;
}

/** \brief Orientation and in-sphere tests written from the determinants, on exact numbers. */
template <class Num>
class ExactReference
{
public:
  explicit ExactReference(std::vector<Num> xyz) : p_(std::move(xyz)), lift_(p_.size() / 3)
  {
    for (std::size_t i = 0; i < lift_.size(); ++i)
      lift_[i] = x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1) + x(i, 2) * x(i, 2);
  }

  std::size_t
  size() const
  {
    return lift_.size();
  }

  const Num&
  x(std::size_t i, int k) const
  {
    return p_[3 * i + k];
  }

  /** \brief det[b-a; c-a; d-a] = 6 * signed volume; positive means positively oriented (the
   * library's orient3d convention). */
  Num
  orientValue(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    Num m[3][3];
    const std::size_t rows[3] = {b, c, d};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k)
        m[r][k] = x(rows[r], k) - x(a, k);
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }

  int
  orient(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    return sgn(orientValue(a, b, c, d));
  }

  /**
   * \brief Coefficients s of D(e) = s0 ex + s1 ey + s2 ez + s3 |e|^2 + s4, the 5x5 determinant
   * with rows (px, py, pz, |p|^2, 1) for p = a, b, c, d, e, expanded along the row of e.
   *
   * D vanishes at a, b, c, d and its |e|^2 coefficient s3 is orient(a,b,c,d) =: O, so
   * D(e) = O (|e - m|^2 - R^2) for the circumsphere (m, R): e is strictly inside iff D(e) has
   * the sign opposite to O.
   */
  std::array<Num, 5>
  sphere(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    const std::size_t ids[4] = {a, b, c, d};
    Num row[4][5];
    for (int r = 0; r < 4; ++r) {
      for (int k = 0; k < 3; ++k)
        row[r][k] = x(ids[r], k);
      row[r][3] = lift_[ids[r]];
      row[r][4] = 1;
    }
    // 2x2 minors of rows (0, 1) and of rows (2, 3), for every pair of columns p < q.
    Num m01[5][5], m23[5][5];
    for (int p = 0; p < 5; ++p)
      for (int q = p + 1; q < 5; ++q) {
        m01[p][q] = row[0][p] * row[1][q] - row[0][q] * row[1][p];
        m23[p][q] = row[2][p] * row[3][q] - row[2][q] * row[3][p];
      }
    std::array<Num, 5> s;
    for (int k = 0; k < 5; ++k) {
      int col[4], j = 0;
      for (int q = 0; q < 5; ++q)
        if (q != k)
          col[j++] = q;
      // Laplace expansion of the 4x4 minor along its first two rows.
      const Num det =
          m01[col[0]][col[1]] * m23[col[2]][col[3]] - m01[col[0]][col[2]] * m23[col[1]][col[3]] +
          m01[col[0]][col[3]] * m23[col[1]][col[2]] + m01[col[1]][col[2]] * m23[col[0]][col[3]] -
          m01[col[1]][col[3]] * m23[col[0]][col[2]] + m01[col[2]][col[3]] * m23[col[0]][col[1]];
      s[k] = (k % 2 == 0) ? det : Num(-det); // cofactor sign (-1)^(5 + (k + 1))
    }
    return s;
  }

  /** \brief Sign of D(e) for the sphere coefficients \a s. */
  int
  sideOfSphere(const std::array<Num, 5>& s, std::size_t e) const
  {
    return sgn(Num(s[0] * x(e, 0) + s[1] * x(e, 1) + s[2] * x(e, 2) + s[3] * lift_[e] + s[4]));
  }

  /** \brief +1 when e is strictly inside the circumsphere of a, b, c, d (any orientation), -1
   * outside, 0 on it; 0 also when a, b, c, d are co-planar. */
  int
  inSphere(std::size_t a, std::size_t b, std::size_t c, std::size_t d, std::size_t e) const
  {
    const std::array<Num, 5> s = sphere(a, b, c, d);
    return -sgn(s[3]) * sideOfSphere(s, e);
  }

private:
  std::vector<Num> p_;
  std::vector<Num> lift_;
};

struct BruteForceResult
{
  std::vector<Cell> cells; ///< sorted quadruples with an empty circumsphere
  std::vector<Tri> hull;   ///< sorted triples with every other point strictly on one side
  std::size_t ties = 0;    ///< degeneracies that would make the answer non-unique
};

/** \brief All Delaunay cells and hull triangles of points in general position, by enumeration. */
template <class Num>
BruteForceResult
bruteForce(const ExactReference<Num>& ref)
{
  BruteForceResult res;
  const std::size_t n = ref.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        for (std::size_t d = c + 1; d < n; ++d) {
          const std::array<Num, 5> s = ref.sphere(a, b, c, d);
          const int o = sgn(s[3]);
          if (o == 0) {
            ++res.ties; // four co-planar points
            continue;
          }
          bool empty = true, tie = false;
          for (std::size_t e = 0; e < n && empty; ++e) {
            if (e == a || e == b || e == c || e == d)
              continue;
            const int side = ref.sideOfSphere(s, e);
            tie = tie || side == 0;
            empty = side != -o;
          }
          if (empty) {
            res.ties += tie ? 1 : 0;
            res.cells.push_back(
                {std::uint32_t(a), std::uint32_t(b), std::uint32_t(c), std::uint32_t(d)});
          }
        }
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        int pos = 0, neg = 0, zero = 0;
        for (std::size_t e = 0; e < n && !(pos && neg); ++e) {
          if (e == a || e == b || e == c)
            continue;
          const int side = ref.orient(a, b, c, e);
          pos += side > 0 ? 1 : 0;
          neg += side < 0 ? 1 : 0;
          zero += side == 0 ? 1 : 0;
        }
        if (pos && neg)
          continue;
        if (zero)
          ++res.ties;
        else
          res.hull.push_back({std::uint32_t(a), std::uint32_t(b), std::uint32_t(c)});
      }
  return res;
}

/** \brief The library's tetrahedrization equals the brute-force one (general position). */
template <class Num>
void
expectMatchesBruteForce(const Points& xyz, const std::vector<Num>& exact)
{
  const ExactReference<Num> ref(exact);
  const BruteForceResult expected = bruteForce(ref);
  ASSERT_EQ(expected.ties, 0u) << "input not in general position: choose another seed";

  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz)) << dt.status().message;
  std::string why;
  EXPECT_TRUE(dt.validate(&why)) << why;
  EXPECT_EQ(dt.numFiniteCells(), expected.cells.size());
  const std::vector<Cell> cells = finiteCells(dt);
  std::size_t unexpected = 0;
  for (const Cell& q : cells)
    if (!std::binary_search(expected.cells.begin(), expected.cells.end(), q) && unexpected++ < 3)
      ADD_FAILURE() << "cell " << q[0] << " " << q[1] << " " << q[2] << " " << q[3]
                    << " is not Delaunay";
  EXPECT_EQ(unexpected, 0u);
  EXPECT_TRUE(cells == expected.cells);

  EXPECT_EQ(dt.numHullFaces(), expected.hull.size());
  EXPECT_TRUE(hullTriangles(dt) == expected.hull);

  // Finite cells are stored positively oriented (exact reference orientation).
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    if (!dt.isInfinite(c)) {
      EXPECT_EQ(ref.orient(dt.vertex(c, 0), dt.vertex(c, 1), dt.vertex(c, 2), dt.vertex(c, 3)), 1)
          << "cell " << c;
    }
  }
}

/**
 * \brief For degenerate input, where the tetrahedrization is not unique: with the exact
 * reference, every finite cell is positively oriented and has no vertex strictly inside its
 * circumsphere, every hull triangle has no vertex strictly outside, and the cells' volumes add up
 * to the volume enclosed by the hull (so they tile it).
 */
void
expectWeaklyDelaunay(const Delaunay3D& dt, const Points& xyz)
{
  const ExactReference<ExactInt> ref(integerCoordinates(xyz));
  const std::vector<std::uint32_t> rep = firstOccurrence(xyz);
  ExactInt cell_volume = 0;
  std::size_t bad = 0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    if (dt.isInfinite(c))
      continue;
    const std::uint32_t a = dt.vertex(c, 0), b = dt.vertex(c, 1), cc = dt.vertex(c, 2),
                        d = dt.vertex(c, 3);
    const ExactInt vol = ref.orientValue(a, b, cc, d);
    if (vol <= 0 && bad++ < 3)
      ADD_FAILURE() << "cell " << c << " is not positively oriented";
    cell_volume += vol;
    const std::array<ExactInt, 5> s = ref.sphere(a, b, cc, d);
    const int o = sgn(s[3]);
    for (std::uint32_t e = 0; e < ref.size(); ++e) {
      if (rep[e] != e || e == a || e == b || e == cc || e == d)
        continue;
      if (ref.sideOfSphere(s, e) == -o && bad++ < 3)
        ADD_FAILURE() << "point " << e << " is strictly inside the circumsphere of cell " << c
                      << " (" << a << " " << b << " " << cc << " " << d << ")";
    }
  }
  ExactInt hull_volume = 0;
  for (const auto& face : dt.hullFaces()) {
    std::uint32_t t[3];
    dt.hullTriangle(face.first, t);
    // det[p0; p1; p2] = 6 * signed volume of (origin, p0, p1, p2); summed over an outward closed
    // surface it is 6 * the enclosed volume.
    ExactInt det =
        ref.x(t[0], 0) * (ref.x(t[1], 1) * ref.x(t[2], 2) - ref.x(t[1], 2) * ref.x(t[2], 1)) -
        ref.x(t[0], 1) * (ref.x(t[1], 0) * ref.x(t[2], 2) - ref.x(t[1], 2) * ref.x(t[2], 0)) +
        ref.x(t[0], 2) * (ref.x(t[1], 0) * ref.x(t[2], 1) - ref.x(t[1], 1) * ref.x(t[2], 0));
    hull_volume += det;
    for (std::uint32_t e = 0; e < ref.size(); ++e)
      if (rep[e] == e && ref.orient(t[0], t[1], t[2], e) > 0 && bad++ < 3)
        ADD_FAILURE() << "point " << e << " is outside hull triangle " << t[0] << " " << t[1] << " "
                      << t[2];
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_TRUE(cell_volume == hull_volume)
      << "6 * cell volume " << cell_volume << " != 6 * hull volume " << hull_volume;
}

// ------------------------------------------------------------------------------------------------
// Structure checks

/** \brief neighbor()/mirrorIndex() are mutually inverse and neighbours share the face. */
void
expectNeighborSymmetry(const Delaunay3D& dt)
{
  std::size_t bad = 0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t nb = dt.neighbor(c, i);
      const int j = dt.mirrorIndex(c, i);
      if (nb >= dt.numCells() || j < 0 || j > 3) {
        if (bad++ < 3)
          ADD_FAILURE() << "cell " << c << " face " << i << ": neighbour " << nb << " mirror " << j;
        continue;
      }
      std::array<std::uint32_t, 3> f1, f2;
      for (int k = 0, m = 0; k < 4; ++k)
        if (k != i)
          f1[m++] = dt.vertex(c, k);
      for (int k = 0, m = 0; k < 4; ++k)
        if (k != j)
          f2[m++] = dt.vertex(nb, k);
      std::sort(f1.begin(), f1.end());
      std::sort(f2.begin(), f2.end());
      const bool ok = nb != c && dt.neighbor(nb, j) == c && dt.mirrorIndex(nb, j) == i &&
                      f1 == f2 && dt.indexOf(nb, dt.vertex(c, i)) < 0;
      if (!ok && bad++ < 3)
        ADD_FAILURE() << "cell " << c << " face " << i << " and cell " << nb << " face " << j
                      << " are not mutual neighbours sharing that face";
    }
  EXPECT_EQ(bad, 0u);
}

/** \brief vertex(), indexOf(), infiniteIndex() and isInfinite() agree. */
void
expectCellAccessorsConsistent(const Delaunay3D& dt)
{
  std::size_t bad = 0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    int inf = -1;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = dt.vertex(c, i);
      if (v == kInf)
        inf = i;
      bad += dt.indexOf(c, v) == i ? 0 : 1;
    }
    bad += dt.infiniteIndex(c) == inf ? 0 : 1;
    bad += dt.isInfinite(c) == (inf >= 0) ? 0 : 1;
  }
  EXPECT_EQ(bad, 0u);
}

/** \brief hullFaces() lists every infinite cell once; each hullTriangle() is the cell's finite
 * face, with every vertex on its inner side or plane; the hull has Euler characteristic 2. */
void
expectHullOutwardAndSpherical(const Delaunay3D& dt)
{
  const auto faces = dt.hullFaces();
  EXPECT_EQ(faces.size(), dt.numHullFaces());
  std::vector<std::uint32_t> listed;
  std::vector<std::uint32_t> hull_vertices;
  std::vector<std::uint64_t> hull_edges;
  std::size_t bad = 0;
  for (const auto& face : faces) {
    const std::uint32_t c = face.first;
    ASSERT_LT(c, dt.numCells());
    listed.push_back(c);
    EXPECT_TRUE(dt.isInfinite(c));
    EXPECT_EQ(dt.infiniteIndex(c), face.second);
    ASSERT_TRUE(face.second >= 0 && face.second < 4);
    EXPECT_EQ(dt.vertex(c, face.second), kInf);
    const std::uint32_t behind = dt.neighbor(c, face.second);
    ASSERT_LT(behind, dt.numCells());
    EXPECT_FALSE(dt.isInfinite(behind));

    std::uint32_t t[3];
    dt.hullTriangle(c, t);
    std::array<std::uint32_t, 3> tri = {t[0], t[1], t[2]}, own;
    for (int k = 0, m = 0; k < 4; ++k)
      if (k != face.second)
        own[m++] = dt.vertex(c, k);
    std::sort(tri.begin(), tri.end());
    std::sort(own.begin(), own.end());
    EXPECT_TRUE(tri == own) << "hullTriangle is not the finite face of cell " << c;

    const double* p0 = dt.point(t[0]);
    const double* p1 = dt.point(t[1]);
    const double* p2 = dt.point(t[2]);
    const std::uint32_t apex = dt.vertex(behind, dt.mirrorIndex(c, face.second));
    if (pcl_gamma::predicates::orient3d(p0, p1, p2, dt.point(apex)) >= 0 && bad++ < 3)
      ADD_FAILURE() << "the cell behind hull face " << c << " is not on its inner side";
    for (std::uint32_t v = 0; v < dt.numPoints(); ++v)
      if (dt.representative(v) == v &&
          pcl_gamma::predicates::orient3d(p0, p1, p2, dt.point(v)) > 0 && bad++ < 3)
        ADD_FAILURE() << "vertex " << v << " is outside hull triangle " << t[0] << " " << t[1]
                      << " " << t[2];
    for (int k = 0; k < 3; ++k) {
      hull_vertices.push_back(t[k]);
      hull_edges.push_back(edgeKey(t[k], t[(k + 1) % 3]));
    }
  }
  EXPECT_EQ(bad, 0u);
  std::sort(listed.begin(), listed.end());
  EXPECT_TRUE(std::adjacent_find(listed.begin(), listed.end()) == listed.end())
      << "a cell is listed twice in hullFaces()";

  const std::size_t f = faces.size();
  std::sort(hull_edges.begin(), hull_edges.end());
  // Closed 2-manifold: each edge in exactly two triangles.
  for (std::size_t k = 0; k < hull_edges.size(); k += 2) {
    ASSERT_LT(k + 1, hull_edges.size());
    ASSERT_EQ(hull_edges[k], hull_edges[k + 1]) << "hull edge not in exactly two triangles";
    if (k + 2 < hull_edges.size()) {
      ASSERT_NE(hull_edges[k], hull_edges[k + 2]) << "hull edge in more than two triangles";
    }
  }
  const std::size_t e = hull_edges.size() / 2;
  std::sort(hull_vertices.begin(), hull_vertices.end());
  const std::size_t v = static_cast<std::size_t>(
      std::unique(hull_vertices.begin(), hull_vertices.end()) - hull_vertices.begin());
  EXPECT_EQ(static_cast<long long>(v) - static_cast<long long>(e) + static_cast<long long>(f), 2)
      << "V=" << v << " E=" << e << " F=" << f;
}

/** \brief V - E + F - C = 0 for the whole complex (the triangulated 3-sphere). */
void
expectComplexEuler(const Delaunay3D& dt)
{
  std::vector<std::uint64_t> edges;
  std::vector<Tri> faces;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    Cell q;
    for (int i = 0; i < 4; ++i)
      q[i] = dt.vertex(c, i);
    std::sort(q.begin(), q.end());
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edges.push_back(edgeKey(q[i], q[j]));
    for (int skip = 0; skip < 4; ++skip) {
      Tri t;
      for (int i = 0, m = 0; i < 4; ++i)
        if (i != skip)
          t[m++] = q[i];
      faces.push_back(t);
    }
  }
  std::sort(edges.begin(), edges.end());
  std::sort(faces.begin(), faces.end());
  const auto e = std::unique(edges.begin(), edges.end()) - edges.begin();
  const auto f = std::unique(faces.begin(), faces.end()) - faces.begin();
  const long long v = static_cast<long long>(dt.numVertices()) + 1; // with the infinite vertex
  const long long c = static_cast<long long>(dt.numCells());
  EXPECT_EQ(v - e + f - c, 0) << "V=" << v << " E=" << e << " F=" << f << " C=" << c;
  EXPECT_EQ(2 * f, 4 * c) << "every face in exactly two cells";
}

/** \brief cellsAroundEdge() (and anyCellAroundEdgeBothWays()) gives, for every edge of every cell
 * (finite edges or edges to the infinite vertex), a closed ring starting at that cell, consecutive
 * cells adjacent across a face containing the edge, every cell containing the edge exactly once. */
void
expectEdgeRings(const Delaunay3D& dt, bool infinite_edges)
{
  std::vector<std::uint64_t> edge_cells; // one key per (cell, edge)
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edge_cells.push_back(edgeKey(dt.vertex(c, i), dt.vertex(c, j)));
  std::sort(edge_cells.begin(), edge_cells.end());

  std::size_t bad = 0, rings = 0;
  for (std::uint32_t c = 0; c < dt.numCells() && bad < 3; ++c)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        if (i == j)
          continue;
        const std::uint32_t u = dt.vertex(c, i), w = dt.vertex(c, j);
        if ((u == kInf || w == kInf) != infinite_edges)
          continue;
        const std::vector<std::uint32_t> ring = dt.cellsAroundEdge(c, i, j);
        ++rings;
        const auto range = std::equal_range(edge_cells.begin(), edge_cells.end(), edgeKey(u, w));
        const auto expected = static_cast<std::size_t>(range.second - range.first);
        std::ostringstream err;
        if (ring.empty() || ring.front() != c)
          err << "ring does not start with the cell; ";
        if (ring.size() != expected)
          err << "ring has " << ring.size() << " cells, the edge is in " << expected << "; ";
        if (ring.size() < 3)
          err << "ring shorter than 3; ";
        std::vector<std::uint32_t> sorted(ring);
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
          err << "a cell repeats; ";
        // The walk both ways round: the same cells, each once, and it stops
        // at the one asked for (here the ring's middle, the last it meets).
        std::vector<std::uint32_t> both;
        const bool stopped = dt.anyCellAroundEdgeBothWays(c, i, j, [&](std::uint32_t x) {
          both.push_back(x);
          return false;
        });
        std::sort(both.begin(), both.end());
        if (stopped || both != sorted)
          err << "the walk both ways round sees other cells than the ring; ";
        const std::uint32_t middle = ring[ring.size() / 2];
        std::size_t visits = 0;
        if (!dt.anyCellAroundEdgeBothWays(c,
                                          i,
                                          j,
                                          [&](std::uint32_t x) {
                                            ++visits;
                                            return x == middle;
                                          }) ||
            visits > ring.size())
          err << "the walk both ways round does not stop at the cell asked for; ";
        for (std::size_t k = 0; k < ring.size() && err.str().empty(); ++k) {
          const std::uint32_t a = ring[k], b = ring[(k + 1) % ring.size()];
          if (a >= dt.numCells() || dt.indexOf(a, u) < 0 || dt.indexOf(a, w) < 0) {
            err << "cell " << a << " does not contain the edge; ";
            break;
          }
          bool adjacent = false;
          for (int m = 0; m < 4; ++m) {
            const std::uint32_t opposite = dt.vertex(a, m);
            adjacent = adjacent || (dt.neighbor(a, m) == b && opposite != u && opposite != w);
          }
          if (!adjacent)
            err << "cells " << a << " and " << b << " are consecutive but not adjacent across a"
                << " face containing the edge; ";
        }
        if (!err.str().empty() && bad++ < 3)
          ADD_FAILURE() << "cellsAroundEdge(" << c << ", " << i << ", " << j << ") (edge " << u
                        << "-" << w << "): " << err.str();
      }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(rings, 0u);
}

/** \brief incidentCells(): a cell containing each vertex, kNone for each merged duplicate. */
void
expectIncidentCells(const Delaunay3D& dt, const Points& xyz)
{
  const std::vector<std::uint32_t> rep = firstOccurrence(xyz);
  const std::vector<std::uint32_t> inc = dt.incidentCells();
  ASSERT_EQ(inc.size(), dt.numPoints());
  std::size_t bad = 0;
  for (std::uint32_t v = 0; v < inc.size(); ++v) {
    bool ok;
    if (rep[v] != v)
      ok = inc[v] == kNone;
    else
      ok = inc[v] < dt.numCells() && dt.indexOf(inc[v], v) >= 0 &&
           dt.vertex(inc[v], dt.indexOf(inc[v], v)) == v;
    if (!ok && bad++ < 3)
      ADD_FAILURE() << "incidentCells()[" << v << "] = " << inc[v]
                    << (rep[v] != v ? " for a duplicate" : " does not contain the vertex");
  }
  EXPECT_EQ(bad, 0u);
}

void
expectAllStructure(const Points& xyz)
{
  Delaunay3D dt;
  ASSERT_NO_FATAL_FAILURE(buildAndCheck(xyz, dt));
  expectNeighborSymmetry(dt);
  expectCellAccessorsConsistent(dt);
  expectHullOutwardAndSpherical(dt);
  expectComplexEuler(dt);
  expectIncidentCells(dt, xyz);
}

/** \brief Random points with some exact duplicates (also of duplicates) at random places. */
Points
withDuplicates(const Points& base, std::size_t extra, std::uint64_t seed)
{
  Rng rng(seed);
  Points xyz(base);
  for (std::size_t k = 0; k < extra; ++k) {
    const std::size_t src = rng.below(numPointsOf(xyz));
    const std::size_t at = rng.below(numPointsOf(xyz) + 1);
    const double p[3] = {xyz[3 * src], xyz[3 * src + 1], xyz[3 * src + 2]};
    xyz.insert(xyz.begin() + static_cast<std::ptrdiff_t>(3 * at), p, p + 3);
  }
  return xyz;
}

void
checkDataFile(const std::string& path)
{
  Points xyz;
  std::string err;
  ASSERT_TRUE(pcl_gamma::readXyz(path, xyz, &err)) << path << ": " << err;
  ASSERT_GE(numPointsOf(xyz), 4u);
  buildAndCheck(xyz);
}

// ================================================================================================
// 1. validate() and one vertex per distinct point, on many kinds of input

// Uniform random points in a cube: the general-position baseline.
TEST(Delaunay3DValid, UniformCube1k)
{
  buildAndCheck(randomCube(1000, 1));
}

// A larger uniform set (many insertions, long walks).
TEST(Delaunay3DValid, HeavyUniformCube20k)
{
  buildAndCheck(randomCube(20000, 2));
}

// Points on a sphere with relative noise 1e-4: a surface sample, most points on the hull.
TEST(Delaunay3DValid, SphereSurfaceWithNoise)
{
  buildAndCheck(sphereWithNoise(3000, 3, 1e-4));
}

// x/|x| on the unit sphere: co-spherical up to rounding, so in-sphere tests are near zero.
TEST(Delaunay3DValid, NormalisedUnitSphere)
{
  buildAndCheck(normalisedSphere(2000, 4));
}

// Dense Gaussian blobs (sigma 1e-3 and 1e-5) in a sparse background: very uneven density.
TEST(Delaunay3DValid, ClusteredBlobs)
{
  buildAndCheck(clustered(5));
}

// The 6x6x6 integer grid: co-spherical and co-planar everywhere, resolved by the perturbation.
TEST(Delaunay3DValid, Grid6)
{
  Delaunay3D dt;
  const Points xyz = grid(6);
  buildAndCheck(xyz, dt);
  expectWeaklyDelaunay(dt, xyz);
}

// The 20x20x20 integer grid: the same degeneracy at scale.
TEST(Delaunay3DValid, HeavyGrid20)
{
  buildAndCheck(grid(20));
}

// Lattice points on the surface of a cube: no interior points, huge co-planar hull facets.
TEST(Delaunay3DValid, CubeSurfaceLattice)
{
  Delaunay3D dt;
  const Points xyz = cubeSurface(10);
  buildAndCheck(xyz, dt);
  expectWeaklyDelaunay(dt, xyz);
}

// Points within 1e-12 of a plane plus four points off it: near-zero orientations everywhere.
TEST(Delaunay3DValid, NearlyCoplanar)
{
  buildAndCheck(nearlyCoplanar(1000, 6));
}

// Random points on parallel planes: exactly co-planar layers (the small set also exactly checked).
TEST(Delaunay3DValid, ParallelPlanes)
{
  buildAndCheck(parallelPlanes(5, 200, 7));
  Delaunay3D dt;
  const Points xyz = parallelPlanes(4, 30, 8);
  buildAndCheck(xyz, dt);
  expectWeaklyDelaunay(dt, xyz);
}

// A range grid on the parabolic cylinder z = 0.2 x + 0.1 y^2: every grid row is
// collinear and every pair of rows coplanar, so cavities with more than 32
// boundary vertices come one after another (as in a real range scan, bun000).
TEST(Delaunay3DValid, RangeGridOnParabolicCylinder)
{
  for (int n : {70, 80}) {
    SCOPED_TRACE("grid " + std::to_string(n));
    Points xyz;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = double(i) / n - 0.5, y = double(j) / n - 0.5;
        if (x * x + y * y <= 0.24)
          addPoint(xyz, x, y, 0.2 * x + 0.1 * y * y);
      }
    buildAndCheck(xyz);
  }
}

// All integer points on spheres of radius 25, 65 and 325: every point exactly co-spherical.
TEST(Delaunay3DValid, IntegerSpheres)
{
  for (int r : {25, 65, 325}) {
    SCOPED_TRACE("radius " + std::to_string(r));
    Delaunay3D dt;
    const Points xyz = integerSphere(r);
    buildAndCheck(xyz, dt);
    if (r <= 65)
      expectWeaklyDelaunay(dt, xyz);
  }
}

// 6630 integer points on the sphere of radius 1105.
TEST(Delaunay3DValid, HeavyIntegerSphere1105)
{
  buildAndCheck(integerSphere(1105));
}

// PCL's bunny.pcd (bundled): a real open range scan.
TEST(Delaunay3DValid, DataBunnyPcd)
{
  checkDataFile(testDataPath("bunny.pcd.xyz"));
}

// PCL's lamppost.pcd (bundled): 14 exact duplicates, merged into points with equal coordinates.
TEST(Delaunay3DValid, DataLamppostDuplicates)
{
  Points xyz;
  std::string err;
  ASSERT_TRUE(pcl_gamma::readXyz(testDataPath("lamppost.pcd.xyz"), xyz, &err)) << err;
  ASSERT_EQ(numPointsOf(xyz), 1771u);
  Delaunay3D dt;
  buildAndCheck(xyz, dt);
  EXPECT_EQ(dt.status().duplicates, 14u);
  ASSERT_EQ(dt.duplicates().size(), 14u);
  EXPECT_EQ(dt.numVertices(), 1757u);
  for (const auto& dup : dt.duplicates()) {
    const std::uint32_t r = dt.representative(dup.first);
    EXPECT_EQ(r, dup.second);
    EXPECT_EQ(dt.representative(r), r);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(dt.point(dup.first)[k], dt.point(r)[k]);
  }
}

#define PCL_GAMMA_SHARED_FILE_TEST(test_name, file)                                                \
  TEST(Delaunay3DValid, test_name)                                                                 \
  {                                                                                                \
    const std::string path = sharedDataPath(file);                                                 \
    if (!fileExists(path))                                                                         \
      GTEST_SKIP() << "shared data not found: " << path;                                           \
    checkDataFile(path);                                                                           \
  }

// Shared data (skipped when ../shared/data is absent): closed and open real surfaces; sphere.off
// has all 162 points on one sphere, elephant is genus 3, fandisk has large flat regions.
PCL_GAMMA_SHARED_FILE_TEST(SharedBunnyOff, "bunny.off.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedSphereOff, "sphere.off.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedFandiskOff, "fandisk.off.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedCheburashkaOff, "cheburashka.off.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedSpotObj, "spot.obj.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedElephantOff, "elephant.off.xyz")
PCL_GAMMA_SHARED_FILE_TEST(SharedOniXyz, "oni.xyz.xyz")
PCL_GAMMA_SHARED_FILE_TEST(HeavySharedBun000Ply, "bun000.ply.xyz")

// sphere.off: all points co-spherical, so check the result against the exact reference too.
TEST(Delaunay3DValid, SharedSphereOffExact)
{
  const std::string path = sharedDataPath("sphere.off.xyz");
  if (!fileExists(path))
    GTEST_SKIP() << "shared data not found: " << path;
  Points xyz;
  ASSERT_TRUE(pcl_gamma::readXyz(path, xyz));
  Delaunay3D dt;
  buildAndCheck(xyz, dt);
  expectWeaklyDelaunay(dt, xyz);
}

// ================================================================================================
// 2. Agreement with an exact brute-force Delaunay tetrahedrization

// The reference itself: known orientation and in/out/on answers for the unit tetrahedron, and
// the integer and rational coordinate conversions agree.
TEST(Delaunay3DBruteForce, ReferenceSanity)
{
  Points xyz;
  addPoint(xyz, 0, 0, 0);
  addPoint(xyz, 1, 0, 0);
  addPoint(xyz, 0, 1, 0);
  addPoint(xyz, 0, 0, 1);
  addPoint(xyz, 0.25, 0.25, 0.25); // inside the tetrahedron, so inside its circumsphere
  addPoint(xyz, 2, 2, 2);          // far outside
  addPoint(xyz, 1, 1, 1);          // on the circumsphere (centre (1/2,1/2,1/2))
  addPoint(xyz, 0.5, 0.5, 0.5);    // the centre
  const ExactReference<ExactInt> ref(integerCoordinates(xyz));
  const ExactReference<Rational> rref(rationalCoordinates(xyz));
  EXPECT_EQ(ref.orient(0, 1, 2, 3), 1);
  EXPECT_EQ(ref.orient(0, 2, 1, 3), -1);
  EXPECT_EQ(ref.orient(0, 1, 2, 7), 1);
  EXPECT_EQ(ref.orient(0, 1, 2, 1), 0);
  EXPECT_EQ(pcl_gamma::predicates::orient3d(&xyz[0], &xyz[3], &xyz[6], &xyz[9]), 1);
  for (const auto& perm : {Cell{0, 1, 2, 3}, Cell{0, 2, 1, 3}}) {
    const std::size_t a = perm[0], b = perm[1], c = perm[2], d = perm[3];
    EXPECT_EQ(ref.inSphere(a, b, c, d, 4), 1);
    EXPECT_EQ(ref.inSphere(a, b, c, d, 5), -1);
    EXPECT_EQ(ref.inSphere(a, b, c, d, 6), 0);
    EXPECT_EQ(ref.inSphere(a, b, c, d, 7), 1);
    EXPECT_EQ(rref.inSphere(a, b, c, d, 4), 1);
    EXPECT_EQ(rref.inSphere(a, b, c, d, 5), -1);
    EXPECT_EQ(rref.inSphere(a, b, c, d, 6), 0);
    EXPECT_EQ(sgn(ref.sphere(a, b, c, d)[3]), ref.orient(a, b, c, d));
  }
  // Both exact forms agree with each other on arbitrary doubles, including tiny and huge ones.
  Points odd;
  Rng rng(99);
  for (int i = 0; i < 30; ++i)
    odd.push_back(std::ldexp(rng.uniform(-1.0, 1.0), static_cast<int>(rng.below(200)) - 100));
  const ExactReference<BigInt> oi(integerCoordinates<BigInt>(odd));
  const ExactReference<Rational> orr(rationalCoordinates(odd));
  for (std::size_t a = 0; a + 4 < 10; ++a) {
    EXPECT_EQ(oi.orient(a, a + 1, a + 2, a + 3), orr.orient(a, a + 1, a + 2, a + 3));
    EXPECT_EQ(oi.inSphere(a, a + 1, a + 2, a + 3, a + 4),
              orr.inSphere(a, a + 1, a + 2, a + 3, a + 4));
  }
  // The fixed-width integers used by the brute-force tests agree with cpp_rational as well.
  const Points cube = normalisedSphere(9, 98);
  const ExactReference<ExactInt> ci(integerCoordinates(cube));
  const ExactReference<Rational> cr(rationalCoordinates(cube));
  for (std::size_t e = 4; e < 9; ++e) {
    EXPECT_EQ(ci.orient(0, 1, 2, e), cr.orient(0, 1, 2, e));
    EXPECT_EQ(ci.inSphere(0, 1, 2, 3, e), cr.inSphere(0, 1, 2, 3, e));
    EXPECT_EQ(ci.inSphere(e - 4, e - 3, e - 2, e - 1, e),
              cr.inSphere(e - 4, e - 3, e - 2, e - 1, e));
  }
  const std::vector<Rational> q = rationalCoordinates(odd);
  for (std::size_t i = 0; i < odd.size(); ++i)
    EXPECT_EQ(static_cast<double>(q[i]), odd[i]);
}

// Small uniform random sets, reference in cpp_rational: same cells and hull as the library.
TEST(Delaunay3DBruteForce, SmallRandomSetsRational)
{
  for (std::size_t n : {5u, 6u, 8u, 12u})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("randomCube(" + std::to_string(n) + ", " + std::to_string(100 + seed) + ")");
      const Points xyz = randomCube(n, 100 + seed);
      expectMatchesBruteForce(xyz, rationalCoordinates(xyz));
    }
}

// Larger uniform random sets, reference in integers over the common denominator.
TEST(Delaunay3DBruteForce, RandomSets)
{
  for (std::size_t n : {16u, 24u, 32u, 40u})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("randomCube(" + std::to_string(n) + ", " + std::to_string(200 + seed) + ")");
      const Points xyz = randomCube(n, 200 + seed);
      expectMatchesBruteForce(xyz, integerCoordinates(xyz));
    }
}

// Nearly co-spherical sets (x/|x|): the filters cannot decide, the exact stage must be right.
TEST(Delaunay3DBruteForce, NearlyCosphericalSets)
{
  for (std::size_t n : {10u, 20u, 30u})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("normalisedSphere(" + std::to_string(n) + ", " + std::to_string(300 + seed) +
                   ")");
      const Points xyz = normalisedSphere(n, 300 + seed);
      expectMatchesBruteForce(xyz, integerCoordinates(xyz));
    }
}

// Nearly co-planar sets (z = 1e-12 * random, plus 4 points off the plane).
TEST(Delaunay3DBruteForce, NearlyCoplanarSets)
{
  for (std::size_t n : {8u, 16u, 26u})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE("nearlyCoplanar(" + std::to_string(n) + ", " + std::to_string(400 + seed) + ")");
      const Points xyz = nearlyCoplanar(n, 400 + seed);
      expectMatchesBruteForce(xyz, integerCoordinates(xyz));
    }
}

// Tiny and huge coordinates (scaled by 2^-500 and 2^+500): the reference is scale-free.
TEST(Delaunay3DBruteForce, ExtremeScales)
{
  for (int e : {-500, 500}) {
    SCOPED_TRACE("randomCube(20, 501) scaled by 2^" + std::to_string(e));
    const Points xyz = scaled(randomCube(20, 501), e);
    expectMatchesBruteForce(xyz, integerCoordinates(xyz));
  }
}

// Degenerate sets (not unique): every cell empty, hull supporting, cells tile the hull.
TEST(Delaunay3DBruteForce, DegenerateSetsWeaklyDelaunay)
{
  std::vector<std::pair<std::string, Points>> sets;
  sets.emplace_back("grid(2)", grid(2));
  sets.emplace_back("grid(3)", grid(3));
  sets.emplace_back("grid(4)", grid(4));
  sets.emplace_back("integerSphere(5)", integerSphere(5));
  sets.emplace_back("cubeSurface(3)", cubeSurface(3));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // 40 points with coordinates in {0,..,3}: many duplicates, co-planar and co-spherical sets.
    Rng rng(600 + seed);
    Points xyz;
    for (int i = 0; i < 40; ++i)
      addPoint(xyz,
               static_cast<double>(rng.below(4)),
               static_cast<double>(rng.below(4)),
               static_cast<double>(rng.below(4)));
    sets.emplace_back("small integers, seed " + std::to_string(600 + seed), xyz);
  }
  for (const auto& set : sets) {
    SCOPED_TRACE(set.first);
    Delaunay3D dt;
    buildAndCheck(set.second, dt);
    if (dt.status().ok())
      expectWeaklyDelaunay(dt, set.second);
  }
}

// ================================================================================================
// 3. Structure accessors

// Neighbour/mirror symmetry, accessors, outward hull, both Euler relations and incident cells on
// random points with duplicates.
TEST(Delaunay3DStructure, RandomWithDuplicates)
{
  expectAllStructure(withDuplicates(randomCube(500, 11), 60, 12));
}

// The same on the degenerate 6x6x6 grid and on exactly co-spherical integer points.
TEST(Delaunay3DStructure, DegenerateInputs)
{
  {
    SCOPED_TRACE("grid(6)");
    expectAllStructure(grid(6));
  }
  {
    SCOPED_TRACE("integerSphere(25) with duplicates");
    expectAllStructure(withDuplicates(integerSphere(25), 20, 13));
  }
  {
    SCOPED_TRACE("cubeSurface(6)");
    expectAllStructure(cubeSurface(6));
  }
}

// cellsAroundEdge() on every finite edge of every cell: closed ring of adjacent cells.
TEST(Delaunay3DStructure, CellsAroundFiniteEdges)
{
  for (const auto& xyz : {randomCube(300, 14), grid(5)}) {
    Delaunay3D dt;
    ASSERT_NO_FATAL_FAILURE(buildAndCheck(xyz, dt));
    expectEdgeRings(dt, false);
  }
}

// cellsAroundEdge() on edges to the infinite vertex (rings of infinite cells around a hull
// vertex): the infinite vertex is an ordinary vertex combinatorially.
TEST(Delaunay3DStructure, CellsAroundInfiniteEdges)
{
  for (const auto& xyz : {randomCube(300, 15), grid(5)}) {
    Delaunay3D dt;
    ASSERT_NO_FATAL_FAILURE(buildAndCheck(xyz, dt));
    expectEdgeRings(dt, true);
  }
}

// hullFaces() and numHullFaces() agree, and four points give the expected small structure.
TEST(Delaunay3DStructure, SmallestTriangulation)
{
  Points xyz;
  addPoint(xyz, 0, 0, 0);
  addPoint(xyz, 1, 0, 0);
  addPoint(xyz, 0, 1, 0);
  addPoint(xyz, 0, 0, 1);
  expectAllStructure(xyz);
  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  expectEdgeRings(dt, false);
  expectEdgeRings(dt, true);
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) {
          EXPECT_EQ(dt.cellsAroundEdge(c, i, j).size(), 3u) << "every edge is in 3 cells";
        }
  EXPECT_GT(dt.memoryBytes(), 0u);
}

// ================================================================================================
// 4. validate() can fail

// A default-constructed object holds no triangulation: validate() rejects it with a reason.
// (The public API offers no way to corrupt a built triangulation; a test-only hook would allow a
// stronger test.)
TEST(Delaunay3DValidate, RejectsNeverBuilt)
{
  const Delaunay3D dt;
  EXPECT_EQ(codeName(dt.status().code), std::string("NotBuilt"));
  std::string why;
  EXPECT_FALSE(dt.validate(&why));
  EXPECT_FALSE(why.empty());
  EXPECT_FALSE(dt.validate()); // no reason requested: must not crash
  EXPECT_EQ(dt.numCells(), 0u);
  EXPECT_EQ(dt.numFiniteCells(), 0u);
  EXPECT_TRUE(dt.hullFaces().empty());
}

// A copy of a valid triangulation is valid and identical (the object has value semantics).
TEST(Delaunay3DValidate, CopyIsValid)
{
  Delaunay3D dt;
  const Points xyz = randomCube(200, 16);
  ASSERT_TRUE(dt.build(xyz));
  const Delaunay3D copy(dt);
  std::string why;
  EXPECT_TRUE(copy.validate(&why)) << why;
  EXPECT_TRUE(finiteCells(copy) == finiteCells(dt));
}

// ================================================================================================
// 5. Bad input (DESIGN §4) and edge cases

/** \brief build() fails with \a code and a message, leaves an empty result and does the same on
 * an object that held a triangulation before. */
void
expectRejected(const Points& xyz, Code code)
{
  const std::size_t n = numPointsOf(xyz);
  Delaunay3D fresh, reused;
  ASSERT_TRUE(reused.build(randomCube(50, 17)));
  for (Delaunay3D* dt : {&fresh, &reused}) {
    SCOPED_TRACE(dt == &fresh ? "fresh object" : "reused object");
    EXPECT_FALSE(dt->build(xyz.data(), n));
    EXPECT_FALSE(dt->status().ok());
    EXPECT_EQ(codeName(dt->status().code), std::string(codeName(code))) << dt->status().message;
    EXPECT_FALSE(dt->status().message.empty());
    EXPECT_EQ(dt->status().points, n);
    EXPECT_EQ(dt->numCells(), 0u) << "a failed build leaves an empty result";
    EXPECT_EQ(dt->numFiniteCells(), 0u);
    EXPECT_TRUE(dt->hullFaces().empty());
  }
}

Points
repeatPoint(double x, double y, double z, std::size_t times)
{
  Points xyz;
  for (std::size_t i = 0; i < times; ++i)
    addPoint(xyz, x, y, z);
  return xyz;
}

// 0, 1, 2 and 3 points: too few for a tetrahedron.
TEST(Delaunay3DBadInput, TooFewPoints)
{
  Delaunay3D dt;
  EXPECT_FALSE(dt.build(nullptr, 0));
  EXPECT_EQ(codeName(dt.status().code), std::string("TooFewPoints"));
  EXPECT_FALSE(dt.status().message.empty());
  expectRejected(Points{}, Code::TooFewPoints);
  Points xyz;
  for (int n = 1; n <= 3; ++n) {
    SCOPED_TRACE(std::to_string(n) + " points");
    addPoint(xyz, n * 1.5, n * n * 0.5, 1.0 / n);
    expectRejected(xyz, Code::TooFewPoints);
  }
}

// 100 copies of one point: TooFewPoints after merging the duplicates.
TEST(Delaunay3DBadInput, AllPointsIdentical)
{
  expectRejected(repeatPoint(0.1, 0.2, 0.3, 100), Code::TooFewPoints);
}

// 1, 2 or 3 distinct points (3 in general position or co-linear), each repeated many times: the
// same status as the distinct points alone (TooFewPoints, "fewer than 4 distinct points"), since
// duplicates are merged first.
TEST(Delaunay3DBadInput, FewDistinctPointsWithDuplicates)
{
  const std::vector<std::pair<std::string, Points>> sets = {
      {"1 distinct point", {0.5, 0.25, 0.125}},
      {"2 distinct points", {0, 0, 0, 1, 2, 3}},
      {"3 distinct points", {0, 0, 0, 1, 0, 0, 0, 1, 0}},
      {"3 distinct co-linear points", {0, 0, 0, 1, 1, 1, 2, 2, 2}}};
  for (const auto& set : sets) {
    SCOPED_TRACE(set.first);
    Delaunay3D alone;
    EXPECT_FALSE(alone.build(set.second));
    EXPECT_EQ(codeName(alone.status().code), std::string("TooFewPoints"));
    // Each point 100 times, interleaved, then with the copies in blocks.
    Points interleaved, blocks;
    const std::size_t m = numPointsOf(set.second);
    for (std::size_t k = 0; k < 100; ++k)
      for (std::size_t i = 0; i < m; ++i)
        addPoint(interleaved, set.second[3 * i], set.second[3 * i + 1], set.second[3 * i + 2]);
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t k = 0; k < 100; ++k)
        addPoint(blocks, set.second[3 * i], set.second[3 * i + 1], set.second[3 * i + 2]);
    {
      SCOPED_TRACE("interleaved copies");
      expectRejected(interleaved, Code::TooFewPoints);
    }
    {
      SCOPED_TRACE("copies in blocks");
      expectRejected(blocks, Code::TooFewPoints);
    }
  }
}

// Four and 1000 exactly co-planar points (axis-aligned and tilted planes, and the bundled planar
// data sets): AllCoplanar.
TEST(Delaunay3DBadInput, AllCoplanar)
{
  {
    SCOPED_TRACE("4 points of a square");
    Points xyz;
    addPoint(xyz, 0, 0, 0);
    addPoint(xyz, 1, 0, 0);
    addPoint(xyz, 0, 1, 0);
    addPoint(xyz, 1, 1, 0);
    expectRejected(xyz, Code::AllCoplanar);
  }
  {
    SCOPED_TRACE("1000 random points on z = 0.5");
    Rng rng(18);
    Points xyz;
    for (int i = 0; i < 1000; ++i)
      addPoint(xyz, rng.uniform(), rng.uniform(), 0.5);
    expectRejected(xyz, Code::AllCoplanar);
  }
  {
    SCOPED_TRACE("1000 integer points on z = 3x - 2y + 7, with duplicates");
    Rng rng(19);
    Points xyz;
    for (int i = 0; i < 1000; ++i) {
      const double x = static_cast<double>(rng.below(201)) - 100.0;
      const double y = static_cast<double>(rng.below(201)) - 100.0;
      addPoint(xyz, x, y, 3 * x - 2 * y + 7);
    }
    expectRejected(xyz, Code::AllCoplanar);
  }
  for (const char* name : {"planar.xyz", "curve_close.pcd.xyz"}) {
    SCOPED_TRACE(name);
    Points xyz;
    std::string err;
    ASSERT_TRUE(pcl_gamma::readXyz(testDataPath(name), xyz, &err)) << err;
    expectRejected(xyz, Code::AllCoplanar);
  }
}

// Co-linear points (4 and 500 of them, exact): AllCollinear.
TEST(Delaunay3DBadInput, AllCollinear)
{
  for (int n : {4, 500}) {
    SCOPED_TRACE(std::to_string(n) + " points on a line");
    Points xyz;
    const std::vector<std::uint32_t> perm = randomPermutation(static_cast<std::size_t>(n), 20);
    for (std::uint32_t t : perm)
      addPoint(xyz, t * 0.5, 2.0 * t + 1.0, -0.125 * t);
    expectRejected(xyz, Code::AllCollinear);
  }
}

// A NaN or an infinite coordinate anywhere, even among many good points: NonFinite.
TEST(Delaunay3DBadInput, NonFinite)
{
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double b : bad)
    for (std::size_t where : {0u, 1u, 1500u, 2999u}) {
      SCOPED_TRACE("coordinate " + std::to_string(where) + " = " + std::to_string(b));
      Points xyz = randomCube(1000, 21);
      xyz[where] = b;
      expectRejected(xyz, Code::NonFinite);
    }
  Points small = randomCube(4, 22);
  small[5] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(small, Code::NonFinite);
}

// Exactly four points, in either orientation: one finite cell, four hull faces.
TEST(Delaunay3DEdgeCases, ExactlyFourPoints)
{
  for (bool flip : {false, true}) {
    SCOPED_TRACE(flip ? "negatively ordered input" : "positively ordered input");
    Points xyz;
    addPoint(xyz, 0, 0, 0);
    addPoint(xyz, flip ? 0 : 1, flip ? 1 : 0, 0);
    addPoint(xyz, flip ? 1 : 0, flip ? 0 : 1, 0);
    addPoint(xyz, 0.25, 0.5, 2);
    Delaunay3D dt;
    buildAndCheck(xyz, dt);
    EXPECT_EQ(dt.numFiniteCells(), 1u);
    EXPECT_EQ(dt.numHullFaces(), 4u);
    EXPECT_EQ(dt.numCells(), 5u);
    for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
      if (!dt.isInfinite(c)) {
        EXPECT_EQ(pcl_gamma::predicates::orient3d(dt.point(dt.vertex(c, 0)),
                                                  dt.point(dt.vertex(c, 1)),
                                                  dt.point(dt.vertex(c, 2)),
                                                  dt.point(dt.vertex(c, 3))),
                  1);
      }
    }
  }
}

// Five points: an interior point (4 cells), a tall bipyramid (2 cells), a flat one (3 cells),
// and the co-spherical bipyramid in between (2 or 3 cells, by the perturbation).
TEST(Delaunay3DEdgeCases, FivePoints)
{
  {
    SCOPED_TRACE("tetrahedron with an interior point");
    Points xyz;
    addPoint(xyz, 0, 0, 0);
    addPoint(xyz, 4, 0, 0);
    addPoint(xyz, 0, 4, 0);
    addPoint(xyz, 0, 0, 4);
    addPoint(xyz, 1, 1, 1);
    Delaunay3D dt;
    buildAndCheck(xyz, dt);
    EXPECT_EQ(dt.numFiniteCells(), 4u);
    EXPECT_EQ(dt.numHullFaces(), 4u);
  }
  // Triangle (5,0,0), (-3,4,0), (-3,-4,0) on the circle of radius 5 about the origin and apexes
  // (0,0,+-h): two cells when h > 5, three around the axis when h < 5, co-spherical at h = 5.
  for (double h : {10.0, 2.0, 5.0}) {
    SCOPED_TRACE("bipyramid h = " + std::to_string(h));
    Points xyz;
    addPoint(xyz, 0, 0, h);
    addPoint(xyz, 5, 0, 0);
    addPoint(xyz, -3, 4, 0);
    addPoint(xyz, -3, -4, 0);
    addPoint(xyz, 0, 0, -h);
    Delaunay3D dt;
    buildAndCheck(xyz, dt);
    EXPECT_EQ(dt.numHullFaces(), 6u);
    if (h > 5) {
      EXPECT_EQ(dt.numFiniteCells(), 2u);
    }
    else if (h < 5) {
      EXPECT_EQ(dt.numFiniteCells(), 3u);
    }
    else {
      EXPECT_TRUE(dt.numFiniteCells() == 2u || dt.numFiniteCells() == 3u);
    }
    expectWeaklyDelaunay(dt, xyz);
  }
}

// Duplicates scattered through a large random input: merged, counted, same tetrahedrization as
// the input without them.
TEST(Delaunay3DEdgeCases, DuplicatesInLargeInput)
{
  const Points xyz = withDuplicates(randomCube(5000, 23), 700, 24);
  // The distinct points alone, in order of first occurrence: distinct[k] is xyz point to_xyz[k].
  const std::vector<std::uint32_t> rep = firstOccurrence(xyz);
  std::vector<std::uint32_t> to_xyz;
  for (std::uint32_t v = 0; v < rep.size(); ++v)
    if (rep[v] == v)
      to_xyz.push_back(v);
  ASSERT_EQ(to_xyz.size(), 5000u);
  const Points distinct = permuted(xyz, to_xyz);
  Delaunay3D dt, plain;
  buildAndCheck(xyz, dt);
  buildAndCheck(distinct, plain);
  EXPECT_EQ(dt.duplicates().size(), 700u);
  EXPECT_EQ(dt.numVertices(), 5000u);
  EXPECT_EQ(dt.numFiniteCells(), plain.numFiniteCells());
  EXPECT_EQ(dt.numHullFaces(), plain.numHullFaces());
  EXPECT_TRUE(finiteCells(plain, &to_xyz) == finiteCells(dt));
}

// Scaling by 2^+-500 (about 1e+-150) is exact, so every predicate and every cell is unchanged,
// even for degenerate input.
TEST(Delaunay3DEdgeCases, ScaledByPowersOfTwo)
{
  for (const auto& named : {std::make_pair(std::string("randomCube(2000)"), randomCube(2000, 25)),
                            std::make_pair(std::string("grid(6)"), grid(6)),
                            std::make_pair(std::string("integerSphere(25)"), integerSphere(25))}) {
    Delaunay3D dt;
    buildAndCheck(named.second, dt);
    const std::vector<Cell> cells = finiteCells(dt);
    for (int e : {500, -500}) {
      SCOPED_TRACE(named.first + " scaled by 2^" + std::to_string(e));
      const Points big = scaled(named.second, e);
      Delaunay3D sdt;
      buildAndCheck(big, sdt);
      EXPECT_EQ(sdt.numFiniteCells(), dt.numFiniteCells());
      EXPECT_EQ(sdt.numHullFaces(), dt.numHullFaces());
      EXPECT_TRUE(finiteCells(sdt) == cells);
    }
  }
}

// Translation by 1e6 of points on a 2^-20 grid is exact: same cells (general position).
TEST(Delaunay3DEdgeCases, TranslatedBy1e6)
{
  Rng rng(26);
  Points xyz, moved;
  for (int i = 0; i < 2000; ++i)
    addPoint(xyz,
             std::ldexp(static_cast<double>(rng.below(1u << 20)), -20),
             std::ldexp(static_cast<double>(rng.below(1u << 20)), -20),
             std::ldexp(static_cast<double>(rng.below(1u << 20)), -20));
  for (double v : xyz) {
    moved.push_back(v + 1e6);
    ASSERT_EQ(moved.back() - 1e6, v) << "translation not exact";
  }
  Delaunay3D dt, mdt;
  buildAndCheck(xyz, dt);
  buildAndCheck(moved, mdt);
  EXPECT_EQ(mdt.numFiniteCells(), dt.numFiniteCells());
  EXPECT_TRUE(finiteCells(mdt) == finiteCells(dt));
}

// Real data far from the origin: the bundled bunny translated by 1e6 (rounded) stays valid.
TEST(Delaunay3DEdgeCases, RealDataFarFromOrigin)
{
  Points xyz;
  ASSERT_TRUE(pcl_gamma::readXyz(testDataPath("bunny.pcd.xyz"), xyz));
  for (std::size_t i = 0; i < xyz.size(); ++i)
    xyz[i] += (i % 3 == 0) ? 1e6 : -3e6;
  buildAndCheck(xyz);
}

// ================================================================================================
// 6. Determinism

/** \brief The complete cell arrays (vertices, neighbours, mirror indices) are identical. */
void
expectIdentical(const Delaunay3D& a, const Delaunay3D& b)
{
  ASSERT_EQ(a.numCells(), b.numCells());
  std::size_t diff = 0;
  for (std::uint32_t c = 0; c < a.numCells(); ++c)
    for (int i = 0; i < 4; ++i)
      diff += (a.vertex(c, i) != b.vertex(c, i) || a.neighbor(c, i) != b.neighbor(c, i) ||
               a.mirrorIndex(c, i) != b.mirrorIndex(c, i))
                  ? 1
                  : 0;
  EXPECT_EQ(diff, 0u);
}

// The same input twice (separate objects and the same object rebuilt) gives identical arrays.
TEST(Delaunay3DDeterminism, SameInputSameCells)
{
  for (const auto& xyz :
       {randomCube(3000, 27), grid(7), withDuplicates(integerSphere(65), 30, 28)}) {
    Delaunay3D a, b;
    ASSERT_TRUE(a.build(xyz));
    ASSERT_TRUE(b.build(xyz));
    expectIdentical(a, b);
    // Rebuilding an object that held another triangulation leaves no trace of it.
    Delaunay3D c;
    ASSERT_TRUE(c.build(randomCube(777, 29)));
    ASSERT_TRUE(c.build(xyz));
    expectIdentical(a, c);
  }
}

// A shuffled input (general position) gives the same tetrahedrization up to relabelling.
TEST(Delaunay3DDeterminism, ShuffledInputSameDelaunay)
{
  const Points xyz = randomCube(3000, 30);
  const std::vector<std::uint32_t> perm = randomPermutation(numPointsOf(xyz), 31);
  const Points shuffled = permuted(xyz, perm); // shuffled point k is xyz point perm[k]
  Delaunay3D dt, sdt;
  buildAndCheck(xyz, dt);
  buildAndCheck(shuffled, sdt);
  EXPECT_EQ(sdt.numFiniteCells(), dt.numFiniteCells());
  EXPECT_EQ(sdt.numHullFaces(), dt.numHullFaces());
  EXPECT_TRUE(finiteCells(sdt, &perm) == finiteCells(dt));
}

} // namespace
