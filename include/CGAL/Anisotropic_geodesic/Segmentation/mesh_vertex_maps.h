// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_MESH_VERTEX_MAPS_H
#define CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_MESH_VERTEX_MAPS_H

#include <CGAL/Anisotropic_geodesic/Geometry/Mesh_principal_curvatures.h>

#include <CGAL/number_utils.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The surface area carried by each vertex of a mesh domain: a third of the area of each
incident triangle (the barycentric cells), so that the sum over all nodes is the mesh's area.
The weights of the shape-cluster signatures and the `area` of a cluster on a mesh, as
`parametric_node_areas()` is on a parametric grid.

\tparam Domain a `Triangle_mesh_domain`
\returns one area per node of `d`; wrap it with `CGAL::make_property_map()` for a property map
*/
template <class Domain>
std::vector<typename Domain::FT> mesh_vertex_areas(const Domain& d)
{
  typedef typename Domain::FT FT;
  typedef typename Domain::Node_index Node_index;
  std::vector<FT> a(d.number_of_nodes(), FT(0));
  for(std::size_t n = 0; n < a.size(); ++n) {
    const Node_index* ring = d.ring(Node_index(n));
    typedef typename Domain::Coordinates Vec;  // not `auto`: Eigen expressions would outlive their operands
    const Vec x = d.coordinates(Node_index(n));
    const auto* t = d.ring_triangles(Node_index(n));
    for(std::size_t k = 0; k < d.number_of_ring_triangles(Node_index(n)); ++k) {
      const Vec e1 = d.coordinates(ring[t[k][0]]) - x, e2 = d.coordinates(ring[t[k][1]]) - x;
      a[n] += e1.cross(e2).norm() / FT(6);  // a third of half the cross product
    }
  }
  return a;
}

/*!
\ingroup PkgAnisotropicGeodesicSegmentation

\brief The absolute Gaussian curvature `|k1 k2|` of each vertex, from the curvatures of
`compute_mesh_principal_curvatures()`: the paper's seed order for the curvature metric (MC)
on a mesh, as `parametric_gaussian_curvature_keys()` is on a parametric grid.

\returns one key per node; wrap it with `CGAL::make_property_map()` for a property map
*/
template <class FT>
std::vector<FT> mesh_gaussian_curvature_keys(const std::vector<Mesh_principal_curvatures<FT>>& c)
{
  std::vector<FT> k(c.size());
  for(std::size_t n = 0; n < c.size(); ++n) k[n] = CGAL::abs(c[n].k1 * c[n].k2);
  return k;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SEGMENTATION_MESH_VERTEX_MAPS_H
