/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// A hint that memory will be read soon, for the walks over millions of
// cells whose order jumps across memory.

namespace pcl_gamma
{
namespace detail
{

inline void
prefetch(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

} // namespace detail
} // namespace pcl_gamma
