/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The PCL adapter (DESIGN §3): extract the selected finite points, run the
// core on plain coordinates, and map every index back to the input cloud.

#include <pcl_gamma/gamma_constriction.h>

#include <pcl/console/print.h>

#include <cmath>
#include <unordered_map>

template <typename PointInT>
void
pcl::GammaConstriction<PointInT>::performReconstruction(pcl::PolygonMesh& output)
{
  performReconstruction(output.polygons);
}

template <typename PointInT>
void
pcl::GammaConstriction<PointInT>::performReconstruction(std::vector<pcl::Vertices>& polygons)
{
  polygons.clear();
  interior_.clear();
  volume_ = 0.0;
  area_ = 0.0;
  status_ = Status();
  using Code = pcl_gamma::ReconstructionStatus::Code;

  // The selected points that are finite; map[k] is the cloud index of the
  // k-th one.
  const pcl::Indices& selected = *indices_;
  status_.points = selected.size();
  std::vector<double> xyz, viewpoints;
  std::vector<index_t> map;
  xyz.reserve(3 * selected.size());
  map.reserve(selected.size());
  // Per-point viewpoints, for point types that carry them.
  constexpr bool kHasViewpoint = pcl::traits::has_field<PointInT, pcl::fields::vp_x>::value &&
                                 pcl::traits::has_field<PointInT, pcl::fields::vp_y>::value &&
                                 pcl::traits::has_field<PointInT, pcl::fields::vp_z>::value;
  const bool per_point = kHasViewpoint && use_point_viewpoints_ && !has_viewpoint_;
  for (const index_t i : selected) {
    if (i < 0 || static_cast<std::size_t>(i) >= input_->size()) {
      status_.code = Code::BadInput;
      status_.message = "index " + std::to_string(i) + " is outside the input cloud";
      PCL_ERROR("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), status_.message.c_str());
      return;
    }
    const PointInT& p = (*input_)[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++status_.skipped_nonfinite;
      continue;
    }
    xyz.insert(xyz.end(), {double(p.x), double(p.y), double(p.z)});
    map.push_back(i);
    if constexpr (kHasViewpoint)
      if (per_point)
        viewpoints.insert(viewpoints.end(), {double(p.vp_x), double(p.vp_y), double(p.vp_z)});
  }
  if (status_.skipped_nonfinite > 0)
    PCL_WARN("[pcl::%s::reconstruct] skipped %zu points with NaN or infinite coordinates\n",
             getClassName().c_str(),
             status_.skipped_nonfinite);

  pcl_gamma::ReconstructionOptions options;
  // Constraint faces name cloud points: the core numbers the used ones.
  if (!constraint_faces_.empty()) {
    std::unordered_map<index_t, std::uint32_t> compact;
    for (std::size_t k = 0; k < map.size(); ++k)
      compact.emplace(map[k], static_cast<std::uint32_t>(k));
    for (std::size_t f = 0; f < constraint_faces_.size(); ++f) {
      std::vector<std::uint32_t> face;
      for (const index_t i : constraint_faces_[f].vertices) {
        const auto it = compact.find(i);
        if (it == compact.end()) {
          status_.code = Code::BadInput;
          status_.message = "constraint face " + std::to_string(f) + " refers to point " +
                            std::to_string(i) +
                            (i < 0 || static_cast<std::size_t>(i) >= input_->size()
                                 ? ", which is outside the input cloud"
                                 : ", which is not used (not in the indices, or not finite)");
          PCL_ERROR("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), status_.message.c_str());
          return;
        }
        face.push_back(it->second);
      }
      options.constraint_faces.push_back(std::move(face));
    }
  }
  options.dimension = dimension_ == 2   ? pcl_gamma::Dimension::Two
                      : dimension_ == 3 ? pcl_gamma::Dimension::Three
                                        : pcl_gamma::Dimension::Automatic;
  options.gamma_c = gamma_c_;
  options.auto_augment = auto_augment_;
  options.augmentation_step = augmentation_step_;
  options.continuation_threshold = continuation_threshold_;
  options.rule = rule_;
  options.refine = refine_;
  options.inflate = inflate_;
  options.unfold = unfold_;
  options.spacing_neighbours = spacing_neighbours_;
  options.threads = threads_;
  options.progress = progress_;
  if (has_viewpoint_)
    options.viewpoints = {viewpoint_.x(), viewpoint_.y(), viewpoint_.z()};
  else if (per_point && !map.empty())
    options.viewpoints = std::move(viewpoints);
  const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), map.size(), options);

  status_.code = r.status.code;
  status_.message = r.status.message;
  status_.unique_points = r.status.unique_points;
  status_.duplicates_merged = r.status.duplicates_merged;
  status_.c_used = r.status.c_used;
  status_.inflated = r.status.inflated;
  status_.unfold_flips = r.status.unfold_flips;
  status_.seconds_delaunay = r.status.seconds_delaunay;
  status_.seconds_constriction = r.status.seconds_constriction;
  status_.seconds_augmentation = r.status.seconds_augmentation;
  status_.cells_removed_gamma = r.status.cells_removed_gamma;
  status_.constraints_missing = r.status.constraints_missing;
  status_.constraint_flips = r.status.constraint_flips;
  for (const std::uint32_t k : r.status.inside)
    status_.inside.push_back(map[k]);
  status_.dimension = r.status.dimension;
  status_.plane_origin = Eigen::Vector3d(r.status.plane_origin);
  status_.plane_normal = Eigen::Vector3d(r.status.plane_normal);
  status_.plane_distance = r.status.plane_distance;
  status_.lines_of_sight = r.status.lines_of_sight;
  for (const std::uint32_t k : r.status.lines_crossing)
    status_.lines_crossing.push_back(map[k]);

  if (status_.code == Code::BadInput && status_.skipped_nonfinite > 0)
    status_.message += " (" + std::to_string(status_.skipped_nonfinite) +
                       " points with NaN or infinite coordinates were skipped)";
  if (status_.code == Code::BadInput || status_.code == Code::Cancelled) {
    if (status_.code == Code::BadInput)
      PCL_ERROR("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), status_.message.c_str());
    else
      PCL_WARN("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), status_.message.c_str());
    return;
  }
  if (status_.duplicates_merged > 0)
    PCL_DEBUG("[pcl::%s::reconstruct] merged %zu duplicate points\n",
              getClassName().c_str(),
              status_.duplicates_merged);
  if (status_.code == Code::Locked)
    PCL_WARN("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), status_.message.c_str());
  if (!status_.lines_crossing.empty())
    PCL_WARN("[pcl::%s::reconstruct] %zu of %zu lines of sight cross the mesh\n",
             getClassName().c_str(),
             status_.lines_crossing.size(),
             status_.lines_of_sight);

  if (!r.polygon.empty()) {
    polygons.resize(1);
    for (const std::uint32_t k : r.polygon)
      polygons[0].vertices.push_back(static_cast<index_t>(map[k]));
    area_ = r.area;
    return;
  }
  polygons.resize(r.triangles.size());
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    auto& v = polygons[t].vertices;
    v.resize(3);
    for (int j = 0; j < 3; ++j)
      v[j] = static_cast<index_t>(map[r.triangles[t][j]]);
  }
  interior_.resize(r.interior_tetrahedra.size());
  for (std::size_t t = 0; t < r.interior_tetrahedra.size(); ++t)
    for (int j = 0; j < 4; ++j)
      interior_[t][j] = map[r.interior_tetrahedra[t][j]];
  volume_ = r.volume;
}

#define PCL_INSTANTIATE_GammaConstriction(T) template class PCL_EXPORTS pcl::GammaConstriction<T>;
