/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Distances between a mesh and a ground-truth mesh; see mesh_distance.h.

#include "mesh_distance.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <utility>

namespace pcl_gamma_bench
{
namespace
{

// ---------------------------------------------------------------------------
// Mesh files.

/** \brief The line without a '#' comment and surrounding blanks. */
std::string
stripComment(const std::string& line)
{
  std::string s = line.substr(0, line.find('#'));
  const std::size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return std::string();
  const std::size_t last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/** \brief Appends the fan triangulation of polygon \a face (k >= 3). */
bool
addFan(Mesh& mesh, const std::vector<long long>& face, std::string& error)
{
  if (face.size() < 3) {
    error = "a face has fewer than 3 vertices";
    return false;
  }
  for (const long long v : face)
    if (v < 0 || v >= static_cast<long long>(mesh.vertices.size())) {
      error = "a face refers to vertex " + std::to_string(v) + " of " +
              std::to_string(mesh.vertices.size());
      return false;
    }
  for (std::size_t k = 1; k + 1 < face.size(); ++k)
    mesh.triangles.push_back({static_cast<std::uint32_t>(face[0]),
                              static_cast<std::uint32_t>(face[k]),
                              static_cast<std::uint32_t>(face[k + 1])});
  return true;
}

/** \brief OFF: "OFF", "nv nf ne", nv lines "x y z", nf lines "k i0 .. ik-1"
 * (anything after the k indices, e.g. a colour, is ignored). */
bool
readOff(std::istream& in, Mesh& mesh, std::string& error)
{
  std::string line;
  std::vector<std::string> content; // non-blank lines without comments
  while (std::getline(in, line)) {
    const std::string s = stripComment(line);
    if (!s.empty())
      content.push_back(s);
  }
  if (content.empty() || content[0].compare(0, 3, "OFF") != 0) {
    error = "no OFF header";
    return false;
  }
  std::size_t next = 0;
  std::istringstream header(content[0].substr(3)); // counts may follow "OFF"
  long long nv = -1, nf = -1;
  if (!(header >> nv >> nf)) {
    if (content.size() < 2) {
      error = "no vertex and face counts";
      return false;
    }
    std::istringstream counts(content[1]);
    if (!(counts >> nv >> nf)) {
      error = "bad counts line '" + content[1] + "'";
      return false;
    }
    next = 2;
  }
  else
    next = 1;
  if (nv < 0 || nf < 0 || content.size() < next + std::size_t(nv) + std::size_t(nf)) {
    error = "the file has fewer lines than its counts say";
    return false;
  }
  for (long long i = 0; i < nv; ++i) {
    std::istringstream ls(content[next++]);
    Vec3 p;
    if (!(ls >> p.x >> p.y >> p.z)) {
      error = "bad vertex line '" + content[next - 1] + "'";
      return false;
    }
    mesh.vertices.push_back(p);
  }
  std::vector<long long> face;
  for (long long i = 0; i < nf; ++i) {
    std::istringstream ls(content[next++]);
    long long k = 0;
    if (!(ls >> k) || k < 0) {
      error = "bad face line '" + content[next - 1] + "'";
      return false;
    }
    face.assign(std::size_t(k), 0);
    for (long long& v : face)
      if (!(ls >> v)) {
        error = "bad face line '" + content[next - 1] + "'";
        return false;
      }
    if (!addFan(mesh, face, error))
      return false;
  }
  return true;
}

/** \brief OBJ: "v x y z" and "f a b c .." with 1-based (or negative,
 * relative) indices, each possibly written a/b/c; other lines are ignored. */
bool
readObj(std::istream& in, Mesh& mesh, std::string& error)
{
  std::string line;
  std::vector<long long> face;
  while (std::getline(in, line)) {
    std::istringstream ls(stripComment(line));
    std::string tag;
    if (!(ls >> tag))
      continue;
    if (tag == "v") {
      Vec3 p;
      if (!(ls >> p.x >> p.y >> p.z)) {
        error = "bad vertex line '" + line + "'";
        return false;
      }
      mesh.vertices.push_back(p);
    }
    else if (tag == "f") {
      face.clear();
      std::string token;
      while (ls >> token) {
        char* end = nullptr;
        const long long v = std::strtoll(token.c_str(), &end, 10);
        if (end == token.c_str() || (*end != '\0' && *end != '/') || v == 0) {
          error = "bad face line '" + line + "'";
          return false;
        }
        face.push_back(v > 0 ? v - 1 : static_cast<long long>(mesh.vertices.size()) + v);
      }
      if (!addFan(mesh, face, error))
        return false;
    }
  }
  return true;
}

} // namespace

bool
endsWith(const std::string& s, const std::string& suffix)
{
  if (s.size() < suffix.size())
    return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i])
      return false;
  return true;
}

/** \brief Reads an OBJ file (name ending in .obj) or else an OFF file. */
bool
readMesh(const std::string& path, Mesh& mesh, std::string& error)
{
  std::ifstream in(path);
  if (!in) {
    error = "cannot open '" + path + "'";
    return false;
  }
  const bool ok = endsWith(path, ".obj") ? readObj(in, mesh, error) : readOff(in, mesh, error);
  if (!ok) {
    error = path + ": " + error;
    return false;
  }
  if (mesh.triangles.empty()) {
    error = path + ": no faces";
    return false;
  }
  return true;
}

bool
writeAsciiPly(const std::string& path,
              const std::vector<double>& xyz,
              const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    return false;
  const std::size_t n = xyz.size() / 3;
  std::fprintf(f,
               "ply\nformat ascii 1.0\nelement vertex %zu\nproperty double x\nproperty double "
               "y\nproperty double z\nelement face %zu\nproperty list uchar int "
               "vertex_indices\nend_header\n",
               n,
               triangles.size());
  for (std::size_t i = 0; i < n; ++i)
    std::fprintf(f, "%.17g %.17g %.17g\n", xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  for (const auto& t : triangles)
    std::fprintf(f, "3 %u %u %u\n", t[0], t[1], t[2]);
  return std::fclose(f) == 0;
}

namespace
{

// ---------------------------------------------------------------------------
// Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5:
// find the Voronoi region of the triangle's vertices, edges or face that
// contains p, and project p on that feature).

Vec3
closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  if (!(len2 > 0.0))
    return a;
  const double t = std::min(1.0, std::max(0.0, dot(p - a, ab) / len2));
  return a + t * ab;
}

Vec3
closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return a; // vertex region a
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return b; // vertex region b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0)
    return a + (d1 / (d1 - d3)) * ab; // edge region ab
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return c; // vertex region c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0)
    return a + (d2 / (d2 - d6)) * ac; // edge region ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 && (d4 - d3) + (d5 - d6) > 0.0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b); // edge region bc
  // Face region. In exact arithmetic va + vb + vc = |ab x ac|^2 and v, w, 1 - v - w
  // are in [0, 1] here; for a (nearly) degenerate triangle rounding breaks both.
  const double sum = va + vb + vc;
  if (sum > 1e-12 * norm2(ab) * norm2(ac) && std::isfinite(sum)) {
    const double v = vb / sum, w = vc / sum;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0)
      return a + v * ab + w * ac;
  }
  // Degenerate (near zero-area) triangle: the nearest point of its three edges.
  const Vec3 q[3] = {
      closestOnSegment(p, a, b), closestOnSegment(p, b, c), closestOnSegment(p, c, a)};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (norm2(q[k] - p) < norm2(q[best] - p))
      best = k;
  return q[best];
}

// ---------------------------------------------------------------------------
// Bounding-volume hierarchy over a mesh's triangles: binary, split at the
// median centroid along the longest axis of the centroids' box, leaves of at
// most kLeafSize triangles. Nearest-triangle queries descend the nearer child
// first and skip boxes farther than the best distance found so far.

class TriangleBvh
{
public:
  explicit TriangleBvh(const Mesh& mesh) : mesh_(mesh)
  {
    const std::size_t n = mesh.triangles.size();
    order_.resize(n);
    centroid_.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      order_[t] = static_cast<std::uint32_t>(t);
      centroid_[t] = (1.0 / 3.0) * (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2));
    }
    nodes_.reserve(2 * n / kLeafSize + 2);
    if (n > 0)
      build(0, n);
  }

  /** \brief Squared distance from \a p to the nearest triangle. */
  double
  nearest2(const Vec3& p) const
  {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty())
      return best;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (boxDistance2(node, p) >= best)
        continue;
      if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
          const std::size_t t = order_[i];
          const Vec3 q =
              closestOnTriangle(p, mesh_.corner(t, 0), mesh_.corner(t, 1), mesh_.corner(t, 2));
          best = std::min(best, norm2(q - p));
        }
        continue;
      }
      // Inner node: children first and first + 1. Push the farther one first
      // so that the nearer one is searched first.
      const std::uint32_t l = node.first, r = node.first + 1;
      const double dl = boxDistance2(nodes_[l], p), dr = boxDistance2(nodes_[r], p);
      if (dl <= dr) {
        stack[top++] = r;
        stack[top++] = l;
      }
      else {
        stack[top++] = l;
        stack[top++] = r;
      }
    }
    return best;
  }

private:
  static constexpr std::size_t kLeafSize = 4;

  struct Node
  {
    Vec3 lo, hi;
    std::uint32_t first; // leaf: first index into order_; inner: left child
    std::uint32_t count; // leaf: number of triangles; inner: 0
  };

  static double
  boxDistance2(const Node& node, const Vec3& p)
  {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double x = coord(p, k), lo = coord(node.lo, k), hi = coord(node.hi, k);
      const double d = x < lo ? lo - x : x > hi ? x - hi : 0.0;
      d2 += d * d;
    }
    return d2;
  }

  /** \brief Builds the node for order_[begin, end) and returns its index. The
   * two children of an inner node are stored next to each other. */
  std::uint32_t
  build(std::size_t begin, std::size_t end)
  {
    const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node());
    fill(index, begin, end);
    return index;
  }

  void
  fill(std::uint32_t index, std::size_t begin, std::size_t end)
  {
    const double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf}, clo = lo, chi = hi;
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t t = order_[i];
      for (int k = 0; k < 3; ++k)
        grow(lo, hi, mesh_.corner(t, k));
      grow(clo, chi, centroid_[t]);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    if (end - begin <= kLeafSize) {
      nodes_[index].first = static_cast<std::uint32_t>(begin);
      nodes_[index].count = static_cast<std::uint32_t>(end - begin);
      return;
    }
    const Vec3 extent = chi - clo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + std::ptrdiff_t(begin),
                     order_.begin() + std::ptrdiff_t(mid),
                     order_.begin() + std::ptrdiff_t(end),
                     [&](std::uint32_t s, std::uint32_t t) {
                       return coord(centroid_[s], axis) < coord(centroid_[t], axis);
                     });
    const std::uint32_t left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node());
    nodes_.push_back(Node());
    nodes_[index].first = left;
    nodes_[index].count = 0;
    fill(left, begin, mid);
    fill(left + 1, mid, end);
  }

  static void
  grow(Vec3& lo, Vec3& hi, const Vec3& p)
  {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }

  const Mesh& mesh_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> centroid_;
  std::vector<Node> nodes_;
};

// ---------------------------------------------------------------------------
// Sampling uniformly by area.

/** \brief Uniform in [0, 1) from the top 53 bits of the engine's output (not
 * std::uniform_real_distribution, whose algorithm the standard leaves open). */
double
uniform01(std::mt19937_64& engine)
{
  return double(engine() >> 11) * 0x1.0p-53;
}

/** \brief \a k points uniformly distributed over the area of \a mesh: a
 * triangle is chosen with probability proportional to its area (binary search
 * in the cumulative areas), then a point uniformly inside it (two uniform
 * barycentric coordinates, reflected into the triangle when their sum exceeds
 * 1). Empty when the mesh has no area. */
std::vector<Vec3>
sampleByArea(const Mesh& mesh, std::size_t k, std::uint64_t seed)
{
  const std::size_t n = mesh.triangles.size();
  std::vector<double> cumulative(n);
  double total = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3 a = mesh.corner(t, 0);
    total += 0.5 * std::sqrt(norm2(cross(mesh.corner(t, 1) - a, mesh.corner(t, 2) - a)));
    cumulative[t] = total;
  }
  std::vector<Vec3> samples;
  if (!(total > 0.0) || !std::isfinite(total))
    return samples;
  samples.reserve(k);
  std::mt19937_64 engine(seed);
  for (std::size_t i = 0; i < k; ++i) {
    const double u = uniform01(engine) * total;
    // First triangle whose cumulative area exceeds u: zero-area triangles
    // (equal cumulative values) are never chosen.
    std::size_t t =
        std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    t = std::min(t, n - 1);
    double r1 = uniform01(engine), r2 = uniform01(engine);
    if (r1 + r2 > 1.0) {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    const Vec3 a = mesh.corner(t, 0);
    samples.push_back(a + r1 * (mesh.corner(t, 1) - a) + r2 * (mesh.corner(t, 2) - a));
  }
  return samples;
}

/** \brief Largest and mean distance from \a samples to the mesh of \a bvh
 * (NaN for no samples). */
void
directed(const std::vector<Vec3>& samples, const TriangleBvh& bvh, double& max, double& mean)
{
  max = samples.empty() ? std::nan("") : 0.0;
  double sum = 0.0;
  for (const Vec3& p : samples) {
    const double d = std::sqrt(bvh.nearest2(p));
    max = std::max(max, d);
    sum += d;
  }
  mean = samples.empty() ? std::nan("") : sum / double(samples.size());
}

constexpr std::uint64_t kTruthSeed = 0x7275746873656564ull; // fixed: runs are repeatable
constexpr std::uint64_t kMeshSeed = 0x6d65736873656564ull;

} // namespace

double
MeshDistances::hausdorff() const
{
  return std::isnan(hausdorff_truth_to_mesh) || std::isnan(hausdorff_mesh_to_truth)
             ? std::nan("")
             : std::max(hausdorff_truth_to_mesh, hausdorff_mesh_to_truth);
}

double
MeshDistances::mean() const
{
  return 0.5 * (mean_truth_to_mesh + mean_mesh_to_truth);
}

struct DistanceReference::Impl
{
  explicit Impl(Mesh mesh, std::size_t k) : truth(std::move(mesh)), bvh(truth), samples(k)
  {
    const double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (const Vec3& p : truth.vertices) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    diagonal = std::sqrt(norm2(hi - lo));
    truth_samples = sampleByArea(truth, samples, kTruthSeed);
  }

  Mesh truth;
  TriangleBvh bvh;
  std::size_t samples;
  double diagonal = 0.0;
  std::vector<Vec3> truth_samples;
};

DistanceReference::DistanceReference(Mesh truth, std::size_t samples)
: impl_(new Impl(std::move(truth), samples))
{}

DistanceReference::~DistanceReference() = default;

double
DistanceReference::diagonal() const
{
  return impl_->diagonal;
}

const Mesh&
DistanceReference::truth() const
{
  return impl_->truth;
}

MeshDistances
DistanceReference::measure(const Mesh& mesh) const
{
  const TriangleBvh mesh_bvh(mesh);
  MeshDistances d;
  directed(impl_->truth_samples, mesh_bvh, d.hausdorff_truth_to_mesh, d.mean_truth_to_mesh);
  directed(sampleByArea(mesh, impl_->samples, kMeshSeed),
           impl_->bvh,
           d.hausdorff_mesh_to_truth,
           d.mean_mesh_to_truth);
  const double diagonal = impl_->diagonal;
  d.hausdorff_truth_to_mesh /= diagonal;
  d.mean_truth_to_mesh /= diagonal;
  d.hausdorff_mesh_to_truth /= diagonal;
  d.mean_mesh_to_truth /= diagonal;
  return d;
}

} // namespace pcl_gamma_bench
