/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Explicit instantiations of pcl::GammaConstriction for PCL's XYZ point
// types (PCL's own pattern: other point types include the .hpp).

#include <pcl_gamma/gamma_constriction.h>
#include <pcl_gamma/impl/gamma_constriction.hpp>

#include <pcl/impl/instantiate.hpp>
#include <pcl/point_types.h>

PCL_INSTANTIATE(GammaConstriction, PCL_XYZ_POINT_TYPES)
