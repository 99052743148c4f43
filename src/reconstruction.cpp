/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The pipeline on plain coordinates: the stages, their timing and one status
// for the caller (the PCL class, the program).

#include "hull_check.h"
#include "inflation.h"
#include "sight_lines.h"
#include "surface_flips.h"

#include <pcl_gamma/reconstruction.h>

#include <chrono>

namespace pcl_gamma
{
namespace
{

/** The mesh and the status of a finished constriction. */
void
finish(Reconstruction& out, ConstrictionResult r)
{
  ReconstructionStatus& status = out.status;
  status.code =
      r.complete() ? ReconstructionStatus::Code::Complete : ReconstructionStatus::Code::Locked;
  status.message = r.message;
  status.inside = std::move(r.inside);
  status.triangles = r.triangles.size();
  out.triangles = std::move(r.triangles);
  out.interior_tetrahedra = std::move(r.interior_cells);
  out.volume = r.volume;
}

/** The status's lines of sight that cross the finished mesh, counted on
 * the triangles themselves (so also after the γ(c) augmentation). */
void
countCrossings(Reconstruction& out,
               const Delaunay3D& dt,
               const double* xyz,
               const std::vector<detail::SightLine>& lines)
{
  if (lines.empty() || out.triangles.empty())
    return;
  std::vector<std::uint32_t> representative(dt.numPoints());
  for (std::uint32_t v = 0; v < dt.numPoints(); ++v)
    representative[v] = dt.representative(v);
  for (const std::uint32_t k :
       detail::linesCrossingMesh(xyz, out.triangles, lines, representative))
    out.status.lines_crossing.push_back(lines[k].point);
}

} // namespace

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
  std::vector<detail::SightLine> lines;
  if (!options.viewpoints.empty() &&
      !detail::sightLines(xyz, n, options.viewpoints, lines, status.message)) {
    status.code = ReconstructionStatus::Code::BadInput;
    return out;
  }
  status.lines_of_sight = lines.size();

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

  // The lines of sight, the labelling, the inflation and the scaled rule's
  // local spacing count as constriction time.
  t0 = Clock::now();
  std::shared_ptr<std::vector<char>> seen;
  if (!lines.empty()) {
    seen = std::make_shared<std::vector<char>>();
    if (!detail::cellsSeenThrough(dt, lines, *seen, status.message)) {
      status.code = ReconstructionStatus::Code::BadInput;
      return out;
    }
  }
  if (options.inflate) {
    // DESIGN §1.2b: the labelled inside, grown as a ball. Its boundary is
    // checked whole before it is used; anything short of a Hamilton
    // polyhedron falls back to the carving.
    const detail::CellLabels labels = detail::labelCells(dt, seen.get());
    detail::InflationOptions iopt;
    iopt.seen = seen.get();
    if (options.progress)
      iopt.progress = [&](double fraction) { return options.progress("constriction", fraction); };
    detail::Inflation grown = detail::inflate(dt, labels, iopt);
    if (grown.cancelled) {
      status.code = ReconstructionStatus::Code::Cancelled;
      status.message = "cancelled by the progress callback";
      return out;
    }
    status.inflation_reached = grown.vertices_reached;
    if (grown.vertices_reached == dt.numVertices()) {
      if (options.unfold) {
        detail::FlipOptions fopt;
        fopt.forbidden = seen.get();
        status.unfold_flips = detail::flipToUnfold(dt, grown.solid, fopt).flips;
      }
      ConstrictionOptions from_solid;
      from_solid.seen = seen;
      if (options.progress)
        from_solid.progress = [&](const char* stage, double fraction) {
          return options.progress(stage, fraction);
        };
      from_solid.initial_solid = std::make_shared<std::vector<char>>(std::move(grown.solid));
      ConstrictionResult r = constrict(dt, from_solid);
      if (r.status == ConstrictionResult::Status::Cancelled) {
        status.code = ReconstructionStatus::Code::Cancelled;
        status.message = r.message;
        return out;
      }
      if (r.complete() && detail::isClosedSphere(r.triangles, nullptr)) {
        status.seconds_constriction = std::chrono::duration<double>(Clock::now() - t0).count();
        status.inflated = true;
        finish(out, std::move(r));
        countCrossings(out, dt, xyz, lines);
        return out;
      }
    }
  }
  ConstrictionOptions copt;
  copt.key = removalKeyFor(options.rule, dt, options.spacing_neighbours);
  copt.continuation_threshold = options.continuation_threshold;
  copt.refine = options.refine;
  copt.spacing = copt.key.spacing(); // null unless scaled_cap: measured when needed
  copt.spacing_neighbours = options.spacing_neighbours;
  copt.seen = seen;
  if (options.progress)
    copt.progress = [&](const char* stage, double fraction) {
      return options.progress(stage, fraction);
    };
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
  finish(out, std::move(r));
  countCrossings(out, dt, xyz, lines);
  return out;
}

} // namespace pcl_gamma
