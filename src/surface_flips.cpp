/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "surface_flips.h"

#include "cell_faces.h"
#include "face_sphere.h"
#include "parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>

namespace pcl_gamma
{
namespace detail
{
namespace
{

/** A boundary triangle: face \a index of the solid cell \a cell. */
struct Face
{
  std::uint32_t cell;
  int index;
};

/** A flip of edge (a, b) waiting, with the bending drop it had when queued;
 * \a cell holds the edge (cells never change, only whether they are solid). */
struct Candidate
{
  double drop;
  std::uint32_t a, b, cell;
  bool
  operator<(const Candidate& o) const // std::priority_queue pops the largest
  {
    if (drop != o.drop)
      return drop < o.drop;
    return a != o.a ? a > o.a : b > o.b;
  }
};

/** The ring of cells around an edge, seen by a flip: its two boundary
 * triangles, and the cell that is the whole solid or the whole open side
 * (kNone when both sides have several). */
struct EdgeRing
{
  Face faces[2];
  int transitions = 0;
  std::uint32_t lone = Delaunay3D::kNone;
};

constexpr std::uint32_t kNone = Delaunay3D::kNone;

class Unfolder
{
public:
  Unfolder(const Delaunay3D& dt, std::vector<char>& solid, const FlipOptions& options)
  : dt_(dt)
  , solid_(solid)
  , options_(options)
  {}

  FlipResult
  run()
  {
    // A flip adds or removes a cell with exactly two faces on the boundary
    // (both holding the edge it flips): one pass over the cells finds every
    // candidate without walking an edge ring. The pass only reads, so it is
    // split over threads; the candidates are queued in cell order.
    const unsigned threads = threadCount(options_.threads);
    std::vector<std::vector<Candidate>> found(threads);
    std::vector<std::size_t> counted(threads, 0);
    parallelFor(dt_.numCells(), threads, [&](std::size_t begin, std::size_t end, unsigned t) {
      for (std::size_t cell = begin; cell < end; ++cell) {
        const auto c = static_cast<std::uint32_t>(cell);
        if (dt_.isInfinite(c))
          continue;
        int faces[4], k = 0;
        for (int i = 0; i < 4; ++i)
          if (solid_[dt_.neighbor(c, i)] != solid_[c])
            faces[k++] = i;
        if (solid_[c])
          counted[t] += std::size_t(k);
        if (k != 2)
          continue;
        const int x = faces[0], y = faces[1]; // the edge is the other two vertices
        int e[2], m = 0;
        for (int i = 0; i < 4; ++i)
          if (i != x && i != y)
            e[m++] = i;
        const std::uint32_t a = dt_.vertex(c, e[0]), b = dt_.vertex(c, e[1]);
        Flip f;
        const double drop = gain(a, b, c, f);
        if (drop > 0.0)
          found[t].push_back(Candidate{drop, std::min(a, b), std::max(a, b), c});
      }
    });
    std::size_t triangles = 0;
    for (unsigned t = 0; t < threads; ++t) {
      triangles += counted[t];
      for (const Candidate& e : found[t])
        heap_.push(e);
    }
    found.clear();
    const std::size_t budget = options_.max_flips_per_triangle * triangles;
    while (!heap_.empty() && out_.flips < budget) {
      const Candidate e = heap_.top();
      heap_.pop();
      Flip f;
      const double drop = gain(e.a, e.b, e.cell, f);
      if (!(drop > 0.0))
        continue;
      if (drop < e.drop) { // changed since it was queued: wait for its turn again
        heap_.push(Candidate{drop, e.a, e.b, e.cell});
        continue;
      }
      flip(e.a, e.b, f);
    }
    return out_;
  }

private:
  /** The corners of boundary triangle f, ordered so that its normal points
   * out of the solid. */
  void
  corners(const Face& f, std::uint32_t v[3]) const
  {
    const int* k = kFaceTowards[f.index];
    v[0] = dt_.vertex(f.cell, k[0]);
    v[1] = dt_.vertex(f.cell, k[2]);
    v[2] = dt_.vertex(f.cell, k[1]);
  }

  /** Walks the cells around edge (a, b) from \a cell, which holds it: two
   * walks, one each way round, taking turns, so that their reads from memory
   * overlap. Each cell is seen once and each face between two of them
   * crossed once; the two boundary faces are found in either order (on the
   * solid's 2-manifold boundary an edge has exactly two). */
  EdgeRing
  ring(std::uint32_t a, std::uint32_t b, std::uint32_t cell) const
  {
    EdgeRing r;
    int solid_cells = 0, open_cells = 0;
    std::uint32_t last_solid = kNone, last_open = kNone;
    auto see = [&](std::uint32_t c) {
      (solid_[c] ? solid_cells : open_cells) += 1;
      (solid_[c] ? last_solid : last_open) = c;
    };
    struct Walk
    {
      std::uint32_t cur;
      int k, l; // as in Delaunay3D::stepAroundEdge()
    };
    int k0, l0;
    Delaunay3D::offEdge(dt_.indexOf(cell, a), dt_.indexOf(cell, b), k0, l0);
    Walk w[2] = {{cell, k0, l0}, {cell, l0, k0}};
    see(cell);
    // Crosses one face; false when it comes to the cell the other walk is in.
    auto step = [&](Walk& x, const Walk& other) {
      const std::uint32_t from = x.cur;
      const int k = x.k;
      dt_.stepAroundEdge(x.cur, x.k, x.l); // x.l: the crossed face's index in x.cur
      if (solid_[from] != solid_[x.cur] && r.transitions++ < 2)
        r.faces[r.transitions - 1] = solid_[from] ? Face{from, k} : Face{x.cur, x.l};
      if (x.cur == other.cur)
        return false;
      see(x.cur);
      return true;
    };
    while (step(w[0], w[1]) && step(w[1], w[0])) {
    }
    if (solid_cells == 1)
      r.lone = last_solid;
    else if (open_cells == 1 && !dt_.isInfinite(last_open))
      r.lone = last_open;
    return r;
  }

  /** The unit normal of triangle pqr. Where the cross product would over-
   * or underflow it is taken at unit scale (a power of two: the same bits
   * as unscaled wherever both are in range). */
  void
  normal(std::uint32_t p, std::uint32_t q, std::uint32_t r, double n[3]) const
  {
    const double *a = dt_.point(p), *b = dt_.point(q), *c = dt_.point(r);
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double len = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      n[0] = u[1] * v[2] - u[2] * v[1];
      n[1] = u[2] * v[0] - u[0] * v[2];
      n[2] = u[0] * v[1] - u[1] * v[0];
      len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 1e-140 && len < 1e140)
        break;
      unitScale({u, v});
    }
    for (int i = 0; i < 3; ++i)
      n[i] /= len; // a flat triangle gives NaN, and NaN never flips
  }

  /** The boundary triangle at edge xy (held by \a cell) other than the one
   * whose third corner is \a apex. */
  Face
  across(std::uint32_t x, std::uint32_t y, std::uint32_t cell, std::uint32_t apex) const
  {
    const EdgeRing r = ring(x, y, cell);
    std::uint32_t v[3];
    corners(r.faces[0], v);
    return (v[0] == apex || v[1] == apex || v[2] == apex) ? r.faces[1] : r.faces[0];
  }

  /** 1 - cos of the dihedral angle at edge xy between the triangle of
   * normal \a n on one side and boundary triangle \a f on the other. */
  double
  bend(const Face& f, const double n[3]) const
  {
    std::uint32_t v[3];
    corners(f, v);
    double m[3];
    normal(v[0], v[1], v[2], m);
    return 1.0 - (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]);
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

  /** The flip of edge ab (held by \a cell), when it may flip: the cell abcd
   * it adds or removes, with c and d ordered so that abc and bad are the
   * boundary triangles, oriented outwards. */
  struct Flip
  {
    std::uint32_t cell = kNone, c = kNone, d = kNone;
  };
  Flip
  flipOf(std::uint32_t a, std::uint32_t b, std::uint32_t cell) const
  {
    Flip f;
    const EdgeRing r = ring(a, b, cell);
    if (r.transitions != 2 || r.lone == kNone)
      return f;
    std::uint32_t u[3], w[3];
    corners(r.faces[0], u);
    corners(r.faces[1], w);
    // The triangle holding a->b has c, the other (b->a) has d.
    const bool first_ab =
        (u[0] == a && u[1] == b) || (u[1] == a && u[2] == b) || (u[2] == a && u[0] == b);
    const std::uint32_t* tab = first_ab ? u : w;
    const std::uint32_t* tba = first_ab ? w : u;
    for (int k = 0; k < 3; ++k) {
      if (tab[k] != a && tab[k] != b)
        f.c = tab[k];
      if (tba[k] != a && tba[k] != b)
        f.d = tba[k];
    }
    // cd on the boundary already: the flip would glue two triangles along it.
    const EdgeRing cd = ring(f.c, f.d, r.lone);
    if (cd.transitions != 0)
      return Flip{};
    if (!solid_[r.lone] && options_.forbidden && (*options_.forbidden)[r.lone])
      return Flip{};
    f.cell = r.lone;
    return f;
  }

  /** How much flipping edge ab lowers the bending; 0 when it may not flip.
   * \a f: the flip, when it may. */
  double
  gain(std::uint32_t a, std::uint32_t b, std::uint32_t cell, Flip& f) const
  {
    f = flipOf(a, b, cell);
    if (f.cell == kNone)
      return 0.0;
    const std::uint32_t c = f.c, d = f.d, q = f.cell;
    double nt[3], ns[3], n1[3], n2[3];
    normal(a, b, c, nt);
    normal(b, a, d, ns);
    normal(a, d, c, n1);
    normal(b, c, d, n2);
    // The triangles beyond the four outer edges stay as they are.
    const Face bc = across(b, c, q, a), ca = across(c, a, q, b);
    const Face ad = across(a, d, q, b), db = across(d, b, q, a);
    const double before = 1.0 - (nt[0] * ns[0] + nt[1] * ns[1] + nt[2] * ns[2]) + bend(bc, nt) +
                          bend(ca, nt) + bend(ad, ns) + bend(db, ns);
    const double after = 1.0 - (n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2]) + bend(bc, n2) +
                         bend(ca, n1) + bend(ad, n1) + bend(db, n2);
    const double drop = before - after;
    // Rounding must not let a flip and its reverse both look like drops.
    if (!(drop > 1e-9))
      return 0.0;
    if (drop > options_.longer_edge_gain || shorter(c, d, a, b))
      return drop;
    return 0.0;
  }

  void
  offer(std::uint32_t a, std::uint32_t b, std::uint32_t cell)
  {
    Flip f;
    const double drop = gain(a, b, cell, f);
    if (drop > 0.0)
      heap_.push(Candidate{drop, std::min(a, b), std::max(a, b), cell});
  }

  /** Flips edge ab by \a f (gain() said it may): the cell abcd leaves or
   * joins the solid, and abc, bad give way to adc, bcd. */
  void
  flip(std::uint32_t a, std::uint32_t b, const Flip& f)
  {
    const std::uint32_t c = f.c, d = f.d, q = f.cell;
    if (!solid_[q])
      ++out_.cells_added;
    solid_[q] = solid_[q] ? 0 : 1;
    ++out_.flips;
    // The five edges whose bending changed, and the eight beyond them whose
    // flips look at the new triangles.
    // Each outer edge, and the corner of the new triangle at it (bcd, adc).
    const std::uint32_t outer[4][3] = {{b, c, d}, {c, a, d}, {a, d, c}, {d, b, c}};
    for (const auto& e : outer) {
      offer(e[0], e[1], q);
      const Face g = across(e[0], e[1], q, e[2]);
      std::uint32_t v[3];
      corners(g, v);
      for (int k = 0; k < 3; ++k)
        if (!((v[k] == e[0] || v[k] == e[1]) && (v[(k + 1) % 3] == e[0] || v[(k + 1) % 3] == e[1])))
          offer(v[k], v[(k + 1) % 3], g.cell);
    }
    offer(c, d, q);
  }

  const Delaunay3D& dt_;
  std::vector<char>& solid_;
  const FlipOptions& options_;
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
