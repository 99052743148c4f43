/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// ScratchList, the Delaunay build's branch-free scratch: a slot written with
// next() counts only when keep() says so, elements survive the growth that
// room() makes, and clear() starts again on the same storage.

#include "scratch_list.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace
{

using pcl_gamma::detail::ScratchList;

TEST(ScratchList, KeepsWhatItIsToldToKeepThroughGrowth)
{
  std::mt19937 rng(7);
  ScratchList<std::uint32_t> list;
  for (int use = 0; use < 3; ++use) {
    list.clear();
    std::vector<std::uint32_t> expected;
    // Writes four at a time after room(4), as the cavity search does; the
    // sizes reach thousands, far past the first allocation.
    for (int round = 0; round < 2000 * (use + 1); ++round) {
      list.room(4);
      for (int k = 0; k < 4; ++k) {
        const auto value = static_cast<std::uint32_t>(rng());
        const bool keep = (value & 1u) != 0;
        list.next() = value;
        list.keep(keep);
        if (keep)
          expected.push_back(value);
      }
    }
    ASSERT_EQ(list.size(), expected.size());
    ASSERT_EQ(std::vector<std::uint32_t>(list.begin(), list.end()), expected);
    for (std::size_t i = 0; i < expected.size(); ++i)
      ASSERT_EQ(list[i], expected[i]);
  }
  // push() makes its own room.
  list.clear();
  for (std::uint32_t i = 0; i < 10000; ++i)
    list.push(i);
  ASSERT_EQ(list.size(), 10000u);
  for (std::uint32_t i = 0; i < 10000; ++i)
    ASSERT_EQ(list[i], i);
  // Read by index while it grows, as the breadth-first cavity search reads
  // the cells it has still to visit: element x writes 2x+1 and 2x+2, so the
  // list is 0, 1, 2, ... when every read saw what was written before it.
  list.clear();
  list.push(0);
  for (std::size_t head = 0; head < list.size() && list.size() < 10000; ++head) {
    const std::uint32_t x = list[head];
    list.room(2);
    list.next() = 2 * x + 1;
    list.keep(true);
    list.next() = 2 * x + 2;
    list.keep(true);
  }
  ASSERT_GE(list.size(), 10000u);
  for (std::uint32_t i = 0; i < list.size(); ++i)
    ASSERT_EQ(list[i], i);
}

} // namespace
