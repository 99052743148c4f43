/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The γ(c) augmentation (DESIGN §1.4): on inputs where the Delaunay carving
// locks, c = 0 reports the lock honestly; the augmentation either completes
// (and the independent validator accepts the mesh) or names what is left,
// with a valid mesh through the rest. Where nothing locks it changes nothing.

#include "hamilton_validator.h"

#include <pcl_gamma/augmentation.h>
#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/reconstruction.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

using pcl_gamma::AugmentationOptions;
using pcl_gamma::ConstrictionResult;
using pcl_gamma::Delaunay3D;
using pcl_gamma::ReconstructionOptions;
using pcl_gamma::ReconstructionStatus;
using pcl_gamma_test::isHamiltonPolyhedron;

/** The corpus locks under the paper's method (DESIGN §1.2: carving from the
 * hull by the gamma-indicator); the default (the inflation, then the cap
 * rule) locks on almost none of it, so these tests name the paper's. */
ReconstructionOptions
paperRule()
{
  ReconstructionOptions o;
  o.inflate = false;
  o.rule = pcl_gamma::SelectionRule::Gamma;
  return o;
}

const std::string kCorpus = std::string(PCL_GAMMA_TEST_DATA_DIR) + "/locking";

std::vector<std::string>
xyzFilesIn(const std::string& dir)
{
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".xyz") == 0)
        names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  return names;
}

/** The corpus was collected with pcl_gamma_reconstruct, which reads points
 * into pcl::PointXYZ: the coordinates are rounded to float as there (two of
 * the jittered lattices lock only so). */
std::vector<double>
load(const std::string& path)
{
  std::vector<double> xyz;
  std::string error;
  EXPECT_TRUE(pcl_gamma::readXyz(path, xyz, &error)) << path << ": " << error;
  for (double& x : xyz)
    x = double(float(x));
  return xyz;
}

std::vector<std::uint32_t>
distinctVertices(const Delaunay3D& dt)
{
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < dt.numPoints(); ++i)
    if (dt.representative(i) == i)
      v.push_back(i);
  return v;
}

/** The vertices the triangles use. */
std::vector<std::uint32_t>
verticesOf(const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  std::vector<std::uint32_t> v;
  for (const auto& t : triangles)
    v.insert(v.end(), t.begin(), t.end());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/** A complete result must be a Hamilton polyhedron through every vertex; a
 * locked one must name exactly the vertices it misses, and be a valid
 * polyhedron through all the others. */
void
checkResult(const std::vector<double>& xyz,
            const Delaunay3D& dt,
            const ConstrictionResult& r,
            const std::string& name)
{
  std::string why;
  const std::vector<std::uint32_t> all = distinctVertices(dt);
  const std::vector<std::uint32_t> used = verticesOf(r.triangles);
  if (r.complete()) {
    EXPECT_TRUE(r.inside.empty()) << name;
    EXPECT_TRUE(isHamiltonPolyhedron(xyz, all, r.triangles, &why)) << name << ": " << why;
  }
  else {
    ASSERT_EQ(r.status, ConstrictionResult::Status::Locked) << name << ": " << r.message;
    EXPECT_FALSE(r.inside.empty()) << name;
    std::vector<std::uint32_t> expected;
    std::set_difference(
        all.begin(), all.end(), r.inside.begin(), r.inside.end(), std::back_inserter(expected));
    EXPECT_EQ(used, expected) << name << ": the vertices reported inside are not those missed";
    EXPECT_TRUE(isHamiltonPolyhedron(xyz, used, r.triangles, &why)) << name << ": " << why;
  }
  EXPECT_EQ(r.vertices_on_hull + r.inside.size(), all.size()) << name;
  EXPECT_GT(r.volume, 0.0) << name;
}

TEST(AugmentationCorpus, LockingInputsLockAtZeroAndAreCarriedFurther)
{
  const std::vector<std::string> files = xyzFilesIn(kCorpus);
  ASSERT_GE(files.size(), 5u) << "the locking corpus is missing from " << kCorpus;
  std::size_t completed = 0;
  for (const std::string& f : files) {
    const std::vector<double> xyz = load(kCorpus + "/" + f);
    Delaunay3D dt;
    ASSERT_TRUE(dt.build(xyz)) << f << ": " << dt.status().message;
    const ConstrictionResult locked = pcl_gamma::constrict(dt);
    EXPECT_EQ(locked.status, ConstrictionResult::Status::Locked) << f << " no longer locks";
    checkResult(xyz, dt, locked, f + " at c = 0");
    const ConstrictionResult r = pcl_gamma::augment(dt, locked);
    checkResult(xyz, dt, r, f + " augmented");
    EXPECT_LT(r.gamma_c, 0.0) << f;
    EXPECT_GE(r.gamma_c, -1.0) << f;
    if (!r.complete()) {
      EXPECT_EQ(r.gamma_c, -1.0) << f << ": gave up before c = -1";
    }
    EXPECT_LE(r.inside.size(), locked.inside.size()) << f;
    completed += r.complete();
    std::printf("[ corpus   ] %-32s %5zu vertices, %4zu inside at c = 0 -> %s (c = %.2f, %zu "
                "cells on gamma(c))\n",
                f.c_str(),
                r.vertices,
                locked.inside.size(),
                r.complete() ? "complete" : (std::to_string(r.inside.size()) + " inside").c_str(),
                r.gamma_c,
                r.removed_gamma);
  }
  std::printf("[ corpus   ] %zu of %zu locking inputs completed\n", completed, files.size());
  EXPECT_GT(completed, 0u);
}

/** Python's random.Random(seed).random() for a small non-negative int seed
 * (MT19937 seeded by init_by_array with one 32-bit word, 53-bit doubles),
 * so the test rebuilds the subsets that make_corpus.py defines. */
class PythonRandom
{
public:
  explicit PythonRandom(std::uint32_t seed)
  {
    constexpr int n = 624;
    std::uint32_t mt[n];
    mt[0] = 19650218u;
    for (int i = 1; i < n; ++i)
      mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + std::uint32_t(i);
    int i = 1;
    for (int k = n; k > 0; --k) { // one key word: the seed
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1664525u)) + seed;
      if (++i >= n) {
        mt[0] = mt[n - 1];
        i = 1;
      }
    }
    for (int k = n - 1; k > 0; --k) {
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1566083941u)) - std::uint32_t(i);
      if (++i >= n) {
        mt[0] = mt[n - 1];
        i = 1;
      }
    }
    mt[0] = 0x80000000u;
    std::stringstream state; // a state read in is twisted before the next draw
    for (const std::uint32_t w : mt)
      state << w << ' ';
    state >> engine_;
  }
  double
  random()
  {
    const std::uint32_t a = std::uint32_t(engine_()) >> 5, b = std::uint32_t(engine_()) >> 6;
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
  }

private:
  std::mt19937 engine_;
};

TEST(AugmentationCorpus, PythonRandomMatchesPython)
{
  PythonRandom r(
      6); // python3 -c "import random; r = random.Random(6); print(r.random(), r.random())"
  EXPECT_EQ(r.random(), 0.793340083761663);
  EXPECT_EQ(r.random(), 0.8219540423197268);
}

// The extended set: subsets of the shared shapes (whose licences keep them
// out of this repository) listed in locking/shared_subsets.txt.
TEST(AugmentationCorpus, SharedSubsets)
{
  std::ifstream list(kCorpus + "/shared_subsets.txt");
  ASSERT_TRUE(list.good());
  std::string name;
  std::uint32_t seed;
  double fraction;
  int found = 0;
  std::size_t completed = 0;
  while (list >> name >> seed >> fraction) {
    const std::string path = std::string(PCL_GAMMA_SHARED_DATA_DIR) + "/" + name;
    if (!std::ifstream(path).good())
      continue;
    ++found;
    const std::vector<double> all = load(path);
    std::vector<double> xyz;
    PythonRandom r(seed);
    for (std::size_t i = 0; i + 2 < all.size(); i += 3)
      if (r.random() < fraction)
        xyz.insert(xyz.end(), {all[i], all[i + 1], all[i + 2]});
    const std::string label = name + " seed " + std::to_string(seed);
    Delaunay3D dt;
    ASSERT_TRUE(dt.build(xyz)) << label;
    const ConstrictionResult locked = pcl_gamma::constrict(dt);
    EXPECT_EQ(locked.status, ConstrictionResult::Status::Locked) << label << " no longer locks";
    const ConstrictionResult aug = pcl_gamma::augment(dt, locked);
    checkResult(xyz, dt, aug, label + " augmented");
    completed += aug.complete();
    std::printf("[ shared   ] %-32s %5zu vertices, %4zu inside at c = 0 -> %s (c = %.2f)\n",
                label.c_str(),
                aug.vertices,
                locked.inside.size(),
                aug.complete() ? "complete"
                               : (std::to_string(aug.inside.size()) + " inside").c_str(),
                aug.gamma_c);
  }
  if (found == 0)
    GTEST_SKIP() << "no ../shared/data here";
  std::printf("[ shared   ] %zu of %d locking subsets completed\n", completed, found);
}

TEST(AugmentationCorpus, ControlsAreUnchanged)
{
  const std::vector<std::string> files = xyzFilesIn(kCorpus + "/controls");
  ASSERT_GE(files.size(), 1u);
  for (const std::string& f : files) {
    const std::vector<double> xyz = load(kCorpus + "/controls/" + f);
    ReconstructionOptions off = paperRule();
    off.auto_augment = false;
    const pcl_gamma::Reconstruction plain = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, off);
    const pcl_gamma::Reconstruction aug =
        pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, paperRule());
    ASSERT_TRUE(plain.status.complete()) << f << ": " << plain.status.message;
    EXPECT_TRUE(aug.status.complete()) << f;
    EXPECT_EQ(plain.triangles, aug.triangles) << f;
    EXPECT_EQ(plain.interior_tetrahedra, aug.interior_tetrahedra) << f;
    EXPECT_EQ(aug.status.c_used, 0.0) << f;
    EXPECT_EQ(aug.status.seconds_augmentation, 0.0) << f;
    EXPECT_EQ(aug.status.cells_removed_gamma, 0u) << f;
  }
}

/** The first file of the corpus that needs c < -0.1 (so that a fixed c is
 * distinguishable from the escalation). */
std::string
fileNeedingEscalation()
{
  for (const std::string& f : xyzFilesIn(kCorpus)) {
    const std::vector<double> xyz = load(kCorpus + "/" + f);
    const pcl_gamma::Reconstruction r =
        pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, paperRule());
    if (r.status.complete() && r.status.c_used < -0.1)
      return f;
  }
  return "";
}

TEST(Augmentation, FixedCDoesNotEscalate)
{
  const std::string f = fileNeedingEscalation();
  ASSERT_FALSE(f.empty()) << "no corpus input needs c below -0.1";
  const std::vector<double> xyz = load(kCorpus + "/" + f);
  ReconstructionOptions fixed = paperRule();
  fixed.gamma_c = -0.1;
  fixed.auto_augment = false;
  const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, fixed);
  EXPECT_EQ(r.status.code, ReconstructionStatus::Code::Locked) << f;
  EXPECT_EQ(r.status.c_used, -0.1) << f;
  EXPECT_FALSE(r.status.inside.empty()) << f;
  EXPECT_NE(r.status.message.find("c = -0.1"), std::string::npos) << r.status.message;
  // The same c with escalation goes on and completes.
  fixed.auto_augment = true;
  const pcl_gamma::Reconstruction e = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, fixed);
  EXPECT_TRUE(e.status.complete()) << f << ": " << e.status.message;
  EXPECT_LT(e.status.c_used, -0.1) << f;
  EXPECT_TRUE(e.interior_tetrahedra.empty()) << f;
  // With c = 0 and no escalation the lock stays.
  ReconstructionOptions none = paperRule();
  none.auto_augment = false;
  const pcl_gamma::Reconstruction z = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, none);
  EXPECT_EQ(z.status.code, ReconstructionStatus::Code::Locked) << f;
  EXPECT_EQ(z.status.c_used, 0.0) << f;
}

TEST(Augmentation, IsDeterministic)
{
  const std::vector<std::string> files = xyzFilesIn(kCorpus);
  ASSERT_FALSE(files.empty());
  const std::vector<double> xyz = load(kCorpus + "/" + files.front());
  const pcl_gamma::Reconstruction a =
      pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, paperRule());
  const pcl_gamma::Reconstruction b =
      pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, paperRule());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.status.c_used, b.status.c_used);
}

TEST(Augmentation, ProgressCanCancel)
{
  const std::vector<std::string> files = xyzFilesIn(kCorpus);
  ASSERT_FALSE(files.empty());
  const std::vector<double> xyz = load(kCorpus + "/" + files.front());
  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const ConstrictionResult locked = pcl_gamma::constrict(dt);
  AugmentationOptions options;
  int calls = 0;
  options.progress = [&](const char* stage, double) {
    EXPECT_STREQ(stage, "augmentation");
    return ++calls < 1;
  };
  const ConstrictionResult r = pcl_gamma::augment(dt, locked, options);
  EXPECT_EQ(r.status, ConstrictionResult::Status::Cancelled) << r.message;
  EXPECT_TRUE(r.triangles.empty());
}

TEST(Augmentation, LeavesOtherResultsAlone)
{
  // A complete constriction (a convex set) is returned as it is.
  std::vector<double> xyz;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    double p[3] = {g(rng), g(rng), g(rng)};
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    xyz.insert(xyz.end(), {p[0] / n, p[1] / n, p[2] / n});
  }
  Delaunay3D dt;
  ASSERT_TRUE(dt.build(xyz));
  const ConstrictionResult c = pcl_gamma::constrict(dt);
  ASSERT_TRUE(c.complete());
  const ConstrictionResult r = pcl_gamma::augment(dt, c);
  EXPECT_EQ(r.triangles, c.triangles);
  EXPECT_EQ(r.gamma_c, 0.0);
}

} // namespace
