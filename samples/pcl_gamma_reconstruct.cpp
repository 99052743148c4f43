/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_reconstruct [INPUT] [OUTPUT.ply]
//
// Reconstructs a closed surface through every point of a cloud (.pcd, .ply or
// .xyz): the exact 3D Delaunay tetrahedrization, then the gamma-indicator
// constriction. Prints a summary and writes the mesh as PLY. With no
// arguments it uses the bundled sample, test/data/bunny.pcd, and writes
// bunny_mesh.ply in the working directory.
// Exit status: 0 complete, 2 written but incomplete (points left inside: the
// constriction locked), 1 error. (The full option set comes with the PCL
// class, issue 4.)

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/PolygonMesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

bool
endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/** Loads finite points as x,y,z triples; returns false with a message. */
bool
loadPoints(const std::string& path,
           std::vector<double>& xyz,
           std::size_t& skipped,
           std::string& error)
{
  skipped = 0;
  std::vector<double> raw;
  if (endsWith(path, ".xyz") || endsWith(path, ".txt")) {
    if (!pcl_gamma::readXyz(path, raw, &error))
      return false;
  }
  else if (endsWith(path, ".pcd") || endsWith(path, ".ply")) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    const int rc = endsWith(path, ".pcd") ? pcl::io::loadPCDFile(path, cloud)
                                          : pcl::io::loadPLYFile(path, cloud);
    if (rc < 0) {
      error = "cannot read point cloud '" + path + "'";
      return false;
    }
    for (const auto& p : cloud.points)
      raw.insert(raw.end(), {double(p.x), double(p.y), double(p.z)});
  }
  else {
    error = "unknown input extension of '" + path + "' (expected .pcd, .ply or .xyz)";
    return false;
  }
  for (std::size_t i = 0; i + 2 < raw.size(); i += 3) {
    if (std::isfinite(raw[i]) && std::isfinite(raw[i + 1]) && std::isfinite(raw[i + 2]))
      xyz.insert(xyz.end(), {raw[i], raw[i + 1], raw[i + 2]});
    else
      ++skipped;
  }
  return true;
}

bool
writeMesh(const pcl_gamma::Delaunay3D& dt,
          const pcl_gamma::ConstrictionResult& result,
          const std::string& path)
{
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (std::size_t i = 0; i < dt.numPoints(); ++i) {
    const double* p = dt.point(static_cast<std::uint32_t>(i));
    vertices.push_back(pcl::PointXYZ(float(p[0]), float(p[1]), float(p[2])));
  }
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  for (const auto& t : result.triangles) {
    pcl::Vertices polygon;
    polygon.vertices.assign(t.begin(), t.end());
    mesh.polygons.push_back(polygon);
  }
  return pcl::io::savePLYFile(path, mesh) == 0;
}

} // namespace

int
main(int argc, char** argv)
{
  if (argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help")) {
    std::printf("usage: %s [INPUT.pcd|.ply|.xyz] [OUTPUT.ply]\n"
                "A closed mesh through every point (Veltkamp's gamma-indicator constriction\n"
                "of the exact Delaunay tetrahedrization). Without arguments: the bundled\n"
                "sample bunny.pcd -> bunny_mesh.ply. Exit 0 complete, 2 incomplete, 1 error.\n",
                argv[0]);
    return 0;
  }
  const std::string input = argc > 1 ? argv[1] : PCL_GAMMA_SAMPLE_CLOUD;
  const std::string output = argc > 2 ? argv[2] : "bunny_mesh.ply";

  std::vector<double> xyz;
  std::size_t skipped = 0;
  std::string error;
  if (!loadPoints(input, xyz, skipped, error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return 1;
  }
  pcl_gamma::Delaunay3D dt;
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = dt.build(xyz);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok) {
    std::fprintf(stderr, "error: %s: %s\n", input.c_str(), dt.status().message.c_str());
    return 1;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const pcl_gamma::ConstrictionResult result = pcl_gamma::constrict(dt);
  const double constriction_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  if (result.status != pcl_gamma::ConstrictionResult::Status::Complete &&
      result.status != pcl_gamma::ConstrictionResult::Status::Locked) {
    std::fprintf(stderr, "error: %s\n", result.message.c_str());
    return 1;
  }
  if (!writeMesh(dt, result, output)) {
    std::fprintf(stderr, "error: cannot write '%s'\n", output.c_str());
    std::remove(output.c_str());
    return 1;
  }
  std::printf("%s: %zu points (%zu non-finite skipped, %zu duplicates merged), "
              "%zu tetrahedra in %.3f s; constriction in %.3f s: %zu triangles, %s\n",
              input.c_str(),
              dt.numPoints(),
              skipped,
              dt.status().duplicates,
              dt.numFiniteCells(),
              seconds,
              constriction_seconds,
              result.triangles.size(),
              result.complete() ? "complete (every point is on the mesh)" : result.message.c_str());
  std::printf("wrote %s (view it with: pcl_viewer %s)\n", output.c_str(), output.c_str());
  if (!result.complete()) {
    std::fprintf(stderr,
                 "warning: %zu points are left inside the mesh (the constriction locked; "
                 "the gamma(c<0) augmentation that resolves this is not implemented yet)\n",
                 result.inside.size());
    return 2;
  }
  return 0;
}
