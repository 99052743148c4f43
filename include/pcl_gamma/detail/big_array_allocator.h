/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pcl_gamma
{
namespace detail
{

/**
 * \brief Allocator for the large flat arrays (cells, coordinates).
 *
 * Two differences from std::allocator, both for speed on big clouds:
 * elements are default-initialised (resize() does not zero memory that is
 * about to be written), and blocks of 4 MiB or more are 2 MiB-aligned and
 * marked for transparent huge pages on Linux, which turns hundreds of
 * thousands of first-touch page faults into a few hundred.
 */
template <class T>
class BigArrayAllocator
{
public:
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t(2) << 20;

  BigArrayAllocator() = default;
  template <class U>
  BigArrayAllocator(const BigArrayAllocator<U>&) noexcept
  {}

  T*
  allocate(std::size_t n)
  {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < 2 * kHuge)
      return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p)
      throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE); // a hint: failure is harmless
#endif
    return static_cast<T*>(p);
  }

  void
  deallocate(T* p, std::size_t n) noexcept
  {
    if (n * sizeof(T) < 2 * kHuge)
      ::operator delete(p);
    else
      std::free(p);
  }

  /** Default-initialise (no zeroing) when constructed without arguments. */
  template <class U>
  void
  construct(U* p) noexcept
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void
  construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }

  template <class U>
  bool
  operator==(const BigArrayAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool
  operator!=(const BigArrayAllocator<U>&) const noexcept
  {
    return false;
  }
};

} // namespace detail
} // namespace pcl_gamma
