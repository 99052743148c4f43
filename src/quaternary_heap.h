/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// A priority queue with std::priority_queue's order (top() is the largest
// by Compare, std::less by default) for millions of candidates. Each
// node has four children, stored side by side: a pop goes half as deep as
// in a binary heap, and the four keys it compares at each level lie in one
// or two cache lines instead of four. With a total order (no two elements
// equivalent) it pops exactly what std::priority_queue pops, so swapping
// one for the other cannot change a result.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

template <class T, class Compare = std::less<T>>
class QuaternaryHeap
{
public:
  explicit QuaternaryHeap(Compare less = Compare()) : less_(less) {}
  bool
  empty() const
  {
    return items_.empty();
  }
  std::size_t
  size() const
  {
    return items_.size();
  }
  const T&
  top() const
  {
    return items_.front();
  }
  void
  clear()
  {
    items_.clear();
  }
  void
  push(const T& x)
  {
    std::size_t i = items_.size();
    items_.push_back(x);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!less_(items_[parent], x))
        break;
      items_[i] = items_[parent];
      i = parent;
    }
    items_[i] = x;
  }
  void
  pop()
  {
    const T last = items_.back();
    items_.pop_back();
    const std::size_t n = items_.size();
    if (n == 0)
      return;
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n)
        break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t k = first + 1; k < end; ++k)
        best = less_(items_[best], items_[k]) ? k : best; // a conditional move, not a branch
      if (!less_(last, items_[best]))
        break;
      items_[i] = items_[best];
      i = best;
    }
    items_[i] = last;
  }

private:
  Compare less_;
  std::vector<T> items_;
};

/**
 * The same order for millions of candidates, cheaper: one small
 * QuaternaryHeap per bucket, \a bucket_of(x) in [0, 2^bits), never smaller
 * for an element that pops later than another; a three-level bitmap finds
 * the first non-empty bucket. One heap of millions misses the cache at
 * every level of every pop; the heap of the first bucket mostly does not.
 * \a BucketOf: std::size_t(const T&). At most 2^24 buckets.
 */
template <class T, class BucketOf>
class BucketedHeap
{
public:
  BucketedHeap(unsigned bits, BucketOf bucket_of)
  : bucket_of_(bucket_of)
  , heaps_(std::size_t(1) << bits)
  , words_(levelSize(heaps_.size()))
  , middle_(levelSize(words_.size()))
  , top_(levelSize(middle_.size()))
  {}
  bool
  empty() const
  {
    return size_ == 0;
  }
  std::size_t
  size() const
  {
    return size_;
  }
  const T&
  top() const
  {
    return heaps_[first()].top();
  }
  void
  push(const T& x)
  {
    const std::size_t b = bucket_of_(x);
    heaps_[b].push(x);
    words_[b / 64] |= bit(b);
    middle_[b / 4096] |= bit(b / 64);
    top_[b / 262144] |= bit(b / 4096);
    ++size_;
  }
  void
  pop()
  {
    const std::size_t b = first();
    heaps_[b].pop();
    --size_;
    if (!heaps_[b].empty() || (words_[b / 64] &= ~bit(b)) != 0 ||
        (middle_[b / 4096] &= ~bit(b / 64)) != 0)
      return;
    top_[b / 262144] &= ~bit(b / 4096);
  }

private:
  static std::size_t
  levelSize(std::size_t below)
  {
    return (below + 63) / 64;
  }
  static std::uint64_t
  bit(std::size_t i)
  {
    return std::uint64_t(1) << (i % 64);
  }
  static std::size_t
  lowest(std::uint64_t w)
  {
    return std::size_t(__builtin_ctzll(w));
  }
  std::size_t
  first() const
  {
    std::size_t t = 0;
    while (top_[t] == 0)
      ++t;
    const std::size_t m = 64 * t + lowest(top_[t]);
    const std::size_t w = 64 * m + lowest(middle_[m]);
    return 64 * w + lowest(words_[w]);
  }

  BucketOf bucket_of_;
  std::vector<QuaternaryHeap<T>> heaps_;
  std::vector<std::uint64_t> words_, middle_, top_;
  std::size_t size_ = 0;
};

} // namespace detail
} // namespace pcl_gamma
