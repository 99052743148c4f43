/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace pcl_gamma
{
namespace detail
{

/**
 * \brief A growable array of trivially copyable elements for the large flat
 * structures (cells, coordinates).
 *
 * Unlike std::vector it grows and shrinks large blocks with mremap (pages
 * are moved, not copied), it leaves new elements uninitialised, as they are
 * written right away, and it marks large blocks for transparent huge pages,
 * which cuts the number of first-touch page faults by up to 512.
 */
template <class T>
class FlatArray
{
  static_assert(std::is_trivially_copyable<T>::value, "FlatArray holds plain data only");

public:
  FlatArray() = default;
  FlatArray(const FlatArray& other) { *this = other; }
  FlatArray(FlatArray&& other) noexcept { swap(other); }
  ~FlatArray()
  {
    size_ = 0;
    setCapacity(0);
  }

  FlatArray&
  operator=(const FlatArray& other)
  {
    if (this != &other) {
      size_ = 0;
      resize(other.size_);
      if (other.size_ > 0)
        std::memcpy(data_, other.data_, other.size_ * sizeof(T));
    }
    return *this;
  }
  FlatArray&
  operator=(FlatArray&& other) noexcept
  {
    swap(other);
    return *this;
  }
  void
  swap(FlatArray& other) noexcept
  {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
  }

  T*
  data()
  {
    return data_;
  }
  const T*
  data() const
  {
    return data_;
  }
  std::size_t
  size() const
  {
    return size_;
  }
  std::size_t
  capacity() const
  {
    return capacity_;
  }
  bool
  empty() const
  {
    return size_ == 0;
  }
  T&
  operator[](std::size_t i)
  {
    return data_[i];
  }
  const T&
  operator[](std::size_t i) const
  {
    return data_[i];
  }
  const T*
  begin() const
  {
    return data_;
  }
  const T*
  end() const
  {
    return data_ + size_;
  }

  /** Set the capacity to exactly \a n (at least size()). */
  void
  setCapacity(std::size_t n)
  {
    if (n < size_)
      n = size_;
    if (n == capacity_)
      return;
    T* p =
        static_cast<T*>(reallocate(data_, capacity_ * sizeof(T), n * sizeof(T), size_ * sizeof(T)));
    if (n > 0 && !p)
      throw std::bad_alloc();
    data_ = p;
    capacity_ = n;
  }
  void
  reserve(std::size_t n)
  {
    if (n > capacity_)
      setCapacity(n);
  }
  /** New elements are left uninitialised. */
  void
  resize(std::size_t n)
  {
    reserve(n);
    size_ = n;
  }
  void
  assign(const T* first, const T* last)
  {
    resize(std::size_t(last - first));
    if (size_ > 0)
      std::memcpy(data_, first, size_ * sizeof(T));
  }
  void
  clear()
  {
    size_ = 0;
  }
  void
  shrink_to_fit()
  {
    setCapacity(size_);
  }

private:
  // Blocks of kBig bytes or more are mapped directly (Linux), so that growing
  // and shrinking them is mremap (no copy) and does not depend on malloc's
  // heuristics; they are marked for transparent huge pages. Smaller blocks
  // use malloc. Which one a block is follows from its size alone.
  static constexpr std::size_t kBig = std::size_t(8) << 20;

  static bool
  isMapped(std::size_t bytes)
  {
#if defined(__linux__)
    return bytes >= kBig;
#else
    (void)bytes;
    return false;
#endif
  }

  static void*
  reallocate(void* old, std::size_t old_bytes, std::size_t new_bytes, std::size_t used_bytes)
  {
#if defined(__linux__)
    constexpr std::size_t kPage = 4096;
    const bool was_mapped = old != nullptr && isMapped(old_bytes);
    const bool mapped = isMapped(new_bytes);
    const std::size_t old_map = (old_bytes + kPage - 1) & ~(kPage - 1);
    const std::size_t new_map = (new_bytes + kPage - 1) & ~(kPage - 1);
    if (was_mapped && mapped) {
      // In place if the addresses after it are free; else to a new place
      // aligned like the old one, so that its huge pages move whole (moved
      // to any other address, the kernel splits them into small pages, and
      // every later pass over the array pays in TLB misses).
      void* p = mremap(old, old_map, new_map, 0);
      if (p == MAP_FAILED) {
        void* to = mapAligned(new_map);
        if (to == nullptr)
          return nullptr;
        // Moved and grown at once, over the reservation: one mapping.
        p = mremap(old, old_map, new_map, MREMAP_MAYMOVE | MREMAP_FIXED, to);
        if (p == MAP_FAILED) {
          munmap(to, new_map);
          return nullptr;
        }
      }
      adviseHugePages(p, new_map);
      return p;
    }
    if (mapped || was_mapped) {
      void* p = nullptr;
      if (mapped) {
        p = mapAligned(new_map);
        if (p == nullptr)
          return nullptr;
        adviseHugePages(p, new_map);
      }
      else if (new_bytes > 0) {
        p = std::malloc(new_bytes);
        if (!p)
          return nullptr;
      }
      if (old && p)
        std::memcpy(p, old, used_bytes < new_bytes ? used_bytes : new_bytes);
      if (was_mapped)
        munmap(old, old_map);
      else
        std::free(old);
      return p;
    }
#endif
    (void)old_bytes;
    (void)used_bytes;
    if (new_bytes == 0) {
      std::free(old);
      return nullptr;
    }
    return std::realloc(old, new_bytes);
  }

#if defined(__linux__)
  /** \a bytes (a multiple of the page size) of fresh memory starting at a
   * multiple of the huge page size (2 MiB on x86-64), so that all of it can
   * be on huge pages; nullptr when there is no memory. */
  static void*
  mapAligned(std::size_t bytes)
  {
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    const std::size_t span = bytes + kHuge;
    void* r = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (r == MAP_FAILED)
      return nullptr;
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(r);
    const std::uintptr_t aligned = (start + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
    if (aligned > start)
      munmap(r, aligned - start);
    const std::size_t tail = span - (aligned - start) - bytes;
    if (tail > 0)
      munmap(reinterpret_cast<void*>(aligned + bytes), tail);
    return reinterpret_cast<void*>(aligned);
  }
#endif

  static void
  adviseHugePages(void* p, std::size_t bytes)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE); // a hint: failure is harmless
#else
    (void)p;
    (void)bytes;
#endif
  }

  T* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

} // namespace detail
} // namespace pcl_gamma
