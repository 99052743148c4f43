/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The selection rules (DESIGN §1.2b): the cap height against a direct
// construction of the circumsphere, the local spacing against brute force,
// and every rule's result through the independent Hamilton validator, on
// bundled and shared data; the refinement only ever lowers the area.

#include "hamilton_validator.h"

#include <pcl_gamma/reconstruction.h>
#include <pcl_gamma/selection_rule.h>
#include <pcl_gamma/xyz_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace
{

using pcl_gamma::SelectionRule;

const SelectionRule kRules[] = {SelectionRule::Gamma, SelectionRule::Cap, SelectionRule::ScaledCap};

/** R - h by the textbook route: solve for the circumcentre o of abcd
 * (2 (p - a) . o = |p|^2 - |a|^2 for p = b, c, d) in long double, then
 * h = (o - m) . n with m the circumcentre of abc, n the unit normal towards
 * d; m is the foot of o on the plane. */
long double
referenceCap(const double* a, const double* b, const double* c, const double* d)
{
  using L = long double;
  L m[3][4];
  const double* p[3] = {b, c, d};
  for (int i = 0; i < 3; ++i) {
    L rhs = 0;
    for (int j = 0; j < 3; ++j) {
      m[i][j] = 2 * (L(p[i][j]) - a[j]);
      rhs += L(p[i][j]) * p[i][j] - L(a[j]) * a[j];
    }
    m[i][3] = rhs;
  }
  for (int col = 0; col < 3; ++col) { // Gaussian elimination, partial pivoting
    int piv = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[piv][col]))
        piv = r;
    std::swap(m[col], m[piv]);
    for (int r = 0; r < 3; ++r)
      if (r != col) {
        const L f = m[r][col] / m[col][col];
        for (int k = col; k < 4; ++k)
          m[r][k] -= f * m[col][k];
      }
  }
  const L o[3] = {m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]};
  const L R = std::sqrt((o[0] - a[0]) * (o[0] - a[0]) + (o[1] - a[1]) * (o[1] - a[1]) +
                        (o[2] - a[2]) * (o[2] - a[2]));
  const L u[3] = {L(b[0]) - a[0], L(b[1]) - a[1], L(b[2]) - a[2]};
  const L v[3] = {L(c[0]) - a[0], L(c[1]) - a[1], L(c[2]) - a[2]};
  L n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const L len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  L towards = 0, h = 0;
  for (int j = 0; j < 3; ++j) {
    n[j] /= len;
    towards += n[j] * (L(d[j]) - a[j]);
  }
  for (int j = 0; j < 3; ++j)
    h += n[j] * (o[j] - a[j]);
  if (towards < 0)
    h = -h;
  return R - h;
}

TEST(CapHeight, MatchesTheCircumsphere)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    double p[4][3];
    for (auto& q : p)
      for (double& x : q)
        x = u(rng);
    const long double ref = referenceCap(p[0], p[1], p[2], p[3]);
    if (!std::isfinite(static_cast<double>(ref)) || ref > 1e3)
      continue; // near-flat: the reference itself is ill-conditioned
    ++checked;
    const double cap = pcl_gamma::capHeight(p[0], p[1], p[2], p[3]);
    EXPECT_NEAR(cap, static_cast<double>(ref), 1e-9 * (1.0 + static_cast<double>(ref)))
        << "trial " << trial;
    EXPECT_GE(cap, 0.0);
  }
  EXPECT_GT(checked, 1900);
}

TEST(CapHeight, KnownCellsAndLimits)
{
  // A regular-ish cell over the unit right triangle: d above the face.
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
  const double high[3] = {0.25, 0.25, 2.0}, low[3] = {0.25, 0.25, 0.01};
  // The sphere through a, b, c and (x, y, z) with the centre above d's side:
  // a tall cell has a small cap, a flat cell (d inside the circumcircle, just
  // above the plane) a huge one.
  EXPECT_LT(pcl_gamma::capHeight(a, b, c, high), pcl_gamma::capHeight(a, b, c, low));
  EXPECT_NEAR(
      pcl_gamma::capHeight(a, b, c, high), static_cast<double>(referenceCap(a, b, c, high)), 1e-12);
  const double in_plane_inside[3] = {0.25, 0.25, 0.0}, in_plane_outside[3] = {2.0, 2.0, 0.0};
  EXPECT_EQ(pcl_gamma::capHeight(a, b, c, in_plane_inside), HUGE_VAL);
  EXPECT_EQ(pcl_gamma::capHeight(a, b, c, in_plane_outside), 0.0);
  const double collinear[3] = {2, 0, 0};
  EXPECT_EQ(pcl_gamma::capHeight(a, b, collinear, high), 0.0); // no circle
}

// The cap is a length: scaling by a power of two scales it exactly, from
// 2^-500 to 2^500 (no under- or overflow inside).
TEST(CapHeight, ScalesWithTheCell)
{
  const double p[4][3] = {{0.1, 0.2, 0.3}, {1.1, 0.25, 0.31}, {0.3, 1.2, 0.2}, {0.4, 0.5, 0.9}};
  const double base = pcl_gamma::capHeight(p[0], p[1], p[2], p[3]);
  for (const int e : {-500, -100, -1, 1, 100, 500}) {
    double q[4][3];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j)
        q[i][j] = std::ldexp(p[i][j], e);
    EXPECT_DOUBLE_EQ(pcl_gamma::capHeight(q[0], q[1], q[2], q[3]), std::ldexp(base, e)) << e;
  }
}

TEST(LocalSpacing, MatchesBruteForceAndSkipsDuplicates)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 300, k = 5;
  std::vector<double> xyz(3 * n);
  for (double& x : xyz)
    x = u(rng);
  std::vector<bool> skip(n, false);
  for (std::size_t i = 0; i < n; i += 7)
    skip[i] = true;
  const std::vector<double> s = pcl_gamma::localSpacing(xyz.data(), n, k, skip);
  ASSERT_EQ(s.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    if (skip[i]) {
      EXPECT_EQ(s[i], 0.0);
      continue;
    }
    std::vector<double> d;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && !skip[j])
        d.push_back(
            std::sqrt((xyz[3 * i] - xyz[3 * j]) * (xyz[3 * i] - xyz[3 * j]) +
                      (xyz[3 * i + 1] - xyz[3 * j + 1]) * (xyz[3 * i + 1] - xyz[3 * j + 1]) +
                      (xyz[3 * i + 2] - xyz[3 * j + 2]) * (xyz[3 * i + 2] - xyz[3 * j + 2])));
    std::sort(d.begin(), d.end());
    double mean = 0.0;
    for (std::size_t j = 0; j < k; ++j)
      mean += d[j] / double(k);
    EXPECT_NEAR(s[i], mean, 1e-12) << i;
  }
}

TEST(SelectionRule, NamesRoundTrip)
{
  for (const SelectionRule r : kRules) {
    SelectionRule back = SelectionRule::Gamma;
    EXPECT_TRUE(pcl_gamma::parseSelectionRule(pcl_gamma::selectionRuleName(r), back));
    EXPECT_EQ(back, r);
  }
  SelectionRule r = SelectionRule::Cap;
  EXPECT_FALSE(pcl_gamma::parseSelectionRule("Gamma", r));
  EXPECT_FALSE(pcl_gamma::parseSelectionRule("", r));
  EXPECT_EQ(r, SelectionRule::Cap);
  EXPECT_EQ(pcl_gamma::ReconstructionOptions().rule, SelectionRule::Cap); // the default
}

/** n points on a bumpy sphere r = 1 + 0.2 sin(5 theta) sin(5 phi), on a spiral. */
std::vector<double>
bumpySphere(int n)
{
  std::vector<double> xyz;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, theta = std::acos(z);
    const double phi = 2.399963229728653 * i;
    const double r = 1.0 + 0.2 * std::sin(5.0 * theta) * std::sin(5.0 * phi);
    xyz.insert(xyz.end(),
               {r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * z});
  }
  return xyz;
}

double
area(const std::vector<double>& xyz, const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  double sum = 0.0;
  for (const auto& t : triangles) {
    const double* a = &xyz[3 * t[0]];
    const double* b = &xyz[3 * t[1]];
    const double* c = &xyz[3 * t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    sum += 0.5 * std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) +
                           std::pow(u[2] * v[0] - u[0] * v[2], 2) +
                           std::pow(u[0] * v[1] - u[1] * v[0], 2));
  }
  return sum;
}

/** Every rule, with and without refinement: complete, a Hamilton polyhedron
 * through every distinct point, the same mesh twice; the refinement never
 * raises the area. */
void
expectEveryRuleValid(const std::vector<double>& xyz, const std::string& name)
{
  const std::vector<std::uint32_t> vertices = pcl_gamma_test::distinctPoints(xyz);
  for (const SelectionRule rule : kRules) {
    double plain_area = 0.0;
    for (const bool refine : {false, true}) {
      SCOPED_TRACE(name + " " + pcl_gamma::selectionRuleName(rule) + (refine ? " refined" : ""));
      pcl_gamma::ReconstructionOptions o;
      o.rule = rule;
      o.refine = refine;
      const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
      ASSERT_TRUE(r.status.complete()) << r.status.message;
      std::string why;
      EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(xyz, vertices, r.triangles, &why)) << why;
      const pcl_gamma::Reconstruction again = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
      EXPECT_EQ(r.triangles, again.triangles);
      const double a = area(xyz, r.triangles);
      if (!refine)
        plain_area = a;
      else
        EXPECT_LE(a, plain_area * (1.0 + 1e-12));
    }
  }
}

TEST(SelectionRule, EveryRuleGivesAHamiltonPolyhedron)
{
  expectEveryRuleValid(bumpySphere(2000), "bumpy sphere");
  std::vector<double> scan;
  std::string error;
  ASSERT_TRUE(
      pcl_gamma::readXyz(std::string(PCL_GAMMA_TEST_DATA_DIR) + "/bunny.pcd.xyz", scan, &error))
      << error;
  expectEveryRuleValid(scan, "bunny scan");
  ASSERT_TRUE(
      pcl_gamma::readXyz(std::string(PCL_GAMMA_TEST_DATA_DIR) + "/lamppost.pcd.xyz", scan, &error))
      << error;
  expectEveryRuleValid(scan, "lamppost (duplicates)");
}

TEST(SelectionRuleShared, EveryRuleOnTheClosedModels)
{
  const std::string dir = PCL_GAMMA_SHARED_DATA_DIR;
  if (!std::ifstream(dir + "/bunny.off.xyz").good())
    GTEST_SKIP() << "../shared/data is not beside the checkout";
  for (const char* model : {"bunny.off", "spot.obj", "fandisk.off", "cheburashka.off"}) {
    std::vector<double> xyz;
    std::string error;
    ASSERT_TRUE(pcl_gamma::readXyz(dir + "/" + model + ".xyz", xyz, &error)) << error;
    expectEveryRuleValid(xyz, model);
  }
}

/** Mean over the mesh's triangle centroids of |r - r(theta, phi)|: how far the
 * mesh is from the bumpy sphere, radially (a stand-in for the distance). */
double
radialError(const std::vector<double>& xyz, const std::vector<std::array<std::uint32_t, 3>>& tris)
{
  double sum = 0.0;
  for (const auto& t : tris) {
    double p[3] = {0, 0, 0};
    for (const std::uint32_t v : t)
      for (int j = 0; j < 3; ++j)
        p[j] += xyz[3 * v + j] / 3.0;
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double theta = std::acos(p[2] / r), phi = std::atan2(p[1], p[0]);
    sum += std::fabs(r - (1.0 + 0.2 * std::sin(5.0 * theta) * std::sin(5.0 * phi)));
  }
  return sum / double(tris.size());
}

// DESIGN §1.2b: the paper's rule bridges concavities; cap follows the shape.
// Measured at 3,000 points: 0.0127 (gamma) against 0.0066 (cap); a flat
// triangle's centroid is off the curved surface even in a perfect mesh, so
// the ratio is smaller than that of the true distances.
TEST(SelectionRule, CapFollowsTheBumpsCloserThanGamma)
{
  const std::vector<double> xyz = bumpySphere(3000);
  double error[2];
  for (int i = 0; i < 2; ++i) {
    pcl_gamma::ReconstructionOptions o;
    o.inflate = false; // the carving rules alone
    o.rule = i == 0 ? SelectionRule::Gamma : SelectionRule::Cap;
    const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
    ASSERT_TRUE(r.status.complete());
    error[i] = radialError(xyz, r.triangles);
  }
  EXPECT_LT(error[1], 0.75 * error[0]) << "gamma " << error[0] << ", cap " << error[1];
}

// The one locking input of the corpus on which cap locks too (a torus, 600
// points): the γ(c) augmentation carries cap's carving on with cap's keys.
TEST(SelectionRule, CapLocksAndTheAugmentationCarriesItOn)
{
  std::vector<double> xyz;
  std::string error;
  ASSERT_TRUE(pcl_gamma::readXyz(std::string(PCL_GAMMA_TEST_DATA_DIR) +
                                     "/locking/nonuniform_clustered_torus_600.xyz",
                                 xyz,
                                 &error))
      << error;
  pcl_gamma::ReconstructionOptions o;
  ASSERT_EQ(o.rule, SelectionRule::Cap);
  o.inflate = false; // the carving alone
  o.auto_augment = false;
  const pcl_gamma::Reconstruction locked = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
  EXPECT_EQ(locked.status.code, pcl_gamma::ReconstructionStatus::Code::Locked);
  o.auto_augment = true;
  const pcl_gamma::Reconstruction r = pcl_gamma::reconstruct(xyz.data(), xyz.size() / 3, o);
  ASSERT_TRUE(r.status.complete()) << r.status.message;
  EXPECT_LT(r.status.c_used, 0.0);
  EXPECT_GT(r.status.cells_removed_gamma, 0u);
  std::string why;
  EXPECT_TRUE(pcl_gamma_test::isHamiltonPolyhedron(
      xyz, pcl_gamma_test::distinctPoints(xyz), r.triangles, &why))
      << why;
}

} // namespace
