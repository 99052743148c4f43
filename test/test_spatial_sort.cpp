/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The insertion order: the Hilbert key is a curve (consecutive cells are
// face-adjacent), and the BRIO order is a permutation, deterministic.

#include "spatial_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <tuple>
#include <vector>

using pcl_gamma::detail::brioHilbertOrder;
using pcl_gamma::detail::brioHilbertOrder2d;
using pcl_gamma::detail::hilbertKey2;
using pcl_gamma::detail::hilbertKey3;
using pcl_gamma::detail::hilbertKey3Top;

// The sorts' short key is the full key's top bits, exactly (so the orders,
// and every tetrahedrization, are the same as with the full key).
TEST(HilbertKey, TopKeyIsTheFullKeysTopBits)
{
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::uint32_t> coordinate(0, (1u << 21) - 1);
  constexpr std::uint64_t kTop = ~((std::uint64_t(1) << 30) - 1);
  for (int t = 0; t < 100000; ++t) {
    const std::uint32_t x = coordinate(rng), y = coordinate(rng), z = coordinate(rng);
    ASSERT_EQ(hilbertKey3Top(x, y, z), hilbertKey3(x, y, z) & kTop) << x << " " << y << " " << z;
  }
}

// Sorting all cells of a 2^k grid (scaled to the top bits of the 21-bit
// range) by key must visit them as a path of unit steps: that is what makes
// it a Hilbert curve and not just some bijection.
TEST(HilbertKey, VisitsA16CubedGridInUnitSteps)
{
  constexpr int k = 16;
  constexpr int shift = 21 - 4;
  std::vector<std::tuple<std::uint64_t, int, int, int>> cells;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      for (int z = 0; z < k; ++z)
        cells.emplace_back(hilbertKey3(std::uint32_t(x) << shift,
                                       std::uint32_t(y) << shift,
                                       std::uint32_t(z) << shift),
                           x,
                           y,
                           z);
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 1; i < cells.size(); ++i) {
    ASSERT_NE(std::get<0>(cells[i - 1]), std::get<0>(cells[i])) << "keys must be distinct";
    const int d = std::abs(std::get<1>(cells[i]) - std::get<1>(cells[i - 1])) +
                  std::abs(std::get<2>(cells[i]) - std::get<2>(cells[i - 1])) +
                  std::abs(std::get<3>(cells[i]) - std::get<3>(cells[i - 1]));
    ASSERT_EQ(d, 1) << "step " << i;
  }
}

// Every aligned cube of the grid is one stretch of a Hilbert curve, so the
// 8^3 cells of one at the lowest bits, wherever it lies, are also visited in
// unit steps: this checks the key down to its last bit.
TEST(HilbertKey, VisitsSmallCubesAnywhereInUnitSteps)
{
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint32_t> corner(0, (1u << 18) - 1);
  for (int trial = 0; trial < 200; ++trial) {
    const std::uint32_t base[3] = {corner(rng) << 3, corner(rng) << 3, corner(rng) << 3};
    std::vector<std::tuple<std::uint64_t, int, int, int>> cells;
    for (int x = 0; x < 8; ++x)
      for (int y = 0; y < 8; ++y)
        for (int z = 0; z < 8; ++z)
          cells.emplace_back(hilbertKey3(base[0] + std::uint32_t(x),
                                         base[1] + std::uint32_t(y),
                                         base[2] + std::uint32_t(z)),
                             x,
                             y,
                             z);
    std::sort(cells.begin(), cells.end());
    ASSERT_EQ(std::get<0>(cells.back()) - std::get<0>(cells.front()), 511u) << "one stretch";
    for (std::size_t i = 1; i < cells.size(); ++i) {
      const int d = std::abs(std::get<1>(cells[i]) - std::get<1>(cells[i - 1])) +
                    std::abs(std::get<2>(cells[i]) - std::get<2>(cells[i - 1])) +
                    std::abs(std::get<3>(cells[i]) - std::get<3>(cells[i - 1]));
      ASSERT_EQ(d, 1) << "trial " << trial << ", step " << i;
    }
  }
}

// The same in 2D: a 64 x 64 grid on the top bits of the 16-bit range.
TEST(HilbertKey, VisitsA64SquaredGridInUnitSteps)
{
  constexpr int k = 64;
  constexpr int shift = 16 - 6;
  std::vector<std::tuple<std::uint32_t, int, int>> cells;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      cells.emplace_back(hilbertKey2(std::uint32_t(x) << shift, std::uint32_t(y) << shift), x, y);
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 1; i < cells.size(); ++i) {
    ASSERT_NE(std::get<0>(cells[i - 1]), std::get<0>(cells[i])) << "keys must be distinct";
    const int d = std::abs(std::get<1>(cells[i]) - std::get<1>(cells[i - 1])) +
                  std::abs(std::get<2>(cells[i]) - std::get<2>(cells[i - 1]));
    ASSERT_EQ(d, 1) << "step " << i;
  }
  // And the 2D order is a permutation too.
  std::vector<double> xy;
  for (int i = 0; i < 5000; ++i)
    xy.insert(xy.end(), {std::sin(0.7 * i), std::cos(1.3 * i)});
  std::vector<std::uint32_t> order = brioHilbertOrder2d(xy.data(), 5000);
  std::sort(order.begin(), order.end());
  for (std::uint32_t i = 0; i < 5000; ++i)
    ASSERT_EQ(order[i], i);
  EXPECT_TRUE(brioHilbertOrder2d(nullptr, 0).empty());
}

// The order is a permutation of 0..n-1 and the same for the same input.
TEST(BrioHilbertOrder, IsADeterministicPermutation)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> xyz(3 * 5000);
  for (double& v : xyz)
    v = u(rng);
  const auto a = brioHilbertOrder(xyz.data(), 5000);
  const auto b = brioHilbertOrder(xyz.data(), 5000);
  EXPECT_EQ(a, b);
  std::vector<std::uint32_t> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < 5000; ++i)
    ASSERT_EQ(sorted[i], i);
}

// Degenerate extents (all points equal, a flat set) still give a permutation.
TEST(BrioHilbertOrder, HandlesZeroExtent)
{
  const std::vector<double> same(3 * 10, 1.5);
  const auto order = brioHilbertOrder(same.data(), 10);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < 10; ++i)
    EXPECT_EQ(sorted[i], i);
  EXPECT_TRUE(brioHilbertOrder(nullptr, 0).empty());
}
