/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_gamma/detail/flat_array.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace pcl_gamma
{

/** \brief Outcome of a Delaunay3D::build() call (DESIGN §4). */
struct DelaunayStatus
{
  enum class Code
  {
    Ok,            ///< every distinct point is a vertex
    TooFewPoints,  ///< fewer than 4 distinct points
    NonFinite,     ///< some coordinate is NaN or infinite
    AllCollinear,  ///< every point lies on one line
    AllCoplanar,   ///< every point lies in one plane (use the 2D mode)
    TooManyPoints, ///< more than Delaunay3D::kMaxPoints points
    NotBuilt       ///< build() has not been called
  };
  Code code = Code::NotBuilt;
  std::string message;        ///< human-readable explanation, empty when Ok
  std::size_t points = 0;     ///< input points
  std::size_t duplicates = 0; ///< exact duplicates merged into an earlier point
  bool
  ok() const
  {
    return code == Code::Ok;
  }
};

/**
 * \brief Exact 3D Delaunay tetrahedrization (Bowyer-Watson insertion in BRIO
 * order along a Hilbert curve, visibility walk, exact predicates with a
 * symbolic perturbation, DESIGN §2).
 *
 * Storage is flat (Geogram style): cell c has vertices vertex(c, 0..3) and,
 * across the face opposite vertex i, the neighbour neighbor(c, i). The convex
 * hull is closed by a vertex at infinity, kInfinite: every hull face is the
 * finite face of exactly one infinite cell. Finite cells are positively
 * oriented (orient3d > 0); an infinite cell is oriented as if kInfinite were a
 * point beyond its hull face.
 *
 * Vertex ids are the indices of the input points. An exact duplicate of an
 * earlier point is not inserted; representative() maps it to that point.
 */
class Delaunay3D
{
public:
  static constexpr std::uint32_t kInfinite = 0x7fffffffu;           ///< the vertex at infinity
  static constexpr std::uint32_t kNone = 0xffffffffu;               ///< "no cell / no vertex"
  static constexpr std::size_t kMaxPoints = (std::size_t(1) << 27); ///< index-space limit

  Delaunay3D() = default;

  /** \brief Build the tetrahedrization of \a n points given as x,y,z triples.
   * The coordinates are copied. Returns status().ok().
   *
   * \a threads (0: one per hardware thread) insert the points of the large
   * rounds in parallel, each in a zone of its own along the curve. The
   * tetrahedrization is the same for any number (it is unique given the
   * perturbation), but the cells' ids and the order of the vertices in a
   * cell are not: sortCells() makes them so. */
  bool
  build(const double* xyz, std::size_t n, unsigned threads = 1);

  /** \brief Convenience overload for a flat x,y,z array. */
  bool
  build(const std::vector<double>& xyz)
  {
    return build(xyz.data(), xyz.size() / 3);
  }

  const DelaunayStatus&
  status() const
  {
    return status_;
  }

  /** \brief Number of input points (vertices and merged duplicates). */
  std::size_t
  numPoints() const
  {
    return coords_.size() / 3;
  }
  /** \brief Number of points that are vertices (input points minus duplicates). */
  std::size_t
  numVertices() const
  {
    return num_vertices_;
  }
  /** \brief Number of cells, finite and infinite. Cell ids are 0..numCells()-1. */
  std::size_t
  numCells() const
  {
    return cells_.size() / 8;
  }
  std::size_t
  numFiniteCells() const;
  /** \brief Number of convex-hull faces (= number of infinite cells). */
  std::size_t
  numHullFaces() const
  {
    return numCells() - numFiniteCells();
  }

  /** \brief Coordinates of input point \a v (3 doubles). */
  const double*
  point(std::uint32_t v) const
  {
    return &coords_[3 * std::size_t(v)];
  }
  /** \brief Vertex \a i (0..3) of cell \a c; may be kInfinite. */
  std::uint32_t
  vertex(std::uint32_t c, int i) const
  {
    return cells_[8 * std::size_t(c) + i];
  }
  /** \brief The cell across the face of \a c opposite vertex \a i. */
  std::uint32_t
  neighbor(std::uint32_t c, int i) const
  {
    return cells_[8 * std::size_t(c) + 4 + i] >> 2;
  }
  /** \brief A hint that cell \a c will be read soon (a walk whose order
   * jumps across memory can ask for the next cell while it works on this). */
  void
  prefetch(std::uint32_t c) const
  {
#if defined(__GNUC__)
    __builtin_prefetch(&cells_[8 * std::size_t(c)]);
#else
    (void)c;
#endif
  }
  /** \brief The index j such that neighbor(neighbor(c,i), j) == c. */
  int
  mirrorIndex(std::uint32_t c, int i) const
  {
    return int(cells_[8 * std::size_t(c) + 4 + i] & 3u);
  }
  bool
  isInfinite(std::uint32_t c) const
  {
    return infiniteIndex(c) >= 0;
  }
  /** \brief Position (0..3) of kInfinite in cell \a c, or -1 for a finite cell. */
  int
  infiniteIndex(std::uint32_t c) const
  {
    return indexOf(c, kInfinite);
  }
  /** \brief Position of vertex \a v in cell \a c, or -1. */
  int
  indexOf(std::uint32_t c, std::uint32_t v) const
  {
    const std::uint32_t* w = &cells_[8 * std::size_t(c)];
    return w[0] == v ? 0 : w[1] == v ? 1 : w[2] == v ? 2 : w[3] == v ? 3 : -1;
  }

  /** \brief For an input point: the vertex it was merged into (itself when it
   * is a vertex). */
  std::uint32_t
  representative(std::uint32_t v) const;
  /** \brief (duplicate, representative) pairs, in input order. */
  const std::vector<std::pair<std::uint32_t, std::uint32_t>>&
  duplicates() const
  {
    return duplicates_;
  }

  /** \brief One cell incident to each point, kNone for merged duplicates.
   * Computed on demand in O(cells) (not stored, to keep memory low). */
  std::vector<std::uint32_t>
  incidentCells() const;

  /** \brief Convex-hull faces as (infinite cell, index of kInfinite); the hull
   * face is the face of that cell opposite kInfinite, and the finite cell
   * behind it is neighbor(cell, index). In cell order, found on \a threads
   * (0: one per hardware thread). */
  std::vector<std::pair<std::uint32_t, int>>
  hullFaces(unsigned threads = 1) const;

  /** \brief Hull face of infinite cell \a c as vertex ids, ordered so that its
   * normal (right-hand rule) points out of the hull. */
  void
  hullTriangle(std::uint32_t c, std::uint32_t out[3]) const;

  /** \brief The cells around edge (\a c, \a i, \a j) (the edge from vertex(c,i)
   * to vertex(c,j)), in rotational order, starting with \a c. */
  std::vector<std::uint32_t>
  cellsAroundEdge(std::uint32_t c, int i, int j) const;

  /** \brief Visit the cells around edge (\a c, \a i, \a j) in rotational
   * order, starting with \a c, until \a stop(cell) returns true; returns
   * whether it did. */
  template <class Stop>
  bool
  anyCellAroundEdge(std::uint32_t c, int i, int j, Stop stop) const
  {
    return anyFaceAroundEdge(c, i, j, [&](std::uint32_t cur, int) { return stop(cur); });
  }

  /** \brief The same walk, telling \a stop(cell, k) also the face of the cell
   * it crosses next: the one opposite its vertex k, which holds the edge and
   * is shared with the next cell around it. */
  template <class Stop>
  bool
  anyFaceAroundEdge(std::uint32_t c, int i, int j, Stop stop) const
  {
    int k, l;
    offEdge(i, j, k, l);
    std::uint32_t cur = c;
    do {
      if (stop(cur, k))
        return true;
      stepAroundEdge(cur, k, l);
    }
    while (cur != c);
    return false;
  }

  /** \brief The same test as anyCellAroundEdge(), the cells in no fixed
   * order: two walks from \a c, one each way round, taking turns, so that
   * the two chains of reads from memory overlap (about half the wait on a
   * long miss each). Only for a \a stop whose answer does not depend on the
   * order. */
  template <class Stop>
  bool
  anyCellAroundEdgeBothWays(std::uint32_t c, int i, int j, Stop stop) const
  {
    if (stop(c))
      return true;
    int k, l;
    offEdge(i, j, k, l);
    // One walk crosses the face opposite k first, the other the face
    // opposite l (so goes round the other way).
    std::uint32_t a = c, b = c;
    int ka = k, la = l, kb = l, lb = k;
    for (;;) {
      stepAroundEdge(a, ka, la);
      if (a == b)
        return false; // the walks met: every cell was seen
      if (stop(a))
        return true;
      stepAroundEdge(b, kb, lb);
      if (b == a)
        return false;
      if (stop(b))
        return true;
    }
  }

  /** \brief For edge (vertex(c, i), vertex(c, j)): the other two positions,
   * \a k < \a l (the four positions are i, j, k, l). */
  static void
  offEdge(int i, int j, int& k, int& l)
  {
    k = 0;
    while (k == i || k == j)
      ++k;
    l = 6 - i - j - k;
  }

  /** \brief One step of a walk round an edge of \a cur, whose other two
   * positions are \a k and \a l: across the face opposite k (it holds the
   * edge and vertex(cur, l)) to the next cell, which \a cur becomes; \a k
   * and \a l become its positions the same way, l the one opposite the
   * face just crossed (mirrorIndex()). */
  void
  stepAroundEdge(std::uint32_t& cur, int& k, int& l) const
  {
    const std::uint32_t next = neighbor(cur, k);
    const int m = mirrorIndex(cur, k);
    k = indexOf(next, vertex(cur, l));
    l = m;
    cur = next;
  }

  /**
   * \brief Check every invariant; on failure put a reason in \a why.
   *
   * Checked: vertex ids in range and no repeated vertex in a cell; positive
   * orientation of every finite cell (exact); neighbour symmetry and shared
   * faces; the local empty-sphere property across every face with the
   * symbolic perturbation (which implies the global one); Euler's relation
   * V - E + F - C = 0 for the triangulation of the 3-sphere; the hull is a
   * closed 2-manifold with Euler characteristic 2; every distinct input point
   * is a vertex and every duplicate maps to an equal vertex.
   */
  bool
  validate(std::string* why = nullptr) const;

  /**
   * \brief Renumber the cells along a Hilbert curve through the points: in
   * the order of whichever of their vertices comes first on it, ties by the
   * next vertex on it, and so on. Each cell's vertices are put in one even
   * permutation: the smallest id first, then the smallest of the others.
   *
   * The cells come out of the build in no spatial order, so a pass over a
   * cell's neighbours misses the cache on millions of cells; in this order
   * neighbours are close in memory, which is what makes the later stages
   * fast. The result depends only on the tetrahedrization, not on the order
   * the build made its cells in (a parallel build gives the same). Cell ids
   * and the vertices' places in a cell change; nothing else does. O(cells)
   * time; while it runs it holds a second copy of the cells. \a threads: for
   * its passes that split (0: one per hardware thread); the order does not
   * depend on it.
   */
  void
  sortCells(unsigned threads = 1);

  /** \brief Bytes held by this object (allocated capacity of every array). */
  std::size_t
  memoryBytes() const;

  /** \brief Work counters of the last build (for benchmarks). */
  struct BuildStats
  {
    std::uint64_t walk_steps = 0;      ///< cells visited by the point-location walks
    std::uint64_t conflict_cells = 0;  ///< cells removed by insertions (cavity sizes)
    std::uint64_t new_cells = 0;       ///< cells created by insertions
    std::uint64_t parallel_points = 0; ///< points inserted by the threads' passes
  };
  const BuildStats&
  buildStats() const
  {
    return stats_;
  }

private:
  friend class DelaunayBuilder;
  friend struct Delaunay3DTestAccess; // tests corrupt a copy to see validate() fail

  template <class T>
  using BigArray = detail::FlatArray<T>;

  BigArray<double> coords_; // 3 per input point
  // 8 per cell, so that one cell is half a cache line: its 4 vertices, then
  // for each face i the neighbour across it as (cell << 2 | mirror index).
  BigArray<std::uint32_t> cells_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> duplicates_;
  std::size_t num_vertices_ = 0;
  BuildStats stats_;
  DelaunayStatus status_;
};

} // namespace pcl_gamma
