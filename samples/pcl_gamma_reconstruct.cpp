/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_reconstruct [options] [INPUT OUTPUT]
//
// A closed mesh through every point of a cloud, with pcl::GammaConstriction.
// Without arguments it reconstructs the bundled sample (test/data/bunny.pcd)
// into bunny_mesh.ply in the working directory: the README's main job.
// Exit status: 0 complete; 2 written but incomplete; 1 error (nothing written).

#include "mesh_files.h"

#include <pcl_gamma/gamma_constriction.h>

#include <pcl/console/print.h>
#include <pcl/conversions.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{

const char* const kUsage =
    "usage: pcl_gamma_reconstruct [options] [INPUT OUTPUT]\n"
    "  A closed, outward-oriented triangle mesh through every point of INPUT\n"
    "  (Veltkamp's gamma-indicator constriction of the exact Delaunay\n"
    "  tetrahedrization). Without INPUT and OUTPUT: the bundled sample\n"
    "  bunny.pcd -> bunny_mesh.ply in the working directory.\n"
    "  INPUT:  .pcd, .ply, .obj, or .xyz (x y z per line, # comments)\n"
    "  OUTPUT: .ply, .obj, .vtk or .stl\n"
    "options:\n"
    "  -c VALUE              gamma-graph parameter in [-1, 0] (default 0: Delaunay;\n"
    "                        c < 0 adds gamma(c) tetrahedra where the carving locks)\n"
    "  --no-auto-augment     when the carving locks, stop there instead of retrying\n"
    "                        with c lowered step by step down to -1\n"
    "  --augment-step STEP   the step of c when retrying, in (0, 1] (default 0.1)\n"
    "  --continue THRESHOLD  after completion, remove two-face cells with key below\n"
    "                        THRESHOLD (default: off)\n"
    "  --stats FILE.json     write the statistics as one JSON object\n"
    "  --progress            stage and percent on stderr (default when a terminal)\n"
    "  --quiet               no summary, no warnings (errors are still printed)\n"
    "  --help                this text\n"
    "exit status: 0 complete, 2 written but incomplete (points left inside), 1 error\n";

struct Options
{
  std::string input, output, stats;
  double c = 0.0;
  bool auto_augment = true;
  double augment_step = 0.1;
  double continuation = -HUGE_VAL;
  bool progress = false;
  bool quiet = false;
};

int
usageError(const std::string& message)
{
  std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n(see --help)\n", message.c_str());
  return 1;
}

bool
parseDouble(const char* s, double& value)
{
  char* end = nullptr;
  value = std::strtod(s, &end);
  return end != s && *end == '\0';
}

/** Parses the command line; returns -1 to go on, or an exit status. */
int
parse(int argc, char** argv, Options& o)
{
  o.progress = isatty(2) != 0;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    else if (a == "-c") {
      const char* v = value();
      if (!v || !parseDouble(v, o.c))
        return usageError("-c needs a number");
      if (!(o.c >= -1.0 && o.c <= 0.0))
        return usageError("-c must be in [-1, 0], got " + std::string(v));
    }
    else if (a == "--continue") {
      const char* v = value();
      if (!v || !parseDouble(v, o.continuation))
        return usageError("--continue needs a number");
    }
    else if (a == "--stats") {
      const char* v = value();
      if (!v)
        return usageError("--stats needs a file name");
      o.stats = v;
    }
    else if (a == "--no-auto-augment") {
      o.auto_augment = false;
    }
    else if (a == "--augment-step") {
      const char* v = value();
      if (!v || !parseDouble(v, o.augment_step) || !(o.augment_step > 0.0 && o.augment_step <= 1.0))
        return usageError("--augment-step needs a number in (0, 1]");
    }
    else if (a == "--progress")
      o.progress = true;
    else if (a == "--quiet")
      o.quiet = true;
    else if (!a.empty() && a[0] == '-' && a != "-")
      return usageError("unknown option '" + a + "'");
    else
      positional.push_back(a);
  }
  if (positional.empty()) {
    o.input = PCL_GAMMA_SAMPLE_CLOUD;
    o.output = "bunny_mesh.ply";
  }
  else if (positional.size() == 2) {
    o.input = positional[0];
    o.output = positional[1];
  }
  else {
    return usageError("give both INPUT and OUTPUT, or neither");
  }
  if (o.quiet)
    o.progress = false;
  return -1;
}

std::string
jsonStats(const pcl::GammaConstriction<pcl::PointXYZ>::Status& s,
          std::size_t triangles,
          double load,
          double total)
{
  std::string j = "{";
  auto field = [&](const std::string& name, const std::string& value) {
    if (j.size() > 1)
      j += ",";
    j += "\"" + name + "\":" + value;
  };
  auto num = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", x);
    return std::string(b);
  };
  field("points", std::to_string(s.points));
  field("unique_points", std::to_string(s.unique_points));
  field("skipped_nonfinite", std::to_string(s.skipped_nonfinite));
  field("duplicates_merged", std::to_string(s.duplicates_merged));
  field("triangles", std::to_string(triangles));
  field("complete", s.complete() ? "true" : "false");
  field("missed", std::to_string(s.inside.size()));
  std::string list = "[";
  const std::size_t cap = 1000; // a cloud can leave many points inside
  for (std::size_t i = 0; i < s.inside.size() && i < cap; ++i)
    list += (i ? "," : "") + std::to_string(s.inside[i]);
  field("missed_indices", list + "]");
  field("c_used", num(s.c_used));
  field("cells_removed_gamma", std::to_string(s.cells_removed_gamma));
  field("seconds",
        "{\"load\":" + num(load) + ",\"delaunay\":" + num(s.seconds_delaunay) +
            ",\"constriction\":" + num(s.seconds_constriction) +
            ",\"augmentation\":" + num(s.seconds_augmentation) + ",\"total\":" + num(total) + "}");
  return j + "}\n";
}

} // namespace

int
main(int argc, char** argv)
{
  Options o;
  const int parsed = parse(argc, argv, o);
  if (parsed >= 0)
    return parsed;
  if (o.quiet)
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::string error;
  if (!pcl_gamma_samples::loadCloud(o.input, *cloud, error)) {
    std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n", error.c_str());
    return 1;
  }
  if (!pcl_gamma_samples::isMeshExtension(o.output)) {
    std::fprintf(stderr,
                 "pcl_gamma_reconstruct: unknown output extension of '%s' (expected .ply, "
                 ".obj, .vtk or .stl)\n",
                 o.output.c_str());
    return 1;
  }
  const double load = std::chrono::duration<double>(Clock::now() - t0).count();

  pcl::GammaConstriction<pcl::PointXYZ> gc;
  gc.setInputCloud(cloud);
  gc.setGammaC(o.c);
  gc.setAutoAugment(o.auto_augment);
  gc.setAugmentationStep(o.augment_step);
  gc.setContinuationThreshold(o.continuation);
  if (o.progress)
    gc.setProgressCallback([](const std::string& stage, double fraction) {
      std::fprintf(stderr, "\r%s: %3.0f%%", stage.c_str(), 100.0 * fraction);
      if (fraction >= 1.0)
        std::fputc('\n', stderr);
      return true;
    });
  pcl::PolygonMesh mesh;
  gc.reconstruct(mesh);
  const auto& status = gc.getStatus();
  using Code = pcl_gamma::ReconstructionStatus::Code;
  if (status.code == Code::BadInput || status.code == Code::Cancelled) {
    std::fprintf(
        stderr, "pcl_gamma_reconstruct: %s: %s\n", o.input.c_str(), status.message.c_str());
    return 1;
  }
  if (!pcl_gamma_samples::saveMesh(o.output, mesh, error)) {
    std::remove(o.output.c_str());
    std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n", error.c_str());
    return 1;
  }
  const double total = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!o.stats.empty()) {
    std::FILE* f = std::fopen(o.stats.c_str(), "w");
    const std::string json = jsonStats(status, mesh.polygons.size(), load, total);
    if (!f || std::fputs(json.c_str(), f) < 0 || std::fclose(f) != 0) {
      std::remove(o.output.c_str());
      std::fprintf(stderr, "pcl_gamma_reconstruct: cannot write '%s'\n", o.stats.c_str());
      return 1;
    }
  }
  if (!o.quiet) {
    std::printf("%s: %zu points (%zu non-finite skipped, %zu duplicates merged) -> %zu "
                "triangles, %s; Delaunay %.3f s, constriction %.3f s\n",
                o.input.c_str(),
                status.points,
                status.skipped_nonfinite,
                status.duplicates_merged,
                mesh.polygons.size(),
                status.complete() ? "complete: every point is on the mesh" : "INCOMPLETE",
                status.seconds_delaunay,
                status.seconds_constriction);
    if (status.c_used < 0.0)
      std::printf("the Delaunay carving locked; %zu gamma(c) tetrahedra down to c = %.2f "
                  "carried it on (%.3f s)\n",
                  status.cells_removed_gamma,
                  status.c_used,
                  status.seconds_augmentation);
    std::printf("wrote %s (view it with: pcl_viewer %s, from Debian's pcl-tools, or any mesh "
                "viewer)\n",
                o.output.c_str(),
                o.output.c_str());
  }
  if (!status.complete()) {
    if (!o.quiet)
      std::fprintf(stderr,
                   "pcl_gamma_reconstruct: warning: %zu points were left inside the mesh "
                   "(the constriction locked: %s)\n",
                   status.inside.size(),
                   status.message.c_str());
    return 2;
  }
  return 0;
}
