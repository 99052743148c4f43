/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

// How far a triangle mesh is from a ground-truth mesh, shared by the
// benchmark's `distance` and `compare` commands: OFF/OBJ reading, sampling
// uniformly by area, and exact point-to-mesh distances through a
// bounding-volume hierarchy (see bench/README.md, "Closeness to the true
// surface").

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_gamma_bench
{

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

/** \brief True when \a s ends in \a suffix (given in lower case), ignoring
 * the case of \a s. */
bool
endsWith(const std::string& s, const std::string& suffix);

/** \brief Reads an OBJ file (name ending in .obj) or else an OFF file;
 * polygons are fan-triangulated. False with \a error set on failure or when
 * the file has no faces. */
bool
readMesh(const std::string& path, Mesh& mesh, std::string& error);

/** \brief Writes x,y,z triples and triangles as an ASCII PLY (17 significant
 * digits, so the vertices read back exactly); false when the file cannot be
 * written. */
bool
writeAsciiPly(const std::string& path,
              const std::vector<double>& xyz,
              const std::vector<std::array<std::uint32_t, 3>>& triangles);

/** \brief Sampled distances between a mesh and the truth, divided by the
 * diagonal of the truth's bounding box (NaN where a mesh has no area). */
struct MeshDistances
{
  double hausdorff_truth_to_mesh = 0.0;
  double hausdorff_mesh_to_truth = 0.0;
  double mean_truth_to_mesh = 0.0;
  double mean_mesh_to_truth = 0.0;

  /** The larger of the two directed maxima (NaN if either is NaN). */
  double
  hausdorff() const;

  /** The average of the two directed means. */
  double
  mean() const;
};

/**
 * \brief A ground-truth mesh prepared for distance queries: its bounding-box
 * diagonal, its bounding-volume hierarchy and its K area-uniform samples
 * (fixed seed), made once and used for every mesh measured against it.
 *
 * measure() samples K points uniformly by area on the mesh (another fixed
 * seed) and takes, for every sample of either mesh, the exact Euclidean
 * distance to the other mesh (Ericson's closest point on a triangle, nearest
 * triangle through a median-split BVH). Runs repeat exactly.
 */
class DistanceReference
{
public:
  DistanceReference(Mesh truth, std::size_t samples);
  ~DistanceReference();
  DistanceReference(const DistanceReference&) = delete;
  DistanceReference&
  operator=(const DistanceReference&) = delete;

  /** \brief The diagonal of the truth's bounding box. */
  double
  diagonal() const;

  const Mesh&
  truth() const;

  MeshDistances
  measure(const Mesh& mesh) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pcl_gamma_bench
