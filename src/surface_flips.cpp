/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "surface_flips.h"

#include "cell_faces.h"
#include "face_sphere.h"

#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>

namespace pcl_gamma
{
namespace detail
{
namespace
{

/** A boundary triangle, oriented outwards, and where it is: face \a index of
 * the solid cell \a cell. */
struct Triangle
{
  std::uint32_t v[3];
  std::uint32_t cell;
  int index;
};

/** A flip of edge (a, b) waiting, with the bending drop it had when queued. */
struct Candidate
{
  double drop;
  std::uint32_t a, b;
  bool
  operator<(const Candidate& o) const // std::priority_queue pops the largest
  {
    if (drop != o.drop)
      return drop < o.drop;
    return a != o.a ? a > o.a : b > o.b;
  }
};

std::uint64_t
edgeKey(std::uint32_t a, std::uint32_t b)
{
  return (std::uint64_t(a) << 32) | b;
}

class Unfolder
{
public:
  Unfolder(const Delaunay3D& dt, std::vector<char>& solid, const FlipOptions& options)
  : dt_(dt), solid_(solid), options_(options)
  {}

  FlipResult
  run()
  {
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (solid_[c])
        for (int i = 0; i < 4; ++i)
          if (!solid_[dt_.neighbor(c, i)])
            addTriangle(c, i);
    for (const Triangle& t : triangles_)
      for (int k = 0; k < 3; ++k)
        offer(t.v[k], t.v[(k + 1) % 3]);
    const std::size_t budget = options_.max_flips_per_triangle * triangles_.size();
    while (!heap_.empty() && out_.flips < budget) {
      const Candidate e = heap_.top();
      heap_.pop();
      const double drop = gain(e.a, e.b);
      if (!(drop > 0.0))
        continue;
      if (drop < e.drop) { // changed since it was queued: wait for its turn again
        heap_.push(Candidate{drop, e.a, e.b});
        continue;
      }
      flip(e.a, e.b);
    }
    return out_;
  }

private:
  /** Face i of the solid cell c becomes a boundary triangle. */
  void
  addTriangle(std::uint32_t c, int i, std::uint32_t slot = kNoSlot)
  {
    const int* f = kFaceTowards[i];
    Triangle t{{dt_.vertex(c, f[0]), dt_.vertex(c, f[2]), dt_.vertex(c, f[1])}, c, i};
    if (slot == kNoSlot) {
      slot = static_cast<std::uint32_t>(triangles_.size());
      triangles_.push_back(t);
    }
    else
      triangles_[slot] = t;
    for (int k = 0; k < 3; ++k)
      edges_[edgeKey(t.v[k], t.v[(k + 1) % 3])] = slot;
  }

  void
  eraseTriangle(std::uint32_t slot)
  {
    const Triangle& t = triangles_[slot];
    for (int k = 0; k < 3; ++k)
      edges_.erase(edgeKey(t.v[k], t.v[(k + 1) % 3]));
  }

  /** The triangle holding the directed edge a->b (kNoSlot: none). */
  std::uint32_t
  triangleOf(std::uint32_t a, std::uint32_t b) const
  {
    const auto it = edges_.find(edgeKey(a, b));
    return it == edges_.end() ? kNoSlot : it->second;
  }

  std::uint32_t
  third(std::uint32_t slot, std::uint32_t a, std::uint32_t b) const
  {
    for (const std::uint32_t v : triangles_[slot].v)
      if (v != a && v != b)
        return v;
    return kNoSlot;
  }

  /** The unit normal of triangle pqr, computed at unit scale (a power of
   * two, so its direction is exact up to rounding at any magnitude). */
  void
  normal(std::uint32_t p, std::uint32_t q, std::uint32_t r, double n[3]) const
  {
    const double *a = dt_.point(p), *b = dt_.point(q), *c = dt_.point(r);
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    unitScale({u, v});
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int i = 0; i < 3; ++i)
      n[i] /= len; // a flat triangle gives NaN, and NaN never flips
  }

  /** 1 - cos of the dihedral angle at edge x->y between a triangle with
   * normal \a n holding x->y and the boundary triangle holding y->x. */
  double
  bendAcross(std::uint32_t x, std::uint32_t y, const double n[3]) const
  {
    const std::uint32_t s = triangleOf(y, x);
    double m[3];
    normal(triangles_[s].v[0], triangles_[s].v[1], triangles_[s].v[2], m);
    return 1.0 - (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]);
  }

  /** Is the tetrahedron abcd the cell next to triangle \a slot, on its solid
   * side (removal) or the other (addition)? The cell, or kNoSlot. */
  std::uint32_t
  flipCell(std::uint32_t slot, std::uint32_t d) const
  {
    const Triangle& t = triangles_[slot];
    if (dt_.vertex(t.cell, t.index) == d)
      return t.cell;
    const std::uint32_t out = dt_.neighbor(t.cell, t.index);
    if (!dt_.isInfinite(out) && dt_.vertex(out, dt_.mirrorIndex(t.cell, t.index)) == d)
      return out;
    return kNoSlot;
  }

  /** How much flipping edge ab lowers the bending; 0 when it may not flip. */
  double
  gain(std::uint32_t a, std::uint32_t b) const
  {
    const std::uint32_t t = triangleOf(a, b), s = triangleOf(b, a);
    if (t == kNoSlot || s == kNoSlot)
      return 0.0;
    const std::uint32_t c = third(t, a, b), d = third(s, a, b);
    // cd already an edge: the flip would glue two triangles along it.
    if (c == d || triangleOf(c, d) != kNoSlot || triangleOf(d, c) != kNoSlot ||
        flipCell(t, d) == kNoSlot)
      return 0.0;
    double nt[3], ns[3], n1[3], n2[3];
    normal(a, b, c, nt);
    normal(b, a, d, ns);
    normal(a, d, c, n1);
    normal(b, c, d, n2);
    const double before = 1.0 - (nt[0] * ns[0] + nt[1] * ns[1] + nt[2] * ns[2]) +
                          bendAcross(b, c, nt) + bendAcross(c, a, nt) + bendAcross(a, d, ns) +
                          bendAcross(d, b, ns);
    const double after = 1.0 - (n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) +
                         bendAcross(b, c, n2) + bendAcross(c, a, n1) + bendAcross(a, d, n1) +
                         bendAcross(d, b, n2);
    const double drop = before - after;
    // Rounding must not let a flip and its reverse both look like drops.
    if (!(drop > 1e-9))
      return 0.0;
    if (drop > options_.longer_edge_gain || shorter(c, d, a, b))
      return drop;
    return 0.0;
  }

  /** Is cd shorter than ab? Both at one unit scale, so neither square
   * over- nor underflows. */
  bool
  shorter(std::uint32_t c, std::uint32_t d, std::uint32_t a, std::uint32_t b) const
  {
    const double *pa = dt_.point(a), *pb = dt_.point(b), *pc = dt_.point(c), *pd = dt_.point(d);
    double u[3] = {pd[0] - pc[0], pd[1] - pc[1], pd[2] - pc[2]};
    double v[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    unitScale({u, v});
    return u[0] * u[0] + u[1] * u[1] + u[2] * u[2] < v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  }

  void
  offer(std::uint32_t a, std::uint32_t b)
  {
    if (a > b)
      return; // one entry per undirected edge
    const double drop = gain(a, b);
    if (drop > 0.0)
      heap_.push(Candidate{drop, a, b});
  }

  /** Flips edge ab (gain() said it may): the cell abcd leaves or joins the
   * solid, and abc, bad give way to adc, bcd. */
  void
  flip(std::uint32_t a, std::uint32_t b)
  {
    const std::uint32_t t = triangleOf(a, b), s = triangleOf(b, a);
    const std::uint32_t cell = flipCell(t, third(s, a, b));
    eraseTriangle(t);
    eraseTriangle(s);
    const int ia = dt_.indexOf(cell, a), ib = dt_.indexOf(cell, b);
    if (solid_[cell]) {
      // Removed: its faces opposite a and b turn to their solid neighbours.
      solid_[cell] = 0;
      addTriangle(dt_.neighbor(cell, ia), dt_.mirrorIndex(cell, ia), t);
      addTriangle(dt_.neighbor(cell, ib), dt_.mirrorIndex(cell, ib), s);
    }
    else {
      solid_[cell] = 1;
      addTriangle(cell, ia, t);
      addTriangle(cell, ib, s);
      ++out_.cells_added;
    }
    ++out_.flips;
    // The five edges whose bending changed, and the four beyond them whose
    // flips look at these triangles.
    for (const std::uint32_t slot : {t, s})
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = triangles_[slot].v[k], y = triangles_[slot].v[(k + 1) % 3];
        offer(x, y);
        offer(y, x);
        const std::uint32_t other = triangleOf(y, x);
        for (int j = 0; j < 3; ++j) {
          offer(triangles_[other].v[j], triangles_[other].v[(j + 1) % 3]);
          offer(triangles_[other].v[(j + 1) % 3], triangles_[other].v[j]);
        }
      }
  }

  static constexpr std::uint32_t kNoSlot = 0xffffffffu;

  const Delaunay3D& dt_;
  std::vector<char>& solid_;
  const FlipOptions& options_;
  std::vector<Triangle> triangles_;
  std::unordered_map<std::uint64_t, std::uint32_t> edges_; // directed edge -> triangle
  std::priority_queue<Candidate> heap_;
  FlipResult out_;
};

} // namespace

FlipResult
flipToUnfold(const Delaunay3D& dt, std::vector<char>& solid, const FlipOptions& options)
{
  return Unfolder(dt, solid, options).run();
}

} // namespace detail
} // namespace pcl_gamma
