/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_reconstruct [options] [INPUT OUTPUT]
//
// A closed mesh through every point of a cloud, with the library's core
// (pcl_gamma::reconstruct) on the file's own numbers: doubles stay doubles,
// floats floats, and the mesh file holds exactly those (DESIGN §4).
// Without arguments it reconstructs the bundled sample (test/data/bunny.pcd)
// into bunny_mesh.ply in the working directory: the README's main job.
// Exit status: 0 complete; 2 written but incomplete; 1 error (nothing written).

#include "file_reconstruction.h"
#include "huge_pages.h"

#include <pcl_gamma/xyz_io.h>

#include <unistd.h>

#ifdef __GLIBC__
#include <malloc.h>

#include <climits>
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

namespace
{

const char* const kUsage =
    "usage: pcl_gamma_reconstruct [options] [INPUT OUTPUT]\n"
    "  A closed, outward-oriented triangle mesh through every point of INPUT\n"
    "  (the exact Delaunay tetrahedrization's labelled inside grown as a ball;\n"
    "  where that cannot reach every point, Veltkamp's constriction, largest\n"
    "  circumsphere cap first). Without INPUT and OUTPUT: the bundled sample\n"
    "  bunny.pcd -> bunny_mesh.ply in the working directory.\n"
    "  INPUT:  .pcd, .ply, .obj, or .xyz (x y z per line, # comments)\n"
    "  OUTPUT: .ply (binary little-endian), .obj, .vtk or .stl\n"
    "  Points that all lie in one plane give one simple polygon through every\n"
    "  point instead (the same method in the plane), counter-clockwise seen\n"
    "  from the plane's normal: one face of the PLY, OBJ or VTK file.\n"
    "  The mesh is computed on the file's own numbers and its vertices are\n"
    "  written so that they read back bit for bit: double for text input and\n"
    "  double fields, float for float fields. STL stores float32 only: a\n"
    "  warning says how many coordinates it had to round.\n"
    "options:\n"
    "  --dimension D         auto (the default: 2 when every point lies exactly in\n"
    "                        one plane, 3 otherwise), 2 (a polygon; nearly planar\n"
    "                        points are projected onto their best-fit plane) or 3\n"
    "  -c VALUE              gamma-graph parameter in [-1, 0] (default 0: Delaunay;\n"
    "                        c < 0 adds gamma(c) tetrahedra where the carving locks)\n"
    "  --no-auto-augment     when the carving locks, stop there instead of retrying\n"
    "                        with c lowered step by step down to -1\n"
    "  --augment-step STEP   the step of c when retrying, in (0, 1] (default 0.1)\n"
    "  --no-inflate          carve from the convex hull only (the paper's method),\n"
    "                        without first growing the labelled inside\n"
    "  --no-unfold           keep the inflation's surface as grown, without the\n"
    "                        edge flips that lower its bending\n"
    "  --rule NAME           the order of removal: cap (largest circumsphere cap\n"
    "                        first, the default), gamma (the paper's gamma-indicator)\n"
    "                        or scaled_cap (the cap over the local point spacing)\n"
    "  --no-refine           skip the refinement after completion (carving the\n"
    "                        groups of large empty spheres at the surface as sets,\n"
    "                        then inward edge flips that lower the area)\n"
    "  --continue THRESHOLD  after completion, remove two-face cells with key below\n"
    "                        THRESHOLD (default: off)\n"
    "  --viewpoint X,Y,Z     the scanner's position, for every point: the segment\n"
    "                        from each point to it is empty space, and the mesh\n"
    "                        keeps out of it wherever every point can still be\n"
    "                        reached (it must lie outside the points' convex hull)\n"
    "  --viewpoint sensor    the same, from the PCD file's VIEWPOINT line\n"
    "  --no-viewpoints       ignore the file's vp_x, vp_y, vp_z fields (used by\n"
    "                        default: one viewpoint per point)\n"
    "  --constraints FILE    faces that must be in the result: one per line, as\n"
    "                        0-based indices of INPUT's points (3 for a triangle,\n"
    "                        2 for an edge of a polygon), '#' comments\n"
    "  --ascii               write PLY as text instead of binary little-endian\n"
    "  --threads N, -j N     threads to use (default 0: one per hardware thread);\n"
    "                        the mesh does not depend on it\n"
    "  --stats FILE.json     write the statistics as one JSON object\n"
    "  --progress            stage and percent on stderr (default when a terminal)\n"
    "  --quiet               no summary, no warnings (errors are still printed)\n"
    "  --help                this text\n"
    "exit status: 0 complete, 2 written but incomplete (points left inside, or\n"
    "  constraint faces not in it), 1 error\n";

struct Options
{
  std::string input, output, stats;
  double c = 0.0;
  bool auto_augment = true;
  double augment_step = 0.1;
  double continuation = -HUGE_VAL;
  bool progress = false;
  bool quiet = false;
  bool ply_ascii = false;
  pcl_gamma::SelectionRule rule = pcl_gamma::SelectionRule::Cap;
  bool refine = true;
  bool inflate = true;
  bool unfold = true;
  bool use_viewpoints = true;    ///< the file's vp_x, vp_y, vp_z fields
  bool sensor_viewpoint = false; ///< --viewpoint sensor
  std::vector<double> viewpoint; ///< --viewpoint X,Y,Z (3 values) or empty
  pcl_gamma::Dimension dimension = pcl_gamma::Dimension::Automatic;
  std::string constraints; ///< --constraints FILE
  unsigned threads = 0;    ///< --threads N (0: all)
};

/** "X,Y,Z" as three finite numbers. */
bool
parseTriple(const std::string& s, double v[3])
{
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = k < 2 ? s.find(',', start) : s.size();
    if (comma == std::string::npos)
      return false;
    const std::string part = s.substr(start, comma - start);
    char* end = nullptr;
    v[k] = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v[k]))
      return false;
    start = comma + 1;
  }
  return true;
}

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
    else if (a == "--threads" || a == "-j") {
      const char* v = value();
      char* end = nullptr;
      const long t = v ? std::strtol(v, &end, 10) : -1;
      if (!v || end == v || *end != '\0' || t < 0 || t > 4096)
        return usageError(a + " needs a whole number of threads in [0, 4096] (0: all)");
      o.threads = unsigned(t);
    }
    else if (a == "--rule") {
      const char* v = value();
      if (!v || !pcl_gamma::parseSelectionRule(v, o.rule))
        return usageError("--rule needs one of gamma, cap, scaled_cap");
    }
    else if (a == "--dimension") {
      const char* v = value();
      const std::string d = v ? v : "";
      if (d == "auto")
        o.dimension = pcl_gamma::Dimension::Automatic;
      else if (d == "2")
        o.dimension = pcl_gamma::Dimension::Two;
      else if (d == "3")
        o.dimension = pcl_gamma::Dimension::Three;
      else
        return usageError("--dimension needs auto, 2 or 3");
    }
    else if (a == "--constraints") {
      const char* v = value();
      if (!v)
        return usageError("--constraints needs a file name");
      o.constraints = v;
    }
    else if (a == "--no-refine")
      o.refine = false;
    else if (a == "--no-inflate")
      o.inflate = false;
    else if (a == "--no-unfold")
      o.unfold = false;
    else if (a == "--no-viewpoints")
      o.use_viewpoints = false;
    else if (a == "--viewpoint") {
      const char* v = value();
      double xyz[3];
      o.sensor_viewpoint = v && std::string(v) == "sensor";
      if (!v || (!o.sensor_viewpoint && !parseTriple(v, xyz)))
        return usageError("--viewpoint needs X,Y,Z (three finite numbers) or 'sensor'");
      o.viewpoint.assign(xyz, xyz + (o.sensor_viewpoint ? 0 : 3));
    }
    else if (a == "--ascii")
      o.ply_ascii = true;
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

/** What the program did, beside the reconstruction. */
struct Run
{
  std::size_t points = 0; ///< points in the file
  pcl_gamma_samples::Precision precision = pcl_gamma_samples::Precision::Float64;
  pcl_gamma_samples::Precision written = pcl_gamma_samples::Precision::Float64;
  std::size_t float_rounded = 0; ///< coordinates an STL file had to round
  pcl_gamma::SelectionRule rule = pcl_gamma::SelectionRule::Cap;
  std::size_t constraint_faces = 0;          ///< faces in the --constraints file
  std::vector<std::size_t> constraint_lines; ///< their line numbers in it
  std::string constraints_file;
};

/** Messages name constraint faces by their number (from 0, in file order):
 * say on which line of the file each one cited is. */
std::string
withLines(const std::string& message, const Run& run)
{
  std::string where;
  const std::regex cited("constraint faces? ([0-9]+)((, | and )([0-9]+))*"), number("[0-9]+");
  for (auto m = std::sregex_iterator(message.begin(), message.end(), cited);
       m != std::sregex_iterator();
       ++m) {
    const std::string text = m->str();
    for (auto k = std::sregex_iterator(text.begin(), text.end(), number);
         k != std::sregex_iterator();
         ++k) {
      const std::size_t face = std::stoul(k->str());
      if (face < run.constraint_lines.size())
        where += (where.empty() ? "" : ", ") + std::string("face ") + k->str() + " is line " +
                 std::to_string(run.constraint_lines[face]);
    }
  }
  return where.empty() ? message : message + " (" + run.constraints_file + ": " + where + ")";
}

std::string
jsonStats(const Run& run, const pcl_gamma_samples::FileReconstruction& f, double load, double total)
{
  const pcl_gamma::ReconstructionStatus& s = f.status;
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
  auto text = [](const char* x) { return "\"" + std::string(x) + "\""; };
  field("points", std::to_string(run.points));
  field("unique_points", std::to_string(s.unique_points));
  field("skipped_nonfinite", std::to_string(f.skipped_nonfinite));
  field("duplicates_merged", std::to_string(s.duplicates_merged));
  field("dimension", std::to_string(s.dimension));
  field("triangles", std::to_string(f.mesh.triangles.size()));
  if (s.dimension == 2) {
    field("polygon_vertices", std::to_string(f.mesh.polygon.size()));
    field("plane_normal",
          "[" + num(s.plane_normal[0]) + "," + num(s.plane_normal[1]) + "," +
              num(s.plane_normal[2]) + "]");
    field("plane_distance", num(s.plane_distance));
  }
  field("complete", s.complete() ? "true" : "false");
  field("missed", std::to_string(f.inside.size()));
  std::string list = "[";
  const std::size_t cap = 1000; // a cloud can leave many points inside
  for (std::size_t i = 0; i < f.inside.size() && i < cap; ++i)
    list += (i ? "," : "") + std::to_string(f.inside[i]);
  field("missed_indices", list + "]");
  field("rule", text(pcl_gamma::selectionRuleName(run.rule)));
  field("inflated", s.inflated ? "true" : "false");
  field("unfold_flips", std::to_string(s.unfold_flips));
  field("lines_of_sight", std::to_string(s.lines_of_sight));
  field("lines_crossing", std::to_string(f.crossing.size()));
  list = "[";
  for (std::size_t i = 0; i < f.crossing.size() && i < cap; ++i)
    list += (i ? "," : "") + std::to_string(f.crossing[i]);
  field("lines_crossing_indices", list + "]");
  field("constraint_faces", std::to_string(run.constraint_faces));
  list = "[";
  for (std::size_t i = 0; i < s.constraints_missing.size() && i < cap; ++i)
    list += (i ? "," : "") + std::to_string(s.constraints_missing[i]);
  field("constraints_missing", list + "]");
  field("constraint_flips", std::to_string(s.constraint_flips));
  field("c_used", num(s.c_used));
  field("cells_removed_gamma", std::to_string(s.cells_removed_gamma));
  field("precision", text(pcl_gamma_samples::precisionName(run.precision)));
  field("written_precision", text(pcl_gamma_samples::precisionName(run.written)));
  field("coordinates_rounded", std::to_string(run.float_rounded));
  field("heap_huge_pages", pcl_gamma_samples::heapOnHugePages() ? "true" : "false");
  field("seconds",
        "{\"load\":" + num(load) + ",\"delaunay\":" + num(s.seconds_delaunay) +
            ",\"constriction\":" + num(s.seconds_constriction) +
            ",\"augmentation\":" + num(s.seconds_augmentation) + ",\"total\":" + num(total) + "}");
  return j + "}\n";
}

/** The pipeline allocates and frees arrays of tens to hundreds of
 * megabytes, stage after stage; glibc maps each one afresh and returns it
 * on free, so every stage pays the page faults of first touching its memory
 * again (1.1 s of 15.7 s at 10^6 points). A program that ends after one mesh
 * can keep what it freed: every request from the heap, which is never
 * trimmed. (Until the labels freed their circumcentres before the flood,
 * the heap's holes raised the peak at 10^7 points from 807 to 917 bytes a
 * point, and only requests up to 64 MiB came from the heap; now all of them
 * save 0.3-0.5 s of 9 at 10^6 and cost 874 -> 890 at 10^7.) */
void
keepFreedMemory()
{
#ifdef __GLIBC__
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#endif
}

} // namespace

int
main(int argc, char** argv)
{
  using pcl_gamma_samples::Precision;
  pcl_gamma_samples::startWithHugePages(argv);
  keepFreedMemory();
  Options o;
  const int parsed = parse(argc, argv, o);
  if (parsed >= 0)
    return parsed;

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  pcl_gamma_samples::MeshFormat format;
  if (!pcl_gamma_samples::meshFormatOf(o.output, format)) {
    std::fprintf(stderr,
                 "pcl_gamma_reconstruct: unknown output extension of '%s' (expected .ply, "
                 ".obj, .vtk or .stl)\n",
                 o.output.c_str());
    return 1;
  }
  pcl_gamma_samples::PointSet points;
  std::string error;
  if (!pcl_gamma_samples::readPoints(o.input, points, error)) {
    std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n", error.c_str());
    return 1;
  }
  const double load = std::chrono::duration<double>(Clock::now() - t0).count();

  Run run;
  run.points = points.size();
  run.rule = o.rule;
  run.precision = points.precision;
  run.written = pcl_gamma_samples::writtenPrecision(format, points.precision);

  pcl_gamma::ReconstructionOptions options;
  options.dimension = o.dimension;
  options.gamma_c = o.c;
  options.auto_augment = o.auto_augment;
  options.augmentation_step = o.augment_step;
  options.continuation_threshold = o.continuation;
  options.rule = o.rule;
  options.refine = o.refine;
  options.inflate = o.inflate;
  options.unfold = o.unfold;
  options.threads = o.threads;
  if (o.sensor_viewpoint) {
    if (!points.has_sensor_origin) {
      std::fprintf(stderr,
                   "pcl_gamma_reconstruct: --viewpoint sensor: %s has no VIEWPOINT line\n",
                   o.input.c_str());
      return 1;
    }
    options.viewpoints.assign(points.sensor_origin, points.sensor_origin + 3);
  }
  else if (!o.viewpoint.empty())
    options.viewpoints = o.viewpoint;
  else if (o.use_viewpoints)
    options.viewpoints = points.viewpoints;
  if (!o.constraints.empty() &&
      !pcl_gamma::readFaces(
          o.constraints, options.constraint_faces, &error, &run.constraint_lines)) {
    std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n", error.c_str());
    return 1;
  }
  if (o.progress)
    options.progress = [](const std::string& stage, double fraction) {
      std::fprintf(stderr, "\r%s: %3.0f%%", stage.c_str(), 100.0 * fraction);
      if (fraction >= 1.0)
        std::fputc('\n', stderr);
      return true;
    };
  run.constraint_faces = options.constraint_faces.size();
  run.constraints_file = o.constraints;
  const pcl_gamma_samples::FileReconstruction f =
      pcl_gamma_samples::reconstructPoints(points, options);
  using Code = pcl_gamma::ReconstructionStatus::Code;
  if (f.status.code == Code::BadInput || f.status.code == Code::Cancelled) {
    std::string message = f.status.message;
    if (f.skipped_nonfinite > 0)
      message += " (" + std::to_string(f.skipped_nonfinite) +
                 " points with NaN or infinite coordinates were skipped)";
    std::fprintf(stderr,
                 "pcl_gamma_reconstruct: %s: %s\n",
                 o.input.c_str(),
                 withLines(message, run).c_str());
    return 1;
  }

  const pcl_gamma_samples::MeshData& mesh = f.mesh;
  if (format == pcl_gamma_samples::MeshFormat::Stl)
    run.float_rounded = pcl_gamma_samples::countFloatRounded(mesh.xyz);
  pcl_gamma_samples::MeshWriteOptions write_options;
  write_options.ply_ascii = o.ply_ascii;
  if (!pcl_gamma_samples::saveMesh(o.output, mesh, write_options, error)) {
    std::remove(o.output.c_str());
    std::fprintf(stderr, "pcl_gamma_reconstruct: %s\n", error.c_str());
    return 1;
  }
  const double total = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!o.stats.empty()) {
    std::FILE* file = std::fopen(o.stats.c_str(), "w");
    const std::string json = jsonStats(run, f, load, total);
    const bool written = file && std::fputs(json.c_str(), file) >= 0;
    const bool closed = file && std::fclose(file) == 0;
    if (!written || !closed) {
      std::remove(o.output.c_str());
      std::fprintf(stderr, "pcl_gamma_reconstruct: cannot write '%s'\n", o.stats.c_str());
      return 1;
    }
  }
  const pcl_gamma::ReconstructionStatus& status = f.status;
  if (!o.quiet && status.dimension == 2) {
    std::printf("%s: %zu points of %s precision (%zu non-finite skipped, %zu duplicates "
                "merged) -> 2D: a polygon of %zu vertices, %s; Delaunay %.3f s, constriction "
                "%.3f s\n",
                o.input.c_str(),
                run.points,
                pcl_gamma_samples::precisionName(run.precision),
                f.skipped_nonfinite,
                status.duplicates_merged,
                mesh.polygon.size(),
                status.complete() ? "complete: every point is on the polygon" : "INCOMPLETE",
                status.seconds_delaunay,
                status.seconds_constriction);
    std::printf("plane: normal (%.6g, %.6g, %.6g), %s\n",
                status.plane_normal[0],
                status.plane_normal[1],
                status.plane_normal[2],
                status.plane_distance > 0.0
                    ? ("points up to " + std::to_string(status.plane_distance) +
                       " from it (projected onto it)")
                          .c_str()
                    : "every point exactly in it");
    if (run.constraint_faces > 0)
      std::printf("constraint edges: %zu of %zu on the polygon (%zu moves brought them in)\n",
                  run.constraint_faces - status.constraints_missing.size(),
                  run.constraint_faces,
                  status.constraint_flips);
    if (status.c_used < 0.0)
      std::printf("the Delaunay carving locked; %zu gamma(c) triangles down to c = %.2f "
                  "carried it on (%.3f s)\n",
                  status.cells_removed_gamma,
                  status.c_used,
                  status.seconds_augmentation);
    std::printf("wrote %s with %s coordinates\n",
                o.output.c_str(),
                pcl_gamma_samples::precisionName(run.written));
  }
  else if (!o.quiet) {
    std::printf("%s: %zu points of %s precision (%zu non-finite skipped, %zu duplicates "
                "merged) -> %zu triangles, %s; Delaunay %.3f s, constriction %.3f s\n",
                o.input.c_str(),
                run.points,
                pcl_gamma_samples::precisionName(run.precision),
                f.skipped_nonfinite,
                status.duplicates_merged,
                mesh.triangles.size(),
                status.complete() ? "complete: every point is on the mesh" : "INCOMPLETE",
                status.seconds_delaunay,
                status.seconds_constriction);
    if (status.inflated)
      std::printf("surface: the labelled inside, grown as a ball of tetrahedra; %zu edges "
                  "flipped to unfold it\n",
                  status.unfold_flips);
    else if (o.inflate && status.unique_points > 0)
      std::printf("surface: the inflation reached %zu of %zu points; carved from the convex "
                  "hull instead (--rule %s)\n",
                  status.inflation_reached,
                  status.unique_points,
                  pcl_gamma::selectionRuleName(o.rule));
    if (status.lines_of_sight > 0)
      std::printf("lines of sight: %zu, of which %zu cross the mesh\n",
                  status.lines_of_sight,
                  f.crossing.size());
    if (run.constraint_faces > 0)
      std::printf("constraint faces: %zu of %zu in the mesh (%zu surface edge flips brought "
                  "them in)\n",
                  run.constraint_faces - status.constraints_missing.size(),
                  run.constraint_faces,
                  status.constraint_flips);
    if (status.c_used < 0.0)
      std::printf("the Delaunay carving locked; %zu gamma(c) tetrahedra down to c = %.2f "
                  "carried it on (%.3f s)\n",
                  status.cells_removed_gamma,
                  status.c_used,
                  status.seconds_augmentation);
    std::printf("wrote %s with %s coordinates (view it with: pcl_viewer %s, from Debian's "
                "pcl-tools, or any mesh viewer)\n",
                o.output.c_str(),
                pcl_gamma_samples::precisionName(run.written),
                o.output.c_str());
    if (run.float_rounded > 0)
      std::fprintf(stderr,
                   "pcl_gamma_reconstruct: warning: STL stores float32: %zu of the %zu "
                   "coordinates were rounded, so the file's vertices are not the input points "
                   "(and may coincide or fold); write .ply, .obj or .vtk to keep them\n",
                   run.float_rounded,
                   mesh.xyz.size());
  }
  if (!status.complete()) {
    if (!o.quiet && !f.inside.empty())
      std::fprintf(stderr,
                   "pcl_gamma_reconstruct: warning: %zu points were left inside the mesh "
                   "or polygon "
                   "(the constriction locked: %s)\n",
                   f.inside.size(),
                   withLines(status.message, run).c_str());
    else if (!o.quiet)
      std::fprintf(stderr,
                   "pcl_gamma_reconstruct: warning: not every constraint face is in the "
                   "result: %s\n",
                   withLines(status.message, run).c_str());
    return 2;
  }
  return 0;
}
