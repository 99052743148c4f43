/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The pipeline on plain coordinates: the stages, their timing and one status
// for the caller (the PCL class, the program).

#include "constraint_faces.h"
#include "constraint_insertion.h"
#include "hull_check.h"
#include "inflation.h"
#include "reconstruction2d.h"
#include "sight_lines.h"
#include "signed_volume.h"
#include "spatial_sort.h"
#include "surface_flips.h"

#include <pcl_gamma/reconstruction.h>

#include <algorithm>
#include <chrono>
#include <cmath>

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

/** The faces of F in the tetrahedrization's vertex ids (duplicates by their
 * representative), each with its index among the caller's faces. */
struct ConstraintFaces
{
  std::vector<std::array<std::uint32_t, 3>> faces;
  std::vector<std::size_t> index;
  std::vector<std::size_t> first_of; ///< see checkConstraintFaces()
};

/** What one inflation gave. */
struct Inflated
{
  bool cancelled = false;
  std::size_t reached = 0, unfold_flips = 0;
  ConstrictionResult result; ///< complete and a closed sphere, or not used
  bool usable = false;
  std::vector<std::uint32_t> crossing; ///< points whose line of sight crosses it
};

/** DESIGN §1.2b: the labelled inside grown as a ball, unfolded, and its
 * boundary checked whole. \a seen (or null) is kept out of the growth where
 * every vertex can still be reached, and out of the unfolding; \a seen_all
 * goes first in the carving from the grown solid; \a lines are counted on
 * the result. */
Inflated
inflateOnce(const Delaunay3D& dt,
            const detail::CellLabels& labels,
            const std::vector<char>* seen,
            const std::vector<std::uint32_t>* lines_per_cell,
            const std::shared_ptr<std::vector<char>>& seen_all,
            const std::vector<detail::SightLine>& lines,
            const ConstraintFaces& constraints,
            const ReconstructionOptions& options)
{
  Inflated out;
  detail::InflationOptions iopt;
  iopt.seen = seen;
  iopt.lines_per_cell = lines_per_cell;
  iopt.threads = options.threads;
  if (options.progress)
    iopt.progress = [&](double fraction) { return options.progress("constriction", fraction); };
  detail::Inflation grown = detail::inflate(dt, labels, iopt);
  out.cancelled = grown.cancelled;
  out.reached = grown.vertices_reached;
  if (grown.cancelled || grown.vertices_reached != dt.numVertices())
    return out;
  if (options.unfold) {
    detail::FlipOptions fopt;
    fopt.forbidden = seen_all.get();
    fopt.threads = options.threads;
    out.unfold_flips = detail::flipToUnfold(dt, grown.solid, fopt).flips;
  }
  ConstrictionOptions from_solid;
  from_solid.seen = seen_all;
  from_solid.kept_faces = constraints.faces;
  if (options.progress)
    from_solid.progress = [&](const char* stage, double fraction) {
      return options.progress(stage, fraction);
    };
  from_solid.initial_solid = std::make_shared<std::vector<char>>(std::move(grown.solid));
  out.result = constrict(dt, from_solid);
  out.cancelled = out.result.status == ConstrictionResult::Status::Cancelled;
  out.usable = out.result.complete() &&
               detail::isClosedSphere(out.result.triangles, nullptr, options.threads);
  if (out.usable)
    out.crossing = detail::linesCrossingMesh(dt, out.result.triangles, lines);
  return out;
}

/** DESIGN §1.5 on the finished mesh: the faces of F not on it are brought
 * onto it by edge flips that keep it a Hamilton polyhedron; those that
 * cannot be are reported like a lock. */
void
constrain(Reconstruction& out,
          const Delaunay3D& dt,
          const ConstraintFaces& f,
          const std::vector<detail::SightLine>& lines)
{
  if (f.faces.empty() || out.triangles.empty())
    return;
  ReconstructionStatus& status = out.status;
  std::vector<std::uint32_t> vertices;
  for (std::uint32_t v = 0; v < dt.numPoints(); ++v)
    if (dt.representative(v) == v)
      vertices.push_back(v);
  const detail::ConstraintInsertion r =
      detail::insertConstraintFaces(dt.point(0), dt.numPoints(), vertices, out.triangles, f.faces);
  if (!r.ok) {
    status.code = ReconstructionStatus::Code::Locked;
    status.message = "internal error: the mesh is not a closed oriented surface";
    return;
  }
  status.constraint_flips = r.flips;
  if (r.flips > 0) {
    // The solid is no longer a union of Delaunay cells.
    out.interior_tetrahedra.clear();
    long double six_volume = 0.0L;
    const double* o = dt.point(out.triangles.front()[0]);
    for (const auto& t : out.triangles)
      six_volume += detail::sixSignedVolume(o, dt.point(t[0]), dt.point(t[1]), dt.point(t[2]));
    out.volume = static_cast<double>(six_volume / 6.0L);
    status.lines_crossing = detail::linesCrossingMesh(dt, out.triangles, lines);
  }
  std::vector<std::size_t> firsts;
  for (const std::size_t m : r.missing)
    firsts.push_back(f.index[m]);
  detail::reportMissing(status, firsts, f.first_of, "constraint faces are not on the surface");
}

/** The pipeline on the points in the order given. \a planar: whether they
 * lie exactly in one plane, when the caller knows (null: found here).
 * \a copy (or null): the vector \a xyz points into, freed once the
 * tetrahedrization holds its own copy. */
Reconstruction
reconstructAsGiven(const double* xyz,
                   std::size_t n,
                   const ReconstructionOptions& options,
                   const bool* planar_known = nullptr,
                   std::vector<double>* copy = nullptr)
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
  // Automatic: exactly planar input (and three points, or co-linear ones,
  // which the 2D method reports) gets the 2D method. Planarity is decided
  // once, here, for both (non-finite input: the 2D method reports it).
  const bool planar =
      planar_known ? *planar_known
                   : options.dimension != Dimension::Three &&
                         std::all_of(xyz, xyz + 3 * n, [](double x) { return std::isfinite(x); }) &&
                         detail::exactlyPlanar(xyz, n);
  if (options.dimension == Dimension::Two || (options.dimension == Dimension::Automatic && planar))
    return detail::reconstructPlanar(xyz, n, options, planar);
  ConstraintFaces constraints;
  if (!options.constraint_faces.empty() &&
      !detail::checkConstraintFaces(
          xyz, n, options.constraint_faces, 3, nullptr, constraints.first_of, status.message)) {
    status.code = ReconstructionStatus::Code::BadInput;
    return out;
  }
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
  const bool built = dt.build(xyz, n, options.threads);
  if (copy)
    std::vector<double>().swap(*copy); // 24 bytes a point less at every later peak
  // The later stages walk from cell to neighbour: keep neighbours in cache.
  if (built)
    dt.sortCells(options.threads);
  status.seconds_delaunay = std::chrono::duration<double>(Clock::now() - t0).count();
  status.duplicates_merged = dt.status().duplicates;
  status.unique_points = built ? dt.numVertices() : 0;
  if (!built) {
    status.code = ReconstructionStatus::Code::BadInput;
    status.message = dt.status().message;
    return out;
  }

  for (std::size_t i = 0; i < constraints.first_of.size(); ++i) {
    if (constraints.first_of[i] != i)
      continue;
    const std::vector<std::uint32_t>& g = options.constraint_faces[i];
    constraints.faces.push_back(
        {dt.representative(g[0]), dt.representative(g[1]), dt.representative(g[2])});
    constraints.index.push_back(i);
  }

  // The lines of sight, the labelling, the inflation and the scaled rule's
  // local spacing count as constriction time.
  t0 = Clock::now();
  std::shared_ptr<std::vector<char>> seen;
  std::vector<std::uint32_t> lines_per_cell;
  if (!lines.empty()) {
    seen = std::make_shared<std::vector<char>>();
    if (!detail::cellsSeenThrough(dt, lines, *seen, status.message, &lines_per_cell)) {
      status.code = ReconstructionStatus::Code::BadInput;
      return out;
    }
  }
  if (options.inflate) {
    // DESIGN §1.2b: the labelled inside, grown as a ball; anything short of a
    // Hamilton polyhedron falls back to the carving. With lines of sight
    // (issue 11) the growth keeps out of the cells they meet, once with the
    // labels of the points alone and once with those cells labelled outside
    // first; neither is better everywhere, so the mesh that fewer lines
    // cross is kept (the first on a tie). If neither reaches every point,
    // the growth without them, which the carving from it then cleans.
    const detail::CellLabels labels = detail::labelCells(dt, nullptr, options.threads);
    std::vector<Inflated> tries;
    tries.push_back(
        inflateOnce(dt, labels, seen.get(), &lines_per_cell, seen, lines, constraints, options));
    // A first mesh that no line crosses cannot be beaten: ties keep it.
    const bool crossed = !tries.back().usable || !tries.back().crossing.empty();
    if (seen && !tries.back().cancelled && crossed)
      tries.push_back(inflateOnce(dt,
                                  detail::labelCells(dt, seen.get(), options.threads),
                                  seen.get(),
                                  &lines_per_cell,
                                  seen,
                                  lines,
                                  constraints,
                                  options));
    if (seen && !tries.back().cancelled &&
        std::none_of(tries.begin(), tries.end(), [](const Inflated& t) { return t.usable; }))
      tries.push_back(inflateOnce(dt, labels, nullptr, nullptr, seen, lines, constraints, options));
    Inflated* best = nullptr;
    for (Inflated& t : tries) {
      if (t.cancelled) {
        status.code = ReconstructionStatus::Code::Cancelled;
        status.message = t.result.status == ConstrictionResult::Status::Cancelled
                             ? t.result.message
                             : "cancelled by the progress callback";
        return out;
      }
      status.inflation_reached = std::max(status.inflation_reached, t.reached);
      if (!t.usable)
        continue;
      if (!best || t.crossing.size() < best->crossing.size())
        best = &t;
    }
    if (best) {
      status.inflated = true;
      status.unfold_flips = best->unfold_flips;
      status.lines_crossing = std::move(best->crossing);
      finish(out, std::move(best->result));
      constrain(out, dt, constraints, lines);
      status.seconds_constriction = std::chrono::duration<double>(Clock::now() - t0).count();
      return out;
    }
  }
  ConstrictionOptions copt;
  copt.key = removalKeyFor(options.rule, dt, options.spacing_neighbours);
  copt.continuation_threshold = options.continuation_threshold;
  copt.refine = options.refine;
  copt.spacing = copt.key.spacing(); // null unless scaled_cap: measured when needed
  copt.spacing_neighbours = options.spacing_neighbours;
  copt.seen = seen;
  copt.kept_faces = constraints.faces;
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
    aopt.kept_faces = copt.kept_faces;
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
  status.lines_crossing = detail::linesCrossingMesh(dt, out.triangles, lines);
  // The constraint faces' flips count as constriction time.
  t0 = Clock::now();
  constrain(out, dt, constraints, lines);
  status.seconds_constriction += std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

} // namespace

Reconstruction
reconstruct(const double* xyz, std::size_t n, const ReconstructionOptions& options)
{
  // The stages keep arrays per point and read them, and the points, vertex
  // by vertex of each cell: with the points in the input's order (a random
  // one, say) every read misses the cache. So the work is done on the points
  // along a Hilbert curve and the result mapped back. Equal points keep
  // their order on it, so the first of each group still represents it. Not
  // where a message could name a point by its index in the work's order
  // (non-finite input, lines of sight: checked on the way), nor for the
  // polygon of planar input.
  if (n < 4 || n > Delaunay3D::kMaxPoints || options.dimension == Dimension::Two ||
      !options.viewpoints.empty() ||
      !std::all_of(xyz, xyz + 3 * n, [](double x) { return std::isfinite(x); }))
    return reconstructAsGiven(xyz, n, options);
  // Decided once for both paths: the order of the points does not change it.
  const bool planar = options.dimension == Dimension::Automatic && detail::exactlyPlanar(xyz, n);
  if (planar)
    return reconstructAsGiven(xyz, n, options, &planar);
  if (!options.constraint_faces.empty()) {
    // Checked here, so that a message names the caller's indices.
    std::vector<std::size_t> first_of;
    std::string message;
    if (!detail::checkConstraintFaces(
            xyz, n, options.constraint_faces, 3, nullptr, first_of, message))
      return reconstructAsGiven(xyz, n, options);
  }
  const std::vector<std::uint32_t> order = detail::hilbertOrder(xyz, n, options.threads);
  std::vector<double> sorted(3 * n);
  for (std::size_t r = 0; r < n; ++r)
    std::copy(xyz + 3 * std::size_t(order[r]), xyz + 3 * std::size_t(order[r]) + 3, &sorted[3 * r]);
  ReconstructionOptions in_order = options;
  if (!in_order.constraint_faces.empty()) {
    std::vector<std::uint32_t> rank(n);
    for (std::size_t r = 0; r < n; ++r)
      rank[order[r]] = static_cast<std::uint32_t>(r);
    for (std::vector<std::uint32_t>& face : in_order.constraint_faces)
      for (std::uint32_t& v : face)
        v = rank[v];
  }
  Reconstruction out = reconstructAsGiven(sorted.data(), n, in_order, &planar, &sorted);
  auto back = [&](std::uint32_t& v) { v = order[v]; };
  for (auto& t : out.triangles)
    std::for_each(t.begin(), t.end(), back);
  for (auto& t : out.interior_tetrahedra)
    std::for_each(t.begin(), t.end(), back);
  std::for_each(out.polygon.begin(), out.polygon.end(), back);
  std::for_each(out.status.inside.begin(), out.status.inside.end(), back);
  std::sort(out.status.inside.begin(), out.status.inside.end());
  return out;
}

} // namespace pcl_gamma
