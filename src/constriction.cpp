/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The constriction on the Delaunay tetrahedrization (DESIGN §1.3, §1.4, §1.6):
// hull bookkeeping, removability, and the greedy loop over a heap of
// removable hull cells with lazy invalidation.

#include "cell_faces.h"
#include "constraint_faces.h"
#include "face_sphere.h"
#include "hull_check.h"
#include "quaternary_heap.h"
#include "signed_volume.h"
#include "vertex_link.h"

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>

namespace pcl_gamma
{
namespace
{

constexpr std::uint32_t kInf = Delaunay3D::kInfinite;

using detail::kFaceTowards;

/** A removable hull cell waiting in the heap (16 bytes: four fit in a cache
 * line, which is what a 4-ary heap reads per level). */
struct HeapEntry
{
  double key;
  std::uint32_t cell;
  std::uint32_t stamp;
};

/**
 * The removal order: the smallest key first; equal keys are ordered by the
 * cells' sorted vertex ids (DESIGN §1.2), so the result does not depend on
 * how cells happen to be numbered. As QuaternaryHeap's Compare: true when
 * \a x comes after \a y.
 */
struct Later
{
  const Delaunay3D* dt;
  bool
  operator()(const HeapEntry& x, const HeapEntry& y) const
  {
    if (x.key != y.key)
      return y.key < x.key;
    if (x.cell == y.cell)
      return false;
    std::uint32_t vx[4], vy[4];
    for (int i = 0; i < 4; ++i) {
      vx[i] = dt->vertex(x.cell, i);
      vy[i] = dt->vertex(y.cell, i);
    }
    std::sort(vx, vx + 4);
    std::sort(vy, vy + 4);
    return std::lexicographical_compare(vy, vy + 4, vx, vx + 4);
  }
};

/** Millions of entries do not fit in cache: four children per node halve
 * the levels of a binary heap and read one cache line per level. */
using CellHeap = detail::QuaternaryHeap<HeapEntry, Later>;

class Constrictor
{
public:
  Constrictor(const Delaunay3D& dt, const ConstrictionOptions& options)
  : dt_(dt)
  , options_(options)
  , state_(dt.numCells())
  , on_hull_(dt.numPoints(), 0)
  , heap_(Later{&dt})
  , kept_(options.kept_faces)
  {}

  ConstrictionResult
  run();

private:
  /** Bit i set when the face opposite vertex i of \a c is on the hull. */
  unsigned
  hullFaces(std::uint32_t c) const
  {
    return state_[c].hull_faces;
  }

  /** Mark c removed; its present neighbours gain a hull face. Kept per cell
   * so that the greedy loop, which jumps all over the surface, reads one
   * byte instead of four neighbours' cells. */
  void
  markRemoved(std::uint32_t c)
  {
    state_[c].removed = 1;
    for (int i = 0; i < 4; ++i)
      state_[dt_.neighbor(c, i)].hull_faces |= std::uint8_t(1u << dt_.mirrorIndex(c, i));
  }

  /** Is edge (vertex(c,i), vertex(c,j)) on the hull, i.e. does a removed cell
   * contain it? */
  bool
  edgeOnHull(std::uint32_t c, int i, int j) const
  {
    return dt_.anyCellAroundEdgeBothWays(
        c, i, j, [&](std::uint32_t n) { return state_[n].removed != 0; });
  }

  /** The key of face i of c under the selection rule (w.r.t. the opposite
   * vertex). */
  double
  faceKey(std::uint32_t c, int i) const
  {
    const int* f = kFaceTowards[i];
    const std::uint32_t a = dt_.vertex(c, f[0]), b = dt_.vertex(c, f[1]), d = dt_.vertex(c, f[2]);
    return options_.key.face(
        dt_.point(a), dt_.point(b), dt_.point(d), dt_.point(dt_.vertex(c, i)), a, b, d);
  }

  /** Area of the face of c opposite vertex i, computed at unit scale (a
   * power of two, exact) so that it neither over- nor underflows. */
  double
  faceArea(std::uint32_t c, int i) const
  {
    const int* f = kFaceTowards[i];
    const double* a = dt_.point(dt_.vertex(c, f[0]));
    const double* b = dt_.point(dt_.vertex(c, f[1]));
    const double* d = dt_.point(dt_.vertex(c, f[2]));
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const int k = detail::unitScale({u, v});
    const double w[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    return std::ldexp(0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), 2 * k);
  }

  /** DESIGN §1.2b, refinement: how much removing the two-face cell c (hull
   * faces \a mask) changes the surface area; the new faces are the other two. */
  double
  areaChange(std::uint32_t c, unsigned mask) const
  {
    double change = 0.0;
    for (int i = 0; i < 4; ++i)
      change += (mask & (1u << i)) ? -faceArea(c, i) : faceArea(c, i);
    return change;
  }

  /** DESIGN §1.2, §1.2b: the key of a cell whose hull faces are \a mask
   * (one or two faces), combined as the rule says (the refinement keys by
   * areaChange() instead, in push()). */
  double
  removalKey(std::uint32_t c, unsigned mask) const
  {
    double key = 0.0;
    bool first = true;
    for (int i = 0; i < 4; ++i)
      if (mask & (1u << i)) {
        key = first ? faceKey(c, i) : options_.key.combine(key, faceKey(c, i));
        first = false;
      }
    return key;
  }

  /** Seen through by a line of sight: removed before any other cell. */
  bool
  seen(std::uint32_t c) const
  {
    return options_.seen && (*options_.seen)[c];
  }
  static constexpr double kSeenKey = -std::numeric_limits<double>::infinity();

  /** DESIGN §1.3: may the present cell c, with hull faces \a mask, be
   * removed? */
  bool
  isRemovable(std::uint32_t c, unsigned mask) const;
  /** Is the face of c opposite vertex i one of options.kept_faces? */
  bool
  isKeptFace(std::uint32_t c, int i) const;

  void
  markOnHull(std::uint32_t v)
  {
    if (!on_hull_[v]) {
      on_hull_[v] = 1;
      ++hull_vertices_;
    }
  }

  /** The hull faces of the present cell c, oriented outwards (the reverse of
   * each face's orientation towards its opposite vertex); with \a in_set,
   * as if the cells flagged there were removed too. */
  template <class Out>
  void
  hullTrianglesOf(std::uint32_t c, Out& out, const std::vector<char>* in_set = nullptr) const
  {
    for (int i = 0; i < 4; ++i)
      if (state_[dt_.neighbor(c, i)].removed || (in_set && (*in_set)[dt_.neighbor(c, i)])) {
        const int* f = kFaceTowards[i];
        out.push_back({dt_.vertex(c, f[0]), dt_.vertex(c, f[2]), dt_.vertex(c, f[1])});
      }
  }

  /** Reports progress; true when the callback asks to stop. */
  bool
  cancelled(ConstrictionResult& result) const
  {
    if (!options_.progress ||
        options_.progress("constriction", double(hull_vertices_) / double(dt_.numVertices())))
      return false;
    result.status = ConstrictionResult::Status::Cancelled;
    result.message = "cancelled by the progress callback";
    return true;
  }

  void
  push(std::uint32_t c);
  void
  remove(std::uint32_t c, unsigned mask);
  bool
  drain(ConstrictionResult& result, bool& completed, std::size_t& steps);
  void
  carveLabelledSets();
  void
  carveSeenSets();
  void
  carveGroups(const std::vector<char>& outside, const std::vector<double>& rank);
  bool
  removableAsSet(std::vector<std::uint32_t>& set, std::vector<char>& in_set) const;
  bool
  linkIsOneCycle(std::uint32_t v, std::uint32_t start, const std::vector<char>& in_set) const;
  bool
  surfaceIsSphere(const std::vector<char>& in_set) const;
  double
  circumradius(std::uint32_t c) const;
  bool
  hullIsSphere(std::string* why) const;
  void
  fillResult(ConstrictionResult& result) const;

  const Delaunay3D& dt_;
  const ConstrictionOptions& options_;
  /** Per cell, together so that one cache line holds all of it: the greedy
   * loop jumps all over the surface, and each look-up is a likely miss. */
  struct CellState
  {
    std::uint32_t stamp = 0;     ///< bumped when the hull faces change (stale heap entries)
    std::uint8_t hull_faces = 0; ///< bit i: the face opposite vertex i is on the hull
    std::uint8_t removed = 0;    ///< outside the solid (infinite cells from the start)
  };
  std::vector<CellState> state_;
  std::vector<char> on_hull_; // per point
  std::size_t hull_vertices_ = 0;
  CellHeap heap_;
  detail::UnorderedFaces<3> kept_; // ConstrictionOptions::kept_faces
  std::size_t one_face_ = 0, two_face_ = 0, continuation_ = 0, refined_ = 0;
  std::size_t carved_sets_ = 0, carved_cells_ = 0;
  bool refining_ = false; ///< the heap holds area changes (DESIGN §1.2b)
};

bool
Constrictor::isKeptFace(std::uint32_t c, int i) const
{
  std::array<std::uint32_t, 3> f;
  int m = 0;
  for (int j = 0; j < 4; ++j)
    if (j != i)
      f[m++] = dt_.vertex(c, j);
  return kept_.contains(f);
}

bool
Constrictor::isRemovable(std::uint32_t c, unsigned mask) const
{
  int faces[4], k = 0;
  for (int i = 0; i < 4; ++i)
    if (mask & (1u << i))
      faces[k++] = i;
  // DESIGN §1.5: the removal would take a kept face off the hull.
  for (int j = 0; j < k && !kept_.empty(); ++j)
    if (isKeptFace(c, faces[j]))
      return false;
  if (k == 1) // one hull face abc: only if the opposite vertex d is not on the hull yet
    return !on_hull_[dt_.vertex(c, faces[0])];
  if (k == 2) // hull faces abc and abd: only if the opposite edge cd is not on the hull
    return !edgeOnHull(c, faces[0], faces[1]);
  return false; // three or four hull faces: never
}

void
Constrictor::push(std::uint32_t c)
{
  if (state_[c].removed)
    return;
  // The two-face test walks the ring of cells around an edge: a chain of
  // cache misses on big inputs. It is left to the pop (which must check
  // removability anyway), so a cell offered several times walks once.
  const unsigned mask = hullFaces(c);
  const int k = __builtin_popcount(mask);
  if (refining_) {
    // Only a removal that lowers the area is a refinement (DESIGN §1.2b).
    const double change = k == 2 ? areaChange(c, mask) : 0.0;
    if (change < 0.0)
      heap_.push(HeapEntry{change, c, state_[c].stamp});
    return;
  }
  if (k == 2 || (k == 1 && isRemovable(c, mask)))
    heap_.push(HeapEntry{seen(c) ? kSeenKey : removalKey(c, mask), c, state_[c].stamp});
}

void
Constrictor::remove(std::uint32_t c, unsigned mask)
{
  markRemoved(c);
  for (int i = 0; i < 4; ++i)
    markOnHull(dt_.vertex(c, i));
  // The neighbours' hull faces changed: their old heap entries are stale.
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t n = dt_.neighbor(c, i);
    if (!state_[n].removed) {
      ++state_[n].stamp;
      push(n);
    }
  }
  // A two-face removal takes the shared edge ab off the hull, which can make
  // cells around ab removable (their opposite edge was ab): offer them again.
  if (__builtin_popcount(mask) == 2) {
    int rest[2], m = 0;
    for (int i = 0; i < 4; ++i)
      if (!(mask & (1u << i)))
        rest[m++] = i;
    dt_.anyCellAroundEdge(c, rest[0], rest[1], [&](std::uint32_t n) {
      if (!state_[n].removed) {
        ++state_[n].stamp;
        push(n);
      }
      return false;
    });
  }
}

bool
Constrictor::hullIsSphere(std::string* why) const
{
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
    if (!state_[c].removed)
      hullTrianglesOf(c, triangles);
  return detail::isClosedSphere(triangles, why);
}

ConstrictionResult
Constrictor::run()
{
  ConstrictionResult result;
  if (!dt_.status().ok()) {
    result.status = ConstrictionResult::Status::Invalid;
    result.message = "the tetrahedrization was not built: " + dt_.status().message;
    return result;
  }
  if (options_.initial_solid) {
    // A given solid: every other cell is outside; a vertex is on the hull
    // when it is in both.
    const std::vector<char>& solid = *options_.initial_solid;
    std::vector<char> in_solid(dt_.numPoints(), 0), outside(dt_.numPoints(), 0);
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c) {
      if (!solid[c])
        markRemoved(c);
      for (int i = 0; i < 4; ++i)
        if (dt_.vertex(c, i) != kInf)
          (solid[c] ? in_solid : outside)[dt_.vertex(c, i)] = 1;
    }
    for (std::uint32_t v = 0; v < dt_.numPoints(); ++v)
      if (in_solid[v] && outside[v])
        markOnHull(v);
    // Every vertex on the hull already, no continuation and no lines of
    // sight: the drain would stop at its first entry, so none is made (a
    // key for each of millions of hull cells).
    const bool carving_ends_here =
        hull_vertices_ == dt_.numVertices() && !options_.seen &&
        !(options_.continuation_threshold > -std::numeric_limits<double>::infinity());
    if (!carving_ends_here)
      for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
        if (solid[c] && hullFaces(c))
          push(c);
  }
  else {
    // The convex hull: infinite cells are outside from the start.
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (dt_.isInfinite(c)) {
        markRemoved(c);
        std::uint32_t t[3];
        dt_.hullTriangle(c, t);
        for (const std::uint32_t v : t)
          markOnHull(v);
      }
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (dt_.isInfinite(c))
        push(dt_.neighbor(c, dt_.infiniteIndex(c)));
  }

  std::size_t steps = 0;
  bool completed = hull_vertices_ == dt_.numVertices();
  if (!drain(result, completed, steps))
    return result;
  // Issue 11: cells seen through that one-cell steps could not remove go
  // as sets, and then any that became removable one at a time.
  if (completed && options_.seen) {
    carveSeenSets();
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (!state_[c].removed && seen(c) && hullFaces(c))
        push(c);
    if (!drain(result, completed, steps))
      return result;
  }
  // DESIGN §1.2b: once every vertex is on the hull, two-face removals that
  // lower the area, the largest drop first; every vertex stays on the hull.
  if (completed && options_.refine) {
    if (options_.spacing || options_.spacing_neighbours > 0)
      carveLabelledSets();
    refining_ = true;
    heap_.clear();
    for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
      if (!state_[c].removed)
        push(c);
    if (!drain(result, completed, steps))
      return result;
  }
  if (cancelled(result))
    return result;
  fillResult(result);
  return result;
}

/** Removes heap cells while they are removable (DESIGN §1.4); false when the
 * run ends here (cancelled, or a failed step check). */
bool
Constrictor::drain(ConstrictionResult& result, bool& completed, std::size_t& steps)
{
  const std::size_t nv = dt_.numVertices();
  while (!heap_.empty()) {
    const HeapEntry e = heap_.top();
    if (completed && !refining_ && !(e.key < options_.continuation_threshold) &&
        !(e.key == kSeenKey && seen(e.cell)))
      break; // continuation: the heap is ordered, nothing below the threshold is left
    heap_.pop();
    if (state_[e.cell].removed || e.stamp != state_[e.cell].stamp)
      continue; // stale: the cell changed since this entry was pushed
    // Same stamp, same hull faces, same key: only removability can have
    // changed (its opposite vertex or edge may have reached the hull).
    const unsigned mask = hullFaces(e.cell);
    if (!isRemovable(e.cell, mask))
      continue;
    if (completed && __builtin_popcount(mask) != 2)
      continue;
    remove(e.cell, mask);
    if (refining_)
      ++refined_;
    else if (completed)
      ++continuation_;
    (__builtin_popcount(mask) == 1 ? one_face_ : two_face_) += 1;
    completed = hull_vertices_ == nv;
    if (options_.check_every_step) {
      std::string why;
      if (!hullIsSphere(&why)) {
        result.status = ConstrictionResult::Status::Invalid;
        result.message = "internal error: the hull stopped being a sphere: " + why;
        return false;
      }
    }
    if ((++steps & 4095u) == 0 && cancelled(result))
      return false;
  }
  return !cancelled(result);
}

double
Constrictor::circumradius(std::uint32_t c) const
{
  return detail::cellCircumsphere(dt_.point(dt_.vertex(c, 0)),
                                  dt_.point(dt_.vertex(c, 1)),
                                  dt_.point(dt_.vertex(c, 2)),
                                  dt_.point(dt_.vertex(c, 3)),
                                  nullptr);
}

/** With the cells flagged in \a in_set removed too: is the link of vertex
 * v (found from the cell \a start around v) one cycle? */
bool
Constrictor::linkIsOneCycle(std::uint32_t v,
                            std::uint32_t start,
                            const std::vector<char>& in_set) const
{
  return detail::linkIsOneCycle(
      dt_, v, start, [&](std::uint32_t c) { return !state_[c].removed && !in_set[c]; });
}

/** The surface with the cells of \a in_set removed too, checked whole: a
 * closed 2-manifold sphere (one component, Euler characteristic 2) through
 * every vertex. The solid stays a union of Delaunay cells, so the surface
 * stays embedded. */
bool
Constrictor::surfaceIsSphere(const std::vector<char>& in_set) const
{
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
    if (!state_[c].removed && !in_set[c])
      hullTrianglesOf(c, triangles, &in_set);
  std::vector<char> seen(dt_.numPoints(), 0);
  std::size_t covered = 0;
  for (const auto& t : triangles)
    for (const std::uint32_t v : t)
      if (!seen[v]) {
        seen[v] = 1;
        ++covered;
      }
  return covered == dt_.numVertices() && detail::isClosedSphere(triangles, nullptr);
}

/** Can \a set (flagged in \a in_set) be removed as one move? Where a vertex
 * of it would get a link that is not one cycle, the set's cells at that
 * vertex are kept and the rest is tried again (a few rounds); what is left
 * must pass the whole-surface check. \a set and \a in_set are left as the
 * set that passed (empty when none). */
bool
Constrictor::removableAsSet(std::vector<std::uint32_t>& set, std::vector<char>& in_set) const
{
  for (int round = 0; round < 8 && !set.empty(); ++round) {
    std::vector<std::uint32_t> bad;
    std::vector<std::uint32_t> checked;
    for (const std::uint32_t c : set)
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t v = dt_.vertex(c, i);
        if (std::find(checked.begin(), checked.end(), v) != checked.end())
          continue;
        checked.push_back(v);
        if (!linkIsOneCycle(v, c, in_set))
          bad.push_back(v);
      }
    if (bad.empty())
      return surfaceIsSphere(in_set);
    std::vector<std::uint32_t> kept;
    for (const std::uint32_t c : set) {
      bool touches = false;
      for (int i = 0; i < 4 && !touches; ++i)
        touches = std::find(bad.begin(), bad.end(), dt_.vertex(c, i)) != bad.end();
      if (touches)
        in_set[c] = 0;
      else
        kept.push_back(c);
    }
    set.swap(kept);
  }
  return false;
}

/** DESIGN §1.2b, "label the outside as a set, remove it at once": cells next
 * to the surface whose circumsphere is large for the local spacing are
 * outside; each connected group of them (through faces) goes as one move,
 * the groups with the largest ratio first, where the result stays a
 * Hamilton polyhedron. */
void
Constrictor::carveLabelledSets()
{
  // Measured only now: most of the time the constriction never gets here.
  const std::shared_ptr<const std::vector<double>> spacing =
      options_.spacing ? options_.spacing : vertexSpacing(dt_, options_.spacing_neighbours);
  const std::vector<double>& s = *spacing;
  const std::uint32_t nc = static_cast<std::uint32_t>(dt_.numCells());
  std::vector<double> ratio(nc, 0.0);
  std::vector<char> outside(nc, 0);
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (state_[c].removed)
      continue;
    double local = 0.0;
    for (int i = 0; i < 4; ++i)
      local += s[dt_.vertex(c, i)] / 4.0;
    ratio[c] = local > 0.0 ? circumradius(c) / local : 0.0;
    outside[c] = ratio[c] > options_.outside_ratio;
  }
  carveGroups(outside, ratio);
}

/** Issue 11: the cells seen through that are still in the solid, each
 * connected group as one move, where the result stays a Hamilton
 * polyhedron (a group that would leave a vertex off the surface gives up
 * that vertex's cells). */
void
Constrictor::carveSeenSets()
{
  const std::uint32_t nc = static_cast<std::uint32_t>(dt_.numCells());
  std::vector<char> outside(nc, 0);
  for (std::uint32_t c = 0; c < nc; ++c)
    outside[c] = !state_[c].removed && seen(c);
  carveGroups(outside, std::vector<double>(nc, 0.0));
}

/** The connected groups (through faces) of the cells flagged \a outside that
 * touch the surface, each removed at once where the result stays a Hamilton
 * polyhedron, the groups with the largest \a rank first. */
void
Constrictor::carveGroups(const std::vector<char>& outside, const std::vector<double>& rank)
{
  const std::uint32_t nc = static_cast<std::uint32_t>(dt_.numCells());
  // Groups that touch the surface, found by a flood through faces.
  std::vector<char> grouped(nc, 0), in_set(nc, 0);
  std::vector<std::pair<double, std::vector<std::uint32_t>>> groups;
  for (std::uint32_t c = 0; c < nc; ++c) {
    if (!outside[c] || grouped[c] || hullFaces(c) == 0)
      continue;
    std::vector<std::uint32_t> group{c};
    grouped[c] = 1;
    double top = 0.0;
    for (std::size_t k = 0; k < group.size(); ++k) {
      top = std::max(top, rank[group[k]]);
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t n = dt_.neighbor(group[k], i);
        if (!state_[n].removed && outside[n] && !grouped[n]) {
          grouped[n] = 1;
          group.push_back(n);
        }
      }
    }
    groups.emplace_back(top, std::move(group));
  }
  std::sort(groups.begin(), groups.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second[0] < y.second[0];
  });
  double work = 0.0;
  for (auto& g : groups) {
    if ((work += double(nc)) > options_.carve_budget)
      break;
    std::vector<std::uint32_t>& set = g.second;
    for (const std::uint32_t c : set)
      in_set[c] = 1;
    bool ok = removableAsSet(set, in_set);
    // DESIGN §1.5: the set must not take a kept face off the hull.
    for (std::size_t k = 0; ok && !kept_.empty() && k < set.size(); ++k)
      for (int i = 0; i < 4 && ok; ++i)
        ok = !state_[dt_.neighbor(set[k], i)].removed || !isKeptFace(set[k], i);
    for (const std::uint32_t c : g.second)
      in_set[c] = 0;
    if (!ok)
      continue;
    for (const std::uint32_t c : set) {
      markRemoved(c);
      ++state_[c].stamp;
    }
    for (const std::uint32_t c : set)
      for (int i = 0; i < 4; ++i)
        ++state_[dt_.neighbor(c, i)].stamp;
    ++carved_sets_;
    carved_cells_ += set.size();
  }
}

void
Constrictor::fillResult(ConstrictionResult& result) const
{
  result.vertices = dt_.numVertices();
  result.vertices_on_hull = hull_vertices_;
  result.removed_one_face = one_face_;
  result.removed_two_face = two_face_;
  result.removed_continuation = continuation_;
  result.removed_refinement = refined_;
  result.carved_sets = carved_sets_;
  result.carved_cells = carved_cells_;
  // Counted first: grown by doubling, the two arrays would hold up to twice
  // their size at the pipeline's end, which on millions of points is its
  // peak of memory.
  std::size_t cells = 0, faces = 0;
  for (std::uint32_t c = 0; c < dt_.numCells(); ++c)
    if (!state_[c].removed) {
      ++cells;
      for (int i = 0; i < 4; ++i)
        faces += state_[dt_.neighbor(c, i)].removed;
    }
  result.interior_cells.reserve(result.interior_cells.size() + cells);
  result.triangles.reserve(result.triangles.size() + faces);
  long double six_volume = 0.0L;
  for (std::uint32_t c = 0; c < dt_.numCells(); ++c) {
    if (state_[c].removed)
      continue;
    std::array<std::uint32_t, 4> cell;
    for (int i = 0; i < 4; ++i)
      cell[i] = dt_.vertex(c, i);
    result.interior_cells.push_back(cell);
    six_volume += detail::sixSignedVolume(
        dt_.point(cell[0]), dt_.point(cell[1]), dt_.point(cell[2]), dt_.point(cell[3]));
    hullTrianglesOf(c, result.triangles);
  }
  result.volume = static_cast<double>(six_volume / 6.0L);
  for (std::uint32_t v = 0; v < dt_.numPoints(); ++v)
    if (!on_hull_[v] && dt_.representative(v) == v)
      result.inside.push_back(v);
  if (hull_vertices_ == result.vertices) {
    result.status = ConstrictionResult::Status::Complete;
  }
  else {
    result.status = ConstrictionResult::Status::Locked;
    result.message = "locked: " + std::to_string(result.inside.size()) + " of " +
                     std::to_string(result.vertices) +
                     " vertices are still inside and no hull cell is removable";
  }
}

} // namespace

ConstrictionResult
constrict(const Delaunay3D& dt, const ConstrictionOptions& options)
{
  return Constrictor(dt, options).run();
}

} // namespace pcl_gamma
