// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_MESH_PRINCIPAL_CURVATURES_H
#define CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_MESH_PRINCIPAL_CURVATURES_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The principal curvatures and directions at a mesh vertex, estimated by
`compute_mesh_principal_curvatures()`.

Sign convention of the package (method notes, section 1): `k > 0` where the surface bends away
from the normal, so a sphere whose faces are oriented outwards has `k1 = k2 = +1/R`.
*/
template <class FT>
struct Mesh_principal_curvatures
{
  /// The first principal curvature (the larger one of the jet fit's Monge form, negated).
  FT k1 = FT(0);
  /// The second principal curvature.
  FT k2 = FT(0);
  /// The unit principal direction of `k1`.
  Eigen::Matrix<FT, 3, 1> d1 = Eigen::Matrix<FT, 3, 1>::UnitX();
  /// The unit principal direction of `k2`.
  Eigen::Matrix<FT, 3, 1> d2 = Eigen::Matrix<FT, 3, 1>::UnitY();
  /// The unit normal, oriented like the mesh's faces; `(d1, d2, normal)` is orthonormal.
  Eigen::Matrix<FT, 3, 1> normal = Eigen::Matrix<FT, 3, 1>::UnitZ();
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief Estimates the principal curvatures and directions at every vertex of a mesh domain by
fitting a degree-2 jet (`CGAL::Monge_via_jet_fitting`, `d = d' = 2`) to a neighbourhood of the
vertex.

The neighbourhood is the `rings`-ring of the vertex when `radius` is 0, else the vertices within
Euclidean distance `radius` that are connected to it through such vertices. A fit needs at least
6 points: a smaller neighbourhood is grown ring by ring. The Monge normal is oriented like the
mesh's faces (`CGAL::Polygon_mesh_processing::compute_vertex_normal()`).

Time: linear in the number of vertices times the neighbourhood size.

\tparam Domain a `Triangle_mesh_domain`
\returns the curvatures indexed by node (slot) of `d`
\throws Invalid_input if `rings` < 1, `radius` is negative or not finite, a vertex belongs to
a connected component of fewer than 6 vertices, or `rings` reach past the whole component of a
vertex (the message gives the largest number of rings that does not).
*/
template <class Domain>
std::vector<Mesh_principal_curvatures<typename Domain::FT>>
compute_mesh_principal_curvatures(const Domain& d, int rings = 2, typename Domain::FT radius = typename Domain::FT(0))
{
  typedef typename Domain::FT FT;
  typedef typename Domain::Node_index Node_index;
  typedef typename Domain::Mesh_kernel K;
  typedef typename Domain::Coordinates Vec;
  typedef CGAL::Monge_via_jet_fitting<K> Fitting;
  if(rings < 1) throw Invalid_input("compute_mesh_principal_curvatures: rings = " + std::to_string(rings) + " must be >= 1");
  if(!(radius >= FT(0)) || !std::isfinite(CGAL::to_double(radius)))
    throw Invalid_input("compute_mesh_principal_curvatures: radius " + std::to_string(CGAL::to_double(radius)) +
                        " must be finite and >= 0");
  const std::size_t nn = d.number_of_nodes();
  std::vector<Mesh_principal_curvatures<FT>> out(nn);
  std::vector<std::uint32_t> mark(nn, 0);  // visit stamp per node: no clearing between vertices
  std::uint32_t stamp = 0;
  std::vector<Node_index> hood;
  std::vector<typename K::Point_3> pts;
  auto to_point = [](const Vec& x) {
    return typename K::Point_3(CGAL::to_double(x[0]), CGAL::to_double(x[1]), CGAL::to_double(x[2]));
  };
  for(Node_index n = 0; n < Node_index(nn); ++n) {
    ++stamp;
    hood.assign(1, n);
    mark[n] = stamp;
    const Vec x = d.coordinates(n);
    // Breadth-first, ring by ring; `done` is the end of the previous ring in `hood`.
    std::size_t begin = 0;
    for(int ring = 1;; ++ring) {
      const std::size_t end = hood.size();
      for(std::size_t k = begin; k < end; ++k) {
        const Node_index* r = d.ring(hood[k]);
        for(std::size_t i = 0; i < d.ring_size(hood[k]); ++i) {
          const Node_index m = r[i];
          if(mark[m] == stamp) continue;
          if(radius > FT(0) && hood.size() >= 6 && (d.coordinates(m) - x).norm() > radius) continue;
          mark[m] = stamp;
          hood.push_back(m);
        }
      }
      begin = end;
      const bool grew = hood.size() > end;
      const bool enough = hood.size() >= 6 && (radius > FT(0) ? !grew : ring >= rings);
      if(enough) break;
      if(!grew && hood.size() >= 6) {
        // (Only with rings: a radius stops when the neighbourhood stops growing.) A neighbourhood
        // past the whole component is not a local fit: the rings are too many, not the mesh too small.
        std::ostringstream s;
        s << "compute_mesh_principal_curvatures: rings = " << rings << " reaches past the whole connected component of "
          << d.describe(n) << " (" << hood.size() << " vertices, all within " << ring - 1
          << " rings): give at most " << ring - 1 << " rings";
        throw Invalid_input(s.str());
      }
      if(!grew) {
        throw Invalid_input(internal::error_message("compute_mesh_principal_curvatures: ", d.describe(n),
            " lies in a connected component of fewer than 6 vertices: a jet fit needs 6"));
      }
    }
    pts.clear();
    for(Node_index m : hood) pts.push_back(to_point(d.coordinates(m)));  // the vertex first: the fit's origin
    Fitting fit;
    typename Fitting::Monge_form mf = fit(pts.begin(), pts.end(), 2, 2);
    const auto vn = CGAL::Polygon_mesh_processing::compute_vertex_normal(
        d.vertex(n), d.mesh(), CGAL::parameters::geom_traits(K()));
    mf.comply_wrt_given_normal(typename K::Vector_3(vn.x(), vn.y(), vn.z()));
    auto vec = [](const typename K::Vector_3& v) {
      return Vec(FT(CGAL::to_double(v.x())), FT(CGAL::to_double(v.y())), FT(CGAL::to_double(v.z())));
    };
    Mesh_principal_curvatures<FT>& c = out[n];
    // Monge form: z = (k1 x^2 + k2 y^2) / 2 along the normal, so a surface bending away from
    // the normal has a negative Monge curvature; the package's sign is the opposite.
    c.k1 = -FT(CGAL::to_double(mf.principal_curvatures(0)));
    c.k2 = -FT(CGAL::to_double(mf.principal_curvatures(1)));
    c.d1 = vec(mf.maximal_principal_direction()).normalized();
    c.d2 = vec(mf.minimal_principal_direction()).normalized();
    c.normal = vec(mf.normal_direction()).normalized();
  }
  return out;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_MESH_PRINCIPAL_CURVATURES_H
