/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The selection rules' keys (DESIGN §1.2b). Like the γ-indicator they rank
// and decide nothing combinatorial: plain floating point, relative to one
// vertex, scaled by a power of two.

#include <pcl_gamma/constriction.h>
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
  double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  double e[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  double largest = 0.0;
  for (const double* x : {u, v, e})
    for (int j = 0; j < 3; ++j)
      largest = std::max(largest, std::fabs(x[j]));
  if (!(largest > 0.0) || !std::isfinite(largest))
    return 0.0;
  const int k = std::ilogb(largest);
  for (double* x : {u, v, e})
    for (int j = 0; j < 3; ++j)
      x[j] = std::ldexp(x[j], -k);
  auto dot = [](const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  auto cross = [](const double* x, const double* y, double* z) {
    z[0] = x[1] * y[2] - x[2] * y[1];
    z[1] = x[2] * y[0] - x[0] * y[2];
    z[2] = x[0] * y[1] - x[1] * y[0];
  };
  double w[3];
  cross(u, v, w);
  const double ww = dot(w, w);
  if (!(ww > 0.0))
    return 0.0; // a degenerate face: no circle
  const double uu = dot(u, u), vv = dot(v, v);
  const double s[3] = {uu * v[0] - vv * u[0], uu * v[1] - vv * u[1], uu * v[2] - vv * u[2]};
  double m[3];
  cross(s, w, m);
  for (double& x : m)
    x /= 2.0 * ww;
  const double r2 = dot(m, m);
  // As in gammaIndicator(): t the distance of d from plane(abc), the
  // circumcentre at signed height h = q / (2t) towards d, R^2 = r^2 + h^2.
  const double t = std::fabs(dot(e, w)) / std::sqrt(ww);
  const double dm[3] = {e[0] - m[0], e[1] - m[1], e[2] - m[2]};
  const double q = dot(dm, dm) - r2;
  if (!(t > 0.0))
    return q < 0.0 ? std::numeric_limits<double>::infinity() : (q > 0.0 ? 0.0 : std::sqrt(r2));
  const double h = q / (2.0 * t), R = std::sqrt(r2 + h * h);
  // R - h without cancellation when h > 0: (R^2 - h^2) / (R + h) = r^2 / (R + h).
  const double cap = h > 0.0 ? r2 / (R + h) : R - h;
  return std::ldexp(cap, k);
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

std::shared_ptr<const std::vector<double>>
vertexSpacing(const Delaunay3D& dt, std::size_t k)
{
  const std::size_t n = dt.numPoints();
  std::vector<double> xyz(3 * n);
  std::vector<bool> duplicate(n, false);
  for (const auto& d : dt.duplicates())
    duplicate[d.first] = true;
  for (std::uint32_t i = 0; i < n; ++i)
    std::copy(dt.point(i), dt.point(i) + 3, &xyz[3 * std::size_t(i)]);
  return std::make_shared<const std::vector<double>>(localSpacing(xyz.data(), n, k, duplicate));
}

RemovalKey
removalKeyFor(SelectionRule rule, const Delaunay3D& dt, std::size_t k)
{
  return RemovalKey(rule, rule == SelectionRule::ScaledCap ? vertexSpacing(dt, k) : nullptr);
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

} // namespace pcl_gamma
