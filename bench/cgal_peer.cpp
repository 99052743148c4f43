/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cgal_peer.h"

#ifdef PCL_GAMMA_BENCH_HAVE_CGAL

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>

#include <chrono>
#include <exception>
#include <iterator>

namespace pcl_gamma_bench
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangulation = CGAL::Delaunay_triangulation_3<Kernel>;
using Point = Kernel::Point_3;
} // namespace

struct CgalPeer::Impl
{
  std::vector<Point> points;
  std::unique_ptr<Triangulation> triangulation;
};

bool
cgalAvailable()
{
  return true;
}

std::string
cgalVersion()
{
  return CGAL_VERSION_STR;
}

CgalPeer::CgalPeer(const std::vector<double>& xyz) : impl_(new Impl)
{
  impl_->points.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    impl_->points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
}

CgalPeer::~CgalPeer() = default;

void
CgalPeer::build()
{
  impl_->triangulation.reset(new Triangulation);
  impl_->triangulation->insert(impl_->points.begin(), impl_->points.end());
}

void
CgalPeer::clear()
{
  impl_->triangulation.reset();
}

std::size_t
CgalPeer::numFiniteCells() const
{
  return impl_->triangulation ? impl_->triangulation->number_of_finite_cells() : 0;
}

std::size_t
CgalPeer::numVertices() const
{
  return impl_->triangulation ? impl_->triangulation->number_of_vertices() : 0;
}

std::size_t
CgalPeer::memoryBytes() const
{
  const Triangulation* t = impl_->triangulation.get();
  if (!t)
    return 0;
  return sizeof(Triangulation) + t->tds().vertices().capacity() * sizeof(Triangulation::Vertex) +
         t->tds().cells().capacity() * sizeof(Triangulation::Cell);
}

bool
cgalAdvancingFront(const std::vector<double>& xyz,
                   std::vector<std::array<std::uint32_t, 3>>& facets,
                   double& seconds,
                   std::string& error)
{
  facets.clear();
  seconds = 0.0;
  std::vector<Point> points;
  points.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  std::vector<std::array<std::size_t, 3>> indices;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::advancing_front_surface_reconstruction(
        points.begin(), points.end(), std::back_inserter(indices));
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  catch (const std::exception& e) {
    error = std::string("CGAL advancing front: ") + e.what();
    return false;
  }
  facets.reserve(indices.size());
  for (const std::array<std::size_t, 3>& f : indices)
    facets.push_back({static_cast<std::uint32_t>(f[0]),
                      static_cast<std::uint32_t>(f[1]),
                      static_cast<std::uint32_t>(f[2])});
  return true;
}

} // namespace pcl_gamma_bench

#else // !PCL_GAMMA_BENCH_HAVE_CGAL

namespace pcl_gamma_bench
{

struct CgalPeer::Impl
{};

bool
cgalAvailable()
{
  return false;
}

std::string
cgalVersion()
{
  return "none";
}

CgalPeer::CgalPeer(const std::vector<double>&) {}

CgalPeer::~CgalPeer() = default;

void
CgalPeer::build()
{}

void
CgalPeer::clear()
{}

std::size_t
CgalPeer::numFiniteCells() const
{
  return 0;
}

std::size_t
CgalPeer::numVertices() const
{
  return 0;
}

std::size_t
CgalPeer::memoryBytes() const
{
  return 0;
}

bool
cgalAdvancingFront(const std::vector<double>&,
                   std::vector<std::array<std::uint32_t, 3>>& facets,
                   double& seconds,
                   std::string& error)
{
  facets.clear();
  seconds = 0.0;
  error = "built without CGAL";
  return false;
}

} // namespace pcl_gamma_bench

#endif
