/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_gamma/augmentation.h>
#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace pcl_gamma
{

/** \brief Which method reconstruct() runs. */
enum class Dimension
{
  Automatic, ///< 2D when every point lies exactly in one plane, 3D otherwise
  Two,       ///< a polygon in the points' plane (nearly planar data: their best-fit plane)
  Three      ///< a closed surface; planar input is an error
};

/** \brief Parameters of reconstruct() (the PCL class exposes them as setX). */
struct ReconstructionOptions
{
  /** \brief 3D (a closed mesh) or 2D (a simple polygon, DESIGN §1 in the
   * plane). In 2D the rule, gamma_c and the augmentation apply; inflate,
   * unfold, refine, the continuation and the viewpoints do not. */
  Dimension dimension = Dimension::Automatic;
  /** \brief The gamma-graph parameter c in [-1, 0]; 0 is the Delaunay graph.
   * With c < 0 the Delaunay cells are carved first and, where that locks,
   * cells of γ(c) (DESIGN §1.1, §1.4). */
  double gamma_c = 0.0;
  /** \brief When the carving locks, go on with c lowered by
   * augmentation_step at a time, down to -1 (DESIGN §1.4). */
  bool auto_augment = true;
  double augmentation_step = 0.1;
  /** \brief First label the Delaunay cells inside/outside and grow the
   * inside as a ball of cells from the deepest one (DESIGN §1.2b, "label,
   * carve as a set, repair", done from the inside). When that reaches every
   * point, its boundary is the mesh; otherwise the carving below runs as if
   * this were off. On by default: it is the closest to the true surface on
   * every set measured (bench/RESULTS_FIDELITY.md). */
  bool inflate = true;
  /** \brief After the inflation, flip edges of its boundary while that
   * lowers the bending (the sum of 1 - cos of the dihedral angles); each
   * flip adds or removes one Delaunay cell, so the mesh stays a Hamilton
   * polyhedron (DESIGN §1.2b). */
  bool unfold = true;
  /** \brief The selection rule of the constriction and the augmentation
   * (DESIGN §1.2, §1.2b); used when inflate is off or does not reach every
   * point. */
  SelectionRule rule = SelectionRule::Cap;
  /** \brief The neighbours whose mean distance is a point's local spacing,
   * for SelectionRule::ScaledCap. */
  std::size_t spacing_neighbours = 10;
  /** \brief See ConstrictionOptions::refine (on: the labelled sets and the
   * area-lowering flips, with the local spacing of spacing_neighbours), after
   * the carving (not after the inflation, where it measured worse). */
  bool refine = true;
  /** \brief See ConstrictionOptions::continuation_threshold (off by default). */
  double continuation_threshold = -std::numeric_limits<double>::infinity();
  /** \brief Where each point was seen from, for range scans (x,y,z triples):
   * empty (no lines of sight), one viewpoint for every point (3 values), or
   * one per point (3 per point; a non-finite one: that point has none). The
   * open segment from a point to its viewpoint is empty space: the cells it
   * meets are kept out of the solid wherever every point can still be
   * reached, and the status counts the lines of sight that still cross the
   * mesh. Every viewpoint must lie outside the convex hull of the points. */
  std::vector<double> viewpoints;
  /** \brief Faces that must be in the result (DESIGN §1.5): triangles of 3
   * point indices in 3D, edges of 2 in 2D, in any orientation. Checked
   * before any work (range, repeated vertices, degenerate or crossing
   * faces, an edge in three triangles, a vertex in three edges); a face the
   * method cannot bring onto the result is reported like a lock
   * (ReconstructionStatus::constraints_missing). Empty: none, and the
   * result is exactly the unconstrained one. */
  std::vector<std::vector<std::uint32_t>> constraint_faces;
  /** \brief Threads the stages may use (0: one per hardware thread). The
   * result does not depend on it: only work whose parts are independent is
   * split, and each part's result is merged in a fixed order. */
  unsigned threads = 0;
  /** \brief Called with the stage ("delaunay", "constriction") and the
   * fraction done; returning false cancels. */
  std::function<bool(const std::string& stage, double fraction)> progress;
};

/** \brief What reconstruct() did (DESIGN §4: every outcome says what happened). */
struct ReconstructionStatus
{
  enum class Code
  {
    Complete, ///< every point is on the mesh
    Locked,   ///< a mesh was made, but some points are left inside
    BadInput, ///< nothing was made; message says why
    Cancelled ///< the progress callback stopped it
  };
  Code code = Code::BadInput;
  std::string message;           ///< empty when complete
  std::size_t points = 0;        ///< points given (after the caller's own filtering)
  std::size_t unique_points = 0; ///< distinct points (vertices of the mesh)
  std::size_t duplicates_merged = 0;
  std::size_t triangles = 0;
  std::vector<std::uint32_t> inside;   ///< indices (into the given points) left inside
  double c_used = 0.0;                 ///< the smallest c the result needed (0: the Delaunay graph)
  std::size_t cells_removed_gamma = 0; ///< cells removed on γ(c), c < 0
  /** \brief The mesh is the inflated solid's boundary (false: the carving's,
   * because inflate was off or the inflation did not reach every point). */
  bool inflated = false;
  std::size_t inflation_reached = 0; ///< points the inflation reached (when it ran)
  std::size_t unfold_flips = 0;      ///< edges flipped after the inflation
  std::size_t lines_of_sight = 0;    ///< lines of sight used (points with a viewpoint)
  /** Indices (into the given points) of the points whose line of sight
   * crosses the mesh (meets a triangle not incident to the point). */
  std::vector<std::uint32_t> lines_crossing;
  /** \brief Indices into ReconstructionOptions::constraint_faces of the
   * faces not in the result (then the code is Locked). */
  std::vector<std::size_t> constraints_missing;
  std::size_t constraint_flips = 0; ///< surface edge flips that brought faces of F onto it
  /** \brief 2 when the result is a polygon, 3 when it is a surface. */
  int dimension = 3;
  /** \brief 2D: the plane of the polygon, through plane_origin (the
   * centroid) with unit normal plane_normal (its largest component
   * positive); the polygon is counter-clockwise seen from the normal's tip. */
  double plane_origin[3] = {0.0, 0.0, 0.0};
  double plane_normal[3] = {0.0, 0.0, 1.0};
  /** \brief 2D: the largest distance of a point from that plane; 0 when
   * every point lies exactly in one plane (then the polygon is exact in the
   * input's own coordinates). */
  double plane_distance = 0.0;
  double seconds_delaunay = 0.0;
  double seconds_constriction = 0.0;
  double seconds_augmentation = 0.0; ///< 0 when nothing locked

  bool
  complete() const
  {
    return code == Code::Complete;
  }
};

/** \brief The result of reconstruct(): indices refer to the given points;
 * duplicates are represented by the first point of their group. */
struct Reconstruction
{
  ReconstructionStatus status;
  std::vector<std::array<std::uint32_t, 3>> triangles; ///< outward oriented
  /** Empty when cells of γ(c) were removed (the solid is then no union of
   * Delaunay cells). */
  std::vector<std::array<std::uint32_t, 4>> interior_tetrahedra;
  double volume = 0.0;
  /** 2D: the polygon through every distinct point, counter-clockwise seen
   * from status.plane_normal (triangles is then empty). */
  std::vector<std::uint32_t> polygon;
  double area = 0.0; ///< 2D: the polygon's area (in its plane)
};

/** \brief The whole method on plain coordinates (\a n points, x,y,z triples):
 * Delaunay tetrahedrization, constriction, and the γ(c) augmentation where
 * the constriction locks; for planar input (options.dimension) the same in
 * the plane, giving a polygon. Never throws on bad input:
 * the status says what is wrong. */
Reconstruction
reconstruct(const double* xyz,
            std::size_t n,
            const ReconstructionOptions& options = ReconstructionOptions());

} // namespace pcl_gamma
