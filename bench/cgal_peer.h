/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// The reference implementation the benchmark compares against: CGAL's
// Delaunay_triangulation_3. Only bench/cgal_peer.cpp includes CGAL headers; it
// is compiled with CGAL when CMake finds it and as a stub otherwise, so the
// benchmark builds either way.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{

/** \brief True when the benchmark was built with CGAL. */
bool
cgalAvailable();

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
  /** \brief \a xyz: x,y,z triples; the points are copied. */
  explicit CgalPeer(const std::vector<double>& xyz);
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

} // namespace pcl_gamma_bench
