/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The cells along a Hilbert curve (Delaunay3D::sortCells) and the stages
// split over threads: the same tetrahedrization, and a result that does not
// depend on the number of threads.

#include "hamilton_validator.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/reconstruction.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{

using Cell = std::array<std::uint32_t, 4>;

/** Points on r = 1 + 0.2 sin(5 theta) sin(5 phi): closed and not convex. */
std::vector<double>
bumpySphere(std::size_t n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> xyz;
  while (xyz.size() < 3 * n) {
    const double x = g(rng), y = g(rng), z = g(rng), len = std::sqrt(x * x + y * y + z * z);
    if (!(len > 1e-9))
      continue;
    const double theta = std::acos(z / len), phi = std::atan2(y, x);
    const double r = 1.0 + 0.2 * std::sin(5.0 * theta) * std::sin(5.0 * phi);
    xyz.insert(xyz.end(), {r * x / len, r * y / len, r * z / len});
  }
  return xyz;
}

/** Every cell as its sorted vertices. */
std::set<Cell>
cellSet(const pcl_gamma::Delaunay3D& dt)
{
  std::set<Cell> out;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c) {
    Cell v = {dt.vertex(c, 0), dt.vertex(c, 1), dt.vertex(c, 2), dt.vertex(c, 3)};
    std::sort(v.begin(), v.end());
    out.insert(v);
  }
  return out;
}

/** Vertices and neighbours, cell by cell. */
std::vector<std::uint32_t>
rows(const pcl_gamma::Delaunay3D& dt)
{
  std::vector<std::uint32_t> out;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int i = 0; i < 4; ++i)
      out.insert(out.end(), {dt.vertex(c, i), dt.neighbor(c, i)});
  return out;
}

/** The mean distance in memory between neighbouring cells. */
double
meanNeighbourGap(const pcl_gamma::Delaunay3D& dt)
{
  double sum = 0.0;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int i = 0; i < 4; ++i)
      sum += std::fabs(double(dt.neighbor(c, i)) - double(c));
  return sum / (4.0 * double(dt.numCells()));
}

TEST(SortCells, SameTetrahedrizationNeighboursCloserAnyThreads)
{
  const std::vector<double> xyz = bumpySphere(20000, 1);
  pcl_gamma::Delaunay3D built, one, three;
  ASSERT_TRUE(built.build(xyz));
  ASSERT_TRUE(one.build(xyz));
  ASSERT_TRUE(three.build(xyz));
  one.sortCells(1);
  three.sortCells(3);
  std::string why;
  EXPECT_TRUE(one.validate(&why)) << why;
  EXPECT_EQ(cellSet(one), cellSet(built));
  EXPECT_EQ(rows(one), rows(three)) << "the order must not depend on the threads";
  // Measured: 18,400 cells apart on average in build order, 1,500 after.
  EXPECT_LT(meanNeighbourGap(one), 0.5 * meanNeighbourGap(built));
}

TEST(Threads, TheResultDoesNotDependOnThem)
{
  // Large enough that every split loop is split (parallelFor's grain is
  // 4,096 iterations).
  const std::vector<double> xyz = bumpySphere(30000, 2);
  const std::size_t n = xyz.size() / 3;
  pcl_gamma::ReconstructionOptions options;
  options.threads = 1;
  const pcl_gamma::Reconstruction a = pcl_gamma::reconstruct(xyz.data(), n, options);
  ASSERT_TRUE(a.status.complete()) << a.status.message;
  ASSERT_TRUE(a.status.inflated);
  ASSERT_GT(a.status.unfold_flips, 0u);
  std::vector<std::uint32_t> all(n);
  for (std::size_t i = 0; i < n; ++i)
    all[i] = std::uint32_t(i);
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(xyz, all, a.triangles, &why)) << why;
  for (const unsigned threads : {2u, 3u, 0u}) {
    SCOPED_TRACE(threads);
    options.threads = threads;
    const pcl_gamma::Reconstruction b = pcl_gamma::reconstruct(xyz.data(), n, options);
    EXPECT_EQ(b.status.unfold_flips, a.status.unfold_flips);
    EXPECT_EQ(b.triangles, a.triangles);
    EXPECT_EQ(b.volume, a.volume);
  }
}

} // namespace

namespace
{

/** A uniform random cube, a lattice (co-spherical everywhere), a bumpy
 * sphere with every tenth point repeated and points on the unit sphere. */
std::vector<std::vector<double>>
parallelInputs()
{
  std::vector<std::vector<double>> out;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> cube(3 * 40000);
  for (double& x : cube)
    x = u(rng);
  out.push_back(cube);
  std::vector<double> lattice;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 0; k < 30; ++k)
        lattice.insert(lattice.end(), {double(i), double(j), double(k)});
  out.push_back(lattice);
  std::vector<double> bumpy = bumpySphere(36000, 3);
  for (std::size_t i = 0; i < 36000; i += 10)
    bumpy.insert(bumpy.end(), {bumpy[3 * i], bumpy[3 * i + 1], bumpy[3 * i + 2]});
  out.push_back(bumpy);
  // Nearly co-spherical: every point on the hull, every cell's sphere the
  // unit one to rounding.
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> sphere;
  while (sphere.size() < 3 * 30000) {
    const double x = g(rng), y = g(rng), z = g(rng), len = std::sqrt(x * x + y * y + z * z);
    if (len > 1e-9)
      sphere.insert(sphere.end(), {x / len, y / len, z / len});
  }
  out.push_back(sphere);
  return out;
}

TEST(ParallelDelaunay, TheSameTetrahedrizationAsOneThread)
{
  const std::vector<std::vector<double>> inputs = parallelInputs();
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE(k);
    const std::vector<double>& xyz = inputs[k];
    pcl_gamma::Delaunay3D one;
    ASSERT_TRUE(one.build(xyz.data(), xyz.size() / 3, 1));
    EXPECT_EQ(one.buildStats().parallel_points, 0u);
    one.sortCells(1);
    for (const unsigned threads : {2u, 3u, 4u}) {
      SCOPED_TRACE(threads);
      pcl_gamma::Delaunay3D many;
      ASSERT_TRUE(many.build(xyz.data(), xyz.size() / 3, threads));
      std::string why;
      EXPECT_TRUE(many.validate(&why)) << why;
      // Most points go in on the threads; the rest, near the zones' borders,
      // one by one. Only the last round (7/8 of the points) is large enough
      // here. Measured: 0.69-0.72 of the points on 2 threads, 0.56-0.58 on
      // 3 and 0.44-0.60 on 4.
      const std::size_t n = xyz.size() / 3;
      EXPECT_GT(many.buildStats().parallel_points, threads == 2 ? n * 3 / 5 : n * 2 / 5)
          << many.buildStats().parallel_points << " of " << n;
      EXPECT_EQ(many.numVertices(), one.numVertices());
      EXPECT_EQ(many.duplicates(), one.duplicates());
      many.sortCells(threads);
      EXPECT_EQ(rows(many), rows(one)) << "sortCells must give the same cells and order";
    }
  }
}

} // namespace

namespace
{

TEST(InputOrder, TheSameSurfaceWhateverTheOrderOfThePoints)
{
  // reconstruct() works on the points along a Hilbert curve, so a shuffled
  // copy gives the same surface, up to the renaming of the points. (Points
  // that share a cell of the curve keep the input's order; where that
  // changes the work's numbering, only ties could change the surface, and
  // random points have none. The triangles' order in the list may differ.)
  const std::vector<double> xyz = bumpySphere(6000, 9);
  const std::size_t n = xyz.size() / 3;
  std::vector<std::uint32_t> shuffle(n);
  for (std::size_t i = 0; i < n; ++i)
    shuffle[i] = std::uint32_t(i);
  std::mt19937 rng(4);
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  std::vector<double> shuffled(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      shuffled[3 * i + j] = xyz[3 * shuffle[i] + j];
  const pcl_gamma::Reconstruction a = pcl_gamma::reconstruct(xyz.data(), n);
  const pcl_gamma::Reconstruction b = pcl_gamma::reconstruct(shuffled.data(), n);
  ASSERT_TRUE(a.status.complete()) << a.status.message;
  ASSERT_TRUE(b.status.complete()) << b.status.message;
  std::vector<std::array<std::uint32_t, 3>> renamed = b.triangles;
  for (auto& t : renamed)
    for (std::uint32_t& v : t)
      v = shuffle[v];
  auto canonical = [](std::vector<std::array<std::uint32_t, 3>> t) {
    for (auto& f : t)
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_EQ(canonical(renamed), canonical(a.triangles));
  EXPECT_NEAR(b.volume, a.volume, 1e-12 * a.volume);
  std::vector<std::uint32_t> all(n);
  for (std::size_t i = 0; i < n; ++i)
    all[i] = std::uint32_t(i);
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(shuffled, all, b.triangles, &why)) << why;
}

} // namespace
