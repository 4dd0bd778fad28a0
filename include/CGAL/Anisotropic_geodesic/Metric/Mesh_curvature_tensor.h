// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_CURVATURE_TENSOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_MESH_CURVATURE_TENSOR_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Mesh_principal_curvatures.h>
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>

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
