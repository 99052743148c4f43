/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The pipeline on plain coordinates: the stages, their timing and one status
// for the caller (the PCL class, the program).

#include <pcl_gamma/reconstruction.h>

#include "inflation.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace pcl_gamma
{

Reconstruction
reconstruct(const double* xyz, std::size_t n, const ReconstructionOptions& options)
{
  using Clock = std::chrono::steady_clock;
  Reconstruction out;
  ReconstructionStatus& status = out.status;
  status.points = n;
  if (!(options.gamma_c >= -1.0 && options.gamma_c <= 0.0)) {
    status.code = ReconstructionStatus::Code::BadInput;
    status.message = "gamma c must be in [-1, 0], got " + std::to_string(options.gamma_c);
    return out;
  }
  if (options.auto_augment &&
      !(options.augmentation_step > 0.0 && options.augmentation_step <= 1.0)) {
    status.code = ReconstructionStatus::Code::BadInput;
    status.message =
        "the augmentation step must be in (0, 1], got " + std::to_string(options.augmentation_step);
    return out;
  }
  status.c_used = 0.0;

  if (options.progress && !options.progress("delaunay", 0.0)) {
    status.code = ReconstructionStatus::Code::Cancelled;
    status.message = "cancelled by the progress callback";
    return out;
  }
  Delaunay3D dt;
  Clock::time_point t0 = Clock::now();
  const bool built = dt.build(xyz, n);
  status.seconds_delaunay = std::chrono::duration<double>(Clock::now() - t0).count();
  status.duplicates_merged = dt.status().duplicates;
  status.unique_points = built ? dt.numVertices() : 0;
  if (!built) {
    status.code = ReconstructionStatus::Code::BadInput;
    status.message = dt.status().message;
    return out;
  }

  // The scaled rule's local spacing counts as constriction time.
  t0 = Clock::now();
  ConstrictionOptions copt;
  copt.key = removalKeyFor(options.rule, dt, options.spacing_neighbours);
  copt.continuation_threshold = options.continuation_threshold;
  copt.refine = options.refine;
  copt.spacing = copt.key.spacing(); // null unless scaled_cap: measured when needed
  copt.spacing_neighbours = options.spacing_neighbours;
  if (options.progress)
    copt.progress = [&](const char* stage, double fraction) {
      return options.progress(stage, fraction);
    };
  if (std::getenv("PCL_GAMMA_INFLATE")) {
    const detail::CellLabels labels = detail::labelCells(dt);
    detail::Inflation inf = detail::inflate(dt, labels);
    std::fprintf(stderr, "inflate: reached %zu of %zu, inside added %zu, outside added %zu, inside left %zu sets %zu rounds %d\n",
                 inf.vertices_reached, dt.numVertices(), inf.added_inside, inf.added_outside, inf.inside_left_out, inf.sets_filled, inf.rescue_rounds);
    if (inf.vertices_reached == dt.numVertices() || std::getenv("PCL_GAMMA_FORCE"))
      copt.initial_solid = std::make_shared<std::vector<char>>(std::move(inf.solid));
  }
  ConstrictionResult r = constrict(dt, copt);
  status.seconds_constriction = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.status == ConstrictionResult::Status::Locked &&
      (options.gamma_c < 0.0 || options.auto_augment)) {
    AugmentationOptions aopt;
    aopt.gamma_c = options.gamma_c < 0.0 ? options.gamma_c : -options.augmentation_step;
    aopt.step = options.auto_augment ? options.augmentation_step : 0.0;
    aopt.progress = copt.progress;
    aopt.key = copt.key;
    t0 = Clock::now();
    r = augment(dt, r, aopt);
    status.seconds_augmentation = std::chrono::duration<double>(Clock::now() - t0).count();
    status.c_used = r.gamma_c;
    status.cells_removed_gamma = r.removed_gamma;
  }
  if (r.status == ConstrictionResult::Status::Cancelled ||
      r.status == ConstrictionResult::Status::Invalid) {
    status.code = r.status == ConstrictionResult::Status::Cancelled
                      ? ReconstructionStatus::Code::Cancelled
                      : ReconstructionStatus::Code::BadInput;
    status.message = r.message;
    return out;
  }
  status.code =
      r.complete() ? ReconstructionStatus::Code::Complete : ReconstructionStatus::Code::Locked;
  status.message = r.message;
  status.inside = std::move(r.inside);
  status.triangles = r.triangles.size();
  out.triangles = std::move(r.triangles);
  out.interior_tetrahedra = std::move(r.interior_cells);
  out.volume = r.volume;
  return out;
}

} // namespace pcl_gamma
