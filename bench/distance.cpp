/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_bench distance TRUTH.off POINTS.xyz [--continue THRESHOLD] [--samples K]
//                                              [--no-augment] [--step S]
//
// Reconstructs POINTS (Delaunay + constriction, and the gamma(c) augmentation
// where that locks, c stepping by S) and measures how close the
// reconstructed mesh is to the ground-truth mesh TRUTH (OFF or OBJ). K points
// are drawn uniformly by area on each mesh; for each, the exact Euclidean
// distance to the other mesh is found with a bounding-volume hierarchy over
// its triangles. Prints one JSON line with the sampled symmetric Hausdorff and
// mean distances and both directed values, all divided by the diagonal of the
// truth's bounding box:
//   {"truth":F,"points":N,"triangles":T,"complete":B,"missed":M,"continue":C,
//    "hausdorff":H,"mean":D,"hausdorff_truth_to_mesh":..,"hausdorff_mesh_to_truth":..,
//    "mean_truth_to_mesh":..,"mean_mesh_to_truth":..,"removed_continuation":R}

#include "commands.h"
#include "measure.h"
#include "mesh_distance.h"

#include <pcl_gamma/augmentation.h>
#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace pcl_gamma_bench
{
namespace
{

int
fail(const std::string& message)
{
  std::fprintf(stderr, "pcl_gamma_bench: distance: %s\n", message.c_str());
  return 1;
}

} // namespace

int
runDistance(int argc, char** argv)
{
  const char* const usage =
      "usage: pcl_gamma_bench distance TRUTH.off POINTS.xyz [--continue THRESHOLD] [--samples K] "
      "[--no-augment] [--step S] [--rule gamma|cap|scaled_cap] [--refine]";
  std::string truth_path, points_path;
  pcl_gamma::SelectionRule rule = pcl_gamma::SelectionRule::Gamma;
  bool refine = false;
  double threshold = -std::numeric_limits<double>::infinity();
  std::size_t samples = 200000;
  bool augment = true;
  pcl_gamma::AugmentationOptions aopt;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--no-augment")
      augment = false;
    else if (arg == "--step" && i + 1 < argc) {
      aopt.step = std::strtod(argv[++i], nullptr);
      aopt.gamma_c = -aopt.step;
      if (!(aopt.step > 0.0 && aopt.step <= 1.0))
        return fail("--step must be in (0, 1]");
    }
    else if (arg == "--refine")
      refine = true;
    else if (arg == "--rule" && i + 1 < argc) {
      if (!pcl_gamma::parseSelectionRule(argv[++i], rule))
        return fail(std::string("unknown rule '") + argv[i] + "'");
    }
    else if (arg == "--continue" || arg == "--samples") {
      if (i + 1 >= argc)
        return fail(arg + " needs a value");
      const char* value = argv[++i];
      char* end = nullptr;
      if (arg == "--continue") {
        threshold = std::strtod(value, &end);
        if (end == value || *end != '\0' || std::isnan(threshold))
          return fail(std::string("--continue must be a number, got '") + value + "'");
      }
      else {
        const long long k = std::strtoll(value, &end, 10);
        if (end == value || *end != '\0' || k < 1 || k > 1000000000)
          return fail(std::string("--samples must be a positive integer, got '") + value + "'");
        samples = std::size_t(k);
      }
    }
    else if (!arg.empty() && arg[0] == '-')
      return fail("unknown option '" + arg + "'\n" + usage);
    else if (truth_path.empty())
      truth_path = arg;
    else if (points_path.empty())
      points_path = arg;
    else
      return fail("more than two files ('" + arg + "')\n" + usage);
  }
  if (points_path.empty())
    return fail(std::string("expected TRUTH and POINTS files\n") + usage);

  Mesh truth;
  std::string error;
  if (!readMesh(truth_path, truth, error))
    return fail(error);
  std::vector<double> xyz;
  if (!pcl_gamma::readXyz(points_path, xyz, &error))
    return fail(error);
  const std::size_t n = xyz.size() / 3;

  pcl_gamma::Delaunay3D dt;
  if (!dt.build(xyz))
    return fail(points_path + ": " + dt.status().message);
  pcl_gamma::ConstrictionOptions options;
  options.continuation_threshold = threshold;
  options.key = pcl_gamma::removalKeyFor(rule, dt, 10);
  options.refine = refine;
  aopt.key = options.key;
  pcl_gamma::ConstrictionResult result = pcl_gamma::constrict(dt, options);
  const std::size_t missed_at_c0 = result.inside.size();
  if (augment && result.status == pcl_gamma::ConstrictionResult::Status::Locked)
    result = pcl_gamma::augment(dt, result, aopt);
  if (result.status == pcl_gamma::ConstrictionResult::Status::Invalid ||
      result.status == pcl_gamma::ConstrictionResult::Status::Cancelled)
    return fail(points_path + ": constriction failed: " + result.message);

  // The reconstructed mesh, as it is (also when locked, with vertices inside).
  Mesh mesh;
  mesh.vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    mesh.vertices[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  mesh.triangles = result.triangles;

  const DistanceReference reference(std::move(truth), samples);
  const MeshDistances d = reference.measure(mesh);
  const double h_tm = d.hausdorff_truth_to_mesh, m_tm = d.mean_truth_to_mesh;
  const double h_mt = d.hausdorff_mesh_to_truth, m_mt = d.mean_mesh_to_truth;
  const double hausdorff = d.hausdorff();
  std::printf("{\"rule\":\"%s\",\"refine\":%s,\"removed_refinement\":%zu,\"truth\":%s,\"points\":%"
              "zu,\"triangles\":%zu,\"complete\":%s,\"missed\":%zu,"
              "\"missed_at_c0\":%zu,\"c_used\":%s,\"continue\":%s,\"hausdorff\":%s,\"mean\":%s,"
              "\"hausdorff_truth_to_mesh\":%s,"
              "\"hausdorff_mesh_to_truth\":%s,\"mean_truth_to_mesh\":%s,"
              "\"mean_mesh_to_truth\":%s,\"removed_continuation\":%zu}\n",
              pcl_gamma::selectionRuleName(rule),
              refine ? "true" : "false",
              result.removed_refinement,
              jsonString(truth_path).c_str(),
              n,
              result.triangles.size(),
              result.complete() ? "true" : "false",
              result.inside.size(),
              missed_at_c0,
              jsonNumber(result.gamma_c).c_str(),
              jsonNumber(threshold).c_str(),
              jsonNumber(hausdorff).c_str(),
              jsonNumber(d.mean()).c_str(),
              jsonNumber(h_tm).c_str(),
              jsonNumber(h_mt).c_str(),
              jsonNumber(m_tm).c_str(),
              jsonNumber(m_mt).c_str(),
              result.removed_continuation);
  std::fflush(stdout);
  return 0;
}

} // namespace pcl_gamma_bench
