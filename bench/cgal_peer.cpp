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

#ifdef PCL_GAMMA_BENCH_HAVE_TBB
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_3.h>
#include <tbb/global_control.h>
#endif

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
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
// CGAL's parallel build (TBB): the same triangulation, its cells and
// vertices in concurrent containers, conflicts resolved by a grid of locks.
using ParallelTds =
    CGAL::Triangulation_data_structure_3<CGAL::Triangulation_vertex_base_3<Kernel>,
                                         CGAL::Delaunay_triangulation_cell_base_3<Kernel>,
                                         CGAL::Parallel_tag>;
using ParallelTriangulation = CGAL::Delaunay_triangulation_3<Kernel, ParallelTds>;
#endif
} // namespace

struct CgalPeer::Impl
{
  std::vector<Point> points;
  unsigned threads = 1;
  std::unique_ptr<Triangulation> triangulation;
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  std::unique_ptr<ParallelTriangulation> parallel;
#endif
};

bool
cgalParallelAvailable()
{
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  return true;
#else
  return false;
#endif
}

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

CgalPeer::CgalPeer(const std::vector<double>& xyz, unsigned threads) : impl_(new Impl)
{
  impl_->threads = threads;
  impl_->points.reserve(xyz.size() / 3);
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
    impl_->points.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
}

CgalPeer::~CgalPeer() = default;

void
CgalPeer::build()
{
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  if (impl_->threads > 1) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, impl_->threads);
    CGAL::Bbox_3 box;
    for (const Point& p : impl_->points)
      box += p.bbox();
    // 50 locks a side: the setting of CGAL's own parallel examples.
    ParallelTriangulation::Lock_data_structure locks(box, 50);
    impl_->parallel.reset(
        new ParallelTriangulation(impl_->points.begin(), impl_->points.end(), &locks));
    impl_->parallel->set_lock_data_structure(nullptr); // the locks go out of scope
    return;
  }
#endif
  impl_->triangulation.reset(new Triangulation);
  impl_->triangulation->insert(impl_->points.begin(), impl_->points.end());
}

void
CgalPeer::clear()
{
  impl_->triangulation.reset();
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  impl_->parallel.reset();
#endif
}

std::size_t
CgalPeer::numFiniteCells() const
{
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  if (impl_->parallel)
    return impl_->parallel->number_of_finite_cells();
#endif
  return impl_->triangulation ? impl_->triangulation->number_of_finite_cells() : 0;
}

std::size_t
CgalPeer::numVertices() const
{
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  if (impl_->parallel)
    return impl_->parallel->number_of_vertices();
#endif
  return impl_->triangulation ? impl_->triangulation->number_of_vertices() : 0;
}

std::size_t
CgalPeer::memoryBytes() const
{
#ifdef PCL_GAMMA_BENCH_HAVE_TBB
  if (const ParallelTriangulation* p = impl_->parallel.get())
    return sizeof(ParallelTriangulation) +
           p->tds().vertices().capacity() * sizeof(ParallelTriangulation::Vertex) +
           p->tds().cells().capacity() * sizeof(ParallelTriangulation::Cell);
#endif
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

bool
cgalParallelAvailable()
{
  return false;
}

CgalPeer::CgalPeer(const std::vector<double>&, unsigned) {}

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
