/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_bench afsr POINTS.xyz [OUT.ply]: CGAL's advancing front as a
// whole program, the peer of `pcl_gamma_reconstruct POINTS.xyz OUT.ply` in
// bench/run_speed.sh: read the points, reconstruct, write a binary PLY (the
// format and precision ours writes for text input), one JSON line.

#include "cgal_peer.h"
#include "commands.h"
#include "measure.h"

#include <pcl_gamma/xyz_io.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{
namespace
{

bool
writeBinaryPly(const std::string& path,
               const std::vector<double>& xyz,
               const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << xyz.size() / 3
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face "
      << triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.write(reinterpret_cast<const char*>(xyz.data()),
            static_cast<std::streamsize>(xyz.size() * sizeof(double)));
  for (const auto& t : triangles) {
    const unsigned char three = 3;
    const std::int32_t v[3] = {std::int32_t(t[0]), std::int32_t(t[1]), std::int32_t(t[2])};
    out.write(reinterpret_cast<const char*>(&three), 1);
    out.write(reinterpret_cast<const char*>(v), sizeof v);
  }
  return bool(out);
}

} // namespace

int
runAfsr(int argc, char** argv)
{
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s afsr POINTS.xyz [OUT.ply]\n", argv[0]);
    return 2;
  }
  if (!cgalAvailable()) {
    std::fprintf(stderr, "pcl_gamma_bench: afsr: built without CGAL\n");
    return 1;
  }
  // Every freed block kept: at least what pcl_gamma_reconstruct keeps (up
  // to 64 MiB), so the peer does not pay page faults ours is spared.
  pcl_gamma_bench::keepHeapWarm();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> xyz;
  std::string error;
  if (!pcl_gamma::readXyz(argv[2], xyz, &error)) {
    std::fprintf(stderr, "pcl_gamma_bench: afsr: %s\n", error.c_str());
    return 1;
  }
  std::vector<std::array<std::uint32_t, 3>> facets;
  double seconds = 0.0;
  if (!cgalAdvancingFront(xyz, facets, seconds, error)) {
    std::fprintf(stderr, "pcl_gamma_bench: afsr: %s\n", error.c_str());
    return 1;
  }
  if (argc == 4 && !writeBinaryPly(argv[3], xyz, facets)) {
    std::fprintf(stderr, "pcl_gamma_bench: afsr: cannot write '%s'\n", argv[3]);
    return 1;
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("{\"tool\":\"afsr\",\"points\":%zu,\"triangles\":%zu,\"seconds\":%.6g,"
              "\"seconds_total\":%.6g}\n",
              xyz.size() / 3,
              facets.size(),
              seconds,
              total);
  return 0;
}

} // namespace pcl_gamma_bench
