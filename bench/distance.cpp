/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// pcl_gamma_bench distance TRUTH.off POINTS.xyz [--continue THRESHOLD] [--samples K]
//                                              [--no-augment] [--step S]
//
// Reconstructs POINTS (Delaunay + constriction, and the gamma(c) augmentation
// where that locks, c stepping by S) and measures how close the
// reconstructed mesh is to the ground-truth mesh TRUTH (OFF or OBJ). K points
// are drawn uniformly by area on each mesh; for each, the exact Euclidean
// distance to the other mesh is found with a bounding-volume hierarchy over
// its triangles. Prints one JSON line with the sampled symmetric Hausdorff and
// mean distances and both directed values, all divided by the diagonal of the
// truth's bounding box:
//   {"truth":F,"points":N,"triangles":T,"complete":B,"missed":M,"continue":C,
//    "hausdorff":H,"mean":D,"hausdorff_truth_to_mesh":..,"hausdorff_mesh_to_truth":..,
//    "mean_truth_to_mesh":..,"mean_mesh_to_truth":..,"removed_continuation":R}

#include "commands.h"
#include "measure.h"

#include <pcl_gamma/augmentation.h>
#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/xyz_io.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{
namespace
{

int
fail(const std::string& message)
{
  std::fprintf(stderr, "pcl_gamma_bench: distance: %s\n", message.c_str());
  return 1;
}

// ---------------------------------------------------------------------------
// Small vector algebra.

struct Vec3
{
  double x, y, z;
};

inline Vec3
operator+(const Vec3& a, const Vec3& b)
{
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

inline Vec3
operator-(const Vec3& a, const Vec3& b)
{
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

inline Vec3
operator*(double s, const Vec3& a)
{
  return {s * a.x, s * a.y, s * a.z};
}

inline double
dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline Vec3
cross(const Vec3& a, const Vec3& b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline double
norm2(const Vec3& a)
{
  return dot(a, a);
}

inline double
coord(const Vec3& a, int axis)
{
  return axis == 0 ? a.x : axis == 1 ? a.y : a.z;
}

/** \brief A triangle mesh: vertices and vertex-index triples. */
struct Mesh
{
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  Vec3
  corner(std::size_t t, int k) const
  {
    return vertices[triangles[t][k]];
  }
};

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

std::string
jsonString(const std::string& s)
{
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    }
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    }
    else
      out += ch;
  }
  return out + "\"";
}

constexpr std::uint64_t kTruthSeed = 0x7275746873656564ull; // fixed: runs are repeatable
constexpr std::uint64_t kMeshSeed = 0x6d65736873656564ull;

} // namespace

int
runDistance(int argc, char** argv)
{
  const char* const usage =
      "usage: pcl_gamma_bench distance TRUTH.off POINTS.xyz [--continue THRESHOLD] [--samples K] "
      "[--no-augment] [--step S] [--rule gamma|cap|scaled_cap] [--refine]";
  std::string truth_path, points_path;
  pcl_gamma::SelectionRule rule = pcl_gamma::SelectionRule::Gamma;
  bool refine = false;
  double threshold = -std::numeric_limits<double>::infinity();
  std::size_t samples = 200000;
  bool augment = true;
  pcl_gamma::AugmentationOptions aopt;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--no-augment")
      augment = false;
    else if (arg == "--step" && i + 1 < argc) {
      aopt.step = std::strtod(argv[++i], nullptr);
      aopt.gamma_c = -aopt.step;
      if (!(aopt.step > 0.0 && aopt.step <= 1.0))
        return fail("--step must be in (0, 1]");
    }
    else if (arg == "--refine")
      refine = true;
    else if (arg == "--rule" && i + 1 < argc) {
      if (!pcl_gamma::parseSelectionRule(argv[++i], rule))
        return fail(std::string("unknown rule '") + argv[i] + "'");
    }
    else if (arg == "--continue" || arg == "--samples") {
      if (i + 1 >= argc)
        return fail(arg + " needs a value");
      const char* value = argv[++i];
      char* end = nullptr;
      if (arg == "--continue") {
        threshold = std::strtod(value, &end);
        if (end == value || *end != '\0' || std::isnan(threshold))
          return fail(std::string("--continue must be a number, got '") + value + "'");
      }
      else {
        const long long k = std::strtoll(value, &end, 10);
        if (end == value || *end != '\0' || k < 1 || k > 1000000000)
          return fail(std::string("--samples must be a positive integer, got '") + value + "'");
        samples = std::size_t(k);
      }
    }
    else if (!arg.empty() && arg[0] == '-')
      return fail("unknown option '" + arg + "'\n" + usage);
    else if (truth_path.empty())
      truth_path = arg;
    else if (points_path.empty())
      points_path = arg;
    else
      return fail("more than two files ('" + arg + "')\n" + usage);
  }
  if (points_path.empty())
    return fail(std::string("expected TRUTH and POINTS files\n") + usage);

  Mesh truth;
  std::string error;
  if (!readMesh(truth_path, truth, error))
    return fail(error);
  std::vector<double> xyz;
  if (!pcl_gamma::readXyz(points_path, xyz, &error))
    return fail(error);
  const std::size_t n = xyz.size() / 3;

  pcl_gamma::Delaunay3D dt;
  if (!dt.build(xyz))
    return fail(points_path + ": " + dt.status().message);
  pcl_gamma::ConstrictionOptions options;
  options.continuation_threshold = threshold;
  options.key = pcl_gamma::removalKeyFor(rule, dt, 10);
  options.refine = refine;
  aopt.key = options.key;
  pcl_gamma::ConstrictionResult result = pcl_gamma::constrict(dt, options);
  const std::size_t missed_at_c0 = result.inside.size();
  if (augment && result.status == pcl_gamma::ConstrictionResult::Status::Locked)
    result = pcl_gamma::augment(dt, result, aopt);
  if (result.status == pcl_gamma::ConstrictionResult::Status::Invalid ||
      result.status == pcl_gamma::ConstrictionResult::Status::Cancelled)
    return fail(points_path + ": constriction failed: " + result.message);

  // The reconstructed mesh, as it is (also when locked, with vertices inside).
  Mesh mesh;
  mesh.vertices.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    mesh.vertices[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  mesh.triangles = result.triangles;

  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const Vec3& p : truth.vertices) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double diagonal = std::sqrt(norm2(hi - lo));

  const TriangleBvh truth_bvh(truth), mesh_bvh(mesh);
  double h_tm, m_tm, h_mt, m_mt;
  directed(sampleByArea(truth, samples, kTruthSeed), mesh_bvh, h_tm, m_tm);
  directed(sampleByArea(mesh, samples, kMeshSeed), truth_bvh, h_mt, m_mt);
  h_tm /= diagonal;
  m_tm /= diagonal;
  h_mt /= diagonal;
  m_mt /= diagonal;

  const double hausdorff =
      std::isnan(h_tm) || std::isnan(h_mt) ? std::nan("") : std::max(h_tm, h_mt);
  std::printf("{\"rule\":\"%s\",\"refine\":%s,\"removed_refinement\":%zu,\"truth\":%s,\"points\":%"
              "zu,\"triangles\":%zu,\"complete\":%s,\"missed\":%zu,"
              "\"missed_at_c0\":%zu,\"c_used\":%s,\"continue\":%s,\"hausdorff\":%s,\"mean\":%s,"
              "\"hausdorff_truth_to_mesh\":%s,"
              "\"hausdorff_mesh_to_truth\":%s,\"mean_truth_to_mesh\":%s,"
              "\"mean_mesh_to_truth\":%s,\"removed_continuation\":%zu}\n",
              pcl_gamma::selectionRuleName(rule),
              refine ? "true" : "false",
              result.removed_refinement,
              jsonString(truth_path).c_str(),
              n,
              result.triangles.size(),
              result.complete() ? "true" : "false",
              result.inside.size(),
              missed_at_c0,
              jsonNumber(result.gamma_c).c_str(),
              jsonNumber(threshold).c_str(),
              jsonNumber(hausdorff).c_str(),
              jsonNumber(0.5 * (m_tm + m_mt)).c_str(),
              jsonNumber(h_tm).c_str(),
              jsonNumber(h_mt).c_str(),
              jsonNumber(m_tm).c_str(),
              jsonNumber(m_mt).c_str(),
              result.removed_continuation);
  std::fflush(stdout);
  return 0;
}

} // namespace pcl_gamma_bench
