/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Transparent huge pages for a program's heap. The stages' work is memory
// latency: on 4 KiB pages, at 10^6 points, the page faults and TLB misses
// cost about 0.9 s of 11.8 (bench/README.md). Where the kernel gives huge
// pages only on request (THP "madvise", Debian's default), glibc's malloc
// asks for them when its tunable glibc.malloc.hugetlb=1 is set; tunables are
// read only when a process starts, so the program starts itself once more
// with it set. Not when the caller set GLIBC_TUNABLES (to anything, even
// empty: that is how to turn this off), and nothing happens where exec fails.

#include <cstdlib>
#include <cstring>

#ifdef __GLIBC__
#include <unistd.h>
#endif

namespace pcl_gamma_samples
{

/** Does this process's malloc use huge pages (the tunable was set when it
 * started)? */
inline bool
heapOnHugePages()
{
  const char* t = std::getenv("GLIBC_TUNABLES");
  return t != nullptr && std::strstr(t, "glibc.malloc.hugetlb=1") != nullptr;
}

/** Call first in main(): returns only if no new start was made (or it
 * failed). */
inline void
startWithHugePages(char** argv)
{
#ifdef __GLIBC__
  if (std::getenv("GLIBC_TUNABLES") != nullptr)
    return;
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  unsetenv("GLIBC_TUNABLES"); // exec failed: go on as we are
#else
  (void)argv;
#endif
}

} // namespace pcl_gamma_samples
