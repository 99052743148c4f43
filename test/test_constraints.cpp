/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Constraint faces in 3D (DESIGN §1.5): faces of a true surface that the
// unconstrained run gets wrong, given as constraints, all come out in a
// Hamilton polyhedron (the independent validator), on a shape made here with
// its true mesh, on faces that are not Delaunay and on the shared models;
// a face that no mesh through every point can hold is reported like a lock;
// every bad constraint gets its error before any work; and no constraints
// give exactly the unconstrained result.

#include "hamilton_validator.h"

#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/gamma_constriction.h>
#include <pcl_gamma/reconstruction.h>
#include <pcl_gamma/xyz_io.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using pcl_gamma::Reconstruction;
using pcl_gamma::ReconstructionOptions;
using Code = pcl_gamma::ReconstructionStatus::Code;
using Face = std::array<std::uint32_t, 3>;
using Faces = std::vector<std::vector<std::uint32_t>>;

constexpr double kPi = 3.14159265358979323846;

std::string
testData(const std::string& name)
{
  return std::string(PCL_GAMMA_TEST_DATA_DIR) + "/" + name;
}

Face
sorted(Face f)
{
  std::sort(f.begin(), f.end());
  return f;
}

std::set<Face>
faceSet(const std::vector<Face>& triangles)
{
  std::set<Face> s;
  for (const Face& t : triangles)
    s.insert(sorted(t));
  return s;
}

Reconstruction
run(const std::vector<double>& xyz, const Faces& constraints = {})
{
  ReconstructionOptions o;
  o.constraint_faces = constraints;
  return pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
}

/** A closed surface and its true mesh: a sphere with bumps of a fifth of
 * its radius (so it has concave parts), sampled on jittered rings of
 * latitude; the mesh joins neighbouring rings and closes at the poles. */
struct TrueShape
{
  std::vector<double> xyz;
  std::vector<Face> faces;
};

TrueShape
bumpySphere(int rings, int per_ring, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  TrueShape s;
  auto add = [&](double theta, double phi) {
    const double r = 1.0 + 0.2 * std::sin(4.0 * theta) * std::sin(3.0 * phi) * std::sin(phi);
    s.xyz.insert(s.xyz.end(),
                 {r * std::sin(phi) * std::cos(theta),
                  r * std::sin(phi) * std::sin(theta),
                  r * std::cos(phi)});
  };
  add(0.0, 0.0); // north pole: vertex 0
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < per_ring; ++i)
      add(2.0 * kPi * (i + jitter(rng)) / per_ring,
          kPi * (j + 1 + 0.5 * jitter(rng)) / (rings + 1));
  add(0.0, kPi); // south pole: the last vertex
  const auto v = [&](int j, int i) { return std::uint32_t(1 + j * per_ring + (i % per_ring)); };
  const std::uint32_t south = std::uint32_t(1 + rings * per_ring);
  for (int i = 0; i < per_ring; ++i) {
    s.faces.push_back({0, v(0, i), v(0, i + 1)});
    s.faces.push_back({south, v(rings - 1, i + 1), v(rings - 1, i)});
    for (int j = 0; j + 1 < rings; ++j) {
      s.faces.push_back({v(j, i), v(j + 1, i), v(j + 1, i + 1)});
      s.faces.push_back({v(j, i), v(j + 1, i + 1), v(j, i + 1)});
    }
  }
  return s;
}

/** Up to \a n faces of \a truth that \a result lacks, no two sharing a
 * vertex, in a shuffled but fixed order. */
Faces
wrongFaces(const std::vector<Face>& truth, const std::vector<Face>& result, std::size_t n)
{
  const std::set<Face> have = faceSet(result);
  std::vector<Face> missing;
  for (const Face& f : truth)
    if (!have.count(sorted(f)))
      missing.push_back(f);
  std::mt19937 rng(5);
  std::shuffle(missing.begin(), missing.end(), rng);
  Faces out;
  std::set<std::uint32_t> used;
  for (const Face& f : missing) {
    if (used.count(f[0]) || used.count(f[1]) || used.count(f[2]))
      continue;
    used.insert(f.begin(), f.end());
    out.push_back({f[0], f[1], f[2]});
    if (out.size() == n)
      break;
  }
  return out;
}

/** The result is a complete Hamilton polyhedron holding every face of \a f. */
void
expectHolds(const std::vector<double>& xyz, const Reconstruction& r, const Faces& f)
{
  ASSERT_EQ(r.status.code, Code::Complete) << r.status.message;
  EXPECT_TRUE(r.status.constraints_missing.empty());
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
      xyz, pcl_gamma_test::distinctPoints(xyz), r.triangles, &why))
      << why;
  const std::set<Face> have = faceSet(r.triangles);
  for (const auto& g : f)
    EXPECT_TRUE(have.count(sorted({g[0], g[1], g[2]}))) << g[0] << " " << g[1] << " " << g[2];
}

/** The triangles that are faces of the Delaunay tetrahedrization of \a xyz. */
std::set<Face>
delaunayFaces(const std::vector<double>& xyz)
{
  pcl_gamma::Delaunay3D dt;
  EXPECT_TRUE(dt.build(xyz.data(), xyz.size() / 3));
  std::set<Face> faces;
  for (std::uint32_t c = 0; c < dt.numCells(); ++c)
    for (int skip = 0; skip < 4; ++skip) {
      Face f{};
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip)
          f[k++] = dt.vertex(c, i);
      if (std::find(f.begin(), f.end(), pcl_gamma::Delaunay3D::kInfinite) == f.end())
        faces.insert(sorted(f));
    }
  return faces;
}

TEST(Constraints, TrueFacesTheRunMissesComeOut)
{
  for (const unsigned seed : {1u, 2u, 3u}) {
    const TrueShape shape = bumpySphere(14, 28, seed);
    const Reconstruction free = run(shape.xyz);
    ASSERT_EQ(free.status.code, Code::Complete) << free.status.message;
    const Faces f = wrongFaces(shape.faces, free.triangles, 25);
    ASSERT_EQ(f.size(), 25u) << "the unconstrained run got too much right to test with";
    const Reconstruction r = run(shape.xyz, f);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectHolds(shape.xyz, r, f);
    EXPECT_GT(r.status.constraint_flips, 0u);
    // The mesh is no longer a union of Delaunay cells; the volume is still
    // that of its triangles.
    EXPECT_TRUE(r.interior_tetrahedra.empty());
    EXPECT_GT(r.volume, 0.0);
  }
}

TEST(Constraints, FacesThatAreNotDelaunay)
{
  // True faces that no Delaunay tetrahedron has: the graph does not hold
  // them, so they must be added.
  const TrueShape shape = bumpySphere(14, 28, 4);
  const std::set<Face> delaunay = delaunayFaces(shape.xyz);
  Faces f;
  std::set<std::uint32_t> used;
  for (const Face& t : shape.faces)
    if (!delaunay.count(sorted(t)) && !used.count(t[0]) && !used.count(t[1]) && !used.count(t[2]) &&
        f.size() < 10) {
      used.insert(t.begin(), t.end());
      f.push_back({t[0], t[1], t[2]});
    }
  ASSERT_GE(f.size(), 5u);
  const Reconstruction r = run(shape.xyz, f);
  expectHolds(shape.xyz, r, f);
}

TEST(Constraints, NoneGiveTheUnconstrainedResultExactly)
{
  std::vector<double> xyz;
  ASSERT_TRUE(pcl_gamma::readXyz(testData("bunny.pcd.xyz"), xyz));
  const Reconstruction free = run(xyz);
  ASSERT_EQ(free.status.code, Code::Complete);
  const Reconstruction empty = run(xyz, {});
  EXPECT_EQ(empty.triangles, free.triangles);
  EXPECT_EQ(empty.interior_tetrahedra, free.interior_tetrahedra);
  EXPECT_EQ(empty.volume, free.volume);
  // Faces already in the result change nothing either (in any orientation).
  Faces present;
  for (std::size_t t = 0; t < free.triangles.size(); t += 97)
    present.push_back({free.triangles[t][2], free.triangles[t][1], free.triangles[t][0]});
  const Reconstruction same = run(xyz, present);
  EXPECT_EQ(same.triangles, free.triangles);
  EXPECT_EQ(same.status.constraint_flips, 0u);
  EXPECT_EQ(same.status.code, Code::Complete);
}

TEST(Constraints, AFaceNoMeshCanHoldIsReportedLikeALock)
{
  // Point 8 lies inside triangle 0 1 2 (on the cube's bottom face): no
  // surface through every point has that triangle as a face.
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
    xyz.insert(xyz.end(), {double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  xyz.insert(xyz.end(), {0.25, 0.25, 0.0});
  xyz.insert(xyz.end(), {0.5, 0.5, 0.5});
  const Reconstruction r = run(xyz, {{0, 1, 2}, {4, 5, 7}});
  EXPECT_EQ(r.status.code, Code::Locked);
  EXPECT_EQ(r.status.constraints_missing, std::vector<std::size_t>{0});
  EXPECT_NE(r.status.message.find("constraint face 0"), std::string::npos) << r.status.message;
  EXPECT_TRUE(r.status.inside.empty());
  // What is returned is still a Hamilton polyhedron, with the face it could hold.
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
      xyz, pcl_gamma_test::distinctPoints(xyz), r.triangles, &why))
      << why;
  EXPECT_TRUE(faceSet(r.triangles).count({4, 5, 7}));
}

TEST(Constraints, BadConstraintsGetTheirErrorBeforeAnyWork)
{
  // Ten points, a copy of one and a point on a line through two.
  std::vector<double> xyz = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0, 4, 4, 4, 4,
                             1, 1, 3, 3, 1, 1, 1, 3, 1, 2, 2, 0, 2, 2, 4};
  xyz.insert(xyz.end(), {0, 0, 0}); // point 10 repeats point 0
  xyz.insert(xyz.end(), {2, 2, 2}); // point 11: on the line through 0 and 4
  struct Case
  {
    Faces faces;
    const char* message;
  };
  const std::vector<Case> cases = {
      {{{0, 1, 12}}, "refers to point 12, but there are 12 points"},
      {{{0, 1, 2}, {3, 3, 4}}, "constraint face 1 repeats a vertex"},
      {{{10, 1, 0}}, "two of its points are at the same coordinates"},
      {{{0, 1, 2, 3}}, "has 4 vertices"},
      {{{0, 1}}, "has 2 vertices"},
      {{{0, 11, 4}}, "degenerate"},
      {{{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}, "constraint faces 0, 1 and 2 share an edge"},
      // Edge 0-4 pierces triangle 5 6 7 at its centroid.
      {{{5, 6, 7}, {0, 4, 1}}, "constraint faces 0 and 1 cross"},
  };
  for (const Case& c : cases) {
    const Reconstruction r = run(xyz, c.faces);
    EXPECT_EQ(r.status.code, Code::BadInput) << c.message;
    EXPECT_NE(r.status.message.find(c.message), std::string::npos)
        << "expected '" << c.message << "', got '" << r.status.message << "'";
    EXPECT_TRUE(r.triangles.empty());
    EXPECT_EQ(r.status.seconds_delaunay, 0.0) << "the check must come before any work";
  }
}

TEST(Constraints, ThePapersCarvingAndTheAugmentation)
{
  // The paper's rule on inputs where it locks at c = 0, so that the γ(c)
  // augmentation runs; the constraints are faces of the default mesh (a
  // previous reconstruction's triangles) that the carving's mesh lacks. The
  // carving keeps those it reaches; the flips bring in most of the rest
  // (where the carving's sheets over concavities lie far from them), and
  // every one left out is reported. Which 10 faces are drawn, and so how
  // many go in, depends on ties the cell order breaks: over 16 draws 261 of
  // 320 went in with the cells along a Hilbert curve, 263 in build order;
  // single draws left out between 0 and 9.
  for (const char* name :
       {"pcl_bunny_subset_s17_60pct.xyz", "nonuniform_clustered_torus_600.xyz"}) {
    SCOPED_TRACE(name);
    std::vector<double> xyz;
    ASSERT_TRUE(pcl_gamma::readXyz(testData(std::string("locking/") + name), xyz));
    ReconstructionOptions carve;
    carve.inflate = false;
    carve.rule = pcl_gamma::SelectionRule::Gamma;
    const Reconstruction free = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, carve);
    ASSERT_EQ(free.status.code, Code::Complete);
    ASSERT_GT(free.status.cells_removed_gamma, 0u) << "the augmentation must run here";
    const Faces f = wrongFaces(run(xyz).triangles, free.triangles, 10);
    ASSERT_EQ(f.size(), 10u);
    carve.constraint_faces = f;
    const Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, carve);
    ASSERT_TRUE(r.status.inside.empty());
    std::string why;
    EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
        xyz, pcl_gamma_test::distinctPoints(xyz), r.triangles, &why))
        << why;
    const std::set<Face> have = faceSet(r.triangles);
    std::vector<std::size_t> off;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (!have.count(sorted({f[k][0], f[k][1], f[k][2]})))
        off.push_back(k);
    EXPECT_EQ(r.status.constraints_missing, off);
    EXPECT_EQ(r.status.code, off.empty() ? Code::Complete : Code::Locked);
    EXPECT_LE(off.size(), 5u) << "at least half go in";
  }
}

TEST(Constraints, AFaceOnAPointLeftInsideIsReported)
{
  // The carving locks (no augmentation): a face through a point left
  // inside cannot be brought onto the mesh by flips; it is reported.
  std::vector<double> xyz;
  ASSERT_TRUE(pcl_gamma::readXyz(testData("locking/pcl_bunny_subset_s17_60pct.xyz"), xyz));
  ReconstructionOptions carve;
  carve.inflate = false;
  carve.rule = pcl_gamma::SelectionRule::Gamma;
  carve.auto_augment = false;
  const Reconstruction locked = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, carve);
  ASSERT_EQ(locked.status.code, Code::Locked);
  ASSERT_FALSE(locked.status.inside.empty());
  const Face t = locked.triangles.front();
  carve.constraint_faces = {{t[0], t[1], locked.status.inside.front()}, {t[2], t[1], t[0]}};
  const Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, carve);
  EXPECT_EQ(r.status.code, Code::Locked);
  EXPECT_EQ(r.status.constraints_missing, std::vector<std::size_t>{0});
  EXPECT_EQ(r.status.inside, locked.status.inside);
  EXPECT_TRUE(faceSet(r.triangles).count(sorted(t)));
}

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using GC = pcl::GammaConstriction<pcl::PointXYZ>;

TEST(Constraints, TheClassTakesCloudIndices)
{
  // The shape behind NaN points and outside the indices: constraint faces
  // name cloud points, and the mesh does too.
  const TrueShape shape = bumpySphere(10, 20, 6);
  const std::size_t n = shape.xyz.size() / 3;
  Cloud::Ptr cloud(new Cloud);
  pcl::Indices indices;
  std::vector<int> cloud_of(n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    cloud->push_back(pcl::PointXYZ(nan, nan, nan));
    cloud->push_back(pcl::PointXYZ(5.0f, 5.0f, 5.0f)); // never selected
    cloud_of[i] = int(cloud->size());
    indices.push_back(int(cloud->size() - 2)); // the NaN one: skipped
    indices.push_back(cloud_of[i]);
    cloud->push_back(pcl::PointXYZ(
        float(shape.xyz[3 * i]), float(shape.xyz[3 * i + 1]), float(shape.xyz[3 * i + 2])));
  }
  std::vector<double> as_float;
  for (const auto& p : *cloud)
    if (std::isfinite(p.x) && !(p.x == 5.0f && p.y == 5.0f))
      as_float.insert(as_float.end(), {double(p.x), double(p.y), double(p.z)});
  const Reconstruction free = run(as_float);
  ASSERT_EQ(free.status.code, Code::Complete);
  const Faces f = wrongFaces(shape.faces, free.triangles, 10);
  ASSERT_GE(f.size(), 5u);

  GC gc;
  gc.setInputCloud(cloud);
  gc.setIndices(pcl::IndicesPtr(new pcl::Indices(indices)));
  std::vector<pcl::Vertices> faces(f.size());
  for (std::size_t k = 0; k < f.size(); ++k)
    for (const std::uint32_t v : f[k])
      faces[k].vertices.push_back(cloud_of[v]);
  gc.setConstraintFaces(faces);
  std::vector<pcl::Vertices> mesh;
  gc.reconstruct(mesh);
  ASSERT_TRUE(gc.getStatus().complete()) << gc.getStatus().message;
  std::set<Face> have;
  for (const auto& t : mesh)
    have.insert(sorted({std::uint32_t(t.vertices[0]),
                        std::uint32_t(t.vertices[1]),
                        std::uint32_t(t.vertices[2])}));
  for (const auto& g : faces)
    EXPECT_TRUE(have.count(sorted({std::uint32_t(g.vertices[0]),
                                   std::uint32_t(g.vertices[1]),
                                   std::uint32_t(g.vertices[2])})));
  EXPECT_GT(gc.getStatus().constraint_flips, 0u);

  // Points the class does not use cannot be in a face: a clear error.
  const std::vector<std::pair<int, const char*>> bad = {
      {0, "which is not used"}, // a NaN point
      {1, "which is not used"}, // not in the indices
      {int(cloud->size()), "outside the input cloud"},
      {-1, "outside the input cloud"}};
  for (const auto& [index, message] : bad) {
    std::vector<pcl::Vertices> one(1);
    one[0].vertices = {cloud_of[0], cloud_of[1], index};
    gc.setConstraintFaces(one);
    gc.reconstruct(mesh);
    EXPECT_EQ(gc.getStatus().code, Code::BadInput);
    EXPECT_NE(gc.getStatus().message.find(message), std::string::npos) << gc.getStatus().message;
    EXPECT_TRUE(mesh.empty());
  }
  // No faces again: the unconstrained mesh.
  gc.setConstraintFaces({});
  gc.reconstruct(mesh);
  EXPECT_TRUE(gc.getStatus().complete());
  EXPECT_TRUE(gc.getConstraintFaces().empty());
}

// The shared models (skipped without ../shared): their own meshes are the
// true surfaces, and the points are their vertices.

std::string
sharedData(const std::string& name)
{
  return std::string(PCL_GAMMA_SHARED_DATA_DIR) + "/" + name;
}

/** The triangles of an OFF or OBJ file (polygons fanned). */
bool
readTrueFaces(const std::string& path, std::vector<Face>& faces)
{
  std::ifstream in(path);
  if (!in)
    return false;
  const bool off = path.size() > 4 && path.compare(path.size() - 4, 4, ".off") == 0;
  auto fan = [&](const std::vector<std::uint32_t>& p) {
    for (std::size_t k = 1; k + 1 < p.size(); ++k)
      faces.push_back({p[0], p[k], p[k + 1]});
  };
  std::string line;
  if (off) {
    std::string word;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> word >> nv >> nf >> ne;
    for (std::size_t i = 0; i < nv; ++i)
      std::getline(in >> std::ws, line);
    for (std::size_t i = 0; i < nf; ++i) {
      std::size_t m = 0;
      in >> m;
      std::vector<std::uint32_t> p(m);
      for (auto& v : p)
        in >> v;
      fan(p);
    }
    return bool(in);
  }
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag != "f")
      continue;
    std::vector<std::uint32_t> p;
    for (std::string w; words >> w;)
      p.push_back(std::uint32_t(std::stoul(w.substr(0, w.find('/'))) - 1));
    fan(p);
  }
  return true;
}

TEST(ConstraintsShared, TwentyFiveTrueFacesOnEachModel)
{
  const std::vector<std::string> models = {
      "bunny.off", "spot.obj", "cheburashka.off", "fandisk.off"};
  for (const std::string& m : models) {
    std::vector<double> xyz;
    std::vector<Face> truth;
    if (!pcl_gamma::readXyz(sharedData(m + ".xyz"), xyz) || !readTrueFaces(sharedData(m), truth))
      GTEST_SKIP() << "no ../shared/data (" << m << ")";
    SCOPED_TRACE(m);
    const Reconstruction free = run(xyz);
    ASSERT_EQ(free.status.code, Code::Complete);
    const Faces f = wrongFaces(truth, free.triangles, 25);
    ASSERT_EQ(f.size(), 25u);
    expectHolds(xyz, run(xyz, f), f);
  }
}

} // namespace
