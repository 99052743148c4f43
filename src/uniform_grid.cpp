/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "uniform_grid.h"

namespace pcl_gamma
{
namespace detail
{

void
GridGeometry::init(const double lo[3], const double hi[3], std::size_t target_cells)
{
  double ext[3], maxext = 0.0;
  for (int k = 0; k < 3; ++k) {
    lo_[k] = lo[k];
    ext[k] = hi[k] - lo[k];
    maxext = std::max(maxext, ext[k]);
  }
  inv_size_ = 1.0;
  dim_[0] = dim_[1] = dim_[2] = 1;
  if (!(maxext > 0.0) || !std::isfinite(maxext))
    return;
  // Relative extents, so that nothing over- or underflows at any scale; flat
  // extents count as a tenth of the largest so that a planar set still gets
  // a sensible cell size.
  double rel_volume = 1.0;
  for (int k = 0; k < 3; ++k)
    rel_volume *= std::max(ext[k] / maxext, 0.1);
  const double size =
      maxext * std::cbrt(rel_volume / double(std::max<std::size_t>(target_cells, 1)));
  const double inv = 1.0 / size;
  if (!(size > 0.0) || !std::isfinite(inv))
    return; // a subnormal extent: one cell
  inv_size_ = inv;
  for (int k = 0; k < 3; ++k)
    dim_[k] = int(std::min(std::max(std::ceil(ext[k] / size), 1.0), 2048.0));
}

void
PointGrid::build(const double* xyz, const std::vector<std::uint32_t>& ids)
{
  double* lo = lo_;
  double* hi = hi_;
  for (int k = 0; k < 3; ++k) {
    lo[k] = HUGE_VAL;
    hi[k] = -HUGE_VAL;
  }
  for (const std::uint32_t v : ids)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], xyz[3 * std::size_t(v) + k]);
      hi[k] = std::max(hi[k], xyz[3 * std::size_t(v) + k]);
    }
  grid_.init(lo, hi, std::max<std::size_t>(ids.size() / 2, 1));
  start_.assign(grid_.numCells() + 1, 0);
  for (const std::uint32_t v : ids)
    ++start_[grid_.cellOf(xyz + 3 * std::size_t(v)) + 1];
  for (std::size_t i = 1; i < start_.size(); ++i)
    start_[i] += start_[i - 1];
  ids_.resize(ids.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const std::uint32_t v : ids)
    ids_[fill[grid_.cellOf(xyz + 3 * std::size_t(v))]++] = v;
  xyz_.resize(3 * ids_.size());
  for (std::size_t n = 0; n < ids_.size(); ++n)
    for (int k = 0; k < 3; ++k)
      xyz_[3 * n + k] = xyz[3 * std::size_t(ids_[n]) + k];
}

void
TriangleGrid::boxOf(const Triangle& t, double lo[3], double hi[3]) const
{
  for (int k = 0; k < 3; ++k) {
    lo[k] = hi[k] = xyz_[3 * std::size_t(t[0]) + k];
    for (int i = 1; i < 3; ++i) {
      lo[k] = std::min(lo[k], xyz_[3 * std::size_t(t[i]) + k]);
      hi[k] = std::max(hi[k], xyz_[3 * std::size_t(t[i]) + k]);
    }
  }
}

void
TriangleGrid::storeBox(std::uint32_t id, const Triangle& t)
{
  if (box_lo_.size() < 3 * (std::size_t(id) + 1)) {
    box_lo_.resize(3 * (std::size_t(id) + 1));
    box_hi_.resize(3 * (std::size_t(id) + 1));
  }
  boxOf(t, &box_lo_[3 * std::size_t(id)], &box_hi_[3 * std::size_t(id)]);
}

std::size_t
TriangleGrid::levelOf(std::uint32_t id) const
{
  const double* l = &box_lo_[3 * std::size_t(id)];
  const double* h = &box_hi_[3 * std::size_t(id)];
  for (std::size_t k = 0; k + 1 < levels_.size(); ++k)
    if (levels_[k].grid.countCells(l, h) <= kMaxCellsPerTriangle)
      return k;
  return levels_.size() - 1; // the coarsest level, whatever it takes
}

void
TriangleGrid::build(const double* xyz,
                    const double lo[3],
                    const double hi[3],
                    const std::vector<Triangle>& triangles)
{
  xyz_ = xyz;
  levels_.clear();
  for (std::size_t cells = std::max<std::size_t>(triangles.size() / 2, 1);; cells /= 8) {
    levels_.emplace_back();
    levels_.back().grid.init(lo, hi, std::max<std::size_t>(cells, 1));
    if (levels_.back().grid.numCells() <= 1 || cells <= 1)
      break;
  }
  box_lo_.resize(3 * triangles.size());
  box_hi_.resize(3 * triangles.size());
  std::vector<std::uint8_t> level_of(triangles.size());
  for (Level& level : levels_)
    level.start.assign(level.grid.numCells() + 1, 0);
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    storeBox(t, triangles[t]);
    level_of[t] = std::uint8_t(levelOf(t));
    Level& level = levels_[level_of[t]];
    level.grid.forEachCell(&box_lo_[3 * std::size_t(t)],
                           &box_hi_[3 * std::size_t(t)],
                           [&](std::size_t cell) { ++level.start[cell + 1]; });
  }
  std::vector<std::vector<std::uint32_t>> fill(levels_.size());
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& level = levels_[k];
    for (std::size_t i = 1; i < level.start.size(); ++i)
      level.start[i] += level.start[i - 1];
    level.ids.resize(level.start.back());
    fill[k].assign(level.start.begin(), level.start.end() - 1);
  }
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    Level& level = levels_[level_of[t]];
    std::vector<std::uint32_t>& f = fill[level_of[t]];
    level.grid.forEachCell(&box_lo_[3 * std::size_t(t)],
                           &box_hi_[3 * std::size_t(t)],
                           [&](std::size_t cell) { level.ids[f[cell]++] = t; });
  }
}

void
TriangleGrid::add(std::uint32_t id, const Triangle& t)
{
  storeBox(id, t);
  Level& level = levels_[levelOf(id)];
  level.grid.forEachCell(&box_lo_[3 * std::size_t(id)],
                         &box_hi_[3 * std::size_t(id)],
                         [&](std::size_t cell) { level.added[cell].push_back(id); });
}

} // namespace detail
} // namespace pcl_gamma
