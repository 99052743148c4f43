/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The constriction (DESIGN §1.2-§1.4, §1.6): every complete result is a
// Hamilton polyhedron by an independent validator; a locked one says so and
// names the vertices left inside. Synthetic shapes with known surfaces, real
// scans, degenerate sets; and the validator itself rejects broken meshes.

#include "hamilton_validator.h"

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace
{

using pcl_gamma::ConstrictionOptions;
using pcl_gamma::ConstrictionResult;
using pcl_gamma::Delaunay3D;
using pcl_gamma_test::isHamiltonPolyhedron;
using pcl_gamma_test::Triangle;

constexpr double kPi = 3.14159265358979323846;

std::vector<std::uint32_t>
distinctVertices(const Delaunay3D& dt)
{
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < dt.numPoints(); ++i)
    if (dt.representative(i) == i)
      v.push_back(i);
  return v;
}

/** Constricts \a xyz and checks the result: a complete one must pass the
 * validator; a locked one must list exactly the vertices not on the mesh. */
ConstrictionResult
constrictAndCheck(const std::vector<double>& xyz,
                  const std::string& name,
                  const ConstrictionOptions& options = ConstrictionOptions())
{
  Delaunay3D dt;
  EXPECT_TRUE(dt.build(xyz)) << name << ": " << dt.status().message;
  const ConstrictionResult r = pcl_gamma::constrict(dt, options);
  const std::vector<std::uint32_t> vertices = distinctVertices(dt);
  EXPECT_EQ(r.vertices, vertices.size()) << name;
  if (r.complete()) {
    std::string why;
    EXPECT_TRUE(isHamiltonPolyhedron(xyz, vertices, r.triangles, &why)) << name << ": " << why;
    EXPECT_TRUE(r.inside.empty()) << name;
    EXPECT_GT(r.volume, 0.0) << name;
  }
  else {
    EXPECT_EQ(r.status, ConstrictionResult::Status::Locked) << name << ": " << r.message;
    EXPECT_FALSE(r.inside.empty()) << name;
    EXPECT_EQ(r.inside.size() + r.vertices_on_hull, r.vertices) << name;
    EXPECT_NE(r.message.find("locked"), std::string::npos) << name;
    // The vertices named inside are exactly those the triangles miss.
    std::vector<char> on_mesh(xyz.size() / 3, 0);
    for (const auto& t : r.triangles)
      for (std::uint32_t v : t)
        on_mesh[v] = 1;
    for (std::uint32_t v : r.inside)
      EXPECT_FALSE(on_mesh[v]) << name << ": vertex " << v << " is reported inside";
    std::size_t on = 0;
    for (char c : on_mesh)
      on += c;
    EXPECT_EQ(on, r.vertices_on_hull) << name;
  }
  // Interior cells tetrahedrize the solid: their volume is the enclosed one.
  EXPECT_EQ(r.removed_one_face + r.removed_two_face + r.interior_cells.size(), dt.numFiniteCells())
      << name;
  return r;
}

std::vector<double>
spherical(std::size_t n, std::uint64_t seed, double (*radius)(double theta, double phi))
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 2.0 * u(rng) - 1.0, phi = 2.0 * kPi * u(rng);
    const double theta = std::acos(z);
    const double r = radius(theta, phi);
    const double s = std::sqrt(1.0 - z * z);
    xyz.insert(xyz.end(), {r * s * std::cos(phi), r * s * std::sin(phi), r * z});
  }
  return xyz;
}

/** Points on a surface of revolution r(z), z in [0, 1], with caps. */
std::vector<double>
revolution(std::size_t n, std::uint64_t seed, double (*profile)(double z))
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = u(rng), phi = 2.0 * kPi * u(rng), r = profile(z);
    xyz.insert(xyz.end(), {r * std::cos(phi), r * std::sin(phi), z});
  }
  return xyz;
}

// --- the validator can fail ----------------------------------------------

std::vector<double>
octahedronPoints()
{
  return {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
}

std::vector<Triangle>
octahedronFaces()
{
  // Vertices: 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z; outward orientation.
  return {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
}

// The octahedron passes; each kind of damage is rejected.
TEST(HamiltonValidator, AcceptsOctahedronRejectsEachDefect)
{
  const std::vector<double> xyz = octahedronPoints();
  const std::vector<std::uint32_t> all = {0, 1, 2, 3, 4, 5};
  std::string why;
  ASSERT_TRUE(isHamiltonPolyhedron(xyz, all, octahedronFaces(), &why)) << why;

  auto missing = octahedronFaces();
  missing.pop_back();
  EXPECT_FALSE(isHamiltonPolyhedron(xyz, all, missing, &why));

  auto flipped = octahedronFaces();
  std::swap(flipped[3][0], flipped[3][1]);
  EXPECT_FALSE(isHamiltonPolyhedron(xyz, all, flipped, &why));
  EXPECT_NE(why.find("orientation"), std::string::npos) << why;

  auto inward = octahedronFaces();
  for (auto& t : inward)
    std::swap(t[0], t[1]);
  EXPECT_FALSE(isHamiltonPolyhedron(xyz, all, inward, &why));
  EXPECT_NE(why.find("volume"), std::string::npos) << why;

  // Two tetrahedra pinched at one shared vertex: 7 points, 8 faces.
  const std::vector<double> pinched_xyz = {0, 0,  0, 1, 0, 0,  0, 1, 0, 0, 0,
                                           1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
  const std::vector<Triangle> pinched = {
      {0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  EXPECT_FALSE(isHamiltonPolyhedron(pinched_xyz, {0, 1, 2, 3, 4, 5, 6}, pinched, &why));

  // A crossing pair: pull the +z vertex through the bottom face (+y, +x, -z),
  // beyond its centroid along the outward normal; the edges from it to -x
  // and -y then pierce that face.
  std::vector<double> crossed = xyz;
  crossed[3 * 4 + 0] = 0.62;
  crossed[3 * 4 + 1] = 0.62;
  crossed[3 * 4 + 2] = -0.62;
  EXPECT_FALSE(pcl_gamma_test::hasNoSelfIntersection(crossed, octahedronFaces(), &why));
  EXPECT_NE(why.find("intersect"), std::string::npos) << why;
  EXPECT_TRUE(pcl_gamma_test::hasNoSelfIntersection(xyz, octahedronFaces(), &why)) << why;
}

// --- the gamma-indicator ----------------------------------------------------

// Against a direct computation: circumcentre of abcd from its linear system.
TEST(GammaIndicator, MatchesDirectFormulaAndLimits)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    double p[4][3];
    for (auto& q : p)
      for (double& x : q)
        x = u(rng);
    // Circumcentre O of the tetrahedron: 2 (p_i - p_0) . O = |p_i|^2 - |p_0|^2.
    double m[3][4];
    for (int i = 0; i < 3; ++i) {
      double rhs = 0.0;
      for (int j = 0; j < 3; ++j) {
        m[i][j] = 2.0 * (p[i + 1][j] - p[0][j]);
        rhs += p[i + 1][j] * p[i + 1][j] - p[0][j] * p[0][j];
      }
      m[i][3] = rhs;
    }
    auto det3 = [](double a[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
             a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        a[i][j] = m[i][j];
    const double d = det3(a);
    if (std::fabs(d) < 1e-3)
      continue;
    double o[3];
    for (int k = 0; k < 3; ++k) {
      double b[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          b[i][j] = j == k ? m[i][3] : m[i][j];
      o[k] = det3(b) / d;
    }
    auto dist = [](const double* x, const double* y) {
      return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                       (x[2] - y[2]) * (x[2] - y[2]));
    };
    const double R = dist(o, p[0]);
    // Face p0 p1 p2: circumradius from the side lengths and the area.
    const double la = dist(p[0], p[1]), lb = dist(p[1], p[2]), lc = dist(p[2], p[0]);
    const double s = 0.5 * (la + lb + lc);
    const double area = std::sqrt(s * (s - la) * (s - lb) * (s - lc));
    const double r = la * lb * lc / (4.0 * area);
    // Side: is O on the same side of plane(p0 p1 p2) as p3?
    double e1[3], e2[3], n[3];
    for (int j = 0; j < 3; ++j) {
      e1[j] = p[1][j] - p[0][j];
      e2[j] = p[2][j] - p[0][j];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double so = 0.0, sd = 0.0;
    for (int j = 0; j < 3; ++j) {
      so += n[j] * (o[j] - p[0][j]);
      sd += n[j] * (p[3][j] - p[0][j]);
    }
    const double expected = (so * sd > 0 ? 1.0 : -1.0) * (1.0 - r / R);
    EXPECT_NEAR(pcl_gamma::gammaIndicator(p[0], p[1], p[2], p[3]), expected, 1e-6) << t;
  }
  // A tall cell is near +1, a flat one (d near the face, inside its circle)
  // near -1; never NaN even for d in the plane.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double tall[3] = {0.3, 0.3, 1e6}, flat[3] = {0.3, 0.3, 1e-9}, in_plane[3] = {0.3, 0.3, 0};
  EXPECT_GT(pcl_gamma::gammaIndicator(a, b, c, tall), 0.99);
  EXPECT_LT(pcl_gamma::gammaIndicator(a, b, c, flat), -0.99);
  EXPECT_FALSE(std::isnan(pcl_gamma::gammaIndicator(a, b, c, in_plane)));
}

// --- convex input: the hull is the answer -----------------------------------

TEST(Constriction, ConvexSphereIsItsHull)
{
  const auto xyz = spherical(2000, 1, [](double, double) { return 1.0; });
  const ConstrictionResult r = constrictAndCheck(xyz, "sphere");
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.removed_one_face + r.removed_two_face, 0u);
  EXPECT_EQ(r.triangles.size(), 2 * 2000 - 4u);
}

TEST(Constriction, EllipsoidIsComplete)
{
  std::vector<double> xyz = spherical(3000, 2, [](double, double) { return 1.0; });
  for (std::size_t i = 0; i < xyz.size(); i += 3) {
    xyz[i] *= 3.0;
    xyz[i + 2] *= 0.5;
  }
  EXPECT_TRUE(constrictAndCheck(xyz, "ellipsoid").complete());
}

// --- non-convex shapes --------------------------------------------------------

TEST(Constriction, BumpySphere)
{
  const auto xyz = spherical(
      4000, 3, [](double t, double p) { return 1.0 + 0.2 * std::sin(5 * t) * std::sin(5 * p); });
  const ConstrictionResult r = constrictAndCheck(xyz, "bumpy sphere");
  EXPECT_GT(r.removed_one_face, 0u);
}

// The paper's fig. 5 shape: a candlestick with a thin stem (481 points there).
TEST(Constriction, CandlestickWithThinStem)
{
  const auto xyz = revolution(481, 4, [](double z) {
    if (z < 0.15)
      return 0.6 - 2.0 * z; // foot
    if (z < 0.75)
      return 0.08;                  // stem
    return 0.08 + 1.2 * (z - 0.75); // cup
  });
  constrictAndCheck(xyz, "candlestick");
}

TEST(Constriction, TwoSpheresJoinedByANeck)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz;
  for (int i = 0; i < 3000; ++i) {
    const double z = 2.0 * u(rng) - 1.0, phi = 2.0 * kPi * u(rng), s = std::sqrt(1 - z * z);
    const double cx = i % 2 ? -1.2 : 1.2;
    const double x = cx + s * std::cos(phi), y = s * std::sin(phi), zz = z;
    // Drop the points where the spheres would overlap the neck.
    if (std::fabs(x) < 0.4)
      continue;
    xyz.insert(xyz.end(), {x, y, zz});
  }
  for (int i = 0; i < 400; ++i) {
    const double x = -0.4 + 0.8 * u(rng), phi = 2.0 * kPi * u(rng), r = 0.3 + 0.5 * x * x;
    xyz.insert(xyz.end(), {x, r * std::cos(phi), r * std::sin(phi)});
  }
  constrictAndCheck(xyz, "two spheres and a neck");
}

// Strongly non-uniform: a dense front and a few sparse points at the back
// (like the paper's mask).
TEST(Constriction, NonUniformSampling)
{
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz;
  for (int i = 0; i < 3000; ++i) {
    const double z = 2.0 * u(rng) - 1.0, phi = 2.0 * kPi * u(rng), s = std::sqrt(1 - z * z);
    const double x = s * std::cos(phi);
    if (x < 0.0 && u(rng) > 0.02)
      continue;
    const double r = 1.0 + 0.1 * std::sin(4 * phi);
    xyz.insert(xyz.end(), {r * x, r * s * std::sin(phi), r * z});
  }
  constrictAndCheck(xyz, "non-uniform");
}

// --- degenerate sets ------------------------------------------------------------

TEST(Constriction, CubeSurfaceLattice)
{
  std::vector<double> xyz;
  const int k = 8;
  for (int x = 0; x <= k; ++x)
    for (int y = 0; y <= k; ++y)
      for (int z = 0; z <= k; ++z)
        if (x == 0 || y == 0 || z == 0 || x == k || y == k || z == k)
          xyz.insert(xyz.end(), {double(x), double(y), double(z)});
  const ConstrictionResult r = constrictAndCheck(xyz, "cube surface lattice");
  EXPECT_TRUE(r.complete()) << r.message;
  EXPECT_NEAR(r.volume, 512.0, 1e-9);
}

TEST(Constriction, StepByStepHullStaysASphere)
{
  ConstrictionOptions options;
  options.check_every_step = true;
  const auto xyz = spherical(
      300, 7, [](double t, double p) { return 1.0 + 0.3 * std::sin(3 * t) * std::cos(4 * p); });
  const ConstrictionResult r = constrictAndCheck(xyz, "checked bumpy", options);
  EXPECT_NE(r.status, ConstrictionResult::Status::Invalid) << r.message;
  EXPECT_GT(r.removed_one_face + r.removed_two_face, 0u);
}

TEST(Constriction, IsDeterministic)
{
  const auto xyz = spherical(
      2000, 8, [](double t, double p) { return 1.0 + 0.2 * std::sin(5 * t) * std::sin(5 * p); });
  Delaunay3D a, b;
  ASSERT_TRUE(a.build(xyz));
  ASSERT_TRUE(b.build(xyz));
  EXPECT_EQ(pcl_gamma::constrict(a).triangles, pcl_gamma::constrict(b).triangles);
}

TEST(Constriction, ProgressCanCancel)
{
  const auto xyz = spherical(
      20000, 9, [](double t, double p) { return 1.0 + 0.2 * std::sin(5 * t) * std::sin(5 * p); });
  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  ConstrictionOptions options;
  int calls = 0;
  options.progress = [&](const char* stage, double fraction) {
    EXPECT_STREQ(stage, "constriction");
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 2;
  };
  const ConstrictionResult r = pcl_gamma::constrict(dt, options);
  EXPECT_EQ(r.status, ConstrictionResult::Status::Cancelled);
  EXPECT_TRUE(r.triangles.empty());
  EXPECT_EQ(calls, 2);
}

TEST(Constriction, UnbuiltTetrahedrizationIsInvalid)
{
  Delaunay3D dt;
  const ConstrictionResult r = pcl_gamma::constrict(dt);
  EXPECT_EQ(r.status, ConstrictionResult::Status::Invalid);
  EXPECT_FALSE(r.message.empty());
}

// --- real data ------------------------------------------------------------------

std::vector<double>
load(const std::string& path)
{
  std::vector<double> xyz;
  std::string error;
  EXPECT_TRUE(pcl_gamma::readXyz(path, xyz, &error)) << error;
  return xyz;
}

bool
exists(const std::string& path)
{
  return std::ifstream(path).good();
}

TEST(ConstrictionRealData, BundledScans)
{
  for (const char* name : {"bunny.pcd.xyz", "lamppost.pcd.xyz"}) {
    const std::string path = std::string(PCL_GAMMA_TEST_DATA_DIR) + "/" + name;
    constrictAndCheck(load(path), name);
  }
}

TEST(ConstrictionRealData, SharedClosedShapes)
{
  int found = 0;
  for (const char* name : {"bunny.off.xyz",
                           "spot.obj.xyz",
                           "sphere.off.xyz",
                           "oni.xyz.xyz",
                           "elephant.off.xyz",
                           "cheburashka.off.xyz",
                           "fandisk.off.xyz"}) {
    const std::string path = std::string(PCL_GAMMA_SHARED_DATA_DIR) + "/" + name;
    if (!exists(path))
      continue;
    ++found;
    const ConstrictionResult r = constrictAndCheck(load(path), name);
    std::printf("[ shared   ] %s: %s, %zu of %zu vertices on the mesh\n",
                name,
                r.complete() ? "complete" : "locked",
                r.vertices_on_hull,
                r.vertices);
  }
  if (found == 0)
    GTEST_SKIP() << "no ../shared/data here";
}

} // namespace
