/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "sight_lines.h"

#include <pcl_gamma/predicates.h>
#include <pcl_gamma/xyz_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace pcl_gamma_bench
{
namespace
{

/** Distance along the ray o + t d to triangle abc (Moeller-Trumbore), or
 * infinity; \a cos_out: cosine between the ray and the triangle's normal. */
double
hitDistance(
    const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double& cos_out)
{
  const double inf = std::numeric_limits<double>::infinity();
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross(d, e2);
  const double det = dot(e1, p);
  if (det == 0.0)
    return inf;
  const Vec3 s = o - a;
  const double u = dot(s, p) / det;
  if (u < 0.0 || u > 1.0)
    return inf;
  const Vec3 q = cross(s, e1);
  const double v = dot(d, q) / det;
  if (v < 0.0 || u + v > 1.0)
    return inf;
  const double t = dot(e2, q) / det;
  if (!(t > 0.0))
    return inf;
  const Vec3 n = cross(e1, e2);
  cos_out = dot(n, d) / std::sqrt(norm2(n) * norm2(d));
  return t;
}

/** The sign of orient3d on Vec3s. */
int
orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const double pa[3] = {a.x, a.y, a.z}, pb[3] = {b.x, b.y, b.z}, pc[3] = {c.x, c.y, c.z},
               pd[3] = {d.x, d.y, d.z};
  return pcl_gamma::predicates::orient3d(pa, pb, pc, pd);
}

/** Does the segment pq meet the closed triangle abc (q is off its plane's
 * side of p, or on it; p itself not in the plane)? Exact. */
bool
segmentMeetsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const int sp = orient(a, b, c, p), sq = orient(a, b, c, q);
  if (sp == 0 && sq == 0)
    return false; // coplanar: a line of sight along the surface, not through it
  if (sp * sq > 0)
    return false;
  const int s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  return (s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0);
}

} // namespace

Scan
rayScan(const Mesh& truth, int views, std::size_t rays, std::uint64_t seed, double min_cos)
{
  Vec3 lo = truth.vertices.front(), hi = lo;
  for (const Vec3& v : truth.vertices) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double radius = 0.5 * std::sqrt(norm2(hi - lo)), distance = 6.0 * radius;
  std::vector<Vec3> eyes;
  if (views == 6)
    eyes = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  else
    eyes = {{0.3, -0.5, 0.81}};
  std::mt19937_64 engine(seed);
  auto uniform = [&engine] { return double(engine() >> 11) * 0x1.0p-53; };
  Scan scan;
  for (Vec3 e : eyes) {
    e = (1.0 / std::sqrt(norm2(e))) * e;
    const Vec3 eye = centre + distance * e;
    // An orthonormal frame around the axis -e, and the cone's half-angle.
    const Vec3 w = -1.0 * e;
    const Vec3 helper = std::fabs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = cross(w, helper);
    u = (1.0 / std::sqrt(norm2(u))) * u;
    const Vec3 v = cross(w, u);
    const double cos_max = std::cos(std::asin(radius / distance));
    for (std::size_t r = 0; r < rays; ++r) {
      // Uniform on the spherical cap: cos uniform in [cos_max, 1].
      const double ct = 1.0 - uniform() * (1.0 - cos_max), st = std::sqrt(1.0 - ct * ct);
      const double phi = 2.0 * 3.14159265358979323846 * uniform();
      const Vec3 d = ct * w + (st * std::cos(phi)) * u + (st * std::sin(phi)) * v;
      double best = std::numeric_limits<double>::infinity(), best_cos = 0.0;
      for (std::size_t t = 0; t < truth.triangles.size(); ++t) {
        double c = 0.0;
        const double h =
            hitDistance(eye, d, truth.corner(t, 0), truth.corner(t, 1), truth.corner(t, 2), c);
        if (h < best) {
          best = h;
          best_cos = c;
        }
      }
      if (!std::isfinite(best) || std::fabs(best_cos) < min_cos)
        continue;
      const Vec3 p = eye + best * d;
      scan.xyz.insert(scan.xyz.end(), {p.x, p.y, p.z});
      scan.viewpoints.insert(scan.viewpoints.end(), {eye.x, eye.y, eye.z});
    }
  }
  return scan;
}

SightLines
linesCrossed(const std::vector<double>& xyz,
             const std::vector<double>& viewpoints,
             const std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  const std::size_t n = xyz.size() / 3;
  auto point = [&](std::uint32_t i) { return Vec3{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; };
  std::vector<char> on_mesh(n, 0);
  for (const auto& t : triangles)
    for (const std::uint32_t v : t)
      on_mesh[v] = 1;
  // Each triangle's bounding box, for a cheap test before the exact one.
  std::vector<std::array<Vec3, 2>> boxes(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Vec3 lo = point(triangles[t][0]), hi = lo;
    for (const std::uint32_t v : triangles[t]) {
      const Vec3 p = point(v);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    boxes[t] = {lo, hi};
  }
  SightLines out;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!on_mesh[i])
      continue;
    ++out.lines;
    const Vec3 p = point(i), q = {viewpoints[3 * i], viewpoints[3 * i + 1], viewpoints[3 * i + 2]};
    const Vec3 lo = {std::min(p.x, q.x), std::min(p.y, q.y), std::min(p.z, q.z)};
    const Vec3 hi = {std::max(p.x, q.x), std::max(p.y, q.y), std::max(p.z, q.z)};
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      if (tri[0] == i || tri[1] == i || tri[2] == i)
        continue;
      const auto& b = boxes[t];
      if (b[1].x < lo.x || b[0].x > hi.x || b[1].y < lo.y || b[0].y > hi.y || b[1].z < lo.z ||
          b[0].z > hi.z)
        continue;
      if (segmentMeetsTriangle(p, q, point(tri[0]), point(tri[1]), point(tri[2]))) {
        ++out.crossed;
        break;
      }
    }
  }
  return out;
}

int
runScan(int argc, char** argv)
{
  const char* usage = "usage: pcl_gamma_bench scan TRUTH.off|.obj VIEWS RAYS SEED OUT.xyz "
                      "[--min-cos C]";
  std::vector<std::string> args;
  double min_cos = 0.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--min-cos" && i + 1 < argc)
      min_cos = std::atof(argv[++i]);
    else
      args.push_back(a);
  }
  const int views = args.size() == 5 ? std::atoi(args[1].c_str()) : 0;
  const long long rays = args.size() == 5 ? std::atoll(args[2].c_str()) : 0;
  if ((views != 1 && views != 6) || rays < 1) {
    std::fprintf(stderr, "pcl_gamma_bench: scan: VIEWS is 1 or 6, RAYS positive\n%s\n", usage);
    return 1;
  }
  Mesh truth;
  std::string error;
  if (!readMesh(args[0], truth, error)) {
    std::fprintf(stderr, "pcl_gamma_bench: scan: %s\n", error.c_str());
    return 1;
  }
  const Scan scan = rayScan(
      truth, views, std::size_t(rays), std::strtoull(args[3].c_str(), nullptr, 10), min_cos);
  if (!pcl_gamma::writeXyz(args[4], scan.xyz, &error) ||
      !pcl_gamma::writeXyz(args[4] + ".vp", scan.viewpoints, &error)) {
    std::fprintf(stderr, "pcl_gamma_bench: scan: %s\n", error.c_str());
    return 1;
  }
  std::printf(
      "{\"points\":%zu,\"views\":%d,\"rays\":%lld,\"file\":\"%s\",\"viewpoints\":\"%s.vp\"}\n",
      scan.xyz.size() / 3,
      views,
      rays,
      args[4].c_str(),
      args[4].c_str());
  return 0;
}

} // namespace pcl_gamma_bench
