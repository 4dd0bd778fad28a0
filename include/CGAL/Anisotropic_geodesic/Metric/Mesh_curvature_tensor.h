// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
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
\throws Invalid_input if `rings` < 1, `radius` is negative or not finite, or a vertex belongs to
a connected component of fewer than 6 vertices.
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
      if(!grew) {
        std::ostringstream s;
        s << "compute_mesh_principal_curvatures: " << d.describe(n)
          << " lies in a connected component of fewer than 6 vertices: a jet fit needs 6";
        throw Invalid_input(s.str());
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

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The isotropic metric on a mesh: `M3` = identity, so that the solver computes geodesic
distances (a model of `TensorField`, constant).

\tparam Traits a model of `AnisotropicGeodesicTraits`
\cgalModels `TensorField`
*/
template <class Traits>
class Isotropic_mesh_metric : public Constant_tensor_field<Traits, 3>
{
public:
  /// The identity field.
  Isotropic_mesh_metric() : Constant_tensor_field<Traits, 3>(Eigen::Matrix<typename Traits::FT, 3, 3>::Identity()) {}
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief The curvature metric MC on a mesh: at each vertex the tangent tensor
\f$ M3 = s(k_1)\, d_1 d_1^T + s(k_2)\, d_2 d_2^T + \max(s(k_1), s(k_2))\, n n^T \f$ with
\f$ s(k) = 1/(\delta + |k|)^p \f$ and the principal curvatures and directions of
`compute_mesh_principal_curvatures()` (a model of `TensorField` for `Triangle_mesh_domain`).

The tangent part is the paper's MC, the same formula as for parametric surfaces
(`curvature_tangent_tensor()`): along a principal direction the cost per unit length is
\f$ 1/\sqrt{s(k_i)} = (\delta + |k_i|)^{p/2} \f$. The normal value only makes `M3` invertible:
the mesh update measures edge vectors, whose normal component is `O(h^2)` of their length, so it
changes the costs by a relative `O(h^2)`; the largest tangent value is chosen so that a normal
component is never dearer than a tangent one, and so that an umbilic gets `M3 = s I` (the
scaled isotropic metric, exactly).

`delta` is absolute (units of 1 / length); for a value relative to the model's size divide by
the bounding-box diagonal.

\tparam Domain a `Triangle_mesh_domain`
\cgalModels `TensorField`
*/
template <class Domain>
class Mesh_curvature_tensor_metric
{
public:
  /// The number type.
  typedef typename Domain::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// The coordinates.
  typedef typename Domain::Coordinates Coordinates;

  /*!
  The metric of `d` from curvatures estimated with `compute_mesh_principal_curvatures(d, rings,
  radius)`.
  \throws Invalid_input if `delta` or `exponent` is not finite and positive, and as
  `compute_mesh_principal_curvatures()`.
  */
  Mesh_curvature_tensor_metric(const Domain& d, FT delta, FT exponent = FT(1), int rings = 2, FT radius = FT(0))
  {
    internal::check_curvature_metric_parameters(delta, exponent);
    build(compute_mesh_principal_curvatures(d, rings, radius), delta, exponent);
  }

  /*!
  The metric from given curvatures, indexed by node.
  \throws Invalid_input if `delta` or `exponent` is not finite and positive.
  */
  Mesh_curvature_tensor_metric(const std::vector<Mesh_principal_curvatures<FT>>& c, FT delta, FT exponent = FT(1))
  {
    internal::check_curvature_metric_parameters(delta, exponent);
    build(c, delta, exponent);
  }

  /// The tensor at node `n`.
  template <class Node_index>
  const Matrix& operator()(Node_index n, const Coordinates& /* x */) const { return m_[n]; }

  /// The Gaussian curvature `k1 k2` of the estimated curvatures at node `n`: the optional
  /// `TensorField` member by which `Shape_cluster_segmentation::segment()` orders the seeds by `|K|`.
  template <class Node_index>
  FT gaussian_curvature(Node_index n, const Coordinates& /* x */) const { return K_[n]; }

  /// \cond SKIP_IN_MANUAL
private:
  void build(const std::vector<Mesh_principal_curvatures<FT>>& c, FT delta, FT p)
  {
    m_.resize(c.size());
    K_.resize(c.size());
    for(std::size_t n = 0; n < c.size(); ++n) {
      K_[n] = c[n].k1 * c[n].k2;
      const FT s1 = FT(std::pow(CGAL::to_double(delta + CGAL::abs(c[n].k1)), -CGAL::to_double(p)));
      const FT s2 = FT(std::pow(CGAL::to_double(delta + CGAL::abs(c[n].k2)), -CGAL::to_double(p)));
      const Matrix m = s1 * c[n].d1 * c[n].d1.transpose() + s2 * c[n].d2 * c[n].d2.transpose() +
                       (std::max)(s1, s2) * c[n].normal * c[n].normal.transpose();
      m_[n] = FT(0.5) * (m + m.transpose());
    }
  }

  std::vector<Matrix> m_;
  std::vector<FT> K_;
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief A user metric on a mesh: the 3 x 3 tensor of each vertex read from a property map (a
model of `TensorField` for `Triangle_mesh_domain`).

The tensor acts on tangent vectors (`M3`, as in `Mesh_curvature_tensor_metric`) and must be
symmetric positive definite on the whole space: give the normal direction a positive value (it
matters to `O(h^2)` only). The solver checks every tensor and names the vertex of a bad one.

\tparam Domain a `Triangle_mesh_domain`
\tparam VertexTensorMap a readable property map from `Domain::vertex_descriptor` to a type
convertible to `Eigen::Matrix<FT, 3, 3>`
\cgalModels `TensorField`
*/
template <class Domain, class VertexTensorMap>
class Mesh_vertex_tensor_metric
{
public:
  /// The number type.
  typedef typename Domain::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// The coordinates.
  typedef typename Domain::Coordinates Coordinates;

  /// The metric of the tensors `map` on the vertices of `d`; both must outlive it.
  Mesh_vertex_tensor_metric(const Domain& d, VertexTensorMap map) : d_(&d), map_(map) {}

  /// The tensor at node `n`: the map's value at its vertex.
  template <class Node_index>
  Matrix operator()(Node_index n, const Coordinates& /* x */) const { return Matrix(get(map_, d_->vertex(n))); }

  /// \cond SKIP_IN_MANUAL
private:
  const Domain* d_;
  VertexTensorMap map_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_CURVATURE_TENSOR_H
