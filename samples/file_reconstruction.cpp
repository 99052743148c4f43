/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "file_reconstruction.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace pcl_gamma_samples
{

FileReconstruction
reconstructPoints(const PointSet& points, const pcl_gamma::ReconstructionOptions& options)
{
  FileReconstruction out;
  // The finite points; map[k] is the file index of the k-th one. When all
  // are finite (the usual file) the file's own array is used, and no map:
  // 32 bytes a point less through the whole run.
  const bool all_finite =
      std::all_of(points.xyz.begin(), points.xyz.end(), [](double x) { return std::isfinite(x); });
  std::vector<double> finite;
  std::vector<std::size_t> map;
  for (std::size_t i = 0; i < points.size() && !all_finite; ++i) {
    const double* p = &points.xyz[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
      finite.insert(finite.end(), p, p + 3);
      map.push_back(i);
    }
  }
  const std::size_t n = all_finite ? points.size() : map.size();
  auto fileIndex = [&](std::size_t k) { return all_finite ? k : map[k]; };
  out.skipped_nonfinite = points.size() - n;
  pcl_gamma::ReconstructionOptions core = options;
  // Constraint faces name file points: the core numbers the finite ones.
  std::vector<std::uint32_t> compact;
  if (!core.constraint_faces.empty()) {
    compact.assign(points.size(), UINT32_MAX);
    for (std::size_t k = 0; k < n; ++k)
      compact[fileIndex(k)] = static_cast<std::uint32_t>(k);
  }
  for (std::size_t i = 0; i < core.constraint_faces.size(); ++i)
    for (std::uint32_t& v : core.constraint_faces[i]) {
      const std::string which =
          "constraint face " + std::to_string(i) + " refers to point " + std::to_string(v);
      if (v >= points.size() || compact[v] == UINT32_MAX) {
        out.status.code = pcl_gamma::ReconstructionStatus::Code::BadInput;
        out.status.message =
            which + (v >= points.size() ? ", but the file has " + std::to_string(points.size()) +
                                              " points (indices are 0-based)"
                                        : ", which is not finite");
        return out;
      }
      v = compact[v];
    }
  if (options.viewpoints.size() == 3 * points.size()) {
    core.viewpoints.clear();
    for (std::size_t k = 0; k < n; ++k)
      core.viewpoints.insert(core.viewpoints.end(),
                             &options.viewpoints[3 * fileIndex(k)],
                             &options.viewpoints[3 * fileIndex(k)] + 3);
  }
  const pcl_gamma::Reconstruction r =
      pcl_gamma::reconstruct(all_finite ? points.xyz.data() : finite.data(), n, core);
  out.status = r.status;
  for (const std::uint32_t k : r.status.inside)
    out.inside.push_back(fileIndex(k));
  for (const std::uint32_t k : r.status.lines_crossing)
    out.crossing.push_back(fileIndex(k));

  std::vector<std::uint32_t> vertex(points.size(), UINT32_MAX);
  for (const auto& t : r.triangles)
    for (const std::uint32_t k : t)
      vertex[fileIndex(k)] = 0;
  for (const std::uint32_t k : r.polygon)
    vertex[fileIndex(k)] = 0;
  MeshData& mesh = out.mesh;
  mesh.precision = points.precision;
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (vertex[i] == 0) {
      vertex[i] = next++;
      mesh.xyz.insert(mesh.xyz.end(), &points.xyz[3 * i], &points.xyz[3 * i] + 3);
    }
  mesh.triangles.reserve(r.triangles.size());
  for (const auto& t : r.triangles)
    mesh.triangles.push_back(
        {vertex[fileIndex(t[0])], vertex[fileIndex(t[1])], vertex[fileIndex(t[2])]});
  for (const std::uint32_t k : r.polygon)
    mesh.polygon.push_back(vertex[fileIndex(k)]);
  return out;
}

} // namespace pcl_gamma_samples
