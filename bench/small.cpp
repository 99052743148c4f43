/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_bench small N CLOUDS [--repeat R]
//
// What a caller with many small clouds pays for each reconstruct() (a ROS
// node on short scans, a fuzzer): CLOUDS clouds of N points, each drawn
// from a standard Gaussian (std::mt19937, seed 1; points in a volume, the
// hard case), reconstructed one after another with the default options;
// one JSON line:
//   {"tool":"pcl_gamma","points":N,"clouds":C,"ms_per_cloud":T,"triangles":K}
// ms_per_cloud: the median over R passes (default 3) over all the clouds.

#include "commands.h"

#include <pcl_gamma/reconstruction.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{

int
runSmall(int argc, char** argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s small N CLOUDS [--repeat R]\n", argv[0]);
    return 1;
  }
  const long n = std::strtol(argv[2], nullptr, 10), clouds = std::strtol(argv[3], nullptr, 10);
  long repeat = 3;
  for (int i = 4; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc)
      repeat = std::strtol(argv[++i], nullptr, 10);
    else {
      std::fprintf(stderr, "pcl_gamma_bench: small: unknown option '%s'\n", arg.c_str());
      return 1;
    }
  }
  if (n < 1 || clouds < 1 || repeat < 1) {
    std::fprintf(stderr, "pcl_gamma_bench: small: N, CLOUDS and R must be positive\n");
    return 1;
  }
  std::mt19937 rng(1);
  std::normal_distribution<double> gaussian;
  std::vector<std::vector<double>> xyz(static_cast<std::size_t>(clouds));
  for (std::vector<double>& cloud : xyz)
    for (long i = 0; i < 3 * n; ++i)
      cloud.push_back(gaussian(rng));
  const pcl_gamma::ReconstructionOptions options;
  std::vector<double> ms;
  std::size_t triangles = 0;
  for (long r = 0; r < repeat; ++r) {
    triangles = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::vector<double>& cloud : xyz)
      triangles += pcl_gamma::reconstruct(cloud.data(), std::size_t(n), options).triangles.size();
    const std::chrono::duration<double, std::milli> d = std::chrono::steady_clock::now() - t0;
    ms.push_back(d.count() / double(clouds));
  }
  std::sort(ms.begin(), ms.end());
  std::printf("{\"tool\":\"pcl_gamma\",\"points\":%ld,\"clouds\":%ld,\"ms_per_cloud\":%.4f,"
              "\"triangles\":%zu}\n",
              n,
              clouds,
              ms[ms.size() / 2],
              triangles);
  return 0;
}

} // namespace pcl_gamma_bench
