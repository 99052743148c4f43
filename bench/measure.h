/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Measurement helpers shared by the benchmark's commands.

#include <pcl_gamma/reconstruction.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/wait.h>
#include <unistd.h>
#endif

#ifdef __GLIBC__
#include <malloc.h>

#include <climits>
#endif

namespace pcl_gamma_bench
{

/**
 * \brief Make glibc keep freed memory for reuse instead of returning it to
 * the system, so that memory is first-touched once (on a VM a page fault can
 * cost 10 us per 4 KiB page): every request from the arenas (M_MMAP_MAX = 0),
 * never trimmed (M_TRIM_THRESHOLD as large as mallopt takes). For delaunay's
 * --warm-heap, and for afsr: pcl_gamma_reconstruct keeps blocks up to 64 MiB,
 * so the peer keeps at least as much. Returns false without glibc.
 */
inline bool
keepHeapWarm()
{
#ifdef __GLIBC__
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
#else
  return false;
#endif
}

/** \brief The process's anonymous resident memory (RssAnon of
 * /proc/self/status) in bytes, or -1 where it cannot be read. */
inline long long
rssAnon()
{
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f)
    return -1;
  char line[256];
  long long kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "RssAnon: %lld kB", &kb) == 1)
      break;
  std::fclose(f);
  return kb < 0 ? -1 : kb * 1024;
}

/**
 * \brief Growth of resident anonymous memory across one build, measured in a
 * child process forked for it (so every tool starts from the same state and
 * no memory freed by an earlier run is reused), with the structure alive.
 * This counts what the build really touches, whichever way it allocates
 * (malloc'd blocks, CGAL's containers, pcl_gamma's own mappings). Returns -1
 * where fork or /proc is not available.
 */
template <class Build>
inline long long
forkedRssGrowth(Build build)
{
#if defined(__linux__)
  int fd[2];
  if (pipe(fd) != 0)
    return -1;
  const pid_t pid = fork();
  if (pid < 0)
    return -1;
  if (pid == 0) {
    close(fd[0]);
    const long long before = rssAnon();
    const long long after = build(); // returns rssAnon() with the structure alive
    const long long growth = before < 0 || after < 0 ? -1 : after - before;
    const ssize_t written = write(fd[1], &growth, sizeof growth);
    _exit(written == sizeof growth ? 0 : 1);
  }
  close(fd[1]);
  long long growth = -1;
  if (read(fd[0], &growth, sizeof growth) != sizeof growth)
    growth = -1;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return growth;
#else
  (void)build;
  return -1;
#endif
}

inline double
median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/** \brief JSON number, or null for NaN/infinity. */
inline std::string
jsonNumber(double x)
{
  if (!std::isfinite(x))
    return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/** \brief \a s as a JSON string literal, quotes included. */
inline std::string
jsonString(const std::string& s)
{
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    }
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    }
    else
      out += ch;
  }
  return out + "\"";
}

/** \brief The status code's name in the benches' JSON lines. */
inline const char*
statusName(pcl_gamma::ReconstructionStatus::Code code)
{
  switch (code) {
  case pcl_gamma::ReconstructionStatus::Code::Complete:
    return "complete";
  case pcl_gamma::ReconstructionStatus::Code::Locked:
    return "locked";
  case pcl_gamma::ReconstructionStatus::Code::BadInput:
    return "bad_input";
  case pcl_gamma::ReconstructionStatus::Code::Cancelled:
    return "cancelled";
  }
  return "unknown";
}

} // namespace pcl_gamma_bench
