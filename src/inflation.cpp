/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "inflation.h"

#include "cell_faces.h"
#include "hull_check.h"
#include "parallel.h"
#include "quaternary_heap.h"
#include "vertex_link.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <utility>

namespace pcl_gamma
{
namespace detail
{
namespace
{

constexpr std::uint32_t kInf = Delaunay3D::kInfinite;

/** The order of the growth: cells labelled inside, then outside, then those
 * a line of sight went through. */
enum Tier : std::uint8_t
{
  kInsideTier = 0,
  kOutsideTier = 1,
  kSeenTier = 2
};

/** Smallest first: by tier, then the key, then the cell, packed into two
 * words that compare as integers (no branch to mispredict in the heap's
 * millions of comparisons): the tier in the top 2 bits, then the key's 64
 * bits mapped to an unsigned order, then the cell. 16 bytes. */
struct Candidate
{
  std::uint64_t hi, lo;
  static Candidate
  make(Tier tier, double key, std::uint32_t cell)
  {
    std::uint64_t bits;
    key += 0.0; // -0 and +0 are one key
    std::memcpy(&bits, &key, sizeof bits);
    bits = bits >> 63 ? ~bits : bits | (std::uint64_t(1) << 63); // negative ones descend
    return Candidate{std::uint64_t(tier) << 62 | bits >> 2, (bits & 3u) << 32 | cell};
  }
  std::uint32_t
  cell() const
  {
    return std::uint32_t(lo);
  }
  Tier
  tier() const
  {
    return Tier(hi >> 62);
  }
  bool
  operator<(const Candidate& o) const // the heap pops the largest: the smallest key
  {
    return (hi > o.hi) | ((hi == o.hi) & (lo > o.lo));
  }
};

/** The heap's buckets: the leading \a bits of Candidate::hi (the tier, the
 * key's sign and exponent, then its mantissa's first bits). */
struct CandidateBucket
{
  unsigned bits;
  std::size_t
  operator()(const Candidate& x) const
  {
    return std::size_t(x.hi >> (64 - bits));
  }
};

/** About one bucket for every 8 cells, up to 2^20 (20 bits: the tier's 2,
 * the key's sign and exponent, 12, and 6 of its mantissa, 64 buckets a
 * binade): small inputs do not pay for a million empty heaps. */
unsigned
bucketBits(std::size_t cells)
{
  unsigned bits = 8;
  while (bits < 20 && (std::size_t(8) << bits) < cells)
    ++bits;
  return bits;
}

/** Tries of a left-out set: after each failed one the set closes the pinch
 * at the vertex whose link failed, or gives up that vertex's cells. */
constexpr int kSetAttempts = 64;
/** Rounds of set filling and growth. */
constexpr int kSetRounds = 4;

class Inflator
{
public:
  Inflator(const Delaunay3D& dt, const CellLabels& labels, const InflationOptions& options)
  : dt_(dt)
  , labels_(labels)
  , options_(options)
  , in_solid_(dt.numPoints(), 0)
  , heap_(bucketBits(dt.numCells()), CandidateBucket{bucketBits(dt.numCells())})
  , near_(dt.numCells(), 0)
  , in_set_(dt.numCells(), 0)
  , flags_(dt.numCells(), 0)
  {
    out_.solid.assign(dt.numCells(), 0);
    parallelFor(
        dt.numCells(), threadCount(options.threads), [&](std::size_t b, std::size_t e, unsigned) {
          for (auto c = static_cast<std::uint32_t>(b); c < e; ++c)
            flags_[c] = std::uint8_t((dt.isInfinite(c) ? kInfinite : 0) |
                                     (labels.inside[c] ? kInside : 0) | (isSeen(c) ? kSeen : 0));
        });
  }

  Inflation
  run()
  {
    // The seed: the largest circumsphere among the cells labelled inside
    // (that no line of sight meets).
    // Each range of cells finds its own, the first on a tie; merged in range
    // order, that is the first in cell order.
    const unsigned parts = std::min(threadCount(options_.threads), 8u);
    std::vector<std::uint32_t> seeds(parts, Delaunay3D::kNone);
    auto larger = [&](std::uint32_t c, std::uint32_t than) {
      return than == Delaunay3D::kNone || labels_.radius[c] > labels_.radius[than];
    };
    parallelFor(dt_.numCells(), parts, [&](std::size_t b, std::size_t e, unsigned t) {
      for (auto c = static_cast<std::uint32_t>(b); c < e; ++c)
        if ((flags_[c] & (kInside | kInfinite | kSeen)) == kInside && larger(c, seeds[t]))
          seeds[t] = c;
    });
    std::uint32_t seed = Delaunay3D::kNone;
    for (const std::uint32_t c : seeds)
      if (c != Delaunay3D::kNone && larger(c, seed))
        seed = c;
    if (seed == Delaunay3D::kNone)
      return out_;
    add(seed);
    // The cells labelled inside first, with the sets they leave out; only
    // then cells labelled outside to reach a vertex (one such cell added
    // early can split a left-out set's surroundings into two cones).
    for (const Tier tier : {kInsideTier, kOutsideTier}) {
      tier_allowed_ = tier;
      drain();
      // Each filled set can make more cells addable one at a time, and
      // those new sets.
      for (int round = 0; round < kSetRounds && options_.fill_sets; ++round) {
        const std::size_t before = out_.sets_filled;
        fillLeftOutSets();
        drain();
        if (out_.sets_filled == before)
          break;
      }
    }
    // Vertices still outside: let cells labelled outside fill dents near
    // them too (two solid faces), in widening rings; then, if that was not
    // enough, cells seen through as well (the status counts the lines of
    // sight that cross the mesh).
    for (const Tier tier : {kOutsideTier, kSeenTier}) {
      tier_allowed_ = tier;
      if (tier == kSeenTier && !options_.seen)
        break;
      for (int round = 1; round <= options_.rescue_rings && !allReached() && !out_.cancelled;
           ++round) {
        markNearUnreached(round);
        for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
          if (near_[c] && !out_.solid[c] && !dt_.isInfinite(c))
            offer(c);
        drain();
        ++out_.rescue_rounds;
      }
    }
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (!dt_.isInfinite(c) && labels_.inside[c] && !out_.solid[c])
        ++out_.inside_left_out;
    return out_;
  }

private:
  bool
  allReached() const
  {
    return out_.vertices_reached == dt_.numVertices();
  }

  /** Inside: the largest circumsphere first (deep cells before the slivers
   * at the surface, so the front reaches the surface everywhere at about the
   * same time and rarely closes on itself). Outside: the smallest first. */
  void
  offer(std::uint32_t c)
  {
    if (flags_[c] & kQueued)
      return; // its key never changes: one entry is enough
    flags_[c] |= kQueued;
    const Tier tier = (flags_[c] & kSeen)      ? kSeenTier
                      : !(flags_[c] & kInside) ? kOutsideTier
                                               : kInsideTier;
    double key = tier != kInsideTier ? labels_.radius[c] : -labels_.radius[c];
    if (tier == kSeenTier && options_.lines_per_cell)
      key = double((*options_.lines_per_cell)[c]);
    heap_.push(Candidate::make(tier, key, c));
  }

  bool
  isSeen(std::uint32_t c) const
  {
    return options_.seen && (*options_.seen)[c];
  }

  void
  drain()
  {
    while (!heap_.empty() && !out_.cancelled) {
      const Candidate top = heap_.top();
      const std::uint32_t cell = top.cell();
      const Tier tier = top.tier();
      if (tier > tier_allowed_)
        return; // the heap pops by tier: none of the allowed ones is left
      heap_.pop();
      flags_[cell] &= std::uint8_t(~kQueued);
      if (out_.solid[cell])
        continue;
      const int mask = solidFaces(cell);
      // The cheap test first: addable() may walk around an edge.
      if (tier != kInsideTier && __builtin_popcount(mask) != 1 && !near_[cell])
        continue; // an outside cell only to reach a vertex, or near one
      if (!addable(cell, mask))
        continue;
      add(cell);
    }
  }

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
   * the opposite edge not in the solid. Never three or four: that would
   * bury a vertex. */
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
      return !dt_.anyCellAroundEdgeBothWays(
          c, faces[0], faces[1], [&](std::uint32_t n) { return out_.solid[n] != 0; });
    return false;
  }

  void
  add(std::uint32_t c)
  {
    if ((++added_ & 4095u) == 0 && options_.progress &&
        !options_.progress(double(out_.vertices_reached) / double(dt_.numVertices())))
      out_.cancelled = true;
    out_.solid[c] = 1;
    (flags_[c] & kInside ? out_.added_inside : out_.added_outside) += 1;
    out_.added_seen += flags_[c] & kSeen ? 1 : 0;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t v = dt_.vertex(c, i);
      if (!in_solid_[v]) {
        in_solid_[v] = 1;
        ++out_.vertices_reached;
      }
    }
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = dt_.neighbor(c, i);
      if (!out_.solid[n] && !(flags_[n] & kInfinite))
        offer(n);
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
          if (v != kInf && vertex_near[v])
            near_[c] = 1;
        }
      for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
        if (near_[c])
          for (int i = 0; i < 4; ++i)
            if (dt_.vertex(c, i) != kInf)
              vertex_near[dt_.vertex(c, i)] = 1;
    }
  }

  void
  fillLeftOutSets();
  bool
  trySet(std::vector<std::uint32_t>& set);
  /** With the solid as it is now: is the boundary around v one cycle? */
  bool
  linkIsOneCycle(std::uint32_t v, std::uint32_t start) const
  {
    return detail::linkIsOneCycle(
        dt_, v, start, [&](std::uint32_t c) { return out_.solid[c] != 0; });
  }
  /** The cells around v, from \a start across the faces that hold v; with
   * \a only_open, only those not in the solid, found through each other. */
  std::vector<std::uint32_t>
  starOf(std::uint32_t v, std::uint32_t start, bool only_open = false) const
  {
    return detail::starOf(
        dt_, v, start, [&](std::uint32_t c) { return !only_open || !out_.solid[c]; });
  }
  bool
  closePinch(std::uint32_t v, std::uint32_t start, std::vector<std::uint32_t>& set);
  std::pair<bool, bool>
  edgeOnBoundary(std::uint32_t c, int i, int j) const;
  bool
  eulerUnchanged(const std::vector<std::uint32_t>& set) const;
  bool
  boundaryIsSphere(const std::vector<std::uint32_t>& set) const;
  /** Solid before the set on trial was made solid. */
  bool
  wasSolid(std::uint32_t c) const
  {
    return out_.solid[c] && !in_set_[c];
  }

  const Delaunay3D& dt_;
  const CellLabels& labels_;
  const InflationOptions& options_;
  std::vector<char> in_solid_; // per point
  BucketedHeap<Candidate, CandidateBucket> heap_;
  std::vector<char> near_;   // per cell: may fill a dent (the rescue rings)
  std::vector<char> in_set_; // per cell: in the set on trial
  // Per cell, what the growth asks of each cell it meets, in one byte
  // where there were three arrays and a look at the cell's vertices.
  enum : std::uint8_t
  {
    kQueued = 1,   // in the heap
    kInside = 2,   // labelled inside
    kSeen = 4,     // a line of sight goes through it
    kInfinite = 8, // has the vertex at infinity
  };
  std::vector<std::uint8_t> flags_;
  std::size_t added_ = 0;
  Tier tier_allowed_ = kSeenTier; // the last tier drain() may add
  Inflation out_;
};

/** Is the edge (vertex(c,i), vertex(c,j)) on the boundary, before and after
 * the set on trial was made solid: are there solid and non-solid cells
 * around it? One walk around the edge for both. */
std::pair<bool, bool>
Inflator::edgeOnBoundary(std::uint32_t c, int i, int j) const
{
  bool solid[2] = {false, false}, other[2] = {false, false}; // [before, after]
  dt_.anyCellAroundEdgeBothWays(c, i, j, [&](std::uint32_t n) {
    (wasSolid(n) ? solid[0] : other[0]) = true;
    (out_.solid[n] ? solid[1] : other[1]) = true;
    return solid[0] && other[0] && solid[1] && other[1];
  });
  return {solid[0] && other[0], solid[1] && other[1]};
}

/** The set on trial has just been made solid. Does the boundary's Euler
 * characteristic stay as it was? */
bool
Inflator::eulerUnchanged(const std::vector<std::uint32_t>& set) const
{
  long delta = 0;
  // Faces: each face of a set cell, counted from its smaller-id side when
  // both sides are in the set.
  for (const std::uint32_t c : set)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = dt_.neighbor(c, i);
      if (in_set_[n] && n < c)
        continue;
      const bool before = wasSolid(c) != wasSolid(n);
      const bool after = out_.solid[c] != out_.solid[n];
      delta += long(after) - long(before);
    }
  // Edges, once each: sorted by their vertices, the first of each run.
  struct Edge
  {
    std::uint32_t a, b, cell;
    int i, j;
  };
  std::vector<Edge> edges;
  for (const std::uint32_t c : set)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const std::uint32_t a = dt_.vertex(c, i), b = dt_.vertex(c, j);
        edges.push_back(Edge{std::min(a, b), std::max(a, b), c, i, j});
      }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (k > 0 && edges[k].a == edges[k - 1].a && edges[k].b == edges[k - 1].b)
      continue;
    const std::pair<bool, bool> on = edgeOnBoundary(edges[k].cell, edges[k].i, edges[k].j);
    delta -= long(on.second) - long(on.first);
  }
  // Vertices: the set's vertices are all on the boundary after (their links
  // were checked); before, those in the solid were.
  std::vector<std::uint32_t> vertices;
  for (const std::uint32_t c : set)
    for (int i = 0; i < 4; ++i)
      vertices.push_back(dt_.vertex(c, i));
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (const std::uint32_t v : vertices)
    delta += in_solid_[v] ? 0 : 1;
  return delta == 0;
}

/** Is the solid's boundary one closed sphere, with the set on trial solid?
 * After a set is added, one cycle at every vertex and an unchanged Euler
 * characteristic cannot tell a sphere from a sphere and a torus (a set
 * closing a pinch can wrap a tunnel). Where the set met the solid in a disc
 * and shows a disc instead, a disc of the sphere was replaced by a disc:
 * still a sphere, known from the set alone. Otherwise the whole boundary is
 * checked (linear in the solid: on millions of cells, checking every set
 * whole made the inflation quadratic). */
bool
Inflator::boundaryIsSphere(const std::vector<std::uint32_t>& set) const
{
  std::vector<std::array<std::uint32_t, 3>> met, shown;
  for (const std::uint32_t c : set)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = dt_.neighbor(c, i);
      if (in_set_[n])
        continue;
      const int* f = kFaceTowards[i];
      (wasSolid(n) ? met : shown)
          .push_back({dt_.vertex(c, f[0]), dt_.vertex(c, f[2]), dt_.vertex(c, f[1])});
    }
  if (isDisc(met) && isDisc(shown))
    return true;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
    if (out_.solid[c])
      for (int i = 0; i < 4; ++i)
        if (!out_.solid[dt_.neighbor(c, i)]) {
          const int* f = kFaceTowards[i];
          triangles.push_back({dt_.vertex(c, f[0]), dt_.vertex(c, f[2]), dt_.vertex(c, f[1])});
        }
  return isClosedSphere(triangles, nullptr);
}

/** With the set on trial solid: if the cells around v not in the solid fall
 * into two or more cones (v pinched), put every cone but one into \a set —
 * not the one that holds an infinite cell, else not the largest — and say
 * so. Nothing to close (one cone, or v buried): false. */
bool
Inflator::closePinch(std::uint32_t v, std::uint32_t start, std::vector<std::uint32_t>& set)
{
  std::vector<std::vector<std::uint32_t>> cones;
  std::vector<std::uint32_t> seen;
  for (const std::uint32_t c : starOf(v, start)) {
    if (out_.solid[c] || std::find(seen.begin(), seen.end(), c) != seen.end())
      continue;
    cones.push_back(starOf(v, c, true));
    seen.insert(seen.end(), cones.back().begin(), cones.back().end());
  }
  if (cones.size() < 2)
    return false;
  std::size_t keep = 0;
  for (std::size_t k = 0; k < cones.size(); ++k) {
    const bool infinite = std::any_of(
        cones[k].begin(), cones[k].end(), [&](std::uint32_t c) { return dt_.isInfinite(c); });
    if (infinite) {
      keep = k;
      break;
    }
    if (cones[k].size() > cones[keep].size())
      keep = k;
  }
  for (std::size_t k = 0; k < cones.size(); ++k) {
    if (k == keep)
      continue;
    for (const std::uint32_t c : cones[k]) {
      if (dt_.isInfinite(c) || isSeen(c))
        return false; // two cones open to infinity (v would be buried on one side), or a
                      // line of sight through one
      set.push_back(c);
      out_.solid[c] = 1;
      in_set_[c] = 1;
    }
  }
  ++out_.pinches_closed;
  return true;
}

/** Can \a set be added at once (every vertex's link one cycle, the Euler
 * characteristic unchanged)? Tentatively solid while it is checked; in_set_
 * tells what was solid before. Where a vertex's link fails, its cells leave
 * the set and the rest is tried again. */
bool
Inflator::trySet(std::vector<std::uint32_t>& set)
{
  bool ok = false;
  for (int attempt = 0; attempt < kSetAttempts && !set.empty() && !ok; ++attempt) {
    for (const std::uint32_t c : set) {
      out_.solid[c] = 1;
      in_set_[c] = 1;
    }
    std::uint32_t failed = kInf, where = kInf;
    for (std::size_t k = 0; k < set.size() && failed == kInf; ++k)
      for (int i = 0; i < 4 && failed == kInf; ++i)
        if (!linkIsOneCycle(dt_.vertex(set[k], i), set[k])) {
          failed = dt_.vertex(set[k], i);
          where = set[k];
        }
    ok = failed == kInf && eulerUnchanged(set) && boundaryIsSphere(set);
    // A pinch at the failed vertex is closed by taking in all but one of the
    // open cones around it; else the set gives up the vertex's cells.
    const bool closed = failed != kInf && options_.close_pinches && closePinch(failed, where, set);
    for (const std::uint32_t c : set) {
      out_.solid[c] = 0;
      in_set_[c] = 0;
    }
    if (failed == kInf)
      break; // the Euler characteristic changed: a smaller set would not mend that
    if (closed)
      continue;
    set.erase(std::remove_if(set.begin(),
                             set.end(),
                             [&](std::uint32_t c) { return dt_.indexOf(c, failed) >= 0; }),
              set.end());
  }
  return ok;
}

/** DESIGN §1.2b, "carve as a set" from the inside: each connected group of
 * cells labelled inside that the growth left out (one cell would pinch the
 * surface, the group together need not) is added at once when the boundary
 * stays a closed 2-manifold of the same Euler characteristic with every
 * vertex on it. */
void
Inflator::fillLeftOutSets()
{
  const std::size_t nc = dt_.numCells();
  std::vector<char> grouped(nc, 0);
  std::vector<std::uint32_t> set, stack;
  for (std::uint32_t s = 0; s < nc; ++s) {
    if (grouped[s] || out_.solid[s] || !labels_.inside[s] || dt_.isInfinite(s) || isSeen(s) ||
        solidFaces(s) == 0)
      continue;
    set.assign(1, s);
    stack.assign(1, s);
    grouped[s] = 1;
    while (!stack.empty() && set.size() <= options_.max_set_cells) {
      const std::uint32_t c = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t n = dt_.neighbor(c, i);
        if (grouped[n] || out_.solid[n] || !labels_.inside[n] || dt_.isInfinite(n) || isSeen(n))
          continue;
        grouped[n] = 1;
        set.push_back(n);
        stack.push_back(n);
      }
    }
    if (set.size() > options_.max_set_cells)
      continue;
    const bool ok = trySet(set);
    if (!ok)
      continue;
    for (const std::uint32_t c : set)
      add(c);
    ++out_.sets_filled;
  }
}

} // namespace

Inflation
inflate(const Delaunay3D& dt, const CellLabels& labels, const InflationOptions& options)
{
  return Inflator(dt, labels, options).run();
}

} // namespace detail
} // namespace pcl_gamma
