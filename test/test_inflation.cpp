/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The inflation (DESIGN §1.2b, "label, carve as a set, repair" from the
// inside): the cell labels against an exact inside test, the grown solid
// through the independent Hamilton validator, its distance to the true
// surface against the carving's, the unfolding flips after it, and the
// fall-back to the carving.

#include "cell_labels.h"
#include "hamilton_validator.h"
#include "inflation.h"
#include "surface_flips.h"

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/reconstruction.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace
{

/** Two unit spheres at x = -+1.5 joined by a cylinder of radius r along x:
 * a thin neck for small r, the kind of part that carving from the hull
 * bridges (DESIGN §1.2b). */
struct Dumbbell
{
  double r;

  /** Signed distance of the union (negative inside): exact outside, a bound
   * inside, enough near the surface. */
  double
  distance(double x, double y, double z) const
  {
    const double s1 = std::sqrt((x + 1.5) * (x + 1.5) + y * y + z * z) - 1.0;
    const double s2 = std::sqrt((x - 1.5) * (x - 1.5) + y * y + z * z) - 1.0;
    const double radial = std::sqrt(y * y + z * z) - r, along = std::fabs(x) - 1.5;
    const double cyl = std::min(std::max(radial, along), 0.0) +
                       std::hypot(std::max(radial, 0.0), std::max(along, 0.0));
    return std::min({s1, s2, cyl});
  }
  bool
  inside(double x, double y, double z) const
  {
    return distance(x, y, z) < 0.0;
  }

  /** n points on the surface of the union, about uniform by area, from the
   * raw output of a fixed-seed mt19937 (whose sequence the standard fixes). */
  std::vector<double>
  sample(std::size_t n, unsigned seed) const
  {
    std::mt19937 gen(seed);
    auto uniform = [&gen] { return (double(gen()) + 0.5) / 4294967296.0; };
    const double pi = 3.14159265358979323846;
    const double sphere_area = 4 * pi, cyl_area = 2 * pi * r * 3.0;
    std::vector<double> xyz;
    while (xyz.size() < 3 * n) {
      double p[3];
      if (uniform() * (2 * sphere_area + cyl_area) < 2 * sphere_area) {
        const double u = 2 * uniform() - 1, t = 2 * pi * uniform(), s = std::sqrt(1 - u * u);
        p[0] = (uniform() < 0.5 ? -1.5 : 1.5) + u;
        p[1] = s * std::cos(t);
        p[2] = s * std::sin(t);
      }
      else {
        const double t = 2 * pi * uniform();
        p[0] = 3.0 * uniform() - 1.5;
        p[1] = r * std::cos(t);
        p[2] = r * std::sin(t);
      }
      if (std::fabs(distance(p[0], p[1], p[2])) > 1e-9)
        continue; // inside another part of the union
      xyz.insert(xyz.end(), p, p + 3);
    }
    return xyz;
  }
};

std::vector<std::uint32_t>
allVertices(std::size_t n)
{
  std::vector<std::uint32_t> v(n);
  for (std::uint32_t i = 0; i < n; ++i)
    v[i] = i;
  return v;
}

/** Mean |distance| to the true surface over the centroids and edge midpoints
 * of the triangles: zero for a mesh lying on the surface at its vertices
 * only if its faces follow it; a bridging sheet is far off. */
double
meanError(const Dumbbell& shape,
          const std::vector<double>& xyz,
          const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& t : triangles) {
    const double* p[3] = {&xyz[3 * t[0]], &xyz[3 * t[1]], &xyz[3 * t[2]]};
    const double w[4][3] = {{1 / 3., 1 / 3., 1 / 3.}, {.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}};
    for (const auto& b : w) {
      double q[3];
      for (int j = 0; j < 3; ++j)
        q[j] = b[0] * p[0][j] + b[1] * p[1][j] + b[2] * p[2][j];
      sum += std::fabs(shape.distance(q[0], q[1], q[2]));
      ++count;
    }
  }
  return count ? sum / double(count) : 0.0;
}

double
cellVolume(const pcl_gamma::Delaunay3D& dt, std::uint32_t c)
{
  const double* a = dt.point(dt.vertex(c, 0));
  double e[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      e[i][j] = dt.point(dt.vertex(c, i + 1))[j] - a[j];
  return std::fabs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                   e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                   e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
         6.0;
}

/** The bundled points test/data/NAME, or a failed assertion. */
std::vector<double>
bundled(const std::string& name)
{
  std::vector<double> xyz;
  std::string error;
  EXPECT_TRUE(pcl_gamma::readXyz(std::string(PCL_GAMMA_TEST_DATA_DIR) + "/" + name, xyz, &error))
      << error;
  return xyz;
}

/** The constriction from \a solid (which changes nothing once every point is
 * on it), checked by the independent Hamilton validator. */
pcl_gamma::ConstrictionResult
expectHamiltonFromSolid(const pcl_gamma::Delaunay3D& dt,
                        const std::vector<double>& xyz,
                        const std::vector<char>& solid)
{
  pcl_gamma::ConstrictionOptions o;
  o.initial_solid = std::make_shared<std::vector<char>>(solid);
  pcl_gamma::ConstrictionResult r = pcl_gamma::constrict(dt, o);
  EXPECT_TRUE(r.complete()) << r.message;
  EXPECT_EQ(r.removed_one_face + r.removed_two_face, 0u);
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
      xyz, pcl_gamma_test::distinctPoints(xyz), r.triangles, &why))
      << why;
  return r;
}

// The labels against the exact inside test, weighted by volume (slivers on
// the surface may go either way and do not matter). Measured: 99.9 % of the
// inside-labelled volume is inside and 99.9 % of the true inside is labelled
// so.
TEST(CellLabels, DumbbellInsideAndOutsideByVolume)
{
  const Dumbbell shape{0.3};
  const std::vector<double> xyz = shape.sample(4000, 7);
  pcl_gamma::Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const pcl_gamma::detail::CellLabels labels = pcl_gamma::detail::labelCells(dt);
  ASSERT_EQ(labels.inside.size(), dt.numCells());
  double volume[2][2] = {{0, 0}, {0, 0}}; // [truly inside][labelled inside]
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    if (dt.isInfinite(c)) {
      EXPECT_EQ(labels.inside[c], 0) << "infinite cell " << c;
      continue;
    }
    double g[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j)
        g[j] += dt.point(dt.vertex(c, i))[j] / 4;
    volume[shape.inside(g[0], g[1], g[2])][labels.inside[c]] += cellVolume(dt, c);
  }
  const double labelled_in = volume[1][1] + volume[0][1];
  const double truly_in = volume[1][1] + volume[1][0];
  EXPECT_GT(volume[1][1] / labelled_in, 0.99) << "outside volume labelled inside";
  EXPECT_GT(volume[1][1] / truly_in, 0.99) << "inside volume labelled outside";
  EXPECT_GT(volume[0][0], 0.0);
}

// On necks of four radii, two samplings each: every result is a Hamilton
// polyhedron by the independent validator, the inflation's is the closest
// (measured, 3,000 points: 0.0020-0.0021 against cap 0.0021-0.0075 and gamma
// 0.017-0.045; about 0.002 is what flat triangles through points of these
// curved parts are off the surface at this density, so this mean cannot go
// far below it).
TEST(Inflation, NecksCloserThanTheCarving)
{
  double total[3] = {0, 0, 0};
  for (const double radius : {0.1, 0.15, 0.2, 0.3})
    for (const unsigned seed : {5u, 11u}) {
      const Dumbbell shape{radius};
      const std::vector<double> xyz = shape.sample(3000, seed);
      const std::string name = "r " + std::to_string(radius) + " seed " + std::to_string(seed);
      double error[3];
      for (int i = 0; i < 3; ++i) {
        pcl_gamma::ReconstructionOptions o; // i == 0: the default
        o.inflate = i == 0;
        o.rule = i == 2 ? pcl_gamma::SelectionRule::Gamma : pcl_gamma::SelectionRule::Cap;
        const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
        ASSERT_TRUE(r.status.complete()) << name << ", " << i << ": " << r.status.message;
        EXPECT_EQ(r.status.inflated, i == 0) << name;
        std::string why;
        EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(xyz, allVertices(3000), r.triangles, &why))
            << name << ", " << i << ": " << why;
        error[i] = meanError(shape, xyz, r.triangles);
        total[i] += error[i];
      }
      EXPECT_LT(error[0], 1.02 * error[1])
          << name << ": inflate " << error[0] << ", cap " << error[1];
      EXPECT_LT(error[0], 0.2 * error[2])
          << name << ": inflate " << error[0] << ", gamma " << error[2];
    }
  EXPECT_LT(total[0], 0.75 * total[1]) << "inflate " << total[0] << ", cap " << total[1];
}

// The solid itself: a ball of Delaunay cells whose boundary passes through
// every point of a real scan (the bundled bunny), and the constriction from
// it (the refinement's starting point) changes nothing.
TEST(Inflation, SolidOfARealScanIsABallThroughEveryPoint)
{
  const std::vector<double> xyz = bundled("bunny.pcd.xyz");
  pcl_gamma::Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const pcl_gamma::detail::CellLabels labels = pcl_gamma::detail::labelCells(dt);
  pcl_gamma::detail::Inflation grown = pcl_gamma::detail::inflate(dt, labels);
  ASSERT_EQ(grown.vertices_reached, dt.numVertices());
  std::size_t solid = 0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    solid += grown.solid[c] != 0;
    if (dt.isInfinite(c)) {
      EXPECT_FALSE(grown.solid[c]) << "infinite cell " << c << " in the solid";
    }
  }
  EXPECT_EQ(solid, grown.added_inside + grown.added_outside);
  const pcl_gamma::ConstrictionResult r = expectHamiltonFromSolid(dt, xyz, grown.solid);
  EXPECT_EQ(r.interior_cells.size(), solid);
  EXPECT_GT(r.volume, 0.0);
}

// Without its repairs (the left-out sets, the rescue rings) the growth stops
// short on a real scan (the bundled lamppost: 1,745 of 1,757 points); with
// them it reaches every point and the result is a Hamilton polyhedron.
// Closing pinches takes more of the labelled inside in (measured: 93 cells
// labelled inside left out, against 171 without).
TEST(Inflation, RepairsReachThePointsTheGrowthMissed)
{
  const std::vector<double> xyz = bundled("lamppost.pcd.xyz");
  pcl_gamma::Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const pcl_gamma::detail::CellLabels labels = pcl_gamma::detail::labelCells(dt);
  pcl_gamma::detail::InflationOptions bare;
  bare.fill_sets = false;
  bare.rescue_rings = 0;
  const pcl_gamma::detail::Inflation short_of = pcl_gamma::detail::inflate(dt, labels, bare);
  const pcl_gamma::detail::Inflation full = pcl_gamma::detail::inflate(dt, labels);
  EXPECT_LT(short_of.vertices_reached, dt.numVertices());
  ASSERT_EQ(full.vertices_reached, dt.numVertices());
  EXPECT_GT(full.sets_filled + std::size_t(full.rescue_rounds), 0u);
  expectHamiltonFromSolid(dt, xyz, full.solid);
  // Closing pinches lets more of the labelled inside in.
  pcl_gamma::detail::InflationOptions no_pinches;
  no_pinches.close_pinches = false;
  const pcl_gamma::detail::Inflation open = pcl_gamma::detail::inflate(dt, labels, no_pinches);
  EXPECT_GT(full.pinches_closed, 0u);
  EXPECT_EQ(open.pinches_closed, 0u);
  EXPECT_LT(full.inside_left_out, open.inside_left_out);
}

/** The bending of a closed mesh, computed here from its triangles alone: the
 * sum over its edges of 1 - cos of the dihedral angle. */
double
bending(const std::vector<double>& xyz, const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::array<double, 3>> normal_of_edge;
  double sum = 0.0;
  for (const auto& t : triangles) {
    const double* p[3] = {&xyz[3 * t[0]], &xyz[3 * t[1]], &xyz[3 * t[2]]};
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    std::array<double, 3> n = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n)
      x /= len;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const auto other = normal_of_edge.find({b, a});
      if (other == normal_of_edge.end()) {
        normal_of_edge[{a, b}] = n;
        continue;
      }
      const std::array<double, 3>& m = other->second;
      sum += 1.0 - (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]);
      normal_of_edge.erase(other);
    }
  }
  EXPECT_TRUE(normal_of_edge.empty()) << normal_of_edge.size() << " edges in one triangle";
  return sum;
}

// The unfolding flips on the grown solid of two real scans: some flip, each
// one adds or removes a Delaunay cell, and the boundary is still a Hamilton
// polyhedron, with a lower bending (measured by the test itself). Measured:
// the bunny 38 flips (26 of them add a cell), the lamppost 500 (344).
TEST(Unfolding, RealScansStayHamiltonWithLessBending)
{
  for (const char* name : {"bunny.pcd.xyz", "lamppost.pcd.xyz"}) {
    const std::vector<double> xyz = bundled(name);
    pcl_gamma::Delaunay3D dt;
    ASSERT_TRUE(dt.build(xyz));
    const pcl_gamma::detail::CellLabels labels = pcl_gamma::detail::labelCells(dt);
    pcl_gamma::detail::Inflation grown = pcl_gamma::detail::inflate(dt, labels);
    ASSERT_EQ(grown.vertices_reached, dt.numVertices()) << name;
    const double before = bending(xyz, expectHamiltonFromSolid(dt, xyz, grown.solid).triangles);
    std::vector<char> solid = grown.solid;
    const pcl_gamma::detail::FlipResult f = pcl_gamma::detail::flipToUnfold(dt, solid);
    EXPECT_GT(f.flips, 0u) << name;
    EXPECT_GT(f.cells_added, 0u) << name;
    EXPECT_LT(f.cells_added, f.flips) << name << ": some flips remove a cell";
    std::size_t changed = 0;
    for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
      changed += solid[c] != grown.solid[c];
      if (dt.isInfinite(c)) {
        EXPECT_FALSE(solid[c]) << name << ": infinite cell " << c << " in the solid";
      }
    }
    EXPECT_LE(changed, f.flips) << name;
    EXPECT_GT(changed, 0u) << name;
    const double after = bending(xyz, expectHamiltonFromSolid(dt, xyz, solid).triangles);
    EXPECT_LT(after, before) << name;
  }
}

// On the dumbbells of NecksCloserThanTheCarving the unfolded surface is
// closer to the true one than the grown solid's own boundary (measured: the
// summed mean error 1.7 % lower, 0.01638 against 0.01665).
TEST(Unfolding, CloserToTheTrueSurface)
{
  double total[2] = {0, 0};
  for (const double radius : {0.1, 0.15, 0.2, 0.3})
    for (const unsigned seed : {5u, 11u}) {
      const Dumbbell shape{radius};
      const std::vector<double> xyz = shape.sample(3000, seed);
      for (int i = 0; i < 2; ++i) {
        pcl_gamma::ReconstructionOptions o;
        o.unfold = i == 0;
        const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
        ASSERT_TRUE(r.status.complete()) << r.status.message;
        ASSERT_TRUE(r.status.inflated);
        EXPECT_EQ(r.status.unfold_flips > 0, i == 0) << r.status.unfold_flips;
        std::string why;
        EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(xyz, allVertices(3000), r.triangles, &why))
            << why;
        total[i] += meanError(shape, xyz, r.triangles);
      }
    }
  EXPECT_LT(total[0], 0.99 * total[1]) << "unfolded " << total[0] << ", as grown " << total[1];
}

// Where the inflation cannot reach every point (a rotated 10^3 lattice: 999 of
// 1000; test/data/README.md), the carving makes the mesh, exactly as with the
// inflation off. Should a better inflation reach every point here, this test
// needs another such input: it is the only one that sees the fall-back.
TEST(Inflation, FallsBackToTheCarving)
{
  const std::vector<double> xyz = bundled("inflation/grid10_rotated.xyz");
  pcl_gamma::ReconstructionOptions on, off;
  off.inflate = false;
  const pcl_gamma::Reconstruction a = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, on);
  const pcl_gamma::Reconstruction b = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, off);
  ASSERT_TRUE(a.status.complete()) << a.status.message;
  EXPECT_FALSE(a.status.inflated);
  EXPECT_LT(a.status.inflation_reached, a.status.unique_points);
  EXPECT_GT(a.status.inflation_reached, 0u);
  EXPECT_EQ(a.triangles, b.triangles);
  std::string why;
  EXPECT_TRUE(
      pcl_gamma_test::isHamiltonPolyhedron(xyz, allVertices(xyz.size() / 3), a.triangles, &why))
      << why;
}

} // namespace
