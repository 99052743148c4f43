/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// A list of scratch that keeps its storage from one use to the next, and
// that can record either outcome of a test and keep one without a branch on
// it: next() is the slot of the next element, written first; keep() then
// says whether it counts. room() makes space for the writes to come.

#include <cstddef>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

template <class T>
class ScratchList
{
public:
  void
  clear()
  {
    count_ = 0;
  }
  void
  room(std::size_t more)
  {
    if (slots_.size() < count_ + more)
      slots_.resize(2 * (count_ + more));
  }
  T&
  next()
  {
    return slots_[count_];
  }
  void
  keep(bool yes)
  {
    count_ += yes;
  }
  void
  push(const T& x)
  {
    room(1);
    slots_[count_++] = x;
  }
  std::size_t
  size() const
  {
    return count_;
  }
  T&
  operator[](std::size_t i)
  {
    return slots_[i];
  }
  const T*
  begin() const
  {
    return slots_.data();
  }
  const T*
  end() const
  {
    return slots_.data() + count_;
  }

private:
  std::vector<T> slots_;
  std::size_t count_ = 0;
};

} // namespace detail
} // namespace pcl_gamma
