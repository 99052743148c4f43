/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Incremental Bowyer-Watson construction of the 3D Delaunay tetrahedrization.
// Geometry is left to the exact predicates (delaunay3d_conflict.h); this file
// only does combinatorics on the flat cell array. The structure's queries and
// validate() are in delaunay3d_queries.cpp.

#include "delaunay3d_conflict.h"
#include "parallel.h"
#include "scratch_list.h"
#include "spatial_sort.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/predicates.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace pcl_gamma
{

namespace
{

constexpr std::uint32_t kInf = Delaunay3D::kInfinite;
constexpr std::uint32_t kMark = 0x80000000u;    // in conflict: flag on vertex 0 of a cell
constexpr std::uint32_t kChecked = 0x80000000u; // tested, not in conflict: on vertex 1
constexpr std::uint32_t kDead = 0xffffffffu;    // vertex 0 of a freed cell
// The positions other than i, in increasing order: the vertices of the face
// opposite vertex i.
constexpr int kFaceOf[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
// For a new cell whose vertex i is the new point: its three faces through
// the point, each as {k, a, b}: the face opposite k, whose edge on the cavity's
// boundary goes from position a to b. The edges go round the boundary face in
// the order that orients it the same way in every cell (1 2 3, 0 3 2, 0 1 3,
// 0 2 1), so the two new cells on an edge see it in opposite directions.
struct NewFace
{
  std::uint8_t k, a, b;
};
constexpr NewFace kNewFaces[4][3] = {{{1, 2, 3}, {2, 3, 1}, {3, 1, 2}},
                                     {{0, 3, 2}, {3, 2, 0}, {2, 0, 3}},
                                     {{0, 1, 3}, {1, 3, 0}, {3, 0, 1}},
                                     {{0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};

} // namespace

/** Does the work of Delaunay3D::build(); its scratch arrays live only as long
 * as the build. */
class DelaunayBuilder
{
public:
  DelaunayBuilder(Delaunay3D& t, unsigned threads)
  : t_(t)
  , cells_(t.cells_)
  , conflict_(nullptr, 0)
  , threads_(std::max(1u, std::min(threads, 255u)))
  {}

  bool
  run();

private:
  bool
  fail(DelaunayStatus::Code code, const std::string& message)
  {
    t_.status_.code = code;
    t_.status_.message = message;
    cells_.clear();
    cells_.shrink_to_fit();
    return false;
  }
  /** Fails with \a code, unless fewer than 4 distinct points explain it
   * better (the answer must depend on the distinct points only). */
  bool
  failDegenerate(std::vector<std::uint32_t> order,
                 DelaunayStatus::Code code,
                 const std::string& message)
  {
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      return std::lexicographical_compare(pt(a), pt(a) + 3, pt(b), pt(b) + 3);
    };
    std::sort(order.begin(), order.end(), less);
    std::size_t distinct = order.empty() ? 0 : 1;
    for (std::size_t i = 1; i < order.size(); ++i)
      distinct += !samePoint(order[i - 1], order[i]);
    t_.status_.duplicates = order.size() - distinct;
    if (distinct < 4)
      return fail(DelaunayStatus::Code::TooFewPoints,
                  "only " + std::to_string(distinct) + " distinct points: at least 4 are needed");
    return fail(code, message);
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
  std::uint32_t*
  cell(std::uint32_t c)
  {
    return &cells_[8 * std::size_t(c)];
  }
  void
  link(std::uint32_t c, int i, std::uint32_t n, int j)
  {
    cell(c)[4 + i] = (n << 2) | std::uint32_t(j);
    cell(n)[4 + j] = (c << 2) | std::uint32_t(i);
  }
  static constexpr std::size_t kLocal = 64; // cavity vertices the edge matrix holds
  // A pass runs on at least kMinParallel points a thread; at most kMaxPasses
  // a round; a thread looks for a start cell of its own among kStartSearch.
  static constexpr std::size_t kMinParallel = 4096;
  static constexpr int kMaxPasses = 8;
  static constexpr std::size_t kStartSearch = 4096;

  /** What one thread of the build keeps: its scratch, its spare cells and
   * where its last insertion was. Worker 0 also does the sequential work. */
  struct Worker
  {
    unsigned zone = 0;      // in a parallel pass: the points and cells it owns
    std::uint32_t hint = 0; // a live cell to start the next walk from
    std::uint64_t rng = 0x2545f4914f6cdd1dull;
    std::vector<std::uint32_t> free;           // freed cells, to be reused first
    std::size_t block_next = 0, block_end = 0; // fresh cells of its own
    Delaunay3D::BuildStats stats;
    // Scratch of one insertion. The conflict cells as neighbour fields
    // (cell << 2 | the face it was reached through), in search order.
    detail::ScratchList<std::uint32_t> conflicts;
    struct BoundaryFace
    {
      std::uint32_t v[4]; // the new cell: the conflict cell with vertex i := p
      std::uint32_t outer;
      int i;
      std::uint8_t local[4]; // local index of v[j] (j != i), for the edge matrix
    };
    detail::ScratchList<BoundaryFace> boundary;
    struct EdgeSlot
    {
      std::uint64_t key;
      std::uint32_t cell_face;
      std::uint32_t stamp;
    };
    std::vector<EdgeSlot> edges;
    // point (or N for kInf) -> the stamp of the insertion that numbered it
    // (high half) and its local index (low half)
    std::vector<std::uint64_t> local;
    std::uint32_t local_stamp = 0; // counts insertions, from 1
    std::vector<std::uint32_t> pairs = std::vector<std::uint32_t>(kLocal * kLocal, 0); // face + 1
    std::uint32_t stamp = 0;
    std::vector<std::uint32_t> failed; // points a parallel pass left for later
  };

  bool
  startTetrahedron(std::vector<std::uint32_t>& order);
  template <bool kParallel>
  std::uint32_t
  locate(Worker& w, std::uint32_t p, std::uint32_t start);
  template <bool kParallel>
  bool
  insert(Worker& w, std::uint32_t p, std::uint32_t located);
  enum class Outcome
  {
    Done,  // inserted or merged
    Lost,  // a parallel walk left the zone
    Later, // in a parallel pass: not in the zone, no room, or a duplicate
  };
  template <bool kParallel>
  Outcome
  insertPoint(Worker& w, std::uint32_t p);
  template <bool kParallel>
  bool
  reserveCells(Worker& w, std::size_t count);
  std::uint32_t
  addCell(Worker& w)
  {
    if (!w.free.empty()) {
      const std::uint32_t c = w.free.back();
      w.free.pop_back();
      return c;
    }
    return static_cast<std::uint32_t>(w.block_next++); // reserveCells() made room
  }
  void
  returnBlock(Worker& w)
  {
    // The unused rest of its block: dead cells, for compact() to drop.
    for (; w.block_next < w.block_end; ++w.block_next) {
      cell(std::uint32_t(w.block_next))[0] = kDead;
      w.free.push_back(std::uint32_t(w.block_next));
    }
  }
  /** In a parallel pass, may \a w change cell \a v (its 4 vertices)? Only
   * when each finite vertex is in its zone: then no other thread reads the
   * cell or its neighbours (they share 3 vertices with it), so the threads
   * never touch the same cell. */
  bool
  owns(const Worker& w, const std::uint32_t* v) const
  {
    if (v[0] == kDead)
      return false;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t u = v[i] & ~kMark;
      if (u != kInf && zone_[u] != w.zone)
        return false;
    }
    return true;
  }
  /** Undoes the marks of an insertion that cannot go on. */
  void
  abandon(Worker& w)
  {
    for (const std::uint32_t e : w.conflicts)
      cell(e >> 2)[0] &= ~kMark;
    // The cells tested and found not in conflict are the outer ones.
    for (const Worker::BoundaryFace& f : w.boundary)
      cell(f.outer >> 2)[1] &= ~kChecked;
  }
  void
  insertParallel(std::vector<std::uint32_t>& points,
                 std::size_t before,
                 std::size_t begin,
                 std::size_t end);
  void
  parallelPass(std::vector<std::uint32_t>& points, std::uint32_t shift, std::size_t end);
  void
  mergeDuplicate(std::uint32_t p, std::uint32_t located, int j);
  void
  compact();
  static std::uint32_t
  randomFace(Worker& w)
  {
    // xorshift: a cheap deterministic choice of the first face to test, which
    // is what keeps the visibility walk from cycling (Devillers et al. 2002).
    w.rng ^= w.rng << 13;
    w.rng ^= w.rng >> 7;
    w.rng ^= w.rng << 17;
    return static_cast<std::uint32_t>(w.rng & 3u);
  }

  Delaunay3D& t_;
  Delaunay3D::BigArray<std::uint32_t>& cells_;
  std::size_t num_cells_ = 0; // cells handed out to the workers' blocks
  detail::ConflictTest conflict_;
  unsigned threads_ = 1;
  std::vector<Worker> workers_;
  std::vector<std::uint32_t> curve_key_; // insertion rank -> Hilbert key (top 32 bits)
  std::vector<std::uint8_t> zone_;       // insertion rank -> zone of the current pass
  // With threads: a live cell at each vertex (kept by every insertion), and
  // for each point of a round the vertex of the round before nearest to it
  // on the curve, where a lost walk starts again.
  std::vector<std::uint32_t> vertex_cell_, guide_;
  std::unordered_map<std::uint32_t, std::uint32_t> relabeled_; // vertex -> earlier duplicate
  std::vector<std::uint32_t> order_;                           // insertion rank -> input index
  detail::FlatArray<double> sorted_;                           // the points in insertion order
};

bool
DelaunayBuilder::startTetrahedron(std::vector<std::uint32_t>& order)
{
  // The first four points in insertion order that span a tetrahedron.
  const std::size_t n = order.size();
  std::size_t i1 = 1;
  while (i1 < n && samePoint(order[0], order[i1]))
    ++i1;
  if (i1 == n) {
    t_.status_.duplicates = n - 1;
    return fail(DelaunayStatus::Code::TooFewPoints,
                "all points are equal: at least 4 distinct points are needed");
  }
  std::size_t i2 = i1 + 1;
  while (i2 < n && predicates::collinear3d(pt(order[0]), pt(order[i1]), pt(order[i2])))
    ++i2;
  if (i2 == n)
    return failDegenerate(order, DelaunayStatus::Code::AllCollinear, "all points lie on one line");
  std::size_t i3 = i2 + 1;
  int o = 0;
  for (; i3 < n; ++i3) {
    o = predicates::orient3d(pt(order[0]), pt(order[i1]), pt(order[i2]), pt(order[i3]));
    if (o != 0)
      break;
  }
  if (i3 == n)
    return failDegenerate(
        order,
        DelaunayStatus::Code::AllCoplanar,
        "all points lie in one plane: a 3D tetrahedrization needs points that "
        "span a volume (planar input: use the 2D mode, dimension 2 or automatic)");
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
  Worker& w0 = workers_[0];
  reserveCells<false>(w0, 5);
  const std::uint32_t c0 = addCell(w0);
  std::memcpy(cell(c0), v, sizeof v);
  for (int i = 0; i < 4; ++i) {
    std::uint32_t w[4] = {v[0], v[1], v[2], v[3]};
    w[i] = kInf;
    std::swap(w[(i + 1) % 4], w[(i + 2) % 4]);
    std::memcpy(cell(addCell(w0)), w, sizeof w);
  }
  // Adjacency of the five cells by matching faces (each face is a vertex set).
  for (std::uint32_t c = 0; c < 5; ++c)
    for (int i = 0; i < 4; ++i)
      for (std::uint32_t d = c + 1; d < 5; ++d)
        for (int j = 0; j < 4; ++j) {
          int shared = 0;
          for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
              shared += a != i && b != j && cell(c)[a] == cell(d)[b];
          if (shared == 3)
            link(c, i, d, j);
        }
  w0.hint = c0;
  if (!vertex_cell_.empty())
    for (const std::uint32_t u : v)
      vertex_cell_[u] = c0;
  return true;
}

template <bool kParallel>
bool
DelaunayBuilder::reserveCells(Worker& w, std::size_t count)
{
  if (w.free.size() + (w.block_end - w.block_next) >= count)
    return true;
  // A new block; what is left of the old one is freed.
  returnBlock(w);
  const std::size_t size = std::max<std::size_t>(count, 1024);
  if (kParallel) {
    // The array cannot grow while threads use it: the pass's caller made it
    // large enough for most, and an insertion that finds it full is left
    // for later.
    const std::size_t first = __atomic_fetch_add(&num_cells_, size, __ATOMIC_RELAXED);
    if (8 * (first + size) > cells_.size())
      return false; // the counter stays past the end: every later request fails too
    w.block_next = first;
    w.block_end = first + size;
    return true;
  }
  if (8 * (num_cells_ + size) > cells_.size()) {
    // Grow by 1/8 rather than doubling: memory per point is a goal, and
    // realloc of a large block moves pages instead of copying them.
    cells_.resize(std::max(8 * (num_cells_ + size), cells_.size() + cells_.size() / 8));
  }
  w.block_next = num_cells_;
  w.block_end = num_cells_ += size;
  return true;
}

template <bool kParallel>
std::uint32_t
DelaunayBuilder::locate(Worker& w, std::uint32_t p, std::uint32_t start)
{
  std::uint32_t c = start;
  for (int i = 0; i < 4; ++i)
    if (cell(c)[i] == kInf)
      c = cell(c)[4 + i] >> 2; // start from the finite cell behind the hull face
  if (kParallel && !owns(w, cell(c)))
    return Delaunay3D::kNone;
  std::uint32_t previous = Delaunay3D::kNone;
  const double* q = pt(p);
  for (;;) {
    ++w.stats.walk_steps;
    const std::uint32_t* v = cell(c);
    if (v[0] == kInf || v[1] == kInf || v[2] == kInf || v[3] == kInf)
      return c; // entered through its hull face: p is beyond it
    for (int i = 0; i < 4; ++i)
      __builtin_prefetch(cell(v[4 + i] >> 2)); // the next cell is one of these
    const double* x[4] = {pt(v[0]), pt(v[1]), pt(v[2]), pt(v[3])};
    const std::uint32_t r = randomFace(w);
    bool moved = false;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const std::uint32_t i = (r + k) & 3u;
      const std::uint32_t n = v[4 + i] >> 2;
      if (n == previous)
        continue; // p is on our side of the face we came through
      const double* save = x[i];
      x[i] = q;
      const int o = conflict_.orient(x[0], x[1], x[2], x[3]);
      x[i] = save;
      if (o < 0) {
        if (kParallel && !owns(w, cell(n)))
          return Delaunay3D::kNone; // the walk leaves the zone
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

template <bool kParallel>
bool
DelaunayBuilder::insert(Worker& w, std::uint32_t p, std::uint32_t located)
{
  // 1. The conflict region: cells whose (perturbed) circumsphere contains p.
  //    It is connected and contains the located cell.
  w.conflicts.clear();
  w.boundary.clear();
  cell(located)[0] |= kMark;
  w.conflicts.push(located << 2);
  // Breadth first: the cells still to search are the conflicts not yet read.
  // Each entry is a cell and the face it was reached through (cell << 2 |
  // face), which leads back into the cavity and is not searched again; the
  // located cell's four faces all are.
  for (std::size_t head = 0; head < w.conflicts.size(); ++head) {
    const std::uint32_t c = w.conflicts[head] >> 2, from = w.conflicts[head] & 3u;
    w.conflicts.room(4);
    w.boundary.room(4);
    for (std::uint32_t k = head == 0 ? 0 : 1; k < 4; ++k) {
      const std::uint32_t i = (from + k) & 3u;
      const std::uint32_t adj = cell(c)[4 + i];
      const std::uint32_t n = adj >> 2;
      std::uint32_t* nv = cell(n);
      if (nv[0] & kMark)
        continue;
      // A cell already tested (through another face) is not in conflict.
      const bool fresh = !(nv[1] & kChecked);
      const bool conflict = fresh && conflict_.inConflict(nv, p);
      if (kParallel && conflict && !owns(w, nv)) {
        abandon(w); // the cavity leaves the zone: insert p later
        return false;
      }
      // Its neighbours are the ones this search reads next if it is in
      // conflict: start their loads now, a whole cell's tests ahead.
      for (int j = 0; j < 4; ++j)
        __builtin_prefetch(cell(nv[4 + j] >> 2));
      // Both outcomes are written and one is kept: the test's answer is a
      // coin toss, and a mispredicted branch cost more than the stores (the
      // filter gives its sign as data, see inConflict()).
      nv[0] |= kMark * std::uint32_t(conflict);
      nv[1] |= kChecked * std::uint32_t(!conflict);
      w.conflicts.next() = adj; // n, and its face back to c
      w.conflicts.keep(conflict);
      // Written in place: a copy of a face built on the stack field by
      // field stalls on the load of the whole (store forwarding fails).
      Worker::BoundaryFace& f = w.boundary.next();
      const std::uint32_t* cv = cell(c);
      f.v[0] = cv[0] & ~kMark;
      f.v[1] = cv[1];
      f.v[2] = cv[2];
      f.v[3] = cv[3];
      f.v[i] = p;
      f.outer = adj;
      f.i = int(i);
      w.boundary.keep(!conflict);
    }
  }

  // 2. One new cell per boundary face, joining it to p; the conflict slots
  //    are reused first.
  const std::size_t nb = w.boundary.size();
  if (!reserveCells<kParallel>(w, nb > w.conflicts.size() ? nb - w.conflicts.size() : 0)) {
    abandon(w); // no room left in this pass
    return false;
  }
  w.stats.conflict_cells += w.conflicts.size();
  w.stats.new_cells += nb;
  // New cells through p are neighbours when they share an edge of the cavity
  // boundary. Edges are keyed by local indices of the boundary vertices (a
  // sparse set: no clearing between insertions) in a small matrix; cavities
  // with more than kLocal boundary vertices (degenerate input) use a hash.
  std::size_t nverts = 0;
  ++w.local_stamp; // once per inserted point at most: below 2^32, never wraps
  for (std::size_t b = 0; b < nb && nverts <= kLocal; ++b) {
    Worker::BoundaryFace& f = w.boundary[b];
    for (int m = 0; m < 3; ++m) {
      const int j = kFaceOf[f.i][m];
      const std::uint32_t v = f.v[j];
      const std::size_t key = v == kInf ? w.local.size() - 1 : v;
      // Entries of earlier insertions carry an older stamp. A vertex is new
      // about one time in five: chosen without a branch, which was mispredicted.
      const std::uint64_t entry = w.local[key];
      const bool known = (entry >> 32) == w.local_stamp;
      const std::uint32_t l = known ? std::uint32_t(entry) : std::uint32_t(nverts);
      nverts += !known;
      w.local[key] = (std::uint64_t(w.local_stamp) << 32) | l;
      f.local[j] = static_cast<std::uint8_t>(l); // read only when nverts <= kLocal
    }
  }
  const bool use_matrix = nverts <= kLocal;
  if (!use_matrix && ++w.stamp == 0) { // stamps wrapped: forget every slot
    std::fill(w.edges.begin(), w.edges.end(), Worker::EdgeSlot{0, 0, 0});
    w.stamp = 1;
  }
  std::uint64_t mask = 0;
  if (!use_matrix) {
    std::size_t table = 16;
    while (table < 4 * nb)
      table <<= 1;
    // Only the first `table` slots are used, so a small cavity stays in cache
    // even after a large one grew the array.
    if (w.edges.size() < table)
      w.edges.resize(table, Worker::EdgeSlot{0, 0, 0});
    mask = table - 1;
  }

  std::uint32_t last = 0;
  // The next walk starts from the new cell whose centroid is nearest the
  // next point in insertion order (p + 1): nearer than a cell at random. In
  // a parallel pass a thread's next point may be another; it is a guess.
  const double* next = pt(std::min(p + 1, std::uint32_t(t_.numPoints() - 1)));
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < nb; ++b) {
    const Worker::BoundaryFace& f = w.boundary[b];
    const std::uint32_t nc = b < w.conflicts.size() ? w.conflicts[b] >> 2 : addCell(w);
    std::memcpy(cell(nc), f.v, sizeof f.v);
    if (f.v[0] != kInf && f.v[1] != kInf && f.v[2] != kInf && f.v[3] != kInf) {
      const double* x[4] = {pt(f.v[0]), pt(f.v[1]), pt(f.v[2]), pt(f.v[3])};
      double dist = 0.0; // 16 times the squared distance
      for (int j = 0; j < 3; ++j) {
        const double e = x[0][j] + x[1][j] + x[2][j] + x[3][j] - 4.0 * next[j];
        dist += e * e;
      }
      last = dist < nearest ? nc : last;
      nearest = std::min(dist, nearest);
    }
    if (!vertex_cell_.empty())
      for (const std::uint32_t v : f.v)
        if (v != kInf)
          vertex_cell_[v] = nc; // in a parallel pass v is in the zone: no other thread writes it
    link(nc, f.i, f.outer >> 2, int(f.outer & 3u));
    cell(f.outer >> 2)[1] &= ~kChecked; // tested, not in conflict: its flag goes
    last = nearest == std::numeric_limits<double>::infinity() ? nc : last;
    // Face k of nc (k != i) contains p and the two vertices other than k, i.
    for (const NewFace& face : kNewFaces[f.i]) {
      const int k = face.k, a = face.a, c = face.b;
      const std::uint32_t cell_face = (nc << 2) | std::uint32_t(k);
      if (use_matrix) {
        // The first of the edge's two cells stores its face under (a, b);
        // the second, which sees the edge as (b, a), finds it there, links
        // and empties the slot, so the matrix is clean after every insertion.
        // Without branches: which cell comes first is a coin toss, and a
        // mispredicted branch cost more than the stores. The first cell's
        // writes land on its own slot, which the second cell overwrites.
        const std::uint32_t la = f.local[a], lb = f.local[c];
        std::uint32_t& theirs = w.pairs[lb * kLocal + la];
        const std::uint32_t other = theirs - 1; // ~0 when the slot is empty
        const std::size_t second = std::size_t(0) - std::size_t(theirs != 0);
        theirs = 0;
        w.pairs[la * kLocal + lb] = (cell_face + 1) & ~std::uint32_t(second);
        const std::size_t own = 8 * std::size_t(nc) + 4 + std::size_t(k);
        const std::size_t back = 8 * std::size_t(other >> 2) + 4 + (other & 3u);
        cells_[own] = other;
        cells_[own ^ ((own ^ back) & second)] = cell_face;
        continue;
      }
      std::uint32_t e0 = f.v[a], e1 = f.v[c];
      if (e0 > e1)
        std::swap(e0, e1);
      const std::uint64_t key = (std::uint64_t(e0) << 32) | e1;
      std::uint64_t h = (key * 0x9e3779b97f4a7c15ull) >> 40;
      for (;; ++h) {
        Worker::EdgeSlot& es = w.edges[h & mask];
        if (es.stamp != w.stamp) {
          es = Worker::EdgeSlot{key, cell_face, w.stamp};
          break;
        }
        if (es.key == key) {
          link(nc, k, es.cell_face >> 2, int(es.cell_face & 3u));
          es.key = ~std::uint64_t(0); // matched: keep the slot occupied, never equal
          break;
        }
      }
    }
  }
  // A cavity with many interior edges can have more cells than faces on its
  // boundary (rare, near co-spherical input): free the spare slots.
  for (std::size_t b = nb; b < w.conflicts.size(); ++b) {
    cell(w.conflicts[b] >> 2)[0] = kDead;
    w.free.push_back(w.conflicts[b] >> 2);
  }
  w.hint = last;
  return true;
}

template <bool kParallel>
DelaunayBuilder::Outcome
DelaunayBuilder::insertPoint(Worker& w, std::uint32_t p)
{
  const std::uint32_t c = locate<kParallel>(w, p, w.hint);
  if (c == Delaunay3D::kNone)
    return Outcome::Lost;
  const std::uint32_t* v = cell(c);
  int same = -1;
  if (v[0] != kInf && v[1] != kInf && v[2] != kInf && v[3] != kInf)
    for (int j = 0; j < 4 && same < 0; ++j)
      if (samePoint(v[j], p))
        same = j;
  if (same < 0)
    return insert<kParallel>(w, p, c) ? Outcome::Done : Outcome::Later;
  if (kParallel)
    return Outcome::Later; // duplicates are merged by the sequential part
  mergeDuplicate(p, c, same);
  return Outcome::Done;
}

void
DelaunayBuilder::insertParallel(std::vector<std::uint32_t>& points,
                                std::size_t before,
                                std::size_t begin,
                                std::size_t end)
{
  // A pass splits the points in zones along the curve, one per thread; a
  // thread inserts a point only where every cell it changes is its own, and
  // leaves the others for the next pass, whose zone borders are elsewhere
  // on the curve (HXT: Marot, Pellerin & Remacle 2019). The rest, near every
  // border, go in one by one. The tetrahedrization is the same whatever the
  // order of insertion: the perturbation makes it unique.
  zone_.resize(end);
  // Guides: both lists are in key order (ranks [before, begin) and the
  // points), so one merge finds them.
  guide_.resize(end);
  std::size_t j = before;
  for (const std::uint32_t p : points) {
    while (j < begin && curve_key_[j] <= curve_key_[p])
      ++j;
    std::uint32_t g = j < begin ? std::uint32_t(j) : std::uint32_t(begin - 1);
    if (j > before &&
        (j == begin || curve_key_[p] - curve_key_[j - 1] < curve_key_[j] - curve_key_[p]))
      g = std::uint32_t(j - 1);
    guide_[p] = g;
  }
  for (unsigned t = 1; t < threads_; ++t)
    if (workers_[t].local.empty())
      workers_[t].local.assign(t_.numPoints() + 1, 0);
  std::uint32_t shift = 0;
  for (int pass = 0; pass < kMaxPasses && points.size() >= kMinParallel * threads_; ++pass) {
    parallelPass(points, shift, end);
    shift += 0x9e3779b9u; // the golden ratio of the curve's length
  }
}

void
DelaunayBuilder::parallelPass(std::vector<std::uint32_t>& points,
                              std::uint32_t shift,
                              std::size_t end)
{
  // The points along the curve started at key -shift (a rotation of their
  // order, which is by key), cut into equal parts between distinct keys.
  const std::size_t m = points.size();
  auto key = [&](std::uint32_t p) { return std::uint32_t(curve_key_[p] + shift); };
  const std::uint32_t wrap = 0u - shift;
  const std::size_t turn = std::size_t(
      std::partition_point(
          points.begin(), points.end(), [&](std::uint32_t p) { return curve_key_[p] < wrap; }) -
      points.begin());
  std::vector<std::uint32_t> seq(points.begin() + std::ptrdiff_t(turn), points.end());
  seq.insert(seq.end(), points.begin(), points.begin() + std::ptrdiff_t(turn));
  std::vector<std::size_t> cut(threads_ + 1, m);
  std::vector<std::uint64_t> border(threads_ + 1, std::uint64_t(1) << 32);
  cut[0] = 0;
  border[0] = 0;
  for (unsigned t = 1; t < threads_; ++t) {
    std::size_t i = std::max(cut[t - 1], m * t / threads_);
    while (i > 0 && i < m && key(seq[i]) == key(seq[i - 1]))
      ++i;
    cut[t] = i;
    border[t] = i < m ? key(seq[i]) : std::uint64_t(1) << 32;
  }
  // Every vertex so far and every point of the pass in its zone.
  detail::parallelFor(end, threads_, [&](std::size_t begin, std::size_t stop, unsigned) {
    for (std::size_t r = begin; r < stop; ++r) {
      const std::uint32_t k = key(std::uint32_t(r));
      unsigned z = 0;
      while (z + 1 < threads_ && k >= border[z + 1])
        ++z;
      zone_[r] = std::uint8_t(z);
    }
  });
  // Room for every new cell: the array cannot grow during the pass.
  const std::size_t room = num_cells_ + 8 * m + 2048 * threads_;
  if (cells_.size() < 8 * room)
    cells_.resize(8 * room);
  // Each thread starts from a cell of its own near its first point.
  std::vector<char> started(threads_, 0);
  for (unsigned t = 0; t < threads_; ++t) {
    if (cut[t] == cut[t + 1])
      continue;
    Worker& w = workers_[t];
    std::uint32_t c = locate<false>(workers_[0], seq[cut[t]], workers_[0].hint);
    std::vector<std::uint32_t> queue(1, c);
    std::unordered_set<std::uint32_t> seen(queue.begin(), queue.end());
    for (std::size_t q = 0; q < queue.size() && q < kStartSearch; ++q) {
      c = queue[q];
      if (owns(w, cell(c))) {
        w.hint = c;
        started[t] = 1;
        break;
      }
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t n = cell(c)[4 + i] >> 2;
        if (seen.insert(n).second)
          queue.push_back(n);
      }
    }
  }
  // Which guides' cells each thread may start from: those it owns now (read
  // before any thread changes a cell; later only the owner changes them, and
  // vertex_cell_ of a vertex in its zone stays a cell of its own).
  std::vector<char> guided(m, 0);
  detail::parallelFor(
      threads_,
      threads_,
      [&](std::size_t t, std::size_t, unsigned) {
        for (std::size_t i = cut[t]; i < cut[t + 1]; ++i) {
          const std::uint32_t g = guide_[seq[i]];
          const std::uint32_t c = vertex_cell_[g];
          guided[i] = zone_[g] == t && c != Delaunay3D::kNone && owns(workers_[t], cell(c));
        }
      },
      1);
  const std::size_t before = num_cells_;
  detail::parallelFor(
      threads_,
      threads_,
      [&](std::size_t t, std::size_t, unsigned) {
        Worker& w = workers_[t];
        w.failed.clear();
        for (std::size_t i = cut[t]; i < cut[t + 1]; ++i) {
          const std::uint32_t p = seq[i];
          if (!started[t] && guided[i]) {
            w.hint = vertex_cell_[guide_[p]];
            started[t] = 1;
          }
          Outcome o = started[t] ? insertPoint<true>(w, p) : Outcome::Later;
          if (o == Outcome::Lost && guided[i]) {
            w.hint = vertex_cell_[guide_[p]]; // the walk from the last point left the zone
            o = insertPoint<true>(w, p);
          }
          if (o == Outcome::Done)
            ++w.stats.parallel_points;
          else
            w.failed.push_back(p);
        }
      },
      1);
  // Blocks were handed out in sequence up to the first that did not fit.
  num_cells_ = before;
  for (unsigned t = 0; t < threads_; ++t) {
    num_cells_ = std::max(num_cells_, workers_[t].block_end);
    if (started[t])
      workers_[0].hint = workers_[t].hint; // alive: no other thread changed it
  }
  points.clear();
  for (const Worker& w : workers_)
    points.insert(points.end(), w.failed.begin(), w.failed.end());
  std::sort(points.begin(), points.end());
}

void
DelaunayBuilder::compact()
{
  // Fill each free slot with the last live cell and fix the back pointers.
  std::vector<std::uint32_t> spare;
  for (Worker& w : workers_) {
    returnBlock(w);
    spare.insert(spare.end(), w.free.begin(), w.free.end());
    w.free.clear();
    w.free.shrink_to_fit();
  }
  std::sort(spare.begin(), spare.end());
  std::size_t live_end = num_cells_;
  auto dead = [&](std::size_t c) { return cells_[8 * c] == kDead; };
  for (const std::uint32_t f : spare) {
    while (live_end > 0 && dead(live_end - 1))
      --live_end;
    if (f >= live_end)
      break;
    const std::uint32_t from = static_cast<std::uint32_t>(live_end - 1);
    std::memcpy(cell(f), cell(from), 8 * sizeof(std::uint32_t));
    cell(from)[0] = kDead;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t adj = cell(f)[4 + i];
      cell(adj >> 2)[4 + (adj & 3u)] = (f << 2) | std::uint32_t(i);
    }
    --live_end;
  }
  while (live_end > 0 && dead(live_end - 1))
    --live_end;
  num_cells_ = live_end;
  spare.clear();
  cells_.resize(8 * num_cells_);
  cells_.shrink_to_fit();
}

void
DelaunayBuilder::mergeDuplicate(std::uint32_t p, std::uint32_t located, int j)
{
  // Vertex ids in the cells are insertion ranks; order_ maps them to input.
  const std::uint32_t v = cell(located)[j];
  if (order_[p] > order_[v]) {
    t_.duplicates_.emplace_back(order_[p], order_[v]);
    return;
  }
  // p comes first in input order: it becomes the vertex and v its duplicate
  // (DESIGN §4: the mesh references the first point of each group). The
  // perturbation depends on coordinates only, so relabelling keeps the
  // tetrahedrization Delaunay. Walk the star of v through faces containing v.
  t_.duplicates_.emplace_back(order_[v], order_[p]);
  if (!vertex_cell_.empty())
    vertex_cell_[p] = located;
  Worker& w = workers_[0];
  relabeled_[order_[v]] = order_[p];
  w.conflicts.clear();
  w.conflicts.push(located << 2);
  cell(located)[0] |= kMark;
  for (std::size_t head = 0; head < w.conflicts.size(); ++head) {
    std::uint32_t* cv = cell(w.conflicts[head] >> 2);
    for (int i = 0; i < 4; ++i)
      if ((cv[i] & ~kMark) == v)
        cv[i] = (cv[i] & kMark) | p;
    for (int i = 0; i < 4; ++i) {
      if ((cv[i] & ~kMark) == p)
        continue; // the face opposite v's position does not contain it
      const std::uint32_t n = cv[4 + i] >> 2;
      if (cell(n)[0] & kMark)
        continue;
      cell(n)[0] |= kMark;
      w.conflicts.push(cv[4 + i]);
    }
  }
  for (const std::uint32_t e : w.conflicts)
    cell(e >> 2)[0] &= ~kMark;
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

  // Work on a copy of the points in insertion order, with insertion ranks as
  // vertex ids: points that are close in space are then close in memory,
  // which is where most of the time goes (cache misses). Ids are mapped back
  // to input indices at the end.
  std::vector<std::size_t> rounds;
  order_ = detail::brioHilbertOrder(xyz, n, curve_key_, rounds, threads_);
  if (threads_ < 2)
    curve_key_ = {};
  sorted_.resize(3 * n);
  for (std::size_t r = 0; r < n; ++r)
    std::memcpy(&sorted_[3 * r], &xyz[3 * std::size_t(order_[r])], 3 * sizeof(double));
  conflict_ = detail::ConflictTest(sorted_.data(), n);
  std::vector<std::uint32_t> order(n);
  for (std::size_t r = 0; r < n; ++r)
    order[r] = static_cast<std::uint32_t>(r);
  workers_.resize(threads_);
  for (unsigned t = 0; t < threads_; ++t)
    workers_[t].zone = t;
  workers_[0].local.assign(n + 1, 0);
  if (threads_ > 1)
    vertex_cell_.assign(n, Delaunay3D::kNone);
  // Surface samples give about 6 cells per point, uniform volumes 6.8
  // (24 pi^2 / 35 finite ones, plus the hull). Start with the smaller; growth
  // and the final trim are cheap (see FlatArray).
  cells_.resize(8 * (n * 6 + 64));
  if (!startTetrahedron(order))
    return false;
  // Round by round of the BRIO order (ranks [rounds[k], rounds[k + 1])); the
  // large rounds in parallel.
  rounds.push_back(n);
  std::size_t next = 0;
  std::vector<std::uint32_t> points;
  for (std::size_t k = 0; k + 1 < rounds.size(); ++k) {
    points.clear();
    while (next < order.size() && order[next] < rounds[k + 1])
      points.push_back(order[next++]);
    if (threads_ > 1 && points.size() >= kMinParallel * threads_ && k > 0)
      insertParallel(points, rounds[k - 1], rounds[k], rounds[k + 1]);
    for (const std::uint32_t p : points)
      insertPoint<false>(workers_[0], p);
  }
  for (const Worker& w : workers_) {
    t_.stats_.walk_steps += w.stats.walk_steps;
    t_.stats_.conflict_cells += w.stats.conflict_cells;
    t_.stats_.new_cells += w.stats.new_cells;
    t_.stats_.parallel_points += w.stats.parallel_points;
  }
  const std::size_t inserted = n - t_.duplicates_.size();
  compact();
  // Back to input indices. The look-ups into order_ are scattered: fetch
  // those of a cell a few cells ahead.
  constexpr std::size_t kAhead = 16;
  const std::size_t nc = cells_.size() / 8;
  detail::parallelFor(nc, threads_, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t c = begin; c < end; ++c) {
      std::uint32_t* v = cell(std::uint32_t(c));
      if (c + kAhead < end)
        for (int j = 0; j < 4; ++j)
          if (v[8 * kAhead + j] != kInf)
            __builtin_prefetch(&order_[v[8 * kAhead + j]]);
      for (int j = 0; j < 4; ++j)
        if (v[j] != kInf)
          v[j] = order_[v[j]];
    }
  });
  // Point every duplicate at the final representative of its group.
  for (auto& d : t_.duplicates_)
    while (relabeled_.count(d.second))
      d.second = relabeled_[d.second];
  std::sort(t_.duplicates_.begin(), t_.duplicates_.end());
  t_.num_vertices_ = inserted;
  t_.status_.duplicates = t_.duplicates_.size();
  t_.status_.code = DelaunayStatus::Code::Ok;
  t_.status_.message.clear();
  return true;
}

bool
Delaunay3D::build(const double* xyz, std::size_t n, unsigned threads)
{
  coords_.assign(xyz, xyz + 3 * n);
  coords_.shrink_to_fit();
  cells_.clear();
  duplicates_.clear();
  num_vertices_ = 0;
  stats_ = BuildStats{};
  status_ = DelaunayStatus{};
  status_.points = n;
  DelaunayBuilder builder(*this, detail::threadCount(threads));
  return builder.run();
}

} // namespace pcl_gamma
