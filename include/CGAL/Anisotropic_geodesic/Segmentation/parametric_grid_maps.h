// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_PARAMETRIC_GRID_MAPS_H
#define CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_PARAMETRIC_GRID_MAPS_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The surface area carried by each node of a 2D grid over the parameters of `surface`:
`|S_u x S_v| h_u h_v` (that is `sqrt(det G) du dv`), halved along each non-periodic axis at its
first and last node (the trapezoidal rule, so that the sum is the surface area to second order).
On a staggered polar axis (`Regular_grid::has_poles()`) every node carries a whole cell.

The sum over a cluster's nodes is its area; as weights, they make per-node statistics (the shape
cluster signatures) approximate surface integrals, independent of the parameterization.

\tparam Surface a model of `ParametricSurface_3`
\tparam Grid `Regular_grid_2<Traits>` whose coordinate 0 is `u` and coordinate 1 is `v`
\returns one area per slot of `grid` (0 for slots that are not nodes); wrap it with
`CGAL::make_property_map()` for a property map
\throws Invalid_input naming the node if `|S_u x S_v|` is not finite there.
*/
template <class Surface, class Grid>
std::vector<typename Surface::FT> parametric_node_areas(const Surface& surface, const Grid& grid)
{
  typedef typename Surface::FT FT;
  typedef typename Grid::Node_index Node_index;
  std::vector<FT> a(grid.number_of_slots(), FT(0));
  const FT cell = grid.spacing()[0] * grid.spacing()[1];
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Node_index n = Node_index(i);
    if(!grid.is_node(n)) continue;
    const auto uv = grid.coordinates(n);
    const auto j = surface.jet(uv[0], uv[1]);
    const FT dA = CGAL::sqrt(j.S_u.cross(j.S_v).squaredNorm());
    if(!std::isfinite(CGAL::to_double(dA)))
      throw Invalid_input("parametric_node_areas: |S_u x S_v| is not finite at " + grid.describe(n));
    FT w = dA * cell;
    const auto idx = grid.grid_index(n);
    for(int ax = 0; ax < 2; ++ax)
      if(!grid.is_periodic(ax) && ax != grid.pole_axis() && (idx[ax] == 0 || idx[ax] == grid.sizes()[ax] - 1))
        w /= FT(2);
    a[i] = w;
  }
  return a;
}

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The absolute Gaussian curvature `|K| = |k1 k2|` at each node of a 2D grid over the
parameters of `surface`, from the exact jet: the paper's seed order for the curvature metric MC
(section 5.1).

\tparam Surface a model of `ParametricSurface_3`
\tparam Grid `Regular_grid_2<Traits>` whose coordinate 0 is `u` and coordinate 1 is `v`
\returns one value per slot of `grid` (0 for slots that are not nodes); wrap it with
`CGAL::make_property_map()` for the `scalar_map` of `segment_into_shape_clusters()`
\throws Invalid_input where the geometry cannot be computed (singular `G`), naming `(u, v)`.
*/
template <class Surface, class Grid>
std::vector<typename Surface::FT> parametric_gaussian_curvature_keys(const Surface& surface, const Grid& grid)
{
  typedef typename Surface::FT FT;
  typedef typename Grid::Node_index Node_index;
  std::vector<FT> k(grid.number_of_slots(), FT(0));
  for(std::size_t i = 0; i < k.size(); ++i) {
    const Node_index n = Node_index(i);
    if(!grid.is_node(n)) continue;
    const auto uv = grid.coordinates(n);
    k[i] = CGAL::abs(compute_parametric_geometry(surface, uv[0], uv[1]).gaussian_curvature);
  }
  return k;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_PARAMETRIC_GRID_MAPS_H
