// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_TANGENT_TENSOR_FIELD_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_TANGENT_TENSOR_FIELD_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief A metric given by the user as a tensor of the tangent plane in 3D space, at each point of
a parametric surface, mapped to parameter coordinates: `M_uv = G^-1 J^T M3 J G^-1`
(`parameter_tensor_from_tangent()`, method notes, section 1).

The functor receives the surface point and its unit normal `S_u x S_v / |S_u x S_v|` and returns
a symmetric 3 x 3 tensor `M3` acting on tangent vectors; only its restriction to the tangent
plane matters (its normal component is ignored), and that restriction must be positive definite.
`M3` = identity gives `G^-1`, the isotropic surface-geodesic metric; the cost per unit length
along a tangent eigenvector of `M3` of eigenvalue `m` is `1 / sqrt(m)`. Because the tensor is
given in 3D, the metric does not depend on the parameterization.

\tparam Surface a model of `ParametricSurface_3`
\tparam F a functor with
`Eigen::Matrix<FT, 3, 3> operator()(const Traits::Point_3& p, const Traits::Vector_3& normal) const`
(the result only needs to be convertible to `Eigen::Matrix<FT, 3, 3>`)

\cgalModels `TensorField`
*/
template <class Surface, class F>
class Tangent_tensor_field
{
public:
  /// \name Types
  /// @{

  /// The traits class of the surface.
  typedef typename Surface::Traits Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, 2, 2> Matrix;
  /// A 3 x 3 tangent-plane tensor.
  typedef Eigen::Matrix<FT, 3, 3> Matrix3;
  /// The coordinate type `(u, v)`.
  typedef Eigen::Matrix<FT, 2, 1> Coordinates;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The 3D vector type.
  typedef typename Traits::Vector_3 Vector_3;
  /// @}

  /// The field varies from node to node.
  static constexpr bool is_constant = false;

  /// Creates the field of surface `s` (copied) and functor `f` (copied).
  explicit Tangent_tensor_field(const Surface& s, F f = F()) : s_(s), f_(std::move(f)) {}

  /*!
  The tangent tensor `M3 = f(S(u, v), n(u, v))` at parameter point `uv`.
  Constant time plus one call of the functor.
  \throws Invalid_input naming `(u, v)` where `G` is singular, or where `M3` has a non-finite
  entry or is not symmetric (to a relative 1e-10).
  */
  Matrix3 tangent_tensor(const Coordinates& uv) const
  {
    return tangent_tensor(compute_parametric_geometry(s_, uv[0], uv[1]), uv);
  }

  /*!
  The tensor `M_uv = G^-1 J^T M3 J G^-1` at parameter point `uv`. Constant time plus one call of
  the functor. Whether `M_uv` is positive definite is checked by the solver, which names the node.
  \throws Invalid_input as `tangent_tensor()`.
  */
  template <class Node_index>
  Matrix operator()(Node_index /* n */, const Coordinates& uv) const
  {
    const Parametric_geometry<Traits> g = compute_parametric_geometry(s_, uv[0], uv[1]);
    return parameter_tensor_from_tangent<FT>(g.J, g.G, tangent_tensor(g, uv));
  }

  /// The surface.
  const Surface& surface() const { return s_; }
  /// The functor.
  const F& functor() const { return f_; }

private:
  /// \cond SKIP_IN_MANUAL
  Matrix3 tangent_tensor(const Parametric_geometry<Traits>& g, const Coordinates& uv) const
  {
    const Point_3 p(g.point[0], g.point[1], g.point[2]);
    const Vector_3 nrm(g.normal[0], g.normal[1], g.normal[2]);
    const Matrix3 M3 = f_(p, nrm);
    double scale = 0;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) {
        const double v = CGAL::to_double(M3(i, j));
        if(!std::isfinite(v))
          throw Invalid_input("tangent tensor field: the tensor at " + internal::uv_to_string(uv[0], uv[1]) +
                              " has a non-finite entry: " + internal::matrix_to_string<FT, 3>(M3));
        scale = (std::max)(scale, std::abs(v));
      }
    for(int i = 0; i < 3; ++i)
      for(int j = i + 1; j < 3; ++j)
        if(std::abs(CGAL::to_double(M3(i, j) - M3(j, i))) > 1e-10 * scale)
          throw Invalid_input("tangent tensor field: the tensor at " + internal::uv_to_string(uv[0], uv[1]) +
                              " is not symmetric: " + internal::matrix_to_string<FT, 3>(M3));
    return M3;
  }

  Surface s_;
  F f_;
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics

Creates a `Tangent_tensor_field<Surface, F>` from the surface `s` and the functor `f`.
*/
template <class Surface, class F>
Tangent_tensor_field<Surface, F> make_tangent_tensor_field(const Surface& s, F f)
{
  return Tangent_tensor_field<Surface, F>(s, std::move(f));
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_TANGENT_TENSOR_FIELD_H
