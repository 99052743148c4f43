/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh_files.h"

#include <pcl_gamma/xyz_io.h>

#include <pcl/conversions.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

namespace pcl_gamma_samples
{
namespace
{

std::string
extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos)
    return "";
  std::string e = path.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  return e;
}

/** Binary STL: PCL writes STL only through VTK, so it is written here. */
bool
saveStl(const std::string& path, const pcl::PolygonMesh& mesh)
{
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::fromPCLPointCloud2(mesh.cloud, points);
  std::ofstream out(path, std::ios::binary);
  if (!out)
    return false;
  char header[80] = "pcl_gamma_reconstruct";
  out.write(header, sizeof header);
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.polygons.size());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (const auto& polygon : mesh.polygons) {
    const auto& a = points[polygon.vertices[0]];
    const auto& b = points[polygon.vertices[1]];
    const auto& c = points[polygon.vertices[2]];
    const float u[3] = {b.x - a.x, b.y - a.y, b.z - a.z}, v[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
    float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (float& x : n)
      x = len > 0.0f ? x / len : 0.0f;
    const float record[12] = {n[0], n[1], n[2], a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z};
    out.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), sizeof attributes);
  }
  return bool(out);
}

} // namespace

bool
loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error)
{
  if (!std::ifstream(path).good()) {
    error = "cannot open '" + path + "'";
    return false;
  }
  const std::string e = extension(path);
  int rc = 0;
  if (e == ".xyz" || e == ".txt") {
    std::vector<double> xyz;
    if (!pcl_gamma::readXyz(path, xyz, &error))
      return false;
    cloud.clear();
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
      cloud.push_back(pcl::PointXYZ(float(xyz[i]), float(xyz[i + 1]), float(xyz[i + 2])));
  }
  else if (e == ".pcd") {
    // PCL 1.13's reader can crash on a file whose header it rejected: check
    // the header on its own first.
    pcl::PCDReader reader;
    pcl::PCLPointCloud2 header;
    rc = reader.readHeader(path, header);
    if (rc >= 0 && (header.fields.empty() || std::size_t(header.width) * header.height == 0))
      rc = -1; // "no points to read": PCDReader::read would crash on it
    if (rc >= 0)
      rc = pcl::io::loadPCDFile(path, cloud);
  }
  else if (e == ".ply")
    rc = pcl::io::loadPLYFile(path, cloud);
  else if (e == ".obj")
    rc = pcl::io::loadOBJFile(path, cloud);
  else {
    error = "unknown input extension of '" + path + "' (expected .pcd, .ply, .obj or .xyz)";
    return false;
  }
  if (rc < 0) {
    error = "cannot read a point cloud from '" + path + "'";
    return false;
  }
  if (cloud.empty()) {
    error = "'" + path + "' has no points";
    return false;
  }
  return true;
}

bool
isMeshExtension(const std::string& path)
{
  const std::string e = extension(path);
  return e == ".ply" || e == ".obj" || e == ".vtk" || e == ".stl";
}

bool
saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error)
{
  const std::string e = extension(path);
  bool ok = false;
  if (e == ".ply")
    ok = pcl::io::savePLYFile(path, mesh) == 0;
  else if (e == ".obj")
    ok = pcl::io::saveOBJFile(path, mesh) == 0;
  else if (e == ".vtk")
    ok = pcl::io::saveVTKFile(path, mesh) == 0;
  else if (e == ".stl")
    ok = saveStl(path, mesh);
  if (!ok)
    error = "cannot write the mesh to '" + path + "'";
  return ok;
}

} // namespace pcl_gamma_samples
