// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_METRIC_TENSOR_FIELD_FROM_FUNCTOR_H
#define CGAL_ANISOTROPIC_GEODESIC_METRIC_TENSOR_FIELD_FROM_FUNCTOR_H

#include <Eigen/Core>

#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief A tensor field given by a user functor of the node coordinates.

The solver evaluates the functor once per node, before it iterates, and checks every value:
a non-finite or non-SPD tensor throws `Invalid_input` naming the node and the value.

\tparam Traits a model of `AnisotropicGeodesicTraits`
\tparam D the dimension of the discretization's coordinates
\tparam F a functor `Eigen::Matrix<FT, D, D>(const Eigen::Matrix<FT, D, 1>&)`

\cgalModels `TensorField`
*/
template <class Traits, int D, class F>
class Tensor_field_from_functor
{
public:
  /// The number type.
  typedef typename Traits::FT FT;
  /// The tensor type.
  typedef Eigen::Matrix<FT, D, D> Matrix;
  /// The coordinate type.
  typedef Eigen::Matrix<FT, D, 1> Coordinates;
  /// The field varies from node to node.
  static constexpr bool is_constant = false;

  /// Wraps `f`.
  explicit Tensor_field_from_functor(F f) : f_(std::move(f)) {}

  /// The tensor at node `n` of coordinates `x`: `f(x)`.
  template <class Node_index>
  Matrix operator()(Node_index /* n */, const Coordinates& x) const { return f_(x); }

private:
  F f_;
};

/*!
\ingroup PkgAnisotropicGeodesicMetrics
Creates a `Tensor_field_from_functor<Traits, D, F>` from `f`.
*/
template <class Traits, int D, class F>
Tensor_field_from_functor<Traits, D, F> make_tensor_field(F f)
{
  return Tensor_field_from_functor<Traits, D, F>(std::move(f));
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_METRIC_TENSOR_FIELD_FROM_FUNCTOR_H
