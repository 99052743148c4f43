/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// FlatArray keeps its elements through growth and shrinking, from malloc'd
// blocks to mapped ones and back, and a mapped block starts on a huge-page
// boundary even after it had to move (else its huge pages would be split).

#include <pcl_gamma/detail/flat_array.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace
{

using pcl_gamma::detail::FlatArray;

std::uint32_t
pattern(std::size_t i)
{
  return static_cast<std::uint32_t>(i * 2654435761u + 7u);
}

bool
holdsPattern(const FlatArray<std::uint32_t>& a, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
    if (a[i] != pattern(i))
      return false;
  return true;
}

TEST(FlatArray, GrowsMovesAndShrinksKeepingItsElements)
{
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  FlatArray<std::uint32_t> a;
  std::size_t n = 1000;
  a.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    a[i] = pattern(i);
  std::vector<void*> blockers;
  int moved = 0;
  while (n < (std::size_t(48) << 20)) { // up to 192 MiB, by 1/8 as the build grows
    const std::size_t m = n + n / 8 + 1000;
#if defined(__linux__)
    // A page just past the block, where one is free, so that it cannot
    // grow in place and has to move.
    const std::uintptr_t end =
        (reinterpret_cast<std::uintptr_t>(a.data()) + a.capacity() * sizeof(std::uint32_t) + 4095) &
        ~std::uintptr_t(4095);
    void* b = mmap(reinterpret_cast<void*>(end),
                   4096,
                   PROT_READ,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE,
                   -1,
                   0);
    if (b != MAP_FAILED)
      blockers.push_back(b);
#endif
    const std::uint32_t* before = a.data();
    a.resize(m);
    moved += a.data() != before;
    ASSERT_TRUE(holdsPattern(a, n)) << "after growing to " << m;
    for (std::size_t i = n; i < m; ++i)
      a[i] = pattern(i);
    n = m;
#if defined(__linux__)
    if (m * sizeof(std::uint32_t) >= (std::size_t(8) << 20)) {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.data()) % kHuge, 0u)
          << "a mapped block of " << m * sizeof(std::uint32_t) << " bytes";
    }
#endif
  }
  EXPECT_GT(moved, 5);
  for (std::size_t m : {n / 2, std::size_t(3) << 20, std::size_t(100)}) {
    a.resize(m);
    a.shrink_to_fit();
    ASSERT_TRUE(holdsPattern(a, m)) << "after shrinking to " << m;
  }
#if defined(__linux__)
  for (void* b : blockers)
    munmap(b, 4096);
#endif
}

} // namespace
