/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// validate() is only worth something if it can fail: each test corrupts one
// invariant of a valid tetrahedrization and expects validate() to say which.

#include <pcl_gamma/delaunay3d.h>

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace pcl_gamma
{
/** Test-only access to the private arrays (a friend of Delaunay3D). */
struct Delaunay3DTestAccess
{
  static Delaunay3D::BigArray<std::uint32_t>&
  cells(Delaunay3D& t)
  {
    return t.cells_;
  }
  static Delaunay3D::BigArray<double>&
  coords(Delaunay3D& t)
  {
    return t.coords_;
  }
  static std::vector<std::pair<std::uint32_t, std::uint32_t>>&
  duplicates(Delaunay3D& t)
  {
    return t.duplicates_;
  }
};
} // namespace pcl_gamma

namespace
{

using pcl_gamma::Delaunay3D;
using Access = pcl_gamma::Delaunay3DTestAccess;

Delaunay3D
validCloud(std::vector<double>* xyz_out = nullptr)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> xyz(3 * 300);
  for (double& v : xyz)
    v = u(rng);
  xyz.insert(xyz.end(), xyz.begin(), xyz.begin() + 3); // one duplicate
  Delaunay3D t;
  EXPECT_TRUE(t.build(xyz));
  std::string why;
  EXPECT_TRUE(t.validate(&why)) << why;
  if (xyz_out)
    *xyz_out = xyz;
  return t;
}

std::uint32_t
firstFiniteCell(const Delaunay3D& t)
{
  for (std::uint32_t c = 0; c < t.numCells(); ++c)
    if (!t.isInfinite(c))
      return c;
  return Delaunay3D::kNone;
}

bool
fails(const Delaunay3D& t, const std::string& expected_part)
{
  std::string why;
  const bool valid = t.validate(&why);
  EXPECT_FALSE(valid);
  EXPECT_NE(why.find(expected_part), std::string::npos) << "reason was: " << why;
  return !valid;
}

// Swapping two vertices of a finite cell reverses its orientation.
TEST(Delaunay3DValidate, RejectsANegativelyOrientedCell)
{
  Delaunay3D t = validCloud();
  auto& cells = Access::cells(t);
  const std::uint32_t c = firstFiniteCell(t);
  std::swap(cells[8 * c + 0], cells[8 * c + 1]);
  EXPECT_TRUE(fails(t, "not positively oriented"));
}

// A neighbour pointer that does not point back.
TEST(Delaunay3DValidate, RejectsAnAsymmetricNeighbour)
{
  Delaunay3D t = validCloud();
  auto& cells = Access::cells(t);
  const std::uint32_t c = firstFiniteCell(t);
  const std::uint32_t n = t.neighbor(c, 0);
  const std::uint32_t other = t.neighbor(n, (t.mirrorIndex(c, 0) + 1) % 4);
  cells[8 * c + 4] = (other << 2) | 0u;
  EXPECT_TRUE(fails(t, "neighbour"));
}

// Moving one vertex into the circumsphere of a neighbouring cell breaks the
// empty-sphere property (or the orientation, whichever is found first).
TEST(Delaunay3DValidate, RejectsAMovedVertex)
{
  Delaunay3D t = validCloud();
  auto& coords = Access::coords(t);
  // Find a finite cell and pull the opposite vertex of one neighbour onto
  // the cell's centroid: inside its circumsphere by construction.
  for (std::uint32_t c = 0; c < t.numCells(); ++c) {
    if (t.isInfinite(c))
      continue;
    const std::uint32_t n = t.neighbor(c, 0);
    const std::uint32_t q = t.vertex(n, t.mirrorIndex(c, 0));
    if (q == Delaunay3D::kInfinite)
      continue;
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int i = 0; i < 4; ++i)
        s += t.point(t.vertex(c, i))[j];
      coords[3 * q + j] = s / 4.0;
    }
    break;
  }
  std::string why;
  EXPECT_FALSE(t.validate(&why));
  EXPECT_FALSE(why.empty());
}

// A cell whose neighbour index is past the end.
TEST(Delaunay3DValidate, RejectsANeighbourOutOfRange)
{
  Delaunay3D t = validCloud();
  auto& cells = Access::cells(t);
  cells[8 * firstFiniteCell(t) + 5] = std::uint32_t(t.numCells() + 7) << 2;
  EXPECT_TRUE(fails(t, "out of range"));
}

// A repeated vertex in one cell.
TEST(Delaunay3DValidate, RejectsARepeatedVertex)
{
  Delaunay3D t = validCloud();
  auto& cells = Access::cells(t);
  const std::uint32_t c = firstFiniteCell(t);
  cells[8 * c + 1] = cells[8 * c + 0];
  EXPECT_TRUE(fails(t, "repeated vertex"));
}

// Duplicate bookkeeping: a duplicate that maps to a point with other
// coordinates, and a point that is neither vertex nor duplicate.
TEST(Delaunay3DValidate, RejectsWrongDuplicateBookkeeping)
{
  {
    Delaunay3D t = validCloud();
    auto& dups = Access::duplicates(t);
    ASSERT_EQ(dups.size(), 1u);
    dups[0].second = dups[0].second == 5 ? 6 : 5;
    EXPECT_TRUE(fails(t, "duplicate"));
  }
  {
    Delaunay3D t = validCloud();
    Access::duplicates(t).clear();
    EXPECT_TRUE(fails(t, "neither a vertex nor a merged duplicate"));
  }
}

// A hull face turned inside out: the infinite cell's orientation is reversed.
TEST(Delaunay3DValidate, RejectsAFlippedHullFace)
{
  Delaunay3D t = validCloud();
  auto& cells = Access::cells(t);
  for (std::uint32_t c = 0; c < t.numCells(); ++c) {
    const int k = t.infiniteIndex(c);
    if (k < 0)
      continue;
    const int a = (k + 1) % 4, b = (k + 2) % 4;
    std::swap(cells[8 * c + a], cells[8 * c + b]);
    std::swap(cells[8 * c + 4 + a], cells[8 * c + 4 + b]);
    break;
  }
  std::string why;
  EXPECT_FALSE(t.validate(&why));
  EXPECT_FALSE(why.empty());
}

} // namespace
