/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl_gamma_bench
{

/** \brief `pcl_gamma_bench reconstruct FILE.xyz [--repeat N] [--out MESH.ply]`. */
int
runReconstruct(int argc, char** argv);

/** \brief `pcl_gamma_bench distance TRUTH.off POINTS.xyz [--continue THRESHOLD]
 * [--samples K]`: reconstruct POINTS and measure the Hausdorff and mean
 * distances to the ground-truth mesh TRUTH (OFF or OBJ). */
int
runDistance(int argc, char** argv);

/** \brief `pcl_gamma_bench compare POINTS.xyz TRUTH.off|.obj [--samples K]
 * [--rules gamma,cap,scaled_cap] [--refine] [--out-dir DIR] [--no-afsr]`: the
 * fidelity bench; each selection rule of reconstruct() and CGAL's advancing
 * front on the same points, one JSON line each. */
int
runCompare(int argc, char** argv);

/** \brief `pcl_gamma_bench scan TRUTH.off|.obj VIEWS RAYS SEED OUT.xyz
 * [--min-cos C]`: a synthetic range scan of TRUTH (sight_lines.h); writes
 * the points to OUT.xyz and each one's viewpoint to OUT.xyz.vp. */
int
runScan(int argc, char** argv);

/** \brief `pcl_gamma_bench planar FILE.xyz [--repeat N] [--vs-cgal]
 * [--concave-hull] [--alpha-factor F] [--only TOOLS]`: the 2D bench; Delaunay2D
 * (and CGAL's Delaunay_triangulation_2), reconstruct() with Dimension::Two
 * (and PCL's ConcaveHull) on a planar point set, one JSON line each. */
int
runPlanar(int argc, char** argv);

/** \brief `pcl_gamma_bench afsr POINTS.xyz [OUT.ply]`: CGAL's advancing
 * front as a whole program (read, reconstruct, write a binary PLY). */
int
runAfsr(int argc, char** argv);

/** \brief `pcl_gamma_bench small N CLOUDS [--repeat R]`: the time of one
 * reconstruct() on each of CLOUDS small Gaussian clouds of N points. */
int
runSmall(int argc, char** argv);

} // namespace pcl_gamma_bench
