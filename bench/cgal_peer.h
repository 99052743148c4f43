/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The reference implementations the benchmark compares against: CGAL's
// Delaunay_triangulation_3, its Advancing Front Surface Reconstruction and
// (planar command) its Delaunay_triangulation_2. Only bench/cgal_peer.cpp and
// bench/cgal_peer2d.cpp include CGAL headers; they are compiled with CGAL when
// CMake finds it and as stubs otherwise, so the benchmark builds either way.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{

/** \brief True when the benchmark was built with CGAL. */
bool
cgalAvailable();

/** \brief True when CGAL's parallel Delaunay build (TBB) is in. */
bool
cgalParallelAvailable();

/** \brief CGAL version string ("5.5.1"), or "none". */
std::string
cgalVersion();

/**
 * \brief CGAL's Delaunay_triangulation_3 with the
 * Exact_predicates_inexact_constructions_kernel over a fixed point set.
 *
 * The constructor converts the points to CGAL's Point_3 once, so that build()
 * (the part the benchmark times) is only the triangulation: construction of an
 * empty triangulation and range insertion T.insert(begin, end), which sorts
 * the points spatially (Hilbert BRIO) before inserting them. Every method
 * other than the constructor, cgalAvailable() and cgalVersion() must only be
 * called when cgalAvailable() is true.
 */
class CgalPeer
{
public:
  /** \brief \a xyz: x,y,z triples; the points are copied. \a threads > 1:
   * build() is CGAL's parallel build (Parallel_tag, TBB) on that many
   * threads; only when cgalParallelAvailable(). */
  explicit CgalPeer(const std::vector<double>& xyz, unsigned threads = 1);
  ~CgalPeer();
  CgalPeer(const CgalPeer&) = delete;
  CgalPeer&
  operator=(const CgalPeer&) = delete;

  /** \brief Triangulate the points; the triangulation stays alive until
   * clear() or the next build(). Call clear() first to keep its destruction out
   * of a timed region. */
  void
  build();

  /** \brief Destroy the triangulation. */
  void
  clear();

  /** \brief number_of_finite_cells() of the current triangulation. */
  std::size_t
  numFiniteCells() const;

  /** \brief number_of_vertices() of the current triangulation. */
  std::size_t
  numVertices() const;

  /** \brief Bytes of the triangulation's storage: the triangulation object and
   * the allocated capacity of its vertex and cell containers (the analogue of
   * Delaunay3D::memoryBytes(); CGAL's per-block sentinels and the allocator's
   * headers are not counted). */
  std::size_t
  memoryBytes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/**
 * \brief CGAL's Delaunay_triangulation_2 with the
 * Exact_predicates_inexact_constructions_kernel over a fixed planar point set,
 * built the way a user builds it fast: range insertion T.insert(begin, end),
 * which sorts the points spatially (Hilbert) before inserting them. As for
 * CgalPeer, the constructor converts the points to Point_2 once, so that
 * build() is only the triangulation; every method other than the constructor
 * must only be called when cgalAvailable() is true.
 */
class CgalPeer2D
{
public:
  /** \brief \a xy: x,y pairs; the points are copied. */
  explicit CgalPeer2D(const std::vector<double>& xy);
  ~CgalPeer2D();
  CgalPeer2D(const CgalPeer2D&) = delete;
  CgalPeer2D&
  operator=(const CgalPeer2D&) = delete;

  /** \brief Triangulate the points (see CgalPeer::build()). */
  void
  build();

  /** \brief Destroy the triangulation. */
  void
  clear();

  /** \brief number_of_faces() (the finite triangles) of the current triangulation. */
  std::size_t
  numFiniteTriangles() const;

  /** \brief number_of_vertices() of the current triangulation. */
  std::size_t
  numVertices() const;

  /** \brief Bytes of the triangulation's storage: the triangulation object and
   * the allocated capacity of its vertex and face containers (the analogue of
   * Delaunay2D::memoryBytes()). */
  std::size_t
  memoryBytes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/**
 * \brief CGAL's Advancing Front Surface Reconstruction with its default
 * parameters (radius_ratio_bound 5, beta 0.52), on the
 * Exact_predicates_inexact_constructions_kernel:
 * `CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(),
 * std::back_inserter(facets))`. \a facets index the points of \a xyz (x,y,z
 * triples); of exact duplicates CGAL keeps one, whichever it inserted first.
 * \a seconds is the wall time of that call alone (the points are converted to
 * Point_3 before). False with \a error set if CGAL threw, or when the
 * benchmark was built without CGAL.
 */
bool
cgalAdvancingFront(const std::vector<double>& xyz,
                   std::vector<std::array<std::uint32_t, 3>>& facets,
                   double& seconds,
                   std::string& error);

} // namespace pcl_gamma_bench
