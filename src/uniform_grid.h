/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_gamma
{
namespace detail
{

/** A uniform grid of boxes over a bounding box. A coordinate's cell is
 * floor((x - lo) / size), clamped; every step is monotone in x, so a query
 * box [qlo, qhi] maps to a cell range that holds every point inside it
 * exactly, without padding. */
class GridGeometry
{
public:
  /** About \a target_cells cubic cells over [lo, hi]. */
  void
  init(const double lo[3], const double hi[3], std::size_t target_cells);

  int
  cellCoord(int axis, double x) const
  {
    const double t = std::floor((x - lo_[axis]) * inv_size_);
    if (!(t > 0.0)) // also NaN
      return 0;
    return t < double(dim_[axis] - 1) ? int(t) : dim_[axis] - 1;
  }
  std::size_t
  index(int i, int j, int k) const
  {
    return (std::size_t(k) * std::size_t(dim_[1]) + std::size_t(j)) * std::size_t(dim_[0]) +
           std::size_t(i);
  }
  std::size_t
  cellOf(const double* p) const
  {
    return index(cellCoord(0, p[0]), cellCoord(1, p[1]), cellCoord(2, p[2]));
  }
  std::size_t
  numCells() const
  {
    return std::size_t(dim_[0]) * std::size_t(dim_[1]) * std::size_t(dim_[2]);
  }
  int
  dim(int axis) const
  {
    return dim_[axis];
  }
  double
  cellSize() const
  {
    return 1.0 / inv_size_;
  }
  /** A box that holds every point binned to cell (i, j, k): the cell grown
   * by far more than the rounding of cellCoord(); the outer cells, which
   * also take the points clamped into them, reach to infinity. */
  void
  cellBox(const int ijk[3], double lo[3], double hi[3]) const
  {
    const double size = cellSize(), margin = 1e-6 * size;
    for (int k = 0; k < 3; ++k) {
      lo[k] = ijk[k] == 0 ? -HUGE_VAL : lo_[k] + double(ijk[k]) * size - margin;
      hi[k] = ijk[k] == dim_[k] - 1 ? HUGE_VAL : lo_[k] + double(ijk[k] + 1) * size + margin;
    }
  }

  /** Visit the indices of the cells that meet box [qlo, qhi]. */
  template <class F>
  void
  forEachCell(const double qlo[3], const double qhi[3], F f) const
  {
    // The inlined filter is constant, so the unused cell boxes are not computed.
    forEachCell(qlo, qhi, f, [](const double*, const double*) { return true; });
  }
  /** The same, skipping every cell whose cellBox() \a may_hold(lo, hi) rejects. */
  template <class F, class CellFilter>
  void
  forEachCell(const double qlo[3], const double qhi[3], F f, CellFilter may_hold) const
  {
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = cellCoord(k, qlo[k]);
      b[k] = cellCoord(k, qhi[k]);
    }
    int ijk[3];
    double lo[3], hi[3];
    for (ijk[2] = a[2]; ijk[2] <= b[2]; ++ijk[2])
      for (ijk[1] = a[1]; ijk[1] <= b[1]; ++ijk[1])
        for (ijk[0] = a[0]; ijk[0] <= b[0]; ++ijk[0]) {
          cellBox(ijk, lo, hi);
          if (may_hold(lo, hi))
            f(index(ijk[0], ijk[1], ijk[2]));
        }
  }
  /** Cells meeting the box, counted without visiting them. */
  std::size_t
  countCells(const double qlo[3], const double qhi[3]) const
  {
    std::size_t n = 1;
    for (int k = 0; k < 3; ++k)
      n *= std::size_t(cellCoord(k, qhi[k]) - cellCoord(k, qlo[k]) + 1);
    return n;
  }

private:
  double lo_[3] = {0, 0, 0};
  double inv_size_ = 1.0;
  int dim_[3] = {1, 1, 1};
};

/** Point ids bucketed by grid cell (compressed rows), for box queries. */
class PointGrid
{
public:
  /** \a xyz: coordinates of all points; \a ids: the ones to index. */
  void
  build(const double* xyz, const std::vector<std::uint32_t>& ids);

  const GridGeometry&
  geometry() const
  {
    return grid_;
  }
  /** The bounding box of the indexed points. */
  const double*
  lower() const
  {
    return lo_;
  }
  const double*
  upper() const
  {
    return hi_;
  }

  /** Visit every indexed point in box [qlo, qhi] (and possibly some near it). */
  template <class F>
  void
  forEachInBox(const double qlo[3], const double qhi[3], F f) const
  {
    grid_.forEachCell(qlo, qhi, [&](std::size_t cell) {
      for (std::uint32_t i = start_[cell]; i < start_[cell + 1]; ++i)
        f(ids_[i]);
    });
  }

  /** Visit the indexed points in box [qlo, qhi] (and possibly some near it)
   * cell by cell in rings around the cell of \a centre, until
   * \a stop(point, its coordinates) returns true; returns whether it did.
   * For searches that end at the first hit, which is most likely near the
   * centre. */
  template <class Stop>
  bool
  anyInBoxNearFirst(const double qlo[3],
                    const double qhi[3],
                    const double centre[3],
                    Stop stop) const
  {
    return anyInBoxNearFirst(
        qlo, qhi, centre, stop, [](const double*, const double*) { return true; });
  }
  /** The same, skipping every non-empty cell whose box (GridGeometry::cellBox)
   * \a may_hold(lo, hi) rejects. */
  template <class Stop, class CellFilter>
  bool
  anyInBoxNearFirst(const double qlo[3],
                    const double qhi[3],
                    const double centre[3],
                    Stop stop,
                    CellFilter may_hold) const
  {
    int a[3], b[3], c[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = grid_.cellCoord(k, qlo[k]);
      b[k] = grid_.cellCoord(k, qhi[k]);
      c[k] = std::min(std::max(grid_.cellCoord(k, centre[k]), a[k]), b[k]);
    }
    const int rings =
        std::max({c[0] - a[0], b[0] - c[0], c[1] - a[1], b[1] - c[1], c[2] - a[2], b[2] - c[2]});
    auto cell = [&](int i, int j, int k) {
      if (i < a[0] || i > b[0] || j < a[1] || j > b[1] || k < a[2] || k > b[2])
        return false;
      const std::size_t id = grid_.index(i, j, k);
      if (start_[id] == start_[id + 1])
        return false;
      const int ijk[3] = {i, j, k};
      double lo[3], hi[3];
      grid_.cellBox(ijk, lo, hi);
      if (!may_hold(lo, hi))
        return false;
      for (std::uint32_t n = start_[id]; n < start_[id + 1]; ++n)
        if (stop(ids_[n], &xyz_[3 * std::size_t(n)]))
          return true;
      return false;
    };
    // Ring r is the shell of the cube of cells within r of c, cut to the box
    // (which may be flat: the loops never leave it).
    for (int r = 0; r <= rings; ++r)
      for (int dk = std::max(-r, a[2] - c[2]); dk <= std::min(r, b[2] - c[2]); ++dk)
        for (int dj = std::max(-r, a[1] - c[1]); dj <= std::min(r, b[1] - c[1]); ++dj) {
          if (dk == -r || dk == r || dj == -r || dj == r) { // on the shell: every i
            for (int di = std::max(-r, a[0] - c[0]); di <= std::min(r, b[0] - c[0]); ++di)
              if (cell(c[0] + di, c[1] + dj, c[2] + dk))
                return true;
          }
          else if (cell(c[0] - r, c[1] + dj, c[2] + dk) || cell(c[0] + r, c[1] + dj, c[2] + dk))
            return true; // inside it only the two ends (r > 0 here)
        }
    return false;
  }

  /** Visit the indexed points in one cell. */
  template <class F>
  void
  forEachInCell(std::size_t cell, F f) const
  {
    for (std::uint32_t i = start_[cell]; i < start_[cell + 1]; ++i)
      f(ids_[i]);
  }

private:
  GridGeometry grid_;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  std::vector<std::uint32_t> start_, ids_;
  std::vector<double> xyz_; // the coordinates of ids_[n] at 3 n: scans read them in order
};

/** Triangles bucketed by the grid cells their bounding boxes meet, on a
 * stack of grids whose cells double in size from one level to the next: each
 * triangle goes to the finest level where its box meets few cells, so that
 * the long triangles a locked hull has do not flood the fine cells. Triangles
 * can be added after the build; removed ones are filtered by the caller (ids
 * are never reused). */
class TriangleGrid
{
public:
  using Triangle = std::array<std::uint32_t, 3>;

  void
  build(const double* xyz,
        const double lo[3],
        const double hi[3],
        const std::vector<Triangle>& triangles);
  void
  add(std::uint32_t id, const Triangle& t);

  /** Visit (once each) the triangles whose bounding boxes meet box [qlo, qhi]. */
  template <class F>
  void
  forEachNear(const double qlo[3], const double qhi[3], F f)
  {
    forEachNear(qlo, qhi, f, [](const double*, const double*) { return true; });
  }
  /** The same, looking only in the cells whose cellBox() \a may_hold(lo, hi)
   * accepts: a triangle is still found when one of its cells is accepted. */
  template <class F, class CellFilter>
  void
  forEachNear(const double qlo[3], const double qhi[3], F f, CellFilter may_hold)
  {
    ++stamp_;
    auto visit = [&](std::uint32_t t) {
      if (t >= seen_.size())
        seen_.resize(std::size_t(t) + 1024, 0);
      if (seen_[t] == stamp_)
        return;
      seen_[t] = stamp_;
      if (boxesMeet(t, qlo, qhi))
        f(t);
    };
    for (const Level& level : levels_)
      level.grid.forEachCell(
          qlo,
          qhi,
          [&](std::size_t cell) {
            for (std::uint32_t i = level.start[cell]; i < level.start[cell + 1]; ++i)
              visit(level.ids[i]);
            const auto it = level.added.find(cell);
            if (it != level.added.end())
              for (const std::uint32_t t : it->second)
                visit(t);
          },
          may_hold);
  }

private:
  static constexpr std::size_t kMaxCellsPerTriangle = 64;

  struct Level
  {
    GridGeometry grid;
    std::vector<std::uint32_t> start, ids;
    std::unordered_map<std::size_t, std::vector<std::uint32_t>> added;
  };

  void
  boxOf(const Triangle& t, double lo[3], double hi[3]) const;
  bool
  boxesMeet(std::uint32_t t, const double qlo[3], const double qhi[3]) const
  {
    const double* l = &box_lo_[3 * std::size_t(t)];
    const double* h = &box_hi_[3 * std::size_t(t)];
    return l[0] <= qhi[0] && h[0] >= qlo[0] && l[1] <= qhi[1] && h[1] >= qlo[1] && l[2] <= qhi[2] &&
           h[2] >= qlo[2];
  }
  void
  storeBox(std::uint32_t id, const Triangle& t);
  /** The finest level where triangle \a id's box meets few cells. */
  std::size_t
  levelOf(std::uint32_t id) const;

  const double* xyz_ = nullptr;
  std::vector<Level> levels_;
  std::vector<double> box_lo_, box_hi_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

} // namespace detail
} // namespace pcl_gamma
