/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// Reading point clouds and writing meshes by file extension, for the
// command-line programs.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/PolygonMesh.h>

#include <string>

namespace pcl_gamma_samples
{

/** Loads .pcd, .ply, .obj (vertices) or .xyz (x y z per line, # comments).
 * False with a message on a missing, empty or unreadable file, or an unknown
 * extension. */
bool
loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/** Is the extension one saveMesh() writes (.ply, .obj, .vtk, .stl)? */
bool
isMeshExtension(const std::string& path);

/** Writes the mesh by extension: PLY, OBJ, legacy VTK or binary STL. */
bool
saveMesh(const std::string& path, const pcl::PolygonMesh& mesh, std::string& error);

} // namespace pcl_gamma_samples
