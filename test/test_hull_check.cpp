/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The constriction's and the augmentation's closing check (isClosedSphere)
// and the edge index under it (also Surface's adjacency): each way of
// failing, on small triangle sets.

#include "directed_edges.h"
#include "hull_check.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace
{

using pcl_gamma::detail::DirectedEdges;
using pcl_gamma::detail::isClosedSphere;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

/** The outward tetrahedron on vertices a, b, c, d. */
Triangles
tetrahedron(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d)
{
  return {{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}};
}

Triangles
joined(Triangles x, const Triangles& y)
{
  x.insert(x.end(), y.begin(), y.end());
  return x;
}

/** The 3 x 3 grid on a torus, each square cut by a diagonal: 9 vertices,
 * 18 triangles, every link a hexagon, Euler characteristic 0. */
Triangles
torus()
{
  Triangles t;
  auto id = [](int i, int j) { return std::uint32_t(3 * (i % 3) + (j % 3)); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      t.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}

std::string
why(const Triangles& t)
{
  std::string reason;
  if (isClosedSphere(t, &reason))
    return "closed sphere";
  return reason;
}

TEST(HullCheck, TetrahedronAndOctahedronAreSpheres)
{
  EXPECT_EQ(why(tetrahedron(0, 1, 2, 3)), "closed sphere");
  // Sparse, large ids: the check does not assume 0..n-1.
  EXPECT_EQ(why(tetrahedron(7, 1000000, 42, 3)), "closed sphere");
  const Triangles octahedron = {
      {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  EXPECT_EQ(why(octahedron), "closed sphere");
}

TEST(HullCheck, EachFailureIsNamed)
{
  EXPECT_EQ(why({}), "0 connected components");
  Triangles t = tetrahedron(0, 1, 2, 3);
  t[0] = {0, 0, 1};
  EXPECT_EQ(why(t), "degenerate triangle");

  t = tetrahedron(0, 1, 2, 3);
  std::swap(t[1][0], t[1][1]); // one face turned over
  EXPECT_EQ(why(t), "a directed edge occurs twice");

  t = tetrahedron(0, 1, 2, 3);
  t.pop_back();
  EXPECT_EQ(why(t), "an edge with one triangle: not closed");

  // Two tetrahedra sharing vertex 0: closed, but 0's link is two cycles.
  EXPECT_EQ(why(joined(tetrahedron(0, 1, 2, 3), tetrahedron(0, 4, 5, 6))),
            "vertex 0 has a pinched link");
  EXPECT_EQ(why(joined(tetrahedron(0, 1, 2, 3), tetrahedron(4, 5, 6, 7))),
            "2 connected components");
  EXPECT_EQ(why(torus()), "Euler characteristic 0, expected 2");
}

TEST(DirectedEdges, FindsEveryEdgeAndNothingElse)
{
  const Triangles t = torus();
  const DirectedEdges edges(t);
  EXPECT_EQ(edges.size(), 54u);
  EXPECT_EQ(edges.numIds(), 9u);
  for (std::uint32_t k = 0; k < t.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const std::size_t e = edges.find(t[k][c], t[k][(c + 1) % 3]);
      ASSERT_NE(e, DirectedEdges::kNone);
      EXPECT_EQ(edges.triangle(e), k);
      EXPECT_EQ(edges.corner(e), c);
    }
  std::size_t found = 0;
  for (std::uint32_t u = 0; u < 12; ++u)
    for (std::uint32_t v = 0; v < 12; ++v)
      found += edges.find(u, v) != DirectedEdges::kNone;
  EXPECT_EQ(found, 54u);
  EXPECT_EQ(edges.begin(100), edges.end(100)); // an id above every vertex
}

// isDisc(), the inflation's local check that a set swapped a disc of the
// boundary for a disc.
TEST(HullCheck, DiscsAndWhatIsNot)
{
  using T = std::vector<std::array<std::uint32_t, 3>>;
  // A fan of six triangles round vertex 0 (closed: 0 is inside the disc).
  T fan;
  for (std::uint32_t k = 0; k < 6; ++k)
    fan.push_back({0, 1 + k, 1 + (k + 1) % 6});
  EXPECT_TRUE(pcl_gamma::detail::isDisc(fan));
  EXPECT_TRUE(pcl_gamma::detail::isDisc({{0, 1, 2}}));
  // The fan without its centre: an annulus of a hexagon ring, 12 triangles.
  T annulus;
  for (std::uint32_t k = 0; k < 6; ++k) {
    const std::uint32_t a = 1 + k, b = 1 + (k + 1) % 6, c = 7 + k, d = 7 + (k + 1) % 6;
    annulus.push_back({a, b, c});
    annulus.push_back({b, d, c});
  }
  EXPECT_FALSE(pcl_gamma::detail::isDisc(annulus)) << "Euler characteristic 0";
  EXPECT_FALSE(pcl_gamma::detail::isDisc({{0, 1, 2}, {3, 4, 5}})) << "two pieces";
  EXPECT_FALSE(pcl_gamma::detail::isDisc({{0, 1, 2}, {0, 3, 4}})) << "a bow tie";
  EXPECT_FALSE(pcl_gamma::detail::isDisc({{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}))
      << "a closed tetrahedron";
  EXPECT_FALSE(pcl_gamma::detail::isDisc({{0, 1, 2}, {0, 1, 3}, {0, 1, 4}})) << "an edge in three";
  EXPECT_FALSE(pcl_gamma::detail::isDisc({}));
  // Two fans joined at one rim vertex: connected through no edge.
  T two = fan;
  for (std::uint32_t k = 0; k < 6; ++k)
    two.push_back({20, 21 + k, k == 5 ? 1 : 21 + (k + 1) % 6});
  EXPECT_FALSE(pcl_gamma::detail::isDisc(two));
}

} // namespace

namespace
{

/** A closed sphere of rows x columns quads between two poles, consistently
 * oriented: vertex 0 the north pole, 1 + r * columns + c on ring r. */
Triangles
globe(std::uint32_t rows, std::uint32_t columns)
{
  auto v = [&](std::uint32_t r, std::uint32_t c) { return 1 + r * columns + c % columns; };
  const std::uint32_t south = 1 + rows * columns;
  Triangles t;
  for (std::uint32_t c = 0; c < columns; ++c) {
    t.push_back({0, v(0, c), v(0, c + 1)});
    for (std::uint32_t r = 0; r + 1 < rows; ++r) {
      t.push_back({v(r, c), v(r + 1, c), v(r + 1, c + 1)});
      t.push_back({v(r, c), v(r + 1, c + 1), v(r, c + 1)});
    }
    t.push_back({south, v(rows - 1, c + 1), v(rows - 1, c)});
  }
  return t;
}

std::string
whyWith(const Triangles& t, unsigned threads)
{
  std::string reason;
  if (isClosedSphere(t, &reason, threads))
    return "closed sphere";
  return reason;
}

} // namespace

TEST(HullCheck, ThreadsGiveTheSameAnswer)
{
  // 22,502 vertices: the per-vertex checks split into several ranges, and
  // each broken mesh below fails in two ranges; the answer is the failure
  // at the smaller vertex, as one pass in vertex order finds it.
  const Triangles sphere = globe(150, 150);
  const std::size_t n = sphere.size();
  for (unsigned threads : {1u, 2u, 3u, 4u, 0u})
    EXPECT_EQ(whyWith(sphere, threads), "closed sphere") << threads;

  Triangles t = sphere;
  std::swap(t[n - 5][1], t[n - 5][2]); // turned over, far down the vertices
  t.erase(t.begin() + 1);              // a hole near vertex 0
  for (unsigned threads : {1u, 2u, 3u, 4u, 0u})
    EXPECT_EQ(whyWith(t, threads), "an edge with one triangle: not closed") << threads;

  t = sphere;
  t.erase(t.end() - 2);        // a hole far down
  std::swap(t[3][1], t[3][2]); // turned over near the start
  for (unsigned threads : {1u, 2u, 3u, 4u, 0u})
    EXPECT_EQ(whyWith(t, threads), "a directed edge occurs twice") << threads;

  // Pinched at two vertices: a tetrahedron hung on each.
  const std::uint32_t apart = 1 + 150 * 150 + 1;
  t = joined(joined(sphere, tetrahedron(20000, apart, apart + 1, apart + 2)),
             tetrahedron(700, apart + 3, apart + 4, apart + 5));
  for (unsigned threads : {1u, 2u, 3u, 4u, 0u})
    EXPECT_EQ(whyWith(t, threads), "vertex 700 has a pinched link") << threads;
}
