/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "inflation.h"

#include "face_sphere.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <queue>

namespace pcl_gamma
{
namespace detail
{
namespace
{

struct Candidate
{
  double key; // smallest first: -confidence inside, 2 + confidence outside
  std::uint32_t cell;
  bool
  operator<(const Candidate& o) const
  {
    if (key != o.key)
      return key > o.key;
    return cell > o.cell;
  }
};

class Inflator
{
public:
  Inflator(const Delaunay3D& dt, const CellLabels& labels)
  : dt_(dt)
  , labels_(labels)
  , in_solid_(dt.numPoints(), 0)
  {
    out_.solid.assign(dt.numCells(), 0);
    near_.assign(dt.numCells(), 0);
  }

  Inflation
  run()
  {
    // The seed: the most confident inside cell (any finite cell if none).
    std::uint32_t seed = Delaunay3D::kNone;
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c) {
      if (dt_.isInfinite(c))
        continue;
      if (labels_.inside[c] && (seed == Delaunay3D::kNone || labels_.confidence[c] > labels_.confidence[seed]))
        seed = c;
    }
    if (seed == Delaunay3D::kNone)
      return out_;
    add(seed);
    drain();
    // Vertices still outside: let cells labelled outside fill dents near
    // them too (two solid faces), in widening rings.
    for (int round = 1; round <= kRescueRings && out_.vertices_reached < dt_.numVertices();
         ++round) {
      markNearUnreached(round);
      for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
        if (near_[c] && !out_.solid[c] && !dt_.isInfinite(c))
          heap_.push(Candidate{key(c), c});
      drain();
      ++out_.rescue_rounds;
    }
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (!dt_.isInfinite(c) && labels_.inside[c] && !out_.solid[c])
        ++out_.inside_left_out;
    return out_;
  }

private:
  static constexpr int kRescueRings = 4;

  void
  drain()
  {
    while (!heap_.empty()) {
      const Candidate e = heap_.top();
      heap_.pop();
      if (out_.solid[e.cell])
        continue;
      const int mask = solidFaces(e.cell);
      if (!addable(e.cell, mask))
        continue;
      if (!labels_.inside[e.cell] && __builtin_popcount(mask) != 1 && !near_[e.cell])
        continue; // an outside cell only to reach a vertex, or near one
      add(e.cell);
    }
  }

  /** near_: the cells within \a rings vertex rings of a vertex not in the
   * solid. */
  void
  markNearUnreached(int rings)
  {
    std::vector<char> vertex_near(dt_.numPoints(), 0);
    for (std::uint32_t v = 0; v < dt_.numPoints(); ++v)
      vertex_near[v] = !in_solid_[v] && dt_.representative(v) == v;
    std::fill(near_.begin(), near_.end(), 0);
    for (int r = 0; r < rings; ++r) {
      for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
        for (int i = 0; i < 4; ++i) {
          const std::uint32_t v = dt_.vertex(c, i);
          if (v != Delaunay3D::kInfinite && vertex_near[v])
            near_[c] = 1;
        }
      for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
        if (near_[c])
          for (int i = 0; i < 4; ++i)
            if (dt_.vertex(c, i) != Delaunay3D::kInfinite)
              vertex_near[dt_.vertex(c, i)] = 1;
    }
  }

  double
  key(std::uint32_t c)
  {
    static int mode = std::getenv("INFL_MODE") ? std::atoi(std::getenv("INFL_MODE")) : 0;
    if (!labels_.inside[c])
      return 1e300 + labels_.confidence[c];
    double centre[3];
    const double R = detail::cellCircumsphere(dt_.point(dt_.vertex(c, 0)), dt_.point(dt_.vertex(c, 1)),
                                              dt_.point(dt_.vertex(c, 2)), dt_.point(dt_.vertex(c, 3)), centre);
    if (mode == 0)
      return -double(labels_.confidence[c]);
    if (mode == 1)
      return std::isfinite(R) ? -R : 0.0;
    if (mode == 2)
      return double(counter_++);
    if (mode == 3) {
      if (!have_seed_) {
        have_seed_ = true;
        for (int j = 0; j < 3; ++j) seed_[j] = centre[j];
      }
      double d2 = 0; for (int j = 0; j < 3; ++j) d2 += (centre[j] - seed_[j]) * (centre[j] - seed_[j]);
      return std::isfinite(R) ? d2 - R * R : 1e200;
    }
    return 0.0;
  }
  double counter_ = 0;
  bool have_seed_ = false;
  double seed_[3];

  /** Bit i: the face of c opposite vertex i is on the solid's boundary. */
  int
  solidFaces(std::uint32_t c) const
  {
    int mask = 0;
    for (int i = 0; i < 4; ++i)
      if (out_.solid[dt_.neighbor(c, i)])
        mask |= 1 << i;
    return mask;
  }

  /** The shelling conditions of DESIGN §1.3, seen from the other side: one
   * solid face, the opposite vertex not yet in the solid; two solid faces,
   * the opposite edge not in the solid. */
  bool
  addable(std::uint32_t c, int mask) const
  {
    int faces[4], k = 0;
    for (int i = 0; i < 4; ++i)
      if (mask & (1 << i))
        faces[k++] = i;
    if (k == 1)
      return !in_solid_[dt_.vertex(c, faces[0])];
    if (k == 2)
      return !dt_.anyCellAroundEdge(
          c, faces[0], faces[1], [&](std::uint32_t n) { return out_.solid[n] != 0; });
    return false;
  }

  void
  add(std::uint32_t c)
  {
    out_.solid[c] = 1;
    (labels_.inside[c] ? out_.added_inside : out_.added_outside) += 1;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = dt_.vertex(c, i);
      if (!in_solid_[v]) {
        in_solid_[v] = 1;
        ++out_.vertices_reached;
      }
    }
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = dt_.neighbor(c, i);
      if (!out_.solid[n] && !dt_.isInfinite(n))
        heap_.push(Candidate{key(n), n});
    }
  }

  const Delaunay3D& dt_;
  const CellLabels& labels_;
  std::vector<char> in_solid_; // per point
  std::priority_queue<Candidate> heap_;
  std::vector<char> near_; // per cell: may fill a dent (the rescue rings)
  Inflation out_;
};

} // namespace

Inflation
inflate(const Delaunay3D& dt, const CellLabels& labels)
{
  return Inflator(dt, labels).run();
}

} // namespace detail
} // namespace pcl_gamma
