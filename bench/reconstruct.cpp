/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_bench reconstruct FILE.xyz [--repeat N] [--out MESH.ply]
//                                      [--no-augment] [--step S]
//
// Times the stages of the reconstruction, the Delaunay tetrahedrization,
// the constriction and (where it locks) the gamma(c) augmentation with c
// stepping down by S (default 0.1), and prints one JSON line:
//   {"tool":"pcl_gamma","points":P,"triangles":T,"complete":B,"missed":M,
//    "missed_at_c0":M0,"c_used":C,"cells_removed_gamma":G,
//    "seconds_delaunay":S1,"seconds_constriction":S2,
//    "seconds_augmentation":S3,"rss_bytes_per_point":R}
// Seconds are medians over the runs; rss_bytes_per_point is the growth of
// resident memory across one whole reconstruction in a forked child.

#include "commands.h"
#include "measure.h"
#include "mesh_distance.h"

#include <pcl_gamma/augmentation.h>
#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{
namespace
{

using Clock = std::chrono::steady_clock;

double
secondsSince(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

int
runReconstruct(int argc, char** argv)
{
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s reconstruct FILE.xyz [--repeat N] [--out MESH.ply] [--no-augment] "
                 "[--step S]\n",
                 argv[0]);
    return 1;
  }
  const std::string path = argv[2];
  long repeat = 1;
  std::string out;
  bool augment = true;
  pcl_gamma::AugmentationOptions aopt;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeat" && i + 1 < argc)
      repeat = std::strtol(argv[++i], nullptr, 10);
    else if (arg == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (arg == "--no-augment")
      augment = false;
    else if (arg == "--step" && i + 1 < argc) {
      aopt.step = std::strtod(argv[++i], nullptr);
      aopt.gamma_c = -aopt.step;
    }
    else {
      std::fprintf(stderr, "pcl_gamma_bench: reconstruct: unknown option '%s'\n", arg.c_str());
      return 1;
    }
  }
  if (repeat < 1) {
    std::fprintf(stderr, "pcl_gamma_bench: reconstruct: --repeat must be at least 1\n");
    return 1;
  }
  std::vector<double> xyz;
  std::string error;
  if (!pcl_gamma::readXyz(path, xyz, &error)) {
    std::fprintf(stderr, "pcl_gamma_bench: reconstruct: %s\n", error.c_str());
    return 1;
  }
  const std::size_t n = xyz.size() / 3;

  const long long rss = forkedRssGrowth([&]() {
    pcl_gamma::Delaunay3D dt;
    dt.build(xyz);
    pcl_gamma::ConstrictionResult r = pcl_gamma::constrict(dt);
    if (augment && r.status == pcl_gamma::ConstrictionResult::Status::Locked)
      r = pcl_gamma::augment(dt, r, aopt);
    return rssAnon();
  });

  std::vector<double> t_delaunay, t_constriction, t_augmentation;
  pcl_gamma::ConstrictionResult result;
  std::size_t missed_at_c0 = 0;
  for (long k = 0; k < repeat; ++k) {
    pcl_gamma::Delaunay3D dt;
    Clock::time_point t0 = Clock::now();
    if (!dt.build(xyz)) {
      std::fprintf(stderr,
                   "pcl_gamma_bench: reconstruct: %s: %s\n",
                   path.c_str(),
                   dt.status().message.c_str());
      return 1;
    }
    t_delaunay.push_back(secondsSince(t0));
    t0 = Clock::now();
    result = pcl_gamma::constrict(dt);
    t_constriction.push_back(secondsSince(t0));
    missed_at_c0 = result.inside.size();
    t0 = Clock::now();
    if (augment && result.status == pcl_gamma::ConstrictionResult::Status::Locked)
      result = pcl_gamma::augment(dt, result, aopt);
    t_augmentation.push_back(secondsSince(t0));
  }
  std::printf("{\"tool\":\"pcl_gamma\",\"points\":%zu,\"triangles\":%zu,\"complete\":%s,"
              "\"missed\":%zu,\"missed_at_c0\":%zu,\"c_used\":%s,\"cells_removed_gamma\":%zu,"
              "\"seconds_delaunay\":%s,\"seconds_constriction\":%s,"
              "\"seconds_augmentation\":%s,\"rss_bytes_per_point\":%s}\n",
              n,
              result.triangles.size(),
              result.complete() ? "true" : "false",
              result.inside.size(),
              missed_at_c0,
              jsonNumber(result.gamma_c).c_str(),
              result.removed_gamma,
              jsonNumber(median(t_delaunay)).c_str(),
              jsonNumber(median(t_constriction)).c_str(),
              jsonNumber(median(t_augmentation)).c_str(),
              jsonNumber(rss < 0 ? std::nan("") : double(rss) / double(n)).c_str());
  if (!out.empty() && !writeAsciiPly(out, xyz, result.triangles)) {
    std::fprintf(stderr, "pcl_gamma_bench: reconstruct: cannot write '%s'\n", out.c_str());
    return 1;
  }
  return 0;
}

} // namespace pcl_gamma_bench
