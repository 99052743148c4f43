/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// A priority queue with std::priority_queue's order (top() is the largest
// by operator<) for the growth's and the flips' millions of candidates. Each
// node has four children, stored side by side: a pop goes half as deep as
// in a binary heap, and the four keys it compares at each level lie in one
// or two cache lines instead of four. With a total order (no two elements
// equivalent) it pops exactly what std::priority_queue pops, so swapping
// one for the other cannot change a result.

#include <cstddef>
#include <utility>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

template <class T>
class QuaternaryHeap
{
public:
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
  push(const T& x)
  {
    std::size_t i = items_.size();
    items_.push_back(x);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(items_[parent] < x))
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
        best = items_[best] < items_[k] ? k : best; // a conditional move, not a branch
      if (!(last < items_[best]))
        break;
      items_[i] = items_[best];
      i = best;
    }
    items_[i] = last;
  }

private:
  std::vector<T> items_;
};

} // namespace detail
} // namespace pcl_gamma
