/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Work split over threads for loops whose iterations are independent. Each
// thread gets one contiguous range, so what a loop computes never depends
// on the number of threads; only loops that write to their own elements, or
// to per-thread results merged in thread order afterwards, may use it.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** The threads to use for \a requested (0: one per hardware thread). */
inline unsigned
threadCount(unsigned requested)
{
  if (requested > 0)
    return requested;
  // Asked once: glibc reads it from /sys each time (a file opened, read and
  // closed), which small inputs paid at every loop.
  static const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? hw : 1;
}

/** Calls \a body(begin, end, t) for the t-th of up to \a threads contiguous
 * ranges of [0, n), each range on its own thread (the last on the caller's),
 * and returns when all are done. Ranges shorter than \a grain are not split
 * off: small loops stay on one thread. An exception in \a body is rethrown
 * here (the first one, in thread order). */
template <class Body>
void
parallelFor(std::size_t n, unsigned threads, Body body, std::size_t grain = 4096)
{
  const std::size_t parts =
      std::max<std::size_t>(1, std::min<std::size_t>(threads, n / std::max<std::size_t>(grain, 1)));
  if (parts <= 1) {
    body(std::size_t(0), n, 0u);
    return;
  }
  std::vector<std::exception_ptr> errors(parts);
  auto run = [&](std::size_t t) {
    try {
      body(n * t / parts, n * (t + 1) / parts, unsigned(t));
    }
    catch (...) {
      errors[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(parts - 1);
  for (std::size_t t = 0; t + 1 < parts; ++t) {
    try {
      pool.emplace_back(run, t);
    }
    catch (const std::system_error&) {
      run(t); // no thread to be had: do that range here
    }
  }
  run(parts - 1);
  for (std::thread& th : pool)
    th.join();
  for (const std::exception_ptr& e : errors)
    if (e)
      std::rethrow_exception(e);
}

} // namespace detail
} // namespace pcl_gamma
