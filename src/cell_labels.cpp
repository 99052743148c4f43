/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cell_labels.h"

#include "face_sphere.h"
#include "parallel.h"
#include "prefetch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>

namespace pcl_gamma
{
namespace detail
{
namespace
{

constexpr std::uint32_t kNone = Delaunay3D::kNone;

double
dot3(const double* x, const double* y)
{
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

/** Can two spheres meet at a depth (neither is flat nor at infinity)? */
bool
bothRound(double ra, double rb)
{
  return std::isfinite(ra) && std::isfinite(rb) && ra > 0.0 && rb > 0.0;
}

/** cos of the angle between the outward normals of two spheres where they
 * meet, centres \a a and \a b (both round): (Ra^2 + Rb^2 - d^2) / (2 Ra Rb),
 * written so that it does not overflow. */
double
meetingDepth(const double* a, double ra, const double* b, double rb)
{
  double d[3];
  for (int j = 0; j < 3; ++j)
    d[j] = a[j] - b[j];
  const double dd = std::sqrt(dot3(d, d));
  const double x = ra / rb, y = rb / ra, z = dd / ra;
  const double depth = 0.5 * (x + y - z * (dd / rb));
  return std::clamp(depth, -1.0, 1.0);
}

/** An offer in the flood's queue: cell << 1 | inside (its confidence only
 * chooses its bucket): 4 bytes an entry, tens of millions of them on
 * millions of points. */
using Pending = std::uint32_t;

/** The flood's queue: the most confident first, by buckets of 1/kBuckets
 * of the range [-1, 1], last in first out within a bucket. The order within
 * a bucket does not matter for the labels' quality, and last in first out
 * keeps the flood local, which on millions of cells is what keeps it out of
 * main memory (a binary heap's order jumps across the whole model). */
class BucketQueue
{
public:
  static constexpr int kBuckets = 4096;
  BucketQueue() : buckets_(kBuckets) {}
  bool
  empty() const
  {
    return size_ == 0;
  }
  void
  push(Pending p, float confidence)
  {
    const int b = bucketOf(confidence);
    buckets_[b].push_back(p);
    top_ = std::max(top_, b);
    ++size_;
  }
  Pending
  pop()
  {
    while (buckets_[top_].empty())
      --top_;
    const Pending p = buckets_[top_].back();
    buckets_[top_].pop_back();
    --size_;
    return p;
  }

private:
  static int
  bucketOf(float confidence)
  {
    const int b = int((double(confidence) + 1.0) * 0.5 * kBuckets);
    return std::clamp(b, 0, kBuckets - 1);
  }
  std::vector<std::vector<Pending>> buckets_;
  int top_ = 0;
  std::size_t size_ = 0;
};

} // namespace

CellLabels
labelCells(const Delaunay3D& dt, const std::vector<char>* seen, unsigned threads)
{
  const std::size_t nc = dt.numCells(), np = dt.numPoints();
  // At unit scale (a power of two, exact): the labels do not change when the
  // points are scaled by one, and nothing below over- or underflows.
  double largest = 0.0;
  for (std::size_t i = 0; i < 3 * np; ++i)
    if (std::isfinite(dt.point(0)[i]))
      largest = std::max(largest, std::fabs(dt.point(0)[i]));
  const int scale = largest > 0.0 ? exponentOf(largest) : 0;
  std::vector<double> unit;
  auto makeUnit = [&]() {
    unit.resize(3 * np);
    for (std::size_t i = 0; i < 3 * np; ++i)
      unit[i] = timesPow2(dt.point(0)[i], -scale);
  };
  makeUnit();
  auto point = [&](std::uint32_t v) { return &unit[3 * std::size_t(v)]; };
  // A finite cell's circumsphere: its radius, its centre into \a centre.
  // The centres are not kept (24 bytes a cell, the largest array here on
  // millions of cells): each pass below makes those it needs again, the
  // same numbers from the same points.
  auto sphereOf = [&](std::uint32_t c, double* centre) {
    return cellCircumsphere(point(dt.vertex(c, 0)),
                            point(dt.vertex(c, 1)),
                            point(dt.vertex(c, 2)),
                            point(dt.vertex(c, 3)),
                            centre);
  };
  CellLabels out;
  std::vector<double>& radius = out.radius;
  auto makeRadii = [&]() {
    radius.resize(nc);
    parallelFor(nc, threadCount(threads), [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t c = begin; c < end; ++c) {
        const auto cell = static_cast<std::uint32_t>(c);
        double centre[3];
        radius[c] =
            dt.isInfinite(cell) ? std::numeric_limits<double>::infinity() : sphereOf(cell, centre);
      }
    });
  };
  makeRadii();

  // The poles of each vertex. A hull vertex's first pole is at infinity
  // along the sum of its hull faces' area normals.
  std::vector<double> normal(3 * np, 0.0);
  std::vector<char> on_hull(np, 0);
  const std::vector<std::pair<std::uint32_t, int>> hull = dt.hullFaces(threads);
  for (const auto& hf : hull) {
    std::uint32_t t[3];
    dt.hullTriangle(hf.first, t);
    const double *a = point(t[0]), *b = point(t[1]), *c = point(t[2]);
    double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const int k = unitScale({u, v});
    (void)k; // a direction only
    const double w[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (const std::uint32_t p : t) {
      on_hull[p] = 1;
      for (int j = 0; j < 3; ++j)
        normal[3 * p + j] += w[j];
    }
  }
  // Each vertex's poles are the largest circumspheres among its cells (the
  // first such cell on a tie), found over ranges of cells in parallel: each
  // range keeps its own, merged in range order, which gives the cells one
  // pass in cell order gives. (At most 8 ranges: each holds 4 or 12 bytes a
  // point.)
  const unsigned parts = std::min(threadCount(threads), 8u);
  std::vector<std::uint32_t> pole1(np, kNone), pole2(np, kNone);
  std::vector<std::vector<std::uint32_t>> range_pole(parts);
  auto better = [&](std::uint32_t c, std::uint32_t than) {
    return c != kNone && (than == kNone || radius[c] > radius[than]);
  };
  parallelFor(nc, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    std::vector<std::uint32_t>& pole = t == 0 ? pole1 : range_pole[t];
    if (t > 0)
      pole.assign(np, kNone);
    for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
      if (dt.isInfinite(c) || !std::isfinite(radius[c]))
        continue;
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t p = dt.vertex(c, i);
        if (!on_hull[p] && better(c, pole[p]))
          pole[p] = c;
      }
    }
  });
  for (unsigned t = 1; t < parts; ++t)
    if (!range_pole[t].empty())
      for (std::uint32_t p = 0; p < np; ++p)
        if (better(range_pole[t][p], pole1[p]))
          pole1[p] = range_pole[t][p];
  // The unit direction from each vertex to its first pole, once per vertex.
  std::vector<double> pole_dir(3 * np, 0.0);
  for (std::uint32_t p = 0; p < np; ++p) {
    if (!on_hull[p] && pole1[p] == kNone)
      continue;
    double* dir = &pole_dir[3 * std::size_t(p)];
    double centre[3];
    if (!on_hull[p])
      sphereOf(pole1[p], centre);
    for (int j = 0; j < 3; ++j)
      dir[j] = on_hull[p] ? normal[3 * p + j] : centre[j] - point(p)[j];
    const double n = std::sqrt(dot3(dir, dir));
    if (n > 0.0)
      for (int j = 0; j < 3; ++j)
        dir[j] /= n;
  }
  std::vector<double> pole2_cos(np, 0.0);
  std::vector<std::vector<double>> range_cos(parts);
  // The second poles, and the depth at which each face's two spheres meet,
  // once per face (the flood then reads 16 bytes of its own cell where it
  // read 32 of each neighbour's, and divides nothing), in one pass: both
  // need each cell's centre. The cell with the smaller index writes both
  // sides of a face, so no two threads write one slot. The flood compares
  // offers as floats: the same labels.
  std::vector<std::array<float, 4>> depth(nc);
  parallelFor(nc, parts, [&](std::size_t begin, std::size_t end, unsigned t) {
    std::vector<std::uint32_t>& pole = t == 0 ? pole2 : range_pole[t];
    std::vector<double>& cosines = t == 0 ? pole2_cos : range_cos[t];
    if (t > 0) {
      pole.assign(np, kNone);
      cosines.assign(np, 0.0);
    }
    // The centres made last, by cell id: a cell's neighbours of higher index
    // are mostly needed again within a few thousand cells (sortCells()).
    struct Made
    {
      std::uint32_t cell = kNone;
      double centre[3];
    };
    std::vector<Made> made(std::size_t(1) << 13);
    auto centreOf = [&](std::uint32_t c) {
      Made& m = made[c & (made.size() - 1)];
      if (m.cell != c) {
        m.cell = c;
        sphereOf(c, m.centre);
      }
      return m.centre;
    };
    for (auto c = static_cast<std::uint32_t>(begin); c < end; ++c) {
      const bool round = !dt.isInfinite(c) && std::isfinite(radius[c]);
      double centre[3];
      if (round)
        std::copy(centreOf(c), centreOf(c) + 3, centre);
      for (int i = 0; i < 4 && round; ++i) {
        const std::uint32_t p = dt.vertex(c, i);
        if (!on_hull[p] && pole1[p] == kNone)
          continue;
        const double* dir = &pole_dir[3 * std::size_t(p)];
        double e[3];
        for (int j = 0; j < 3; ++j)
          e[j] = centre[j] - point(p)[j];
        const double ne = std::sqrt(dot3(e, e));
        if (!(ne > 0.0))
          continue;
        const double cosine = dot3(e, dir) / ne;
        if (cosine < 0.0 && better(c, pole[p])) {
          pole[p] = c;
          cosines[p] = cosine;
        }
      }
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t n = dt.neighbor(c, i);
        if (n < c)
          continue;
        const float d = bothRound(radius[c], radius[n])
                            ? float(meetingDepth(centre, radius[c], centreOf(n), radius[n]))
                            : 0.0f; // undecided
        depth[c][i] = d;
        depth[n][dt.mirrorIndex(c, i)] = d;
      }
    }
  });
  for (unsigned t = 1; t < parts; ++t)
    if (!range_pole[t].empty())
      for (std::uint32_t p = 0; p < np; ++p)
        if (better(range_pole[t][p], pole2[p])) {
          pole2[p] = range_pole[t][p];
          pole2_cos[p] = range_cos[t][p];
        }
  range_pole = {};
  range_cos = {};

  // The cells behind the hull: cos = n . (centre - a) / R for the half-space
  // beyond the hull face, n its outward unit normal.
  std::vector<double> beyond(hull.size(), 0.0);
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const std::uint32_t b = dt.neighbor(hull[h].first, hull[h].second);
    if (!std::isfinite(radius[b]))
      continue;
    std::uint32_t t[3];
    dt.hullTriangle(hull[h].first, t);
    const double *a = point(t[0]), *p = point(t[1]), *q = point(t[2]);
    const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    const double v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
    const double w[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double nw = std::sqrt(dot3(w, w));
    double centre[3], e[3];
    sphereOf(b, centre);
    for (int j = 0; j < 3; ++j)
      e[j] = centre[j] - a[j];
    if (nw > 0.0)
      beyond[h] = std::clamp(dot3(w, e) / (nw * radius[b]), -1.0, 1.0);
  }
  // The flood needs the depths and the poles only: on millions of points
  // it is the pipeline's peak of memory, so the rest goes first, the radii
  // too (8 bytes a cell), made again after it.
  unit = std::vector<double>();
  normal = std::vector<double>();
  pole_dir = std::vector<double>();
  radius = std::vector<double>();

  out.inside.assign(nc, 0);
  BucketQueue queue;
  // An offer no better than one the cell already has for that label is
  // dropped: it could only ever pop as stale. Both labels' best side by
  // side, and a settled cell's at +infinity, which no offer beats: one
  // array where there were three, a byte a cell less at the flood.
  constexpr float kDone = std::numeric_limits<float>::infinity();
  std::vector<std::array<float, 2>> best(nc, {-3.0f, -3.0f});
  auto done = [&](std::uint32_t c) { return best[c][0] == kDone; };
  auto finish = [&](std::uint32_t c) { best[c] = {kDone, kDone}; };
  auto offer = [&](std::uint32_t c, bool inside, double confidence) {
    if (c == kNone || !(float(confidence) > best[c][inside])) // done (infinite too): never
      return;
    best[c][inside] = float(confidence);
    queue.push(c << 1 | std::uint32_t(inside), float(confidence));
    // Last in, first out: it is often the next to settle.
    dt.prefetch(c);
    prefetch(&depth[c]);
  };
  auto settle = [&](std::uint32_t c, bool inside) {
    finish(c);
    out.inside[c] = inside;
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t n = dt.neighbor(c, i);
      if (!done(n))
        offer(n, inside, depth[c][i]);
    }
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t p = dt.vertex(c, i);
      if (p == Delaunay3D::kInfinite || on_hull[p] || pole1[p] == kNone || pole2[p] == kNone)
        continue;
      const std::uint32_t other = pole1[p] == c ? pole2[p] : pole2[p] == c ? pole1[p] : kNone;
      if (other != kNone)
        offer(other, !inside, -pole2_cos[p]);
    }
  };
  if (seen)
    for (std::uint32_t c = 0; c < nc; ++c)
      if ((*seen)[c])
        finish(c); // before any offer, so none can take them
  if (seen)
    for (std::uint32_t c = 0; c < nc; ++c)
      if ((*seen)[c])
        settle(c, false);
  for (std::size_t h = 0; h < hull.size(); ++h) { // the infinite cells, in cell order
    finish(hull[h].first);
    offer(dt.neighbor(hull[h].first, hull[h].second), false, beyond[h]);
  }
  for (std::uint32_t p = 0; p < np; ++p)
    if (on_hull[p])
      offer(pole2[p], true, -pole2_cos[p]);

  while (!queue.empty()) {
    const Pending e = queue.pop();
    const std::uint32_t c = e >> 1;
    if (done(c))
      continue;
    settle(c, (e & 1u) != 0);
  }
  queue = BucketQueue(); // empty, but its buckets keep their capacity
  depth = std::vector<std::array<float, 4>>();
  best = std::vector<std::array<float, 2>>();
  makeUnit();
  makeRadii();
  return out;
}

} // namespace detail
} // namespace pcl_gamma
