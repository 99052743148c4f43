/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Incremental Bowyer-Watson construction of the 3D Delaunay tetrahedrization.
// Geometry is left to the exact predicates (predicates.cpp); this file only
// does combinatorics on flat arrays. The structure's queries and validate()
// are in delaunay3d_queries.cpp.

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>

#include "delaunay3d_conflict.h"
#include "spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace pcl_gamma
{

/** Does the work of Delaunay3D::build(); its scratch arrays live only as long
 * as the build. */
class DelaunayBuilder
{
public:
  explicit DelaunayBuilder(Delaunay3D& t)
  : t_(t), V_(t.cell_vertex_), A_(t.cell_adj_), conflict_(t.coords_.data(), t.numPoints())
  {}

  bool
  run();

private:
  bool
  fail(DelaunayStatus::Code code, const std::string& message)
  {
    t_.status_.code = code;
    t_.status_.message = message;
    V_.clear();
    A_.clear();
    return false;
  }
  const double*
  pt(std::uint32_t v) const
  {
    return conflict_.point(v);
  }
  bool
  samePoint(std::uint32_t a, std::uint32_t b) const
  {
    const double *p = pt(a), *q = pt(b);
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  std::uint32_t
  addCell()
  {
    if (!free_.empty()) {
      const std::uint32_t c = free_.back();
      free_.pop_back();
      return c;
    }
    V_.resize(V_.size() + 4);
    A_.resize(A_.size() + 4);
    return static_cast<std::uint32_t>(V_.size() / 4 - 1);
  }
  void
  link(std::uint32_t c, int i, std::uint32_t n, int j)
  {
    A_[4 * std::size_t(c) + i] = (n << 2) | std::uint32_t(j);
    A_[4 * std::size_t(n) + j] = (c << 2) | std::uint32_t(i);
  }
  bool
  startTetrahedron(std::vector<std::uint32_t>& order);
  std::uint32_t
  locate(std::uint32_t p, std::uint32_t start);
  void
  insert(std::uint32_t p, std::uint32_t located);
  void
  compact();
  void
  mergeDuplicate(std::uint32_t p, std::uint32_t cell, int j);
  std::uint32_t
  randomFace()
  {
    // xorshift: a cheap deterministic choice of the first face to test, which
    // is what keeps the visibility walk from cycling (Devillers et al. 2002).
    rng_ ^= rng_ << 13;
    rng_ ^= rng_ >> 7;
    rng_ ^= rng_ << 17;
    return static_cast<std::uint32_t>(rng_ & 3u);
  }

  Delaunay3D& t_;
  std::vector<std::uint32_t>& V_;
  std::vector<std::uint32_t>& A_;
  detail::ConflictTest conflict_;
  std::uint64_t rng_ = 0x2545f4914f6cdd1dull;
  std::uint32_t hint_ = 0;

  // Scratch of one insertion.
  struct BoundaryFace
  {
    std::uint32_t v[4]; // the new cell: the conflict cell with vertex i := p
    std::uint32_t outer;
    int i;
  };
  std::vector<std::uint32_t> conflicts_, stack_, free_;
  std::vector<BoundaryFace> boundary_;
  struct EdgeSlot
  {
    std::uint64_t key;
    std::uint32_t cell_face;
    std::uint32_t stamp;
  };
  std::vector<EdgeSlot> edges_;
  std::uint32_t stamp_ = 0;
  std::unordered_map<std::uint32_t, std::uint32_t> relabeled_; // vertex -> earlier duplicate
};

namespace
{

constexpr std::uint32_t kInf = Delaunay3D::kInfinite;
constexpr std::uint32_t kMark = 0x80000000u; // conflict flag on vertex 0 of a cell

} // namespace

bool
DelaunayBuilder::startTetrahedron(std::vector<std::uint32_t>& order)
{
  // The first four points in insertion order that span a tetrahedron.
  const std::size_t n = order.size();
  std::size_t i1 = 1;
  while (i1 < n && samePoint(order[0], order[i1]))
    ++i1;
  if (i1 == n)
    return fail(DelaunayStatus::Code::TooFewPoints,
                "all points are equal: at least 4 distinct points are needed");
  std::size_t i2 = i1 + 1;
  while (i2 < n && predicates::collinear3d(pt(order[0]), pt(order[i1]), pt(order[i2])))
    ++i2;
  if (i2 == n)
    return fail(DelaunayStatus::Code::AllCollinear, "all points lie on one line");
  std::size_t i3 = i2 + 1;
  int o = 0;
  for (; i3 < n; ++i3) {
    o = predicates::orient3d(pt(order[0]), pt(order[i1]), pt(order[i2]), pt(order[i3]));
    if (o != 0)
      break;
  }
  if (i3 == n)
    return fail(DelaunayStatus::Code::AllCoplanar,
                "all points lie in one plane: a 3D tetrahedrization needs a volume "
                "(use the 2D mode for planar input)");
  std::uint32_t v[4] = {order[0], order[i1], order[i2], order[i3]};
  if (o < 0)
    std::swap(v[1], v[2]);
  // Remove the four from the order, keeping the others in sequence.
  order.erase(order.begin() + std::ptrdiff_t(i3));
  order.erase(order.begin() + std::ptrdiff_t(i2));
  order.erase(order.begin() + std::ptrdiff_t(i1));
  order.erase(order.begin());

  // Cell 0 is finite; cell 1 + i is the infinite cell behind face i. It is
  // cell 0 with vertex i replaced by kInf and two others swapped, so that kInf
  // acts as a point beyond the face (positive orientation).
  const std::uint32_t c0 = addCell();
  std::memcpy(&V_[4 * c0], v, sizeof v);
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t c = addCell();
    std::uint32_t w[4] = {v[0], v[1], v[2], v[3]};
    w[i] = kInf;
    std::swap(w[(i + 1) % 4], w[(i + 2) % 4]);
    std::memcpy(&V_[4 * std::size_t(c)], w, sizeof w);
  }
  // Adjacency of the five cells by matching faces (each face is a vertex set).
  for (std::uint32_t c = 0; c < 5; ++c)
    for (int i = 0; i < 4; ++i)
      for (std::uint32_t d = c + 1; d < 5; ++d)
        for (int j = 0; j < 4; ++j) {
          int shared = 0;
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
              shared += a != i && b != j && V_[4 * c + a] == V_[4 * d + b];
          if (shared == 3)
            link(c, i, d, j);
        }
  hint_ = c0;
  return true;
}

std::uint32_t
DelaunayBuilder::locate(std::uint32_t p, std::uint32_t start)
{
  std::uint32_t c = start;
  {
    const int k = t_.infiniteIndex(c);
    if (k >= 0)
      c = A_[4 * std::size_t(c) + k] >> 2;
  }
  std::uint32_t previous = Delaunay3D::kNone;
  const double* q = pt(p);
  for (;;) {
    ++t_.walk_steps_;
    const std::uint32_t* v = &V_[4 * std::size_t(c)];
    if (v[0] == kInf || v[1] == kInf || v[2] == kInf || v[3] == kInf)
      return c; // entered through its hull face: p is beyond it
    const double* x[4] = {pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3])};
    const std::uint32_t r = randomFace();
    bool moved = false;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::uint32_t i = (r + k) & 3u;
      const std::uint32_t n = A_[4 * std::size_t(c) + i] >> 2;
      if (n == previous)
        continue; // p is on our side of the face we came through
      const double* save = x[i];
      x[i] = q;
      const int o = conflict_.orient(x[0], x[1], x[2], x[3]);
      x[i] = save;
      if (o < 0) {
        previous = c;
        c = n;
        moved = true;
        break;
      }
    }
    if (!moved)
      return c; // p is in the closed cell c
  }
}

void
DelaunayBuilder::insert(std::uint32_t p, std::uint32_t located)
{
  // 1. The conflict region: cells whose (perturbed) circumsphere contains p.
  //    It is connected and contains the located cell.
  conflicts_.clear();
  boundary_.clear();
  stack_.clear();
  V_[4 * std::size_t(located)] |= kMark;
  conflicts_.push_back(located);
  stack_.push_back(located);
  while (!stack_.empty()) {
    const std::uint32_t c = stack_.back();
    stack_.pop_back();
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t adj = A_[4 * std::size_t(c) + i];
      const std::uint32_t n = adj >> 2;
      if (V_[4 * std::size_t(n)] & kMark)
        continue;
      if (conflict_.inConflict(&V_[4 * std::size_t(n)], p)) {
        V_[4 * std::size_t(n)] |= kMark;
        conflicts_.push_back(n);
        stack_.push_back(n);
      }
      else {
        BoundaryFace f;
        for (int j = 0; j < 4; ++j)
          f.v[j] = V_[4 * std::size_t(c) + j] & ~kMark;
        f.v[i] = p;
        f.outer = adj;
        f.i = i;
        boundary_.push_back(f);
      }
    }
  }

  // 2. One new cell per boundary face, joining it to p. A cavity that is a
  //    ball has more boundary faces than cells, so conflict slots are reused
  //    first and the rest appended.
  const std::size_t nb = boundary_.size();
  std::size_t table = 16;
  while (table < 4 * nb)
    table <<= 1;
  if (edges_.size() < table)
    edges_.assign(table, EdgeSlot{0, 0, 0});
  else
    table = edges_.size();
  if (++stamp_ == 0) { // stamps wrapped: forget every slot
    std::fill(edges_.begin(), edges_.end(), EdgeSlot{0, 0, 0});
    stamp_ = 1;
  }
  const std::uint64_t mask = table - 1;

  std::uint32_t last = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const BoundaryFace& f = boundary_[b];
    const std::uint32_t nc = b < conflicts_.size() ? conflicts_[b] : addCell();
    std::memcpy(&V_[4 * std::size_t(nc)], f.v, sizeof f.v);
    link(nc, f.i, f.outer >> 2, int(f.outer & 3u));
    // Faces of nc through p: face k contains p and the edge of the boundary
    // face without vertex k; new cells sharing that edge are neighbours.
    for (int k = 0; k < 4; ++k) {
      if (k == f.i)
        continue;
      std::uint32_t e0 = Delaunay3D::kNone, e1 = Delaunay3D::kNone;
      for (int j = 0; j < 4; ++j)
        if (j != k && j != f.i)
          (e0 == Delaunay3D::kNone ? e0 : e1) = f.v[j];
      if (e0 > e1)
        std::swap(e0, e1);
      const std::uint64_t key = (std::uint64_t(e0) << 32) | e1;
      std::uint64_t h = (key * 0x9e3779b97f4a7c15ull) >> 40;
      for (;; ++h) {
        EdgeSlot& s = edges_[h & mask];
        if (s.stamp != stamp_) {
          s = EdgeSlot{key, (nc << 2) | std::uint32_t(k), stamp_};
          break;
        }
        if (s.key == key) {
          link(nc, k, s.cell_face >> 2, int(s.cell_face & 3u));
          s.key = ~std::uint64_t(0); // matched: keep the slot occupied, never equal
          break;
        }
      }
    }
    last = nc;
  }
  // A cavity with many interior edges can have more cells than faces on its
  // boundary (rare, near co-spherical input): free the spare slots.
  for (std::size_t b = nb; b < conflicts_.size(); ++b) {
    std::memset(&V_[4 * std::size_t(conflicts_[b])], 0xff, 4 * sizeof(std::uint32_t));
    free_.push_back(conflicts_[b]);
  }
  hint_ = last;
}

void
DelaunayBuilder::compact()
{
  // Fill each free slot with the last live cell and fix the back pointers.
  std::sort(free_.begin(), free_.end());
  std::size_t live_end = V_.size() / 4;
  auto dead = [&](std::size_t c) { return V_[4 * c] == 0xffffffffu; };
  for (const std::uint32_t f : free_) {
    while (live_end > 0 && dead(live_end - 1))
      --live_end;
    if (f >= live_end)
      break;
    const std::uint32_t from = static_cast<std::uint32_t>(live_end - 1);
    std::memcpy(&V_[4 * std::size_t(f)], &V_[4 * std::size_t(from)], 4 * sizeof(std::uint32_t));
    std::memcpy(&A_[4 * std::size_t(f)], &A_[4 * std::size_t(from)], 4 * sizeof(std::uint32_t));
    std::memset(&V_[4 * std::size_t(from)], 0xff, 4 * sizeof(std::uint32_t));
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t adj = A_[4 * std::size_t(f) + i];
      A_[4 * std::size_t(adj >> 2) + (adj & 3u)] = (f << 2) | std::uint32_t(i);
    }
    --live_end;
  }
  while (live_end > 0 && dead(live_end - 1))
    --live_end;
  V_.resize(4 * live_end);
  A_.resize(4 * live_end);
  free_.clear();
}

void
DelaunayBuilder::mergeDuplicate(std::uint32_t p, std::uint32_t cell, int j)
{
  const std::uint32_t v = V_[4 * std::size_t(cell) + j];
  if (p > v) {
    t_.duplicates_.emplace_back(p, v);
    return;
  }
  // p comes first in input order: it becomes the vertex and v its duplicate
  // (DESIGN §4: the mesh references the first point of each group). The
  // perturbation depends on coordinates only, so relabelling keeps the
  // tetrahedrization Delaunay. Walk the star of v through faces containing v.
  t_.duplicates_.emplace_back(v, p);
  relabeled_[v] = p;
  stack_.assign(1, cell);
  conflicts_.assign(1, cell);
  V_[4 * std::size_t(cell)] |= kMark;
  while (!stack_.empty()) {
    const std::uint32_t c = stack_.back();
    stack_.pop_back();
    for (int i = 0; i < 4; ++i) {
      std::uint32_t& w = V_[4 * std::size_t(c) + i];
      if ((w & ~kMark) == v)
        w = (w & kMark) | p;
    }
    for (int i = 0; i < 4; ++i) {
      if ((V_[4 * std::size_t(c) + i] & ~kMark) == p)
        continue; // the face opposite v's position does not contain it
      const std::uint32_t n = A_[4 * std::size_t(c) + i] >> 2;
      if (V_[4 * std::size_t(n)] & kMark)
        continue;
      V_[4 * std::size_t(n)] |= kMark;
      conflicts_.push_back(n);
      stack_.push_back(n);
    }
  }
  for (const std::uint32_t c : conflicts_)
    V_[4 * std::size_t(c)] &= ~kMark;
}

bool
DelaunayBuilder::run()
{
  const std::size_t n = t_.numPoints();
  const double* xyz = t_.coords_.data();
  for (std::size_t i = 0; i < 3 * n; ++i)
    if (!std::isfinite(xyz[i]))
      return fail(DelaunayStatus::Code::NonFinite,
                  "point " + std::to_string(i / 3) +
                      " has a non-finite coordinate (NaN or infinite): remove such points first");
  if (n < 4)
    return fail(DelaunayStatus::Code::TooFewPoints,
                "a 3D tetrahedrization needs at least 4 points, got " + std::to_string(n));
  if (n > Delaunay3D::kMaxPoints)
    return fail(DelaunayStatus::Code::TooManyPoints,
                "at most " + std::to_string(Delaunay3D::kMaxPoints) + " points are supported");

  std::vector<std::uint32_t> order = detail::brioHilbertOrder(xyz, n);
  // About 6.8 cells per point for uniform points (24 pi^2 / 35): reserve a
  // little less, growth handles the rest.
  V_.reserve(4 * (n * 13 / 2 + 64));
  A_.reserve(4 * (n * 13 / 2 + 64));
  if (!startTetrahedron(order))
    return false;
  std::size_t inserted = 4;
  for (const std::uint32_t p : order) {
    const std::uint32_t c = locate(p, hint_);
    const std::uint32_t* v = &V_[4 * std::size_t(c)];
    int same = -1;
    if (v[0] != kInf && v[1] != kInf && v[2] != kInf && v[3] != kInf)
      for (int j = 0; j < 4 && same < 0; ++j)
        if (samePoint(v[j], p))
          same = j;
    if (same >= 0) {
      mergeDuplicate(p, c, same);
      continue;
    }
    insert(p, c);
    ++inserted;
  }
  compact();
  // Point every duplicate at the final representative of its group.
  for (auto& d : t_.duplicates_)
    while (relabeled_.count(d.second))
      d.second = relabeled_[d.second];
  std::sort(t_.duplicates_.begin(), t_.duplicates_.end());
  t_.num_vertices_ = inserted;
  t_.status_.duplicates = t_.duplicates_.size();
  if (inserted < 4)
    return fail(DelaunayStatus::Code::TooFewPoints, "fewer than 4 distinct points");
  t_.status_.code = DelaunayStatus::Code::Ok;
  t_.status_.message.clear();
  return true;
}

bool
Delaunay3D::build(const double* xyz, std::size_t n)
{
  coords_.assign(xyz, xyz + 3 * n);
  coords_.shrink_to_fit();
  cell_vertex_.clear();
  cell_adj_.clear();
  duplicates_.clear();
  num_vertices_ = 0;
  walk_steps_ = 0;
  status_ = DelaunayStatus{};
  status_.points = n;
  DelaunayBuilder builder(*this);
  return builder.run();
}

} // namespace pcl_gamma
