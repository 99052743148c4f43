/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl_gamma/reconstruction.h>

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/PolygonMesh.h>
#include <pcl/surface/reconstruction.h>
#include <pcl/Vertices.h>

#include <Eigen/Core>

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace pcl
{

/**
 * \brief Surface reconstruction by gamma-neighborhood graph constriction
 * (R. C. Veltkamp, "Boundaries through Scattered Points of Unknown Density",
 * 1995).
 *
 * Builds a closed, genus-0, outward-oriented triangle mesh that passes
 * through every (distinct, finite) input point. By default the tetrahedra of
 * the exact 3D Delaunay tetrahedrization of the points are labelled inside or
 * outside from their circumspheres, and the inside is grown as a ball of
 * tetrahedra from the deepest one until every point is on its surface
 * (setInflation()). Where that does not reach every point, or with the
 * inflation off, the tetrahedrization is carved from the convex hull inwards,
 * one hull tetrahedron at a time in the order of a selection rule (by default
 * the largest circumsphere cap first; the paper's gamma-indicator with
 * setSelectionRule()), until every point is on the surface, then refined.
 * No normals and no density parameter are needed.
 * When the carving locks with points still inside, the mesh is returned as
 * it is and getStatus() says so and lists them.
 *
 * Planar input gets the same method in the plane (setDimension()): one
 * simple polygon through every point, a single pcl::Vertices,
 * counter-clockwise seen from getStatus().plane_normal.
 *
 * Polygons index into the input cloud. Only the points selected by
 * setIndices() are used; non-finite points are skipped, exact duplicates are
 * merged into the first point of their group (both counted in getStatus()).
 *
 * \code
 * pcl::MeshConstruction<pcl::PointXYZ>::Ptr gc(new pcl::GammaConstriction<pcl::PointXYZ>);
 * gc->setInputCloud(cloud);
 * pcl::PolygonMesh mesh;
 * gc->reconstruct(mesh);
 * \endcode
 * \ingroup surface
 */
template <typename PointInT>
class GammaConstriction : public MeshConstruction<PointInT>
{
public:
  using Ptr = shared_ptr<GammaConstriction<PointInT>>;
  using ConstPtr = shared_ptr<const GammaConstriction<PointInT>>;

  using MeshConstruction<PointInT>::input_;
  using MeshConstruction<PointInT>::indices_;
  using MeshConstruction<PointInT>::initCompute;
  using MeshConstruction<PointInT>::deinitCompute;

  using PointCloudIn = pcl::PointCloud<PointInT>;

  /** \brief What the last reconstruction did (DESIGN §4). */
  struct Status
  {
    /** \brief Complete, Locked (mesh made, points left inside), BadInput
     * (no mesh; see message) or Cancelled. */
    pcl_gamma::ReconstructionStatus::Code code = pcl_gamma::ReconstructionStatus::Code::BadInput;
    std::string message;    ///< empty when complete
    std::size_t points = 0; ///< points selected (input cloud or indices)
    std::size_t skipped_nonfinite = 0;
    std::size_t unique_points = 0; ///< vertices of the mesh
    std::size_t duplicates_merged = 0;
    std::vector<index_t> inside;         ///< input cloud indices left inside
    double c_used = 0.0;                 ///< the smallest c the mesh needed (0: Delaunay only)
    bool inflated = false;               ///< the mesh is the inflation's (false: the carving's)
    std::size_t unfold_flips = 0;        ///< edges flipped to unfold the inflation's surface
    std::size_t cells_removed_gamma = 0; ///< tetrahedra removed on the gamma(c) graph
    std::size_t lines_of_sight = 0;      ///< points that had a viewpoint
    /** \brief Input cloud indices of the points whose line of sight crosses
     * the mesh (where keeping out of it would have left a point off the
     * surface). */
    std::vector<index_t> lines_crossing;
    /** \brief 2: the result is one polygon; 3: a closed surface. */
    int dimension = 3;
    /** \brief 2D: the polygon's plane, through plane_origin with unit
     * normal plane_normal (largest component positive; +z for z = const). */
    Eigen::Vector3d plane_origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
    /** \brief 2D: the largest distance of a point from that plane (0 when
     * the points lie exactly in one plane). */
    double plane_distance = 0.0;
    /** \brief Indices into setConstraintFaces()'s faces of those not in the
     * result (the code is then Locked). */
    std::vector<std::size_t> constraints_missing;
    std::size_t constraint_flips = 0; ///< surface edge flips that brought constraint faces in
    double seconds_delaunay = 0.0;
    double seconds_constriction = 0.0;
    double seconds_augmentation = 0.0; ///< 0 when nothing locked

    /** \brief True when every point is on the mesh (and every constraint
     * face in it). */
    bool
    complete() const
    {
      return code == pcl_gamma::ReconstructionStatus::Code::Complete;
    }
  };

  /** \brief A tetrahedron of the solid, as input cloud indices. */
  using Tetrahedron = std::array<index_t, 4>;

  /** \brief Progress callback: stage name and fraction done in [0, 1];
   * return false to cancel (the result is then empty). */
  using ProgressCallback = std::function<bool(const std::string& stage, double fraction)>;

  GammaConstriction()
  {
    // The method needs no spatial search structure: do not let the base
    // class build one.
    this->check_tree_ = false;
  }

  /** \brief 2 (a polygon in the points' plane), 3 (a closed surface) or 0
   * (automatic, the default: 2 when every point lies exactly in one plane,
   * 3 otherwise). With 2, nearly planar points are projected onto their
   * best-fit plane first; getStatus().plane_distance says how far they were
   * from it. Any other value is refused with an error. */
  void
  setDimension(int dimension)
  {
    if (dimension != 0 && dimension != 2 && dimension != 3) {
      PCL_ERROR("[pcl::%s::setDimension] %d is not 0 (automatic), 2 or 3; keeping %d\n",
                getClassName().c_str(),
                dimension,
                dimension_);
      return;
    }
    dimension_ = dimension;
  }
  int
  getDimension() const
  {
    return dimension_;
  }

  /** \brief Set the gamma-graph parameter c, -1 <= c <= 0 (default 0: the
   * Delaunay graph). With c < 0 the Delaunay tetrahedra are carved first and,
   * where that locks, the tetrahedra of the gamma(c) graph (DESIGN §1.1,
   * §1.4). */
  void
  setGammaC(double c)
  {
    gamma_c_ = c;
  }
  /** \brief Get the gamma-graph parameter c. */
  double
  getGammaC() const
  {
    return gamma_c_;
  }

  /** \brief When the carving locks with points inside, go on with c lowered
   * step by step down to -1 until every point is on the surface (default
   * on). getStatus().c_used says which c was needed. */
  void
  setAutoAugment(bool on)
  {
    auto_augment_ = on;
  }
  /** \brief Get whether locks are retried with smaller c. */
  bool
  getAutoAugment() const
  {
    return auto_augment_;
  }

  /** \brief The step of c in the automatic augmentation, in (0, 1] (default
   * 0.1; bench/README.md has the measurements behind it). */
  void
  setAugmentationStep(double step)
  {
    augmentation_step_ = step;
  }
  /** \brief Get the step of c in the automatic augmentation. */
  double
  getAugmentationStep() const
  {
    return augmentation_step_;
  }

  /** \brief After every point is on the surface, go on removing tetrahedra
   * with two surface faces whose key is below \a threshold (the rule's key:
   * for Gamma a sum of two gamma-indicators, in [-2, 2]; for the cap rules
   * minus the larger cap). -infinity (default) turns it off; the
   * measurements in bench/README.md found no threshold that brings meshes
   * closer to the true surface. */
  void
  setContinuationThreshold(double threshold)
  {
    continuation_threshold_ = threshold;
  }
  /** \brief Get the continuation threshold. */
  double
  getContinuationThreshold() const
  {
    return continuation_threshold_;
  }

  /** \brief The rule that picks the next tetrahedron to remove (DESIGN
   * §1.2, §1.2b): pcl_gamma::SelectionRule::Cap (default: the largest
   * circumsphere cap first, Boissonnat's sculpting order), Gamma (the
   * paper's gamma-indicator) or ScaledCap (the cap in units of the local
   * point spacing). Every rule gives a closed genus-0 mesh through every
   * point; Cap follows concavities that the paper's rule bridges (README,
   * bench/RESULTS_FIDELITY.md). */
  void
  setSelectionRule(pcl_gamma::SelectionRule rule)
  {
    rule_ = rule;
  }

  /** \brief Get the selection rule. */
  pcl_gamma::SelectionRule
  getSelectionRule() const
  {
    return rule_;
  }

  /** \brief Label the tetrahedra and grow the inside (default on; DESIGN
   * §1.2b). On the shared models it is 1.1x (bunny) to 5,000x (fandisk)
   * closer to the true surface than the cap carving (README, "How the surface
   * is made"); getStatus().inflated says
   * whether the mesh came from it. Off: the paper's carving from the hull. */
  void
  setInflation(bool on)
  {
    inflate_ = on;
  }

  /** \brief Get whether the inflation runs first. */
  bool
  getInflation() const
  {
    return inflate_;
  }

  /** \brief After the inflation, flip surface edges while that lowers the
   * bending (default on): each flip adds or removes one tetrahedron, so the
   * mesh stays closed, genus 0 and through every point (DESIGN §1.2b);
   * getStatus().unfold_flips counts them. */
  void
  setUnfolding(bool on)
  {
    unfold_ = on;
  }

  /** \brief Get whether the inflation's surface is unfolded. */
  bool
  getUnfolding() const
  {
    return unfold_;
  }

  /** \brief One viewpoint (the scanner's position) for every point, in the
   * cloud's frame: the segment from each point to it is empty space, and the
   * mesh keeps out of it wherever every point can still be reached
   * (getStatus().lines_crossing lists the lines it could not). It must lie
   * outside the convex hull of the points (else BadInput). It takes
   * precedence over per-point viewpoints. Not taken from the cloud's
   * sensor_origin_ by itself: PCL leaves that at 0 0 0 for every cloud; pass
   * it here when it is the real sensor position. */
  void
  setViewpoint(const Eigen::Vector3d& viewpoint)
  {
    viewpoint_ = viewpoint;
    has_viewpoint_ = true;
  }
  /** \brief Forget the viewpoint given by setViewpoint(). */
  void
  resetViewpoint()
  {
    has_viewpoint_ = false;
  }
  /** \brief The viewpoint given by setViewpoint(); false when none. */
  bool
  getViewpoint(Eigen::Vector3d& viewpoint) const
  {
    if (has_viewpoint_)
      viewpoint = viewpoint_;
    return has_viewpoint_;
  }

  /** \brief Faces the result must contain (DESIGN §1.5): triangles (3
   * input cloud indices) in 3D, edges (2) in 2D, in any orientation; the
   * points must be among those used (setIndices(), finite). Faces that no
   * simple closed surface (or simple polygon) can hold are refused before
   * any work with a message (BadInput): an index outside the cloud or not
   * used, a vertex twice, a degenerate triangle, an edge in three faces (2D:
   * a vertex in three edges), two faces that cross. A face the method cannot
   * bring into the result makes it Locked, listed in
   * getStatus().constraints_missing. Empty (the default): none. */
  void
  setConstraintFaces(const std::vector<pcl::Vertices>& faces)
  {
    constraint_faces_ = faces;
  }
  /** \brief Get the constraint faces. */
  const std::vector<pcl::Vertices>&
  getConstraintFaces() const
  {
    return constraint_faces_;
  }

  /** \brief For point types with vp_x, vp_y and vp_z fields
   * (pcl::PointWithViewpoint), use each point's viewpoint as its line of
   * sight (default on; a point with a non-finite viewpoint has none). */
  void
  setUsePointViewpoints(bool on)
  {
    use_point_viewpoints_ = on;
  }
  /** \brief Get whether per-point viewpoints are used. */
  bool
  getUsePointViewpoints() const
  {
    return use_point_viewpoints_;
  }

  /** \brief After every point is on the surface, refine it (default on):
   * remove, each as one set, the groups of tetrahedra next to the surface
   * whose circumsphere is more than twice the local point spacing, where the
   * result is still closed, genus 0 and through every point; then flip
   * surface edges inward while that lowers the area (DESIGN §1.2b). On the
   * bunny this took the mean distance to the true surface from 0.0008 to
   * 0.00012 of the diagonal (README). */
  void
  setRefinement(bool on)
  {
    refine_ = on;
  }

  /** \brief Get whether the refinement runs. */
  bool
  getRefinement() const
  {
    return refine_;
  }

  /** \brief The number of nearest neighbours whose mean distance is a
   * point's local spacing, for ScaledCap (default 10). */
  void
  setSpacingNeighbours(std::size_t k)
  {
    spacing_neighbours_ = k;
  }

  /** \brief Get the number of neighbours of the local spacing. */
  std::size_t
  getSpacingNeighbours() const
  {
    return spacing_neighbours_;
  }

  /** \brief The threads the reconstruction may use (0, the default: one per
   * hardware thread). The mesh does not depend on it. */
  void
  setNumberOfThreads(unsigned threads)
  {
    threads_ = threads;
  }

  /** \brief Get the threads the reconstruction may use (0: all). */
  unsigned
  getNumberOfThreads() const
  {
    return threads_;
  }

  /** \brief Set a progress callback (empty: none). */
  void
  setProgressCallback(const ProgressCallback& callback)
  {
    progress_ = callback;
  }

  /** \brief The status of the last reconstruct() call. */
  const Status&
  getStatus() const
  {
    return status_;
  }

  /** \brief The tetrahedra that fill the reconstructed solid (last call);
   * empty when gamma(c) tetrahedra were removed (the solid is then not a
   * union of Delaunay tetrahedra). */
  const std::vector<Tetrahedron>&
  getInteriorTetrahedra() const
  {
    return interior_;
  }

  /** \brief The volume enclosed by the last mesh (in the cloud's units^3). */
  double
  getVolume() const
  {
    return volume_;
  }

  /** \brief 2D: the area enclosed by the last polygon (units^2). */
  double
  getArea() const
  {
    return area_;
  }

protected:
  std::string
  getClassName() const override
  {
    return "GammaConstriction";
  }

  /** \brief Reconstruct into \a output (its cloud is already set by the base). */
  void
  performReconstruction(pcl::PolygonMesh& output) override;

  /** \brief Reconstruct into \a polygons. */
  void
  performReconstruction(std::vector<pcl::Vertices>& polygons) override;

private:
  int dimension_ = 0;
  double gamma_c_ = 0.0;
  bool auto_augment_ = true;
  double augmentation_step_ = 0.1;
  double continuation_threshold_ = -std::numeric_limits<double>::infinity();
  pcl_gamma::SelectionRule rule_ = pcl_gamma::SelectionRule::Cap;
  std::size_t spacing_neighbours_ = 10;
  unsigned threads_ = 0;
  bool refine_ = true;
  bool inflate_ = true;
  bool unfold_ = true;
  bool use_point_viewpoints_ = true;
  bool has_viewpoint_ = false;
  Eigen::Vector3d viewpoint_ = Eigen::Vector3d::Zero();
  std::vector<pcl::Vertices> constraint_faces_;
  ProgressCallback progress_;
  Status status_;
  std::vector<Tetrahedron> interior_;
  double volume_ = 0.0;
  double area_ = 0.0;
};

} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_gamma/impl/gamma_constriction.hpp>
#endif
