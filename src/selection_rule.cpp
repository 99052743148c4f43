/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The selection rules' keys (DESIGN §1.2b), from the circumsphere of the
// cell seen from its face (face_sphere.h), and the local spacing.

#include "face_sphere.h"

#include <pcl_gamma/constriction.h>
#include <pcl_gamma/delaunay2d.h>
#include <pcl_gamma/delaunay3d.h>
#include <pcl_gamma/selection_rule.h>

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_gamma
{

const char*
selectionRuleName(SelectionRule rule)
{
  switch (rule) {
  case SelectionRule::Gamma:
    return "gamma";
  case SelectionRule::Cap:
    return "cap";
  case SelectionRule::ScaledCap:
    return "scaled_cap";
  }
  return "gamma";
}

bool
parseSelectionRule(const std::string& name, SelectionRule& rule)
{
  for (const SelectionRule r : {SelectionRule::Gamma, SelectionRule::Cap, SelectionRule::ScaledCap})
    if (name == selectionRuleName(r)) {
      rule = r;
      return true;
    }
  return false;
}

double
capHeight(const double* a, const double* b, const double* c, const double* d)
{
  const detail::FaceSphere f = detail::faceSphere(a, b, c, d);
  if (!f.valid)
    return 0.0; // a degenerate face: no circle
  if (!(f.t > 0.0))
    return f.q < 0.0 ? std::numeric_limits<double>::infinity()
                     : (f.q > 0.0 ? 0.0 : std::sqrt(f.r2));
  const double h = f.q / (2.0 * f.t), R = std::sqrt(f.r2 + h * h);
  // R - h without cancellation when h > 0: (R^2 - h^2) / (R + h) = r^2 / (R + h).
  const double cap = h > 0.0 ? f.r2 / (R + h) : R - h;
  return detail::timesPow2(cap, f.scale);
}

namespace
{

/** The angle at k of triangle abk, as |u x v|, u . v and |u| |v| with u = a -
 * k, v = b - k, all scaled by a power of two so that no product overflows. */
struct AngleAt
{
  double cross, dot, norms;
};

AngleAt
angleAt(const double* a, const double* b, const double* k)
{
  double u[2] = {a[0] - k[0], a[1] - k[1]}, v[2] = {b[0] - k[0], b[1] - k[1]};
  const double largest = std::max(std::max(std::fabs(u[0]), std::fabs(u[1])),
                                  std::max(std::fabs(v[0]), std::fabs(v[1])));
  const int scale = largest > 0.0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  for (int j = 0; j < 2; ++j) {
    u[j] = std::ldexp(u[j], -scale);
    v[j] = std::ldexp(v[j], -scale);
  }
  return {std::fabs(u[0] * v[1] - u[1] * v[0]),
          u[0] * v[0] + u[1] * v[1],
          std::sqrt((u[0] * u[0] + u[1] * u[1]) * (v[0] * v[0] + v[1] * v[1]))};
}

} // namespace

double
gammaIndicator2d(const double* a, const double* b, const double* k)
{
  const AngleAt t = angleAt(a, b, k);
  if (!(t.norms > 0.0))
    return 0.0;
  const double one_minus_sin = 1.0 - std::min(1.0, t.cross / t.norms);
  return t.dot > 0.0 ? one_minus_sin : -one_minus_sin;
}

double
capHeight2d(const double* a, const double* b, const double* k)
{
  const AngleAt t = angleAt(a, b, k);
  if (!(t.norms > 0.0))
    return 0.0;
  // tan(θ/2) = sin / (1 + cos) = (1 - cos) / sin: each where it does not cancel.
  double tan_half;
  if (t.dot >= 0.0)
    tan_half = t.cross / (t.norms + t.dot);
  else if (t.cross > 0.0)
    tan_half = (t.norms - t.dot) / t.cross;
  else
    return std::numeric_limits<double>::infinity();
  return 0.5 * std::hypot(a[0] - b[0], a[1] - b[1]) * tan_half;
}

std::vector<double>
localSpacing(const double* xyz, std::size_t n, std::size_t k, const std::vector<bool>& skip)
{
  std::vector<double> spacing(n, 0.0);
  std::vector<double> points;
  std::vector<std::size_t> id;
  for (std::size_t i = 0; i < n; ++i)
    if (skip.empty() || !skip[i]) {
      points.insert(points.end(), xyz + 3 * i, xyz + 3 * i + 3);
      id.push_back(i);
    }
  // Squared distances of coordinates near 2^+-500 leave double's range:
  // search at unit scale (a power of two, exact) and scale back.
  double largest = 0.0;
  for (const double x : points)
    largest = std::max(largest, std::fabs(x));
  const int scale = largest > 0.0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  for (double& x : points)
    x = std::ldexp(x, -scale);
  const std::size_t m = id.size();
  if (m < 2 || k == 0)
    return spacing;
  const std::size_t kk = std::min(k + 1, m); // the nearest is the point itself
  flann::Matrix<double> data(points.data(), m, 3);
  flann::KDTreeSingleIndex<flann::L2_Simple<double>> index(data,
                                                           flann::KDTreeSingleIndexParams(15));
  index.buildIndex();
  std::vector<std::size_t> nn(m * kk);
  std::vector<double> d2(m * kk);
  flann::Matrix<std::size_t> indices(nn.data(), m, kk);
  flann::Matrix<double> dists(d2.data(), m, kk);
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED);
  params.cores = 1;
  index.knnSearch(data, indices, dists, kk, params);
  for (std::size_t i = 0; i < m; ++i) {
    double sum = 0.0;
    for (std::size_t j = 1; j < kk; ++j)
      sum += std::sqrt(d2[i * kk + j]);
    spacing[id[i]] = std::ldexp(sum / double(kk - 1), scale);
  }
  return spacing;
}

namespace
{

/** localSpacing() of a triangulation's vertices, 2D or 3D (z = 0 in 2D). */
template <int Dim, class Triangulation>
std::shared_ptr<const std::vector<double>>
spacingOfVertices(const Triangulation& dt, std::size_t k)
{
  const std::size_t n = dt.numPoints();
  std::vector<double> xyz(3 * n, 0.0);
  std::vector<bool> duplicate(n, false);
  for (const auto& d : dt.duplicates())
    duplicate[d.first] = true;
  for (std::uint32_t i = 0; i < n; ++i)
    std::copy(dt.point(i), dt.point(i) + Dim, &xyz[3 * std::size_t(i)]);
  return std::make_shared<const std::vector<double>>(localSpacing(xyz.data(), n, k, duplicate));
}

} // namespace

std::shared_ptr<const std::vector<double>>
vertexSpacing(const Delaunay3D& dt, std::size_t k)
{
  return spacingOfVertices<3>(dt, k);
}

RemovalKey
removalKeyFor(SelectionRule rule, const Delaunay3D& dt, std::size_t k)
{
  return RemovalKey(rule, rule == SelectionRule::ScaledCap ? vertexSpacing(dt, k) : nullptr);
}

RemovalKey
removalKeyFor(SelectionRule rule, const Delaunay2D& dt, std::size_t k)
{
  return RemovalKey(rule, rule == SelectionRule::ScaledCap ? spacingOfVertices<2>(dt, k) : nullptr);
}

double
RemovalKey::face(const double* a,
                 const double* b,
                 const double* c,
                 const double* d,
                 std::uint32_t ia,
                 std::uint32_t ib,
                 std::uint32_t ic) const
{
  switch (rule_) {
  case SelectionRule::Gamma:
    return gammaIndicator(a, b, c, d);
  case SelectionRule::Cap:
    return -capHeight(a, b, c, d);
  case SelectionRule::ScaledCap: {
    const std::vector<double>& s = *spacing_;
    const double local = (s[ia] + s[ib] + s[ic]) / 3.0;
    const double cap = capHeight(a, b, c, d);
    return local > 0.0 ? -cap / local : -cap;
  }
  }
  return 0.0;
}

double
RemovalKey::edge(
    const double* a, const double* b, const double* k, std::uint32_t ia, std::uint32_t ib) const
{
  double key = 0.0;
  switch (rule_) {
  case SelectionRule::Gamma:
    key = gammaIndicator2d(a, b, k);
    break;
  case SelectionRule::Cap:
    key = -capHeight2d(a, b, k);
    break;
  case SelectionRule::ScaledCap: {
    const std::vector<double>& s = *spacing_;
    const double local = (s[ia] + s[ib]) / 2.0;
    const double cap = capHeight2d(a, b, k);
    key = local > 0.0 ? -cap / local : -cap;
    break;
  }
  }
  // Differences of coordinates near the double range can overflow; a NaN
  // key would break the heap's order.
  return std::isnan(key) ? 0.0 : key;
}

} // namespace pcl_gamma
